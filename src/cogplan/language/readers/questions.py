"""Questions about the world ("is the fridge open?", "where is the red cup?", "what is on the table?",
"what are you holding?"), answered from the observed state with no action taken."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from cogplan.errors import UnknownObject
from cogplan.world import Atom, Scene, WorldState, parse_atom
from cogplan.world.queries import held, is_graspable, position_of, robot_place

_OPENERS = ("hey robot", "robot", "please", "tell me", "can you tell me", "could you tell me", "do you know")
_BE = ("is", "are", "'s")
_HOLDING = re.compile(r"^what (are|do) you (holding|carrying|have|hold)( now)?$|^what is in your (hand|hands|gripper)$"
                      r"|^what('s| is) in your (hand|hands|gripper)$|^are you holding anything$")
_WHERE_ARE_YOU = re.compile(r"^where are you( now)?$")


@dataclass(frozen=True)
class Answer:
    """A question, its answer in words, and the facts of the observed state it rests on."""

    question: str
    text: str
    facts: tuple[str, ...]
    about: tuple[str, ...] = ()  # the objects asked about, for "it" in the next command

    def to_json(self) -> dict:
        return {"question": self.question, "text": self.text, "facts": list(self.facts)}


def looks_like_question(text: str) -> bool:
    """One sentence that asks rather than tells: it ends with "?" (and holds no other sentence)."""
    stripped = text.strip()
    return stripped.endswith("?") and not re.search(r"[.!?;]\s+\S", stripped[:-1])


def looking_first(question: str, scene: Scene, state: WorldState) -> str | None:
    """The command that lets the robot see what `question` asks about, when it cannot see it from where it
    is: "open the fridge, then close it" for what is in the fridge while it is shut; None when nothing hides it."""
    words = _plain_words(question)
    at = next((k for k in range(1, len(words) - 1) if words[k] in ("in", "inside")), None)
    openable, opened = scene.domain.role("openable"), scene.domain.conditions.get("open")
    if at is None or not openable or not opened:
        return None
    from cogplan.language.readers.phrases import ground_phrase

    holder = ground_phrase(" ".join(words[at + 1:]), scene, state)
    if not holder.ok or len(holder.names) != 1:
        return None
    name = holder.names[0]
    if not state.matching(openable, name) or parse_atom(opened.replace("?object", name)) in state:
        return None
    verbs = [next((" ".join(spec.words[0]) for spec in scene.domain.intents.values()
                   if spec.words and any(atom in goal.atoms for goal in spec.goals)), None) for atom in (opened, f"(not {opened})")]
    if None in verbs:
        return None
    return f"{verbs[0]} the {name.replace('_', ' ')}, then {verbs[1]} it"  # it is left as it was found


def read_question(text: str, scene: Scene, state: WorldState, mentions: Sequence = ()) -> Answer | None:
    """The answer to `text` from `state`; None when `text` is not a question of a kind read here.

    A phrase naming nothing in the room is UnknownObject; one naming several things is answered
    for each of them (a question needs no choice).
    """
    if not looks_like_question(text):
        return None
    words = _plain_words(text)
    sentence = " ".join(words)
    if _HOLDING.match(sentence):
        return _holding(text, scene, state)
    if _WHERE_ARE_YOU.match(sentence):
        place = robot_place(scene, state)
        if place is None:
            return Answer(text, "I do not know where I am.", ())
        atom = next(a for a in state.facts if a.args == (place,) and a.predicate != "found")
        at = "in" if scene.is_a(place, scene.domain.role("room") or "room") else "at"
        return Answer(text, f"I am {at} {_spoken(place, scene)}.", (str(atom),))
    if len(words) >= 3 and words[0] == "where" and words[1] in _BE:
        return _where(text, _names(words[2:], text, scene, state, mentions), scene, state)
    if len(words) >= 4 and words[0] == "what" and words[1] in _BE and words[2] in _RELATIONS:
        holders = _names(words[3:], text, scene, state, mentions)
        return _contents(text, _RELATIONS[words[2]], holders, scene, state)
    if len(words) >= 3 and words[0] in ("is", "are"):
        if len(words) >= 4 and any(w in _RELATIONS for w in words[2:-1]):
            at = next(k for k in range(2, len(words) - 1) if words[k] in _RELATIONS)
            holders = _names(words[at + 1:], text, scene, state, mentions)
            asked = [w for w in words[1:at] if w != "there"]  # "is there a cup on the table?"
            if asked in (["anything"], ["something"]):
                return _anything(text, _RELATIONS[words[at]], holders, scene, state)
            if len(asked) > 1 and asked[0] in _SOME:  # "any cups", "a cup": is one of them there?
                return _one_of(text, _names(asked[1:], text, scene, state, mentions), _RELATIONS[words[at]],
                               holders, scene, state)
            things = _names(asked, text, scene, state, mentions)
            return _related(text, things, _RELATIONS[words[at]], holders, scene, state)
        condition = _condition(words[-1], scene)
        if condition is not None:
            things = _names(words[1:-1], text, scene, state, mentions)
            return _in_condition(text, things, words[-1], condition, scene, state)
    return None


_RELATIONS = {"on": "on", "in": "in", "inside": "in", "on top of": "on"}
_SOME = ("a", "an", "any", "some")  # a yes/no question naming a kind asks whether one of its kind is there


def _plain_words(text: str) -> list[str]:
    sentence = " ".join(text.lower().replace("?", " ").replace(",", " ").split())
    sentence = sentence.replace("what's", "what is").replace("where's", "where is").replace("on top of", "on")
    for opener in _OPENERS:
        if sentence.startswith(opener + " "):
            sentence = sentence[len(opener) + 1:]
    return [word for word in sentence.split() if word != "please"]


def _condition(word: str, scene: Scene) -> str | None:
    """The goal template a condition word tests: the domain's [conditions], then its [states]."""
    return scene.domain.conditions.get(word) or scene.domain.states.get(word)


def _names(words: Sequence[str], question: str, scene: Scene, state: WorldState, mentions: Sequence) -> tuple[str, ...]:
    """The objects a phrase of the question names (all of them if it fits several)."""
    from cogplan.language.readers.phrases import ground_phrase

    phrase = " ".join(words)
    grounding = ground_phrase(phrase, scene, state, mentions)
    if grounding.error is not None and not grounding.names:
        raise grounding.error
    if not grounding.names:
        raise UnknownObject(f"there is no '{phrase}' here to answer about", [])
    return grounding.names


def _spoken(name: str, scene: Scene) -> str:
    """How an answer names an object: "the red cup", "the kitchen counter"."""
    obj = scene.object(name)
    plain = " ".join(part for part in (obj.colour, obj.noun) if part)
    alike = [o for o in scene.objects.values() if o.noun == obj.noun and o.colour == obj.colour]
    if len(alike) > 1 and obj.names:  # two tables: "the coffee table"
        return f"the {obj.names[0]}"
    return f"the {plain}"


def _listed(names: Sequence[str], scene: Scene) -> str:
    spoken = [_spoken(name, scene) for name in names]
    return spoken[0] if len(spoken) == 1 else ", ".join(spoken[:-1]) + " and " + spoken[-1]


def _be(names: Sequence) -> str:
    return "is" if len(names) == 1 else "are"


def _holding(question: str, scene: Scene, state: WorldState) -> Answer:
    things = held(scene, state)
    if not things:
        empty = [str(a) for a in state.facts if not a.args and a.predicate.startswith("hand")]
        return Answer(question, "Nothing: my hand is empty.", tuple(empty))
    facts = tuple(str(Atom(_take_predicate(scene), (thing,))) for thing in things)
    return Answer(question, f"I am holding {_listed(things, scene)}.", facts, tuple(things))


def _take_predicate(scene: Scene) -> str:
    from cogplan.world.queries import role_predicate

    return role_predicate(scene, "take") or ""


def _where(question: str, names: tuple[str, ...], scene: Scene, state: WorldState) -> Answer:
    lines, facts = [], []
    holding = set(held(scene, state))
    for name in names:
        if name in holding:
            lines.append(f"I am holding {_spoken(name, scene)}.")
            facts.append(str(Atom(_take_predicate(scene), (name,))))
            continue
        atom = position_of(name, scene, state) if is_graspable(name, scene) else None
        if atom is not None:
            where = f"{atom.predicate} {_spoken(atom.args[1], scene)}"
            room = scene.room_of(atom.args[1])
            if room and room != atom.args[1]:
                where += f" in {_spoken(room, scene)}"
            lines.append(f"{_spoken(name, scene).capitalize()} is {where}.")
            facts.append(str(atom))
        elif scene.object(name).room:
            lines.append(f"{_spoken(name, scene).capitalize()} is in {_spoken(scene.object(name).room, scene)}.")
        else:
            lines.append(f"I do not know where {_spoken(name, scene)} is.")
    return Answer(question, " ".join(lines), tuple(facts), names)


def _contents(question: str, relation: str, holders: tuple[str, ...], scene: Scene, state: WorldState) -> Answer:
    lines, facts = [], []
    for holder in holders:
        found = sorted(a for a in state.matching(relation, None, holder))
        placed = [a.args[0] for a in found]
        if placed:
            lines.append(f"{relation.capitalize()} {_spoken(holder, scene)}: {_listed(placed, scene)}.")
        else:
            lines.append(f"Nothing is {relation} {_spoken(holder, scene)}.")
        facts += [str(a) for a in found]
    return Answer(question, " ".join(lines), tuple(facts), holders)


def _related(question: str, things: tuple[str, ...], relation: str, holders: tuple[str, ...], scene: Scene,
             state: WorldState) -> Answer:
    lines, facts = [], []
    for thing in things:
        matches = [Atom(relation, (thing, holder)) for holder in holders if Atom(relation, (thing, holder)) in state]
        if matches:
            lines.append(f"Yes: {_spoken(thing, scene)} is {relation} {_spoken(matches[0].args[1], scene)}.")
            facts.append(str(matches[0]))
        else:
            elsewhere = _where(question, (thing,), scene, state)
            lines.append(f"No: {elsewhere.text[0].lower()}{elsewhere.text[1:]}")
            facts += elsewhere.facts
    return Answer(question, " ".join(lines), tuple(facts), things)


def _anything(question: str, relation: str, holders: tuple[str, ...], scene: Scene, state: WorldState) -> Answer:
    """ "Is there anything in the fridge?": yes, and what, or no; one line, not one per object of the house."""
    found = sorted(a for holder in holders for a in state.matching(relation, None, holder))
    if not found:
        return Answer(question, f"No: nothing is {relation} {_listed(holders, scene)}.", (), holders)
    return Answer(question, f"Yes: {_listed([a.args[0] for a in found], scene)} {_be(found)} {relation} "
                            f"{_listed(list(dict.fromkeys(a.args[1] for a in found)), scene)}.",
                  tuple(str(a) for a in found), holders)


def _one_of(question: str, things: tuple[str, ...], relation: str, holders: tuple[str, ...], scene: Scene,
            state: WorldState) -> Answer:
    """ "Is there a cup on the table?": yes, naming those that are, or no, saying where they are instead."""
    found = [Atom(relation, (thing, holder)) for thing in things for holder in holders
             if Atom(relation, (thing, holder)) in state]
    if found:
        return _anything(question, relation, tuple(dict.fromkeys(a.args[1] for a in found)), scene,
                         WorldState(frozenset(found)))
    elsewhere = _where(question, things, scene, state)
    return Answer(question, f"No: {elsewhere.text[0].lower()}{elsewhere.text[1:]}", elsewhere.facts, things)


def _in_condition(question: str, things: tuple[str, ...], word: str, template: str, scene: Scene,
                  state: WorldState) -> Answer:
    lines, facts = [], []
    for thing in things:
        goal = parse_atom(template.replace("?object", thing))
        holds = state.holds(goal)
        facts.append(str(goal.positive) if goal.positive in state.facts else str(goal.positive.negate()))
        verdict = "Yes" if holds else "No"
        lines.append(f"{verdict}: {_spoken(thing, scene)} {_be([thing])} {'' if holds else 'not '}{word}.")
    return Answer(question, " ".join(lines), tuple(facts), things)
