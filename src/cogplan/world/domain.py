"""A domain's declaration (``domain.toml`` beside its ``domain.pddl``): words, goals, skills and perception.

Every layer reads what it needs of a domain from here, so that a new domain is a folder:
the language layer its verbs and their kinds, the goal layer the goal templates, slots and
tidy rules, the tree compiler which actions get a recovery branch, scenes the facts their
tables imply, and the backends the skill behind each action and the test behind each
perceived predicate. The type hierarchy is read from the PDDL's ``(:types …)`` block.
"""

from __future__ import annotations

import functools
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping

from cogplan.errors import UsageError

if TYPE_CHECKING:
    from cogplan.world.actions import GroundAction

# How the language layer reads a verb's arguments (see domain.toml's [intents] comment).
INTENT_KINDS = ("take", "put", "carry", "go", "come", "give", "find", "act")


@dataclass(frozen=True)
class GoalTemplate:
    """Goal atoms over roles (``(on ?object ?target)``), applying when each role's type matches."""

    atoms: tuple[str, ...]
    when: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class IntentSpec:
    """One thing a user can ask for: the verb phrases naming it and the goals it means."""

    name: str
    kind: str
    words: tuple[tuple[str, ...], ...]
    object_types: tuple[str, ...] = ()
    target_types: tuple[str, ...] = ()
    goals: tuple[GoalTemplate, ...] = ()
    requires: tuple[str, ...] = ()
    refusal: str = ""  # participle: "the kitchen cannot be picked up: it is a room"
    # Put verbs: the noun of where the object goes when the command says nowhere ("throw away the can": a bin).
    destination: str = ""


@dataclass(frozen=True)
class ActionSpec:
    """How a PDDL action is carried out: the backend skill behind it, whether it gets recovery, and about
    how long it takes (simulated seconds; DISTANCE for a drive, timed by its length; None when undeclared)."""

    name: str
    skill: str
    recover: bool = False
    duration: float | str | None = None


DISTANCE = "distance"  # an [actions] duration: the drive's length at [schedule]'s speed


@dataclass(frozen=True)
class TidyRules:
    """What "leave things as found" undoes at the end of a command (see domain.toml's [tidy])."""

    undo: tuple[str, ...] = ()
    tools: tuple[str, ...] = ()
    needs_free: str | None = None


@dataclass(frozen=True)
class Category:
    """What a category of things is called ("fruit", "cleaning tools"), what its things are for ("eat" in
    "something to eat") and the broader categories they belong to as well (a fruit is food)."""

    name: str
    words: tuple[str, ...] = ()
    purposes: tuple[str, ...] = ()
    within: tuple[str, ...] = ()
    mass: tuple[str, ...] = ()  # its words said of all its things with "the": "the food"


@dataclass(frozen=True)
class DomainSpec:
    """Everything cogplan knows of a domain besides its PDDL actions."""

    name: str
    path: Path
    pddl_path: Path
    description: str
    default_backend: str  # where `cogplan run` acts unless told: a domain without physics says symbolic
    parents: Mapping[str, str]  # type -> its supertype, from the PDDL
    type_phrases: Mapping[str, str]
    roles: Mapping[str, str]
    static: tuple[str, ...]
    position: tuple[str, ...]
    passing: tuple[str, ...]
    slots: Mapping[str, tuple[str, ...]]
    tidy: TidyRules
    implied: Mapping[str, str]
    intents: Mapping[str, IntentSpec]
    actions: Mapping[str, ActionSpec]
    perception: Mapping[str, str]
    # Words before a noun that ask for a state of its object: "a chilled apple" -> "(cold ?object)".
    states: Mapping[str, str] = field(default_factory=dict)
    # Words a question asks of a thing's condition, beyond [states]: "is the fridge open?" -> "(open ?object)".
    conditions: Mapping[str, str] = field(default_factory=dict)
    # Verbs of the intents above whose words are read in a way of their own ([verbs]): "fetching" -> {"fetch"}.
    verb_roles: Mapping[str, frozenset[str]] = field(default_factory=dict)
    # The keys of a scene object's table the language layer reads, with what each means ([scene_keys]).
    scene_keys: Mapping[str, str] = field(default_factory=dict)
    # The robot's own predicates ([predicates] robot): actions reading or changing one need the robot. None
    # declared: every action does, and a plan runs one step at a time.
    robot: tuple[str, ...] = ()
    schedule: Mapping[str, float] = field(default_factory=dict)  # [schedule]: drive speed and overheads

    def needs_robot(self, action: "GroundAction") -> bool:
        """Whether `action` reads or changes the robot's own state (always, when the domain declares none)."""
        if not self.robot:
            return True
        atoms = (*action.preconditions, *action.add_effects, *action.delete_effects)
        return any(atom.predicate in self.robot for atom in atoms)
    # What kinds of thing are ([categories], [kinds]): "a fruit", "the dishes", "something to eat".
    categories: Mapping[str, Category] = field(default_factory=dict)
    kinds: Mapping[str, tuple[str, ...]] = field(default_factory=dict)  # a noun -> its categories

    def verbs(self, role: str) -> frozenset[str]:
        """The verbs declared under `role` in [verbs]; none when the domain declares none."""
        return self.verb_roles.get(role, frozenset())

    def is_a(self, kind: str, ancestor: str) -> bool:
        """Whether type `kind` is `ancestor` or one of its subtypes."""
        seen = set()
        while kind and kind not in seen:
            if kind == ancestor:
                return True
            seen.add(kind)
            kind = self.parents.get(kind, "object" if kind != "object" else "")
        return ancestor == "object"

    def fits(self, kind: str, allowed: tuple[str, ...] | list[str] | None) -> bool:
        """Whether type `kind` is one of `allowed` (or a subtype of one); None allows any."""
        return allowed is None or any(self.is_a(kind, a) for a in allowed)

    def phrase(self, kind: str) -> str:
        """What a type is called in messages: its own phrase or its nearest ancestor's."""
        while kind:
            if kind in self.type_phrases:
                return self.type_phrases[kind]
            kind = self.parents.get(kind, "")
        return self.type_phrases.get("object", "a thing")

    def role(self, name: str, default: str = "") -> str:
        return self.roles.get(name, default)

    def skill_for(self, action: str) -> str:
        spec = self.actions.get(action)
        return spec.skill if spec is not None else action

    def recovers(self, action: str) -> bool:
        spec = self.actions.get(action)
        return spec is not None and spec.recover


def spec_path_for(pddl_path: Path) -> Path:
    return Path(pddl_path).with_name("domain.toml")


def load_domain(pddl_path: str | Path) -> DomainSpec:
    """The declaration beside `pddl_path`; a missing or malformed one is a UsageError naming the problem."""
    path = Path(pddl_path)
    spec = spec_path_for(path)
    try:
        stamp = (spec.stat().st_mtime, path.stat().st_mtime)
    except OSError as exc:
        raise UsageError(f"domain {path.parent.name!r} has no declaration: {spec} is missing ({exc.strerror})") from exc
    return _load(str(path.resolve()), stamp)


def read_tables(path: Path, what: str, build):
    """`build(tables)` of the TOML file at `path`; unreadable or malformed, a UsageError naming `what`."""
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except UnicodeDecodeError as exc:
        raise UsageError(f"cannot read {what} {path}: it is not UTF-8 text ({exc.reason} at byte {exc.start})") from exc
    except (OSError, tomllib.TOMLDecodeError) as exc:
        raise UsageError(f"cannot read {what} {path}: {exc}") from exc
    try:
        return build(data)
    except (KeyError, TypeError, ValueError) as exc:
        raise UsageError(f"{what} {path} is malformed: {exc}") from exc


@functools.lru_cache(maxsize=16)
def _load(pddl_path: str, stamp: tuple[float, float]) -> DomainSpec:
    path = Path(pddl_path)
    spec = spec_path_for(path)
    return read_tables(spec, "domain declaration", lambda data: _from_tables(spec, path, data))


def _from_tables(spec: Path, pddl: Path, data: Mapping[str, Any]) -> DomainSpec:
    parents = pddl_type_parents(pddl.read_text())
    intents = {name: _intent(name, table) for name, table in data.get("intents", {}).items()}
    _check_words(intents)
    for intent in intents.values():
        for kind in (*intent.object_types, *intent.target_types):
            if kind not in parents and kind != "object":
                raise ValueError(f"intent {intent.name!r} names type {kind!r}, which {pddl.name} does not declare")
    predicates = data.get("predicates", {})
    tidy = data.get("tidy", {})
    actions = {
        name: ActionSpec(name, str(table.get("skill", name)), bool(table.get("recover", False)),
                         _duration(name, table.get("duration")))
        for name, table in data.get("actions", {}).items()
    }
    return DomainSpec(
        name=str(data.get("name", pddl.parent.name)),
        path=spec,
        pddl_path=pddl,
        description=str(data.get("description", "")),
        default_backend=str(data.get("backend", "symbolic")),
        parents=parents,
        type_phrases=dict(data.get("types", {})),
        roles={k: str(v) for k, v in data.get("roles", {}).items()},
        static=tuple(predicates.get("static", ())),
        position=tuple(predicates.get("position", ())),
        passing=tuple(predicates.get("passing", ())),
        slots={k: tuple(v) for k, v in data.get("slots", {}).items()},
        tidy=TidyRules(tuple(tidy.get("undo", ())), tuple(tidy.get("tools", ())), tidy.get("needs_free")),
        implied={k: str(v) for k, v in data.get("implied", {}).items()},
        intents=intents,
        actions=actions,
        perception={k: str(v) for k, v in data.get("perception", {}).items()},
        states={k.lower(): str(v) for k, v in data.get("states", {}).items()},
        conditions={k.lower(): str(v) for k, v in data.get("conditions", {}).items()},
        verb_roles=_verb_roles(data.get("verbs", {}), intents),
        scene_keys={k: str(v) for k, v in data.get("scene_keys", {}).items()},
        robot=tuple(predicates.get("robot", ())),
        schedule={k: float(v) for k, v in data.get("schedule", {}).items()},
        categories=_categories(data.get("categories", {})),
        kinds=_kinds(data.get("kinds", {}), data.get("categories", {})),
    )


def _duration(action: str, value: Any) -> float | str | None:
    if value is None or value == DISTANCE:
        return value
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value >= 0:
        return float(value)
    raise ValueError(f"action {action!r}: duration must be seconds (a number) or {DISTANCE!r}, not {value!r}")


def _categories(table: Mapping[str, Any]) -> dict[str, Category]:
    categories = {name: Category(name, tuple(" ".join(w.lower().split()) for w in spec.get("words", ())),
                                 tuple(spec.get("for", ())), tuple(spec.get("within", ())), tuple(spec.get("mass", ())))
                  for name, spec in table.items()}
    for category in categories.values():
        unknown = [name for name in category.within if name not in categories]
        if unknown:
            raise ValueError(f"category {category.name!r} is within {unknown[0]!r}, which [categories] does not declare")
    return categories


def _kinds(table: Mapping[str, Any], categories: Mapping[str, Any]) -> dict[str, tuple[str, ...]]:
    for noun, names in table.items():
        unknown = [name for name in names if name not in categories]
        if unknown:
            raise ValueError(f"[kinds] says a {noun} is a {unknown[0]}, which [categories] does not declare")
    return {noun.lower(): tuple(names) for noun, names in table.items()}


# [verbs] roles whose verbs must be the first word of an intent's words; the others name verbs of no intent.
_INTENT_VERB_ROLES = frozenset({"fetching", "putting", "returning"})


def _verb_roles(table: Mapping[str, Any], intents: Mapping[str, IntentSpec]) -> dict[str, frozenset[str]]:
    """The [verbs] table, each verb of an intent-bound role checked against the intents' words."""
    first_words = {words[0] for intent in intents.values() for words in intent.words}
    roles = {role: frozenset(str(v) for v in verbs) for role, verbs in table.items()}
    for role, verbs in roles.items():
        unknown = sorted(v for v in verbs if role in _INTENT_VERB_ROLES and v not in first_words)
        if unknown:
            raise ValueError(f"[verbs] {role} names {', '.join(unknown)}, which no intent's words begin with")
    return roles


def _intent(name: str, table: Mapping[str, Any]) -> IntentSpec:
    kind = table.get("kind")
    if kind not in INTENT_KINDS:
        raise ValueError(f"intent {name!r} has kind {kind!r}; kinds are {', '.join(INTENT_KINDS)}")
    goals = []
    for goal in table.get("goals", ()):
        if isinstance(goal, str):
            goals.append(GoalTemplate((goal,)))
        else:
            goals.append(GoalTemplate(tuple(goal["atoms"]), dict(goal.get("when", {}))))
    return IntentSpec(
        name=name,
        kind=kind,
        words=tuple(tuple(phrase.split()) for phrase in table.get("words", ())),
        object_types=tuple(table.get("object", ())),
        target_types=tuple(table.get("target", ())),
        goals=tuple(goals),
        requires=tuple(table.get("requires", ())),
        refusal=str(table.get("refusal", name)),
        destination=str(table.get("destination", "")),
    )


def _check_words(intents: Mapping[str, IntentSpec]) -> None:
    owner: dict[tuple[str, ...], str] = {}
    for intent in intents.values():
        for words in intent.words:
            if words in owner and owner[words] != intent.name:
                raise ValueError(f"the words {' '.join(words)!r} name both {owner[words]!r} and {intent.name!r}")
            owner[words] = intent.name


_TYPES_BLOCK = re.compile(r"\(:types(.*?)\)", re.S | re.I)


def pddl_type_parents(pddl_text: str) -> dict[str, str]:
    """type -> supertype from a PDDL domain's ``(:types a b - c d - object)`` block."""
    text = re.sub(r";[^\n]*", "", pddl_text)
    match = _TYPES_BLOCK.search(text)
    if not match:
        return {}
    tokens = match.group(1).lower().split()
    parents: dict[str, str] = {}
    pending: list[str] = []
    k = 0
    while k < len(tokens):
        if tokens[k] == "-" and k + 1 < len(tokens):
            for name in pending:
                parents[name] = tokens[k + 1]
            pending = []
            k += 2
            continue
        pending.append(tokens[k])
        k += 1
    for name in pending:
        parents[name] = "object"
    return parents
