"""The passes that parse a command, in the order `order.PASSES` gives: normalise, clauses, frames,
ground, places, vessels, share, intents (docs/language.md).

These modules import `cogplan.world`, `cogplan.errors`, `cogplan.language.words`, `.records`, `.grounding`, `.intent`, `.spacy_model` and each other.
"""
