"""Grounding a noun phrase in a scene: its head, its pronouns, its modifiers and relations.

These modules import `cogplan.world`, `cogplan.errors`, `cogplan.language.words`, `cogplan.language.records` and each other.
"""
