"""The language layer: plain-English commands to grounded intents (or goal atoms, from the language model).

The readers (readers/) run first, then the passes (passes/), over the word resources (words/), the
records they hand on (records/) and noun-phrase grounding (grounding/); `read_command` is the entry,
`parse_command` the passes alone. spaCy loads on the first parse, not on import. The layer imports
nothing of cogplan but `cogplan.world`, `cogplan.errors` and `cogplan.caching` (tests/language/test_layering.py): what an
intent's goal is, the goal layer hands in (`goals_of`).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

__all__ = ["READERS", "read_command", "Reading", "parse_command", "ParsedCommand", "language_model"]

if TYPE_CHECKING:
    from cogplan.language.passes.parse import ParsedCommand, parse_command
    from cogplan.language.readers import READERS
    from cogplan.language.readers.order import read_command
    from cogplan.language.readers.reading import Reading
    from cogplan.language.spacy_model import language_model

_HOMES = {
    "READERS": "cogplan.language.readers",
    "read_command": "cogplan.language.readers.order",
    "Reading": "cogplan.language.readers.reading",
    "parse_command": "cogplan.language.passes.parse",
    "ParsedCommand": "cogplan.language.passes.parse",
    "language_model": "cogplan.language.spacy_model",
}


def __getattr__(name: str) -> Any:
    # None of these modules imports spaCy at import time; spaCy loads on the first parse.
    if name in _HOMES:
        import importlib

        return getattr(importlib.import_module(_HOMES[name]), name)
    raise AttributeError(f"module 'cogplan.language' has no attribute {name!r}")
