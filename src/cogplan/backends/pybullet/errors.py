"""The one exception skills raise: `SkillFailed`, kept in a leaf so every layer can raise it."""

from __future__ import annotations


class SkillFailed(Exception):
    """A skill cannot go on; the message says why, for the tree's feedback."""
