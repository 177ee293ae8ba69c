"""A household's habits: statements of where things belong ("we keep the mugs in the cabinet", "fruit
lives in the bowl", "in our kitchen, washed spoons go in the drawer"), read off a command before the rest.

A statement is one sentence, or one comma-separated part of one, of a form below; what it is about
and where are grounded in the room as any phrase is (`ground_phrase`), and either naming nothing
here is UnknownObject. A habit covers the scene nouns of what its subject names ("fruit": the
apples), so that "put the apple away" finds it; a later statement about the same thing (and
condition) replaces an earlier one. Habits are values: a reading returns the habits in force.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from typing import Sequence

from cogplan.errors import AmbiguousReference, UnknownObject
from cogplan.world import Scene, WorldState
from cogplan.world.queries import is_graspable, template_predicate

_ADVERBS = r"(?:(?:usually|always|normally|generally|often|typically|tend to|like to|mostly)\s+)*"
_PREFIX = (r"(?:(?:just so you know|for your information|for reference|fyi|by the way|note that|remember that|"
           r"remember|as a rule|house rule:?|for the record),?\s+)?"
           r"(?:(?:in|at|around) (?:our|this|the|my) (?:house|home|kitchen|household|place|bathroom|bedroom|"
           r"living room|room|flat|apartment|family),?\s+)?(?:here,?\s+)?")
_RELATION = r"(?P<rel>on top of|inside|into|onto|in|on|at)"
_AFTER = r"(?:\s+(?:after|once|when|whenever)\s+(?P<after>.+))?"
_STATEMENTS = tuple(re.compile(pattern) for pattern in (
    rf"^{_PREFIX}(?:we|i)\s+{_ADVERBS}(?:keep|store|put|leave|place|stow)\s+(?P<what>.+?)\s+{_RELATION}\s+"
    rf"(?P<where>.+?){_AFTER}$",
    rf"^{_PREFIX}(?P<what>.+?)\s+{_ADVERBS}(?:go|goes|belong|belongs|live|lives|stay|stays|are kept|is kept|"
    rf"are stored|is stored|should go|should be kept|have their place|has its place)\s+{_ADVERBS}{_RELATION}\s+"
    rf"(?P<where>.+?){_AFTER}$",
    rf"^{_PREFIX}(?:the |our )?(?:(?:usual|proper|regular|normal|right) )?(?:place|spot|home) (?:for|of) (?P<what>.+?) "
    rf"is {_RELATION}\s+(?P<where>.+?){_AFTER}$",
    rf"^{_PREFIX}(?:the )?(?P<what>.+?)(?:'s|s') (?:usual )?(?:place|spot|home) is {_RELATION}\s+"
    rf"(?P<where>.+?){_AFTER}$",
))
# Where a statement's place ends and an instruction after it begins: "... in the drawer, rinse the spoon".
_WHERE_ENDS = re.compile(r"\s*,\s*|\s+(?:and then|then|and|so)\s+")
_LEADING = re.compile(r"^(?:all (?:of )?(?:the |our )?|the |our |my |any |every |a |an )+")
_PRONOUNS = {"it", "they", "this", "that", "these", "those", "he", "she", "we", "i", "you", "them"}
MAX_SUBJECT_WORDS = 5


@dataclass(frozen=True)
class Habit:
    """Where things of a kind belong: `what` as said ("mugs"), the scene nouns it covers, the place
    (`where`, an object of the room) and how things go there (`relation`); `condition` is a state word
    said of them ("washed"), `said` the statement."""

    what: str
    nouns: tuple[str, ...]
    where: str
    relation: str
    condition: str = ""
    said: str = ""
    things: tuple[str, ...] = field(default=(), compare=False)  # what it named in the room when said

    @property
    def text(self) -> str:
        """ "washed spoons go in drawer_1" """
        verb = "goes" if len(self.nouns) == 1 and not self.what.endswith("s") else "go"
        return f"{self.condition + ' ' if self.condition else ''}{self.what} {verb} {self.relation} {self.where}"

    def covers(self, noun: str) -> bool:
        return noun in self.nouns

    def to_json(self) -> dict:
        return {"what": self.what, "where": self.where, "relation": self.relation, "condition": self.condition,
                "nouns": list(self.nouns), "said": self.said, "text": self.text}


@dataclass(frozen=True)
class Statements:
    """A command's habit statements, read as habits, and what is left of it to read as an instruction."""

    rest: str
    stated: tuple[Habit, ...]
    named: tuple = ()  # what the statements were about, for "it" after them: any one of each kind


def read_statements(text: str, scene: Scene, state: WorldState, mentions: Sequence = (),
                    choose=None) -> Statements:
    """The habits `text` states and the text without them ("" when it only states)."""
    rest: list[str] = []
    stated: list[Habit] = []
    for sentence in _sentences(text):
        before = len(stated)
        habit, after = _statement(sentence, scene, state, mentions, choose)
        if habit is not None:
            stated.append(habit)
            rest += [after] if after else []
            continue
        parts = [part for part in re.split(r"\s*,\s*", sentence) if part]
        kept = []
        for part in parts:
            habit, after = _statement(part, scene, state, mentions, choose) if len(parts) > 1 else (None, "")
            if habit is None:
                kept.append(part)
            else:
                stated.append(habit)
                kept += [after] if after else []
        rest.append(", ".join(kept) if len(stated) > before else sentence)
    if not stated:
        return Statements(text, ())
    from cogplan.language.records.references import Mention

    named = tuple(Mention(habit.things, False, "object", indefinite=len(habit.things) > 1) for habit in stated)
    return Statements(". ".join(piece.strip(" .;,") for piece in rest if piece.strip(" .;,")), tuple(stated), named)


def in_force(habits: Sequence[Habit], stated: Sequence[Habit]) -> tuple[Habit, ...]:
    """The habits after `stated`: each new one replaces an older one about the same things and condition."""
    kept = list(habits)
    for new in stated:
        kept = [h for h in kept if not (set(h.nouns) & set(new.nouns) and h.condition == new.condition)] + [new]
    return tuple(kept)


def forget(habits: Sequence[Habit], what: str = "") -> tuple[Habit, ...]:
    """The habits without those about `what` ("mugs", "mug", "the mugs"); without all when `what` is empty."""
    words = {singular(word) for word in _LEADING.sub("", what.lower().strip()).split()}
    if not words:
        return ()
    return tuple(h for h in habits if not (words & ({singular(w) for w in h.what.split()} | set(h.nouns))))


def acknowledgement(stated: Sequence[Habit]) -> str:
    """What cogplan answers to a command that only states habits."""
    return "noted: " + "; ".join(habit.text for habit in stated)


def habit_words(habit: Habit, scene: Scene) -> set[str]:
    """The single words that name what a habit covers: its subject's head, its nouns and their synonyms."""
    words = {singular(habit.what.split()[-1]), *habit.nouns}
    words |= {word.lower() for word, target in scene.synonyms.items()
              if target.lower() in habit.nouns and " " not in word}
    return words


def _sentences(text: str) -> list[str]:
    return [s.strip() for s in re.split(r"(?<=[.!?;])\s+|;\s*", text.strip()) if s.strip(" .;!")]


def _statement(sentence: str, scene: Scene, state: WorldState, mentions: Sequence,
               choose) -> tuple[Habit | None, str]:
    """The habit one sentence states, and the instruction after its place ("" for none); (None, "") if none."""
    clause = " ".join(sentence.strip(" .!;").split())
    lowered = clause.lower()
    for pattern in _STATEMENTS:
        match = pattern.match(lowered)
        if match is None or not _a_subject(match.group("what"), scene):
            continue
        where, after = _where_and_after(clause[match.start("where"):match.end("where")])
        habit = _habit(match, where, clause, scene, state, mentions, choose)
        if match.group("after"):
            habit = _with_condition_after(habit, match.group("after"), scene)
        return habit, after
    return None, ""


def _a_subject(what: str, scene: Scene) -> bool:
    """A noun phrase, not a clause: short, no pronoun first, no verb of the domain first, no "where"."""
    words = what.split()
    if not words or len(words) > MAX_SUBJECT_WORDS or words[0] in _PRONOUNS or "where" in words or "," in what:
        return False
    verbs = {phrase[0] for spec in scene.domain.intents.values() for phrase in spec.words}
    return words[0] not in verbs or words[0] in scene.domain.states  # "clean spoons" is a state, not a verb


def _where_and_after(where: str) -> tuple[str, str]:
    pieces = _WHERE_ENDS.split(where, maxsplit=1)
    return pieces[0], (pieces[1] if len(pieces) > 1 else "")


def _habit(match: re.Match, where_said: str, clause: str, scene: Scene, state: WorldState, mentions: Sequence,
           choose) -> Habit:
    from cogplan.language.readers.phrases import ground_phrase

    what = match.group("what")
    things = ground_phrase(what, scene, state, mentions)
    if not things.names:
        raise UnknownObject(f"'{clause}': there is no '{what}' here to keep anywhere"
                            + (f" ({things.error.message})" if things.error else ""), list(things.error.candidates)
                            if things.error else [])
    place = ground_phrase(where_said, scene, state, mentions)
    if not place.names:
        raise UnknownObject(f"'{clause}': there is no '{where_said}' here to keep {what} in"
                            + (f" ({place.error.message})" if place.error else ""), list(place.error.candidates)
                            if place.error else [])
    where = _one_place(place, where_said, scene, state, choose)
    condition, subject = _condition(what, scene)
    nouns = tuple(dict.fromkeys(scene.object(name).noun for name in things.names if is_graspable(name, scene)))
    if not nouns:
        raise UnknownObject(f"'{clause}': '{what}' names nothing that can be put somewhere", list(things.names))
    things_named = tuple(name for name in things.names if is_graspable(name, scene))
    return Habit(subject, nouns, where, _relation(where, match.group("rel"), scene), condition, clause, things_named)


def _one_place(place, said: str, scene: Scene, state: WorldState, choose) -> str:
    names = tuple(name for name in place.names if not is_graspable(name, scene) or scene.is_a(
        name, *scene.domain.intents[scene.domain.role("put", "place")].target_types)) or place.names
    if len(names) == 1:
        return names[0]
    from cogplan.world.queries import describe_object

    question = f"Which {place.noun}: {', '.join(names[:-1])} or {names[-1]}?"
    if choose is None:
        raise AmbiguousReference(question, candidates=list(names))
    chosen = choose(question, list(names), [describe_object(n, scene, state) for n in names])
    if chosen not in names:
        raise AmbiguousReference(f"{question} ({chosen!r} is not one of them)", candidates=list(names))
    return chosen


def _condition(what: str, scene: Scene) -> tuple[str, str]:
    """The state word said of the subject ("washed spoons") and the subject without it and its determiner."""
    words = _LEADING.sub("", what).split()
    said = [w for w in words if w in scene.domain.states]
    rest = [w for w in words if w not in scene.domain.states] or words
    return (said[0] if said else ""), " ".join(rest)


def _with_condition_after(habit: Habit, after: str, scene: Scene) -> Habit:
    """ "we usually put mugs in the coffee maker after heating them": the state the verb brings about."""
    if habit.condition:
        return habit
    verb = after.split()[0] if after.split() else ""
    stem = verb.removesuffix("ing")
    for spec in scene.domain.intents.values():
        if spec.kind != "act" or not any(phrase[0] in (verb, stem, stem + "e") for phrase in spec.words):
            continue
        goals = [atom for goal in spec.goals for atom in goal.atoms]
        for word, template in scene.domain.states.items():
            if goals and template == goals[0]:
                return replace(habit, condition=word)
    return habit


def _relation(where: str, said: str, scene: Scene) -> str:
    """ "in" or "on": as the domain's put intent puts things there, else as said."""
    put = scene.domain.intents.get(scene.domain.role("put", "place"))
    for goal in put.goals if put is not None else ():
        if goal.when and all(scene.is_a(where, kind) for role, kind in goal.when.items() if role == "target"):
            return template_predicate(goal.atoms[0])
    return {"inside": "in", "into": "in", "onto": "on", "on top of": "on"}.get(said, said)


def singular(word: str) -> str:
    """A plural noun's singular, by English spelling: "knives" -> knife, "tomatoes" -> tomato."""
    if word.endswith("ives") and len(word) > 5:
        return word[:-3] + "fe"  # knives
    if word.endswith("oes") and len(word) > 4:
        return word[:-2]  # tomatoes
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "sses", "xes")):
        return word[:-2]
    if word.endswith("s") and not word.endswith("ss") and len(word) > 3:
        return word[:-1]
    return word
