"""Records the readers and the passes hand on: a command's annotated words, what phrases refer to,
the discourse, a group's arguments.

These modules import `cogplan.world`, `cogplan.errors`, `cogplan.language.words`, `cogplan.language.intent` and each other.
"""
