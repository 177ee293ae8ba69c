"""The language layer: plain-English commands to grounded intents, with spaCy loaded only when used."""

from __future__ import annotations

from typing import Any, TYPE_CHECKING

# Who can read a command into goals (--nlu): the rules, a language model, or the model for what the rules refuse.
READERS = ("spacy", "llm", "auto")

__all__ = ["READERS", "read_command", "Reading", "parse_command", "ParsedCommand", "language_model"]

if TYPE_CHECKING:
    from cogplan.language.passes.parse import ParsedCommand, parse_command
    from cogplan.language.readers.order import read_command
    from cogplan.language.readers.reading import Reading
    from cogplan.language.spacy_model import language_model

_HOMES = {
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
