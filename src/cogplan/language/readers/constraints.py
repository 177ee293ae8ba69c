"""What a command says must not happen on the way: "but leave the red cup where it is", "don't touch
the bowl", "without opening the fridge"; split off before the command is read, kept by every plan."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

from cogplan.errors import InvalidGoal
from cogplan.world import Atom, Scene, WorldState, parse_atom
from cogplan.world.queries import is_graspable

_LEAVE = re.compile(r"(?:,?\s*\b(?:but|and)\s+|,\s*|^)(?:please\s+)?(?:leave|keep)\s+(?P<what>.+?)\s+"
                    r"(?:where (?:it is|they are)|as (?:it is|they are)|alone|in place|untouched)(?=$|[,.;!])")
_DONT = re.compile(r"(?:,?\s*\b(?:but|and)\s+|,\s*|^)(?:please\s+)?(?:don't|do not|dont|never)\s+"
                   r"(?:touch|move|disturb)\s+(?P<what>.+?)(?=$|[,.;!]|\s+(?:and|but|then)\s)")
_DONT_DO = re.compile(r"(?:,?\s*\b(?:but|and)\s+|,\s*|^)(?:please\s+)?(?:don't|do not|dont|never)\s+"
                      r"(?P<verb>[a-z]+)(?:\s+(?P<particle>up|on|off|down|out))?\s+(?P<what>.+?)"
                      r"(?=$|[,.;!]|\s+(?:and|but|then)\s)(?:[,.;!]\s*(?:just|only|simply)\b)?")
_WITHOUT = re.compile(r",?\s*\bwithout\s+(?P<verb>[a-z]+ing)(?:\s+(?P<particle>up|on|off|down|out))?\s+(?P<what>.+?)"
                      r"(?=$|[,.;!]|\s+(?:and|but|then)\s)")
_HANDS_OFF_VERBS = {"touching", "moving", "disturbing", "using", "handling"}


@dataclass(frozen=True)
class Constraints:
    """Objects no step may touch, and static facts the planner is not given, so that what needs them
    ("(openable fridge)" for opening it) cannot be planned; `said` is how the command put each."""

    untouched: tuple[str, ...] = ()
    withheld: tuple[Atom, ...] = ()
    said: tuple[str, ...] = ()

    def __bool__(self) -> bool:
        return bool(self.untouched or self.withheld)

    def planning_state(self, state: WorldState) -> WorldState:
        """The state a plan is made from: without the facts of untouched things (so no action can take
        them up) nor the withheld facts."""
        dropped = [atom for atom in state.facts if set(atom.args) & set(self.untouched)]
        return state.with_changes(delete=[*dropped, *(a for a in self.withheld if a in state.facts)])

    def joined(self, other: "Constraints") -> "Constraints":
        """These and `other`'s, each once."""
        return Constraints(tuple(dict.fromkeys((*other.untouched, *self.untouched))),
                           tuple(dict.fromkeys((*other.withheld, *self.withheld))), (*other.said, *self.said))

    def allows(self, action) -> bool:
        return not set(action.args) & set(self.untouched)

    def to_json(self) -> dict:
        return {"untouched": list(self.untouched), "withheld": [str(a) for a in self.withheld], "said": list(self.said)}


def split_constraints(text: str, scene: Scene, state: WorldState, mentions: Sequence = ()) -> tuple[str, Constraints]:
    """`text` without its constraint clauses, and the constraints they say; a constraint the domain
    cannot keep is InvalidGoal."""
    untouched: list[str] = []
    withheld: list[Atom] = []
    said: list[str] = []
    rest = text
    for pattern in (_LEAVE, _DONT):
        for match in list(pattern.finditer(rest.lower())):
            untouched += _hands_off(match.group("what"), scene, state, mentions)
            said.append(_plain(match.group(0)))
        rest = _cut(rest, pattern)
    for match in list(_DONT_DO.finditer(rest.lower())):  # "don't open the fridge": as "without opening the fridge"
        if not _intents_for(_verb_forms(_gerund(match.group("verb")), match.group("particle")), scene):
            continue  # "don't forget to …" is no constraint
        withheld += _without(_gerund(match.group("verb")), match.group("particle"), match.group("what"), scene, state,
                             mentions)
        said.append(_plain(match.group(0)))
        rest = rest[:match.start()] + rest[match.end():]
    for match in list(_WITHOUT.finditer(rest.lower())):
        verb = match.group("verb")
        if verb in _HANDS_OFF_VERBS:
            untouched += _hands_off(match.group("what"), scene, state, mentions)
        else:
            withheld += _without(verb, match.group("particle"), match.group("what"), scene, state, mentions)
        said.append(_plain(match.group(0)))
    rest = _cut(rest, _WITHOUT)
    rest = re.sub(r"^\s*(?:just|only|simply)\s+", "", rest.strip(" ,;")) if said else rest
    return rest.strip(" ,;") or text, Constraints(tuple(dict.fromkeys(untouched)), tuple(dict.fromkeys(withheld)),
                                                 tuple(said))


def check_goals(constraints: Constraints, goals: Sequence) -> None:
    """A command that asks for what its own constraint forbids is refused, not planned in vain."""
    for goal in goals:
        touched = set(getattr(goal, "args", ())) & set(constraints.untouched)
        if touched:
            raise InvalidGoal(f"the command both asks for {goal} and says to leave {', '.join(sorted(touched))} "
                              "alone; say which it is")


def _plain(clause: str) -> str:
    return re.sub(r"^(?:but|and)\s+", "", clause.strip(" ,"))


def _cut(text: str, pattern: re.Pattern) -> str:
    lowered = text.lower()
    pieces, last = [], 0
    for match in pattern.finditer(lowered):
        pieces.append(text[last:match.start()])
        last = match.end()
    return "".join(pieces) + text[last:]


def _names(phrase: str, scene: Scene, state: WorldState, mentions: Sequence) -> tuple[str, ...]:
    from cogplan.language.readers.phrases import ground_phrase

    grounding = ground_phrase(phrase, scene, state, mentions)
    if not grounding.names:
        raise grounding.error or InvalidGoal(f"'{phrase}' names nothing here")
    return grounding.names


def _hands_off(phrase: str, scene: Scene, state: WorldState, mentions: Sequence) -> list[str]:
    names = _names(phrase, scene, state, mentions)
    fixed = [name for name in names if not is_graspable(name, scene)]
    if fixed:
        raise InvalidGoal(f"'{phrase}': cogplan can keep things it could pick up where they are, but "
                          f"{', '.join(fixed)} is not one of them (say what not to do with it: 'without opening …')")
    return list(names)


def _without(verb: str, particle: str | None, phrase: str, scene: Scene, state: WorldState,
             mentions: Sequence) -> list[Atom]:
    """The static facts that doing `verb` to the thing needs, by the domain's intent for the verb."""
    intents = _intents_for(_verb_forms(verb, particle), scene)
    if not intents:
        raise InvalidGoal(f"'without {verb} {phrase}': no action of this domain is called '{verb}'")
    facts: list[Atom] = []
    for name in _names(phrase, scene, state, mentions):
        needed = [parse_atom(template.replace("?object", name)) for spec in intents for template in spec.requires]
        kept = [atom for atom in needed if atom in state.facts]
        if not kept:
            raise InvalidGoal(f"'without {verb} {phrase}': the domain cannot keep a plan from {verb.removesuffix('ing')}"
                              f"ing {name} (nothing it declares is needed for that)")
        facts += kept
    return facts


def _intents_for(words: set[str], scene: Scene) -> list:
    """The domain's intents said with one of `words`."""
    return [spec for spec in scene.domain.intents.values() if any(" ".join(w) in words for w in spec.words)]


def _gerund(verb: str) -> str:
    """open -> opening, close -> closing."""
    return (verb[:-1] if verb.endswith("e") and not verb.endswith("ee") else verb) + "ing"


def _verb_forms(gerund: str, particle: str | None) -> set[str]:
    """The base forms a gerund may come from: opening -> open, closing -> close, putting -> put."""
    stem = gerund.removesuffix("ing")
    forms = {stem, stem + "e"}
    if len(stem) > 2 and stem[-1] == stem[-2]:
        forms.add(stem[:-1])  # putting -> put
    return {f"{form} {particle}" if particle else form for form in forms}
