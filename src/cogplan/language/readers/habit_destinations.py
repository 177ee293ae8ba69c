"""Destinations a habit gives ("put the mug away", "put it where it goes", "where we usually keep mugs", "its
usual spot", "put it back"), rewritten into the habit's place before the rest of the command is read.

The thing a destination is for is the noun it names ("where we keep mugs"), else the object of its
verb ("put the mug away"), else the nearest thing before it that a habit covers, else after it,
else what was mentioned before or is held. Of the habits for that thing, one whose condition
the command brings about ("rinse the spoon and put it where it goes": washed spoons) comes
first, then one with no condition. A place said in the command wins: "put the mug back on the
table" is left as it is; so is "away" or "back" that no habit covers (today's meaning: a
cabinet, where it was). "where we keep X" or "its usual place" with no habit for X is
UnknownObject, saying how to tell one.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from cogplan.errors import AmbiguousReference, UnknownObject
from cogplan.language.readers.habits import Habit, habit_words, singular
from cogplan.language.records.discourse import Chooser
from cogplan.world import Scene, WorldState
from cogplan.world.queries import held, is_graspable

_ADVERBS = r"(?:(?:usually|always|normally|generally|often|typically)\s+)*"
_INTO = r"(?:back\s+)?(?:(?:in|on|into|onto|to|at|from)\s+)?"
_WHO = r"(?P<who>it|them|they|that|this|these|those|(?:the |our |my |all )?[a-z]+(?: [a-z]+)?)"
_CLAUSE_END = r"(?=$|[,.;!?]|\s+(?:and|then|after|once|before|when|so)\b)"
_NO_PLACE_AFTER = r"(?!\s+(?:in|on|into|onto|inside|to|at|under|where|from|beside|next)\b)"
_KEEP_VERBS = r"(?:keep|store|put|leave|place|have)"
_BELONG_VERBS = (r"(?:goes|go|belongs|belong|lives|live|stays|stay|is kept|are kept|is usually kept|are usually kept|"
                 r"should go|should be|is stored|are stored|sits|sit)")
_USUAL = r"(?:usual|proper|regular|normal|right|designated|own|rightful)"
_SPOT = r"(?:place|spot|home|location|position)s?"
_AWAY_VERBS = r"(?:put|place|set|stow|tuck|pack|clear|store)"
_BACK_VERBS = r"(?:put|place|set|bring|take|move|return)"
_OBJECT = r"(?P<obj>[^,.;!?]+?)"
# (pattern, whether the phrase means a habit and nothing else: with none known, it is an error)
_SITES = tuple((re.compile(pattern, re.I), only_habit) for pattern, only_habit in (
    (rf"(?P<site>{_INTO}where\s+(?:we|i|you|people)\s+{_ADVERBS}{_KEEP_VERBS}\s+{_WHO}"
     rf"(?:\s+(?:usually|normally|always))?){_CLAUSE_END}", True),
    (rf"(?P<site>{_INTO}where\s+{_WHO}\s+{_ADVERBS}{_BELONG_VERBS})\b", False),
    (rf"(?P<site>{_INTO}(?:its|their|the)\s+{_USUAL}\s+(?:storage\s+|storing\s+|keeping\s+|resting\s+)?{_SPOT}"
     rf"(?:\s+for\s+(?P<who>[a-z]+))?)\b{_NO_PLACE_AFTER}", True),
    (rf"(?P<site>(?:back\s+)?(?:in|on|into|onto|to|from)\s+(?:its|their)\s+(?:place|spot|home)s?)\b{_NO_PLACE_AFTER}",
     False),
    (rf"\b{_AWAY_VERBS}\s+{_OBJECT}\s+(?P<site>away)\b{_NO_PLACE_AFTER}", False),
    (rf"\b{_BACK_VERBS}\s+{_OBJECT}\s+(?P<site>back)\b{_NO_PLACE_AFTER}", False),
))
_AWAY_FIRST = re.compile(rf"\b(?P<verb>put|tuck|stow|pack|clear)\s+away\s+{_OBJECT}{_CLAUSE_END}", re.I)
_MAKE_SURE = re.compile(r"\b(?:make sure|ensure|see to it)\s+(?:that\s+)?(?P<obj>it|they|them|(?:the|two|both|all|all the|all of the) [a-z]+(?: [a-z]+)?)(?:\s+|(?='s))"
                        r"(?:is|are|'s|gets|get|ends up|end up|has been|have been)\s+(?:placed|put|kept|left|stored|set|"
                        r"returned|put back)\s+(?=where|in its|in their|on its|on their|back|away)", re.I)
_PRONOUNS = {"it", "them", "they", "that", "this", "these", "those"}


@dataclass(frozen=True)
class Placed:
    """The command with each habit's destination written in, the habits used, and the chooser to read it with."""

    text: str
    used: tuple[Habit, ...] = ()
    choose: Chooser | None = None


def place_by_habit(text: str, scene: Scene, state: WorldState, mentions: Sequence, habits: Sequence[Habit],
                   choose: Chooser | None) -> Placed:
    """`text` with the destinations its habits give written in; `choose` answers a question about which
    of several alike places with the habit's place, and passes the rest on."""
    if habits:
        text = _MAKE_SURE.sub(lambda m: f"put {m.group('obj')} ", text)
        text = _AWAY_FIRST.sub(lambda m: f"{m.group('verb')} {m.group('obj')} away", text)
    sites = _sites(text)
    if not sites:
        return Placed(text, (), choose)
    used: list[Habit] = []
    asking: list[str] = []
    for match, only_habit in sorted(sites, key=lambda pair: -pair[0].start("site")):
        habit = _habit_for(match, text, scene, state, mentions, habits)
        if habit is None:
            if only_habit:
                raise UnknownObject(f"'{match.group('site')}': no habit says where to keep {_thing(match)}; "
                                    f"say where, or tell cogplan first ('we keep the mugs in the cabinet')", [])
            continue
        destination, ask = _destination(habit, scene, state)
        kept = re.match(r"(?:back\s+)?(to|from)\b", match.group("site"), re.I)  # "from where it lives": a source
        if kept:
            destination = f"{kept.group(1).lower()} {destination.split(' ', 1)[1]}"
        text = text[:match.start("site")] + destination + text[match.end("site"):]
        used.insert(0, habit)
        asking += [habit.where] if ask else []
    return Placed(text, tuple(dict.fromkeys(used)), _answering_with(asking, choose) if asking else choose)


def _sites(text: str) -> list[tuple[re.Match, bool]]:
    found: list[tuple[re.Match, bool]] = []
    for pattern, only_habit in _SITES:
        for match in pattern.finditer(text):
            span = match.span("site")
            if not any(span[0] < m.end("site") and m.start("site") < span[1] for m, _ in found):
                found.append((match, only_habit))
    return found


def _thing(match: re.Match) -> str:
    who = _group(match, "who")
    return who if who and who.lower() not in _PRONOUNS else "it"


def _group(match: re.Match, name: str) -> str:
    return (match.groupdict().get(name) or "").strip()


def _last_phrase(obj: str) -> str:
    """The object of the verb nearest the destination: "the mug in the sink and then put the cup" -> "the cup"."""
    return re.split(r"\b(?:and|then|put|place|set|take|move|bring|return)\b", obj)[-1]


def _habit_for(match: re.Match, text: str, scene: Scene, state: WorldState, mentions: Sequence,
               habits: Sequence[Habit]) -> Habit | None:
    if not habits:
        return None
    for said in (_group(match, "who"), _last_phrase(_group(match, "obj"))):
        words = [w for w in re.findall(r"[a-z]+", said.lower()) if w not in _PRONOUNS]
        if words:
            return _chosen(_covering(words, habits, scene), text, scene)
    before = re.findall(r"[a-z]+", text[:match.start("site")].lower())
    after = re.findall(r"[a-z]+", text[match.end("site"):].lower())
    things = _thing_words(scene)
    for words in (list(reversed(before)), after):
        for word in words:
            found = _covering([word], habits, scene)
            if found or singular(word) in things or word in things:  # the nearest thing named decides
                return _chosen(found, text, scene)
    named = [n for m in reversed(tuple(mentions)) if m.role == "object" for n in m.names] or list(held(scene, state))
    nouns = [scene.object(name).noun for name in named if name in scene.objects and is_graspable(name, scene)]
    for noun in nouns:
        found = [h for h in habits if h.covers(noun)]
        if found:
            return _chosen(found, text, scene)
    return None


def _thing_words(scene: Scene) -> set[str]:
    """The single words naming things that can be put somewhere: their nouns and the synonyms of those."""
    nouns = {obj.noun for obj in scene.objects.values() if is_graspable(obj.name, scene)}
    return nouns | {word.lower() for word, target in scene.synonyms.items() if target.lower() in nouns}


def _covering(words: Sequence[str], habits: Sequence[Habit], scene: Scene) -> list[Habit]:
    forms = {form for word in words for form in (word, singular(word))}
    return [habit for habit in habits if forms & habit_words(habit, scene)]


def _chosen(found: Sequence[Habit], text: str, scene: Scene) -> Habit | None:
    """Of the habits for one thing: the latest whose condition the command brings about, else the latest with none."""
    if not found:
        return None
    said = set(re.findall(r"[a-z]+", text.lower()))
    met = [h for h in found if h.condition and said & _words_for_condition(h.condition, scene)]
    plain = [h for h in found if not h.condition]
    return (met or plain or list(found))[-1]


def _words_for_condition(condition: str, scene: Scene) -> set[str]:
    """The words that bring a condition about or say it: "washed" -> wash, rinse, clean, washed, rinsed ..."""
    template = scene.domain.states.get(condition, "")
    words = {word for word, same in scene.domain.states.items() if same == template}
    for spec in scene.domain.intents.values():
        if any(template in goal.atoms for goal in spec.goals):
            words |= {phrase[0] for phrase in spec.words}
    return words


def _destination(habit: Habit, scene: Scene, state: WorldState) -> tuple[str, bool]:
    """How to say the habit's place so the reader finds it, and whether a question of which one must be answered."""
    from cogplan.language.readers.phrases import ground_phrase

    spoken = habit.where.replace("_", " ")
    if ground_phrase(spoken, scene, state).names == (habit.where,):
        return f"{habit.relation} {spoken}", False
    return f"{habit.relation} the {scene.object(habit.where).noun}", True


def _answering_with(places: Sequence[str], choose: Chooser | None) -> Chooser:
    def answer(question: str, names: Sequence[str], descriptions: Sequence[str] = ()) -> str:
        for place in places:
            if place in names:
                return place
        if choose is None:
            raise AmbiguousReference(question, candidates=list(names))
        return choose(question, names, descriptions)

    return answer
