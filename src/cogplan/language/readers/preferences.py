"""Stated preferences: which one of a kind the household prefers ("I prefer the blue cup", "my favourite cup is
the blue one", "I like my coffee in the blue cup"), read off a command that only states one.

What is preferred is grounded as any phrase is and must be one thing (`naming.one_thing`); the
preference is about its noun ("cup"). The passes use it when a phrase fits several things of that
noun and one will do ("bring me a cup", "the cup"): the preferred one is taken, and the account says
so, where without a preference "the cup" is asked back (`passes/settling.py`).
"""

from __future__ import annotations

import re
from typing import Sequence

from cogplan.language.readers.naming import one_thing
from cogplan.language.records.discourse import Preferred
from cogplan.language.records.references import Mention
from cogplan.world import Scene, WorldState

_FAVOURITE = r"(?:favou?rite|preferred)"
_WORDS = r"[a-z0-9' -]+?"  # what is preferred is words alone, no clause after a comma
_DRINKS = r"(?:coffee|tea|water|juice|milk|drinks?|cocoa|soup|cereal|fruit)"
_PREFERENCES = tuple(re.compile(pattern) for pattern in (
    rf"^(?:i|we)(?:'d| would)? (?:much |really |always )?(?:prefer|rather have) (?P<thing>(?:the|that|this) {_WORDS})"
    r"(?: (?:please|best|most|to the others|over the others))?$",
    rf"^(?:my|our) {_FAVOURITE} (?P<about>[a-z]+(?: [a-z]+)?) is (?P<thing>{_WORDS})$",
    rf"^(?P<thing>(?:the|that) {_WORDS}) is (?:my|our) {_FAVOURITE}(?: (?P<about>[a-z]+(?: [a-z]+)?))?$",
    rf"^(?:i|we) (?:like|love) (?P<thing>(?:the|that) {_WORDS}) (?:best|most)$",
    rf"^(?:i|we) (?:like|want|prefer|have|take) (?:my|our) {_DRINKS} (?:in|from|on) (?P<thing>{_WORDS})$",
))


def read_preference(text: str, scene: Scene, state: WorldState) -> Preferred | None:
    """The preference `text` states, when it only states one (None when it does something else)."""
    said = text.strip().rstrip(".!").strip()
    lowered = said.lower()
    for pattern in _PREFERENCES:
        match = pattern.match(lowered)
        if match is None:
            continue
        thing_said = match.group("thing").strip()
        about = (match.groupdict().get("about") or "").strip()
        if about and re.search(r"\bones?\b", thing_said):  # "my favourite cup is the blue one"
            thing_said = re.sub(r"\bones?\b", about, thing_said)
        thing = one_thing(thing_said, scene, state, "to prefer")
        return Preferred(scene.object(thing).noun, thing, said)
    return None


def acknowledged(told: Sequence) -> str:
    """What cogplan answers to a command that names a place or states a preference."""
    return "noted: " + "; ".join(item.text for item in told)


def chosen_by_preference(parsed) -> tuple[str, ...]:
    """Why a preference chose what the parse settled on, for the account: "the blue cup: your preferred cup"."""
    from cogplan.language.passes.settling import PREFERRED_MARK

    phrases = parsed.explanation.phrases if parsed is not None and parsed.explanation is not None else ()
    return tuple(dict.fromkeys(record.why.split(PREFERRED_MARK, 1)[1].split(";")[0]
                               for record in phrases if PREFERRED_MARK in record.why))


def mention_of(told) -> tuple[Mention, ...]:
    """What a naming or a preference named, for "it" next."""
    return (Mention((told.thing,), False, "object"),)
