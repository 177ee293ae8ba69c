"""The exceptions skills raise, kept in a leaf so every layer can raise them."""

from __future__ import annotations


class SkillFailed(Exception):
    """A skill cannot go on; the message says why, for the tree's feedback."""


class Unreachable(SkillFailed):
    """The skill cannot succeed as things stand: every way of doing it was tried, or there is none,
    so trying again would fail the same way; the message says plainly what cannot be reached."""


class Obstructed(Unreachable):
    """Something lies in the way of a moving part (a door closing on an item): pressing on would
    crush it or fail the same way, so the skill stops and says what is in the way."""
