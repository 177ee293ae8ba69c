"""The second reader: a chat-completions model proposes goal stages for a command, and every atom is checked.

The model is asked for goals, never for a plan: one JSON object ``{"goals": [["(in apple
drawer)"], …]}``, a list of stages of goal atoms, of which the goal layer makes its goal stages (a
Markdown code fence around it is accepted). Its prompt holds the command, the room's objects with their types, the facts
that hold, and the goals the domain can express. What a goal may be is what the rule-based
reader could produce: an atom is taken when it is an instance of one of the domain's intent
goal templates (``domain.toml``'s [intents] ``goals``), which fixes its predicate, its arity,
whether it may be negated (``(not (open ?object))`` is declared, ``(not (found ?object))`` is
not) and the types of its objects (the intent's ``object`` and ``target`` types, through the
domain's type hierarchy), with the static facts the intent ``requires`` holding in the room.
A reply is text that is only ever parsed: nothing in it is evaluated, and an atom naming an
action is refused like any other predicate that is not a goal.

The endpoint is read from the environment (`ModelConfig.from_environment`): ``OPENAI_BASE_URL``,
``OPENAI_API_KEY`` and ``COGPLAN_LLM_MODEL``, with ``COGPLAN_LLM_TIMEOUT`` (seconds for the
whole reading, retries included), ``COGPLAN_LLM_RETRIES`` and ``COGPLAN_LLM_MAX_REPLY``
(bytes). Every failure is a `ModelReaderFailed` whose message never holds the key.
"""

from __future__ import annotations

import json
import os
import re
import time
from dataclasses import dataclass, field
from typing import Mapping, Sequence

from cogplan.errors import ModelReaderFailed, ModelReplyRejected, UsageError
from cogplan.language.readers import READERS
from cogplan.language.records.references import Mention
from cogplan.world import Atom, Goal, Scene, WorldState, parse_atom
from cogplan.world.slots import goal_slots

# The refusals of the rule-based reader that `auto` asks the model about.
ASKED_KINDS = ("unparseable", "unknown_object")
DEFAULT_TIMEOUT_S = 10.0
DEFAULT_RETRIES = 1
DEFAULT_MAX_REPLY_BYTES = 64 * 1024
MAX_STAGES = 8
MAX_ATOMS_PER_STAGE = 16
MAX_ATOM_CHARS = 200
_FENCE = re.compile(r"^```[\w-]*\s*\n?(.*?)\n?\s*```$", re.S)


@dataclass(frozen=True)
class ModelConfig:
    """Where the model is and how long to wait for it; the key is kept out of repr()."""

    base_url: str | None
    model: str | None
    api_key: str | None = field(default=None, repr=False)
    timeout: float = DEFAULT_TIMEOUT_S
    retries: int = DEFAULT_RETRIES
    max_reply_bytes: int = DEFAULT_MAX_REPLY_BYTES

    @classmethod
    def from_environment(cls, environ: Mapping[str, str] = os.environ) -> "ModelConfig":
        """The endpoint of OPENAI_BASE_URL, OPENAI_API_KEY and the COGPLAN_LLM_* variables (see the module)."""
        return cls(
            base_url=environ.get("OPENAI_BASE_URL") or None,
            model=environ.get("COGPLAN_LLM_MODEL") or None,
            api_key=environ.get("OPENAI_API_KEY") or None,
            timeout=_setting(environ, "COGPLAN_LLM_TIMEOUT", float, DEFAULT_TIMEOUT_S, 0.001),
            retries=_setting(environ, "COGPLAN_LLM_RETRIES", int, DEFAULT_RETRIES, 0),
            max_reply_bytes=_setting(environ, "COGPLAN_LLM_MAX_REPLY", int, DEFAULT_MAX_REPLY_BYTES, 1),
        )


def _setting(environ: Mapping[str, str], name: str, kind: type, default, minimum):
    text = environ.get(name)
    if not text:
        return default
    try:
        value = kind(text)
    except ValueError:
        raise UsageError(f"{name}={text!r} is not a number") from None
    if not value >= minimum or value == float("inf"):
        raise UsageError(f"{name}={text!r} is out of range (at least {minimum})")
    return value


def reader_from_environment(environ: Mapping[str, str] = os.environ) -> str:
    """COGPLAN_NLU, the reader used when --nlu is not given: spacy unless it says otherwise."""
    reader = environ.get("COGPLAN_NLU") or "spacy"
    if reader not in READERS:
        raise UsageError(f"COGPLAN_NLU={reader!r} is not a reader; readers are {', '.join(READERS)}")
    return reader


# --- what the domain lets a goal be ----------------------------------------------------------


@dataclass(frozen=True)
class GoalShape:
    """One intent goal template's atom: the roles in its argument places and what each role may be."""

    intent: str
    atom: Atom  # over roles: (on ?object ?target)
    types: Mapping[str, tuple[str, ...]]  # role -> allowed types (empty: any)
    requires: tuple[Atom, ...]  # static atoms over roles, to hold in the room


def goal_shapes(scene: Scene) -> list[GoalShape]:
    """Every atom the domain's intent goal templates produce, with the intent's role types and needs."""
    shapes = []
    for spec in scene.domain.intents.values():
        for template in spec.goals:
            for text in template.atoms:
                types = {"object": spec.object_types, "target": spec.target_types}
                for role, kind in template.when.items():
                    types[role] = (kind,)
                shapes.append(GoalShape(spec.name, _template(text), types, tuple(_template(r) for r in spec.requires)))
    return shapes


def _template(text: str) -> Atom:
    """A template atom such as ``(not (open ?object))``, its roles kept as ``?object`` arguments."""
    atom = parse_atom(text.replace("?", "role--"))
    return Atom(atom.predicate, tuple(a.replace("role--", "?") for a in atom.args), atom.negated)


def describe_goal_predicates(scene: Scene) -> list[str]:
    """The goal atoms the domain allows, one line each: ``(on ?object ?target)  ?object: item; ?target: surface``."""
    merged: dict[str, dict[str, list[str]]] = {}
    for shape in goal_shapes(scene):
        roles = merged.setdefault(str(shape.atom), {})
        for arg in shape.atom.args:
            role = arg.lstrip("?")
            kinds = roles.setdefault(arg, [])
            kinds.extend(k for k in shape.types.get(role, ()) or ("object",) if k not in kinds)
    return [f"{atom}  " + "; ".join(f"{arg}: {' or '.join(kinds)}" for arg, kinds in roles.items())
            for atom, roles in merged.items()]


def check_atom(text: object, scene: Scene, shapes: list[GoalShape]) -> Atom:
    """The atom `text` names, when it is a goal the domain can express over the room; else ModelReplyRejected."""
    if not isinstance(text, str):
        raise ModelReplyRejected(f"a goal must be an atom in a string, not {_shown(text)}")
    if len(text) > MAX_ATOM_CHARS:
        raise ModelReplyRejected(f"the goal {_shown(text)} is longer than {MAX_ATOM_CHARS} characters")
    try:
        atom = parse_atom(text)
    except ValueError:
        raise ModelReplyRejected(f"{_shown(text)} is not a ground atom such as (in apple drawer)") from None
    domain = scene.domain
    same = [s for s in shapes if s.atom.predicate == atom.predicate]
    if not same:
        if atom.predicate in domain.actions:
            raise ModelReplyRejected(f"{atom} names the action {atom.predicate!r}: a reply gives goals, not actions")
        known = sorted({s.atom.predicate for s in shapes})
        raise ModelReplyRejected(f"{atom}: {atom.predicate!r} is not a goal predicate of the {domain.name} domain "
                                 f"(goal predicates: {', '.join(known)})")
    polarity = [s for s in same if s.atom.negated == atom.negated]
    if not polarity:
        what = "negated" if atom.negated else "asked for as true"
        raise ModelReplyRejected(f"{atom}: {atom.predicate!r} cannot be {what} in the {domain.name} domain")
    arity = [s for s in polarity if len(s.atom.args) == len(atom.args)]
    if not arity:
        wanted = " or ".join(sorted({str(len(s.atom.args)) for s in polarity}))
        raise ModelReplyRejected(f"{atom}: {atom.predicate!r} takes {wanted} argument(s), not {len(atom.args)}")
    for name in atom.args:
        if name not in scene.objects:
            raise ModelReplyRejected(f"{atom}: {name!r} is not an object of this room")
    reasons = [_misfit(shape, atom, scene) for shape in arity]
    if all(reasons):
        raise ModelReplyRejected(f"{atom}: {reasons[0]}")
    return atom


def _misfit(shape: GoalShape, atom: Atom, scene: Scene) -> str:
    """Why `atom` is not an instance of `shape` ("" when it is)."""
    roles: dict[str, str] = {}
    for want, got in zip(shape.atom.args, atom.args):
        if not want.startswith("?"):
            if want != got:
                return f"the {shape.intent} goal has {want} there, not {got}"
            continue
        role = want[1:]
        if roles.setdefault(role, got) != got:
            return f"the {shape.intent} goal names one object twice there"
        allowed = shape.types.get(role, ())
        if allowed and not scene.is_a(got, *allowed):
            return (f"{got} is of type {scene.object(got).type}, and {shape.atom} wants {want} to be of type "
                    f"{' or '.join(allowed)}")
    for needed in shape.requires:
        if any(arg.startswith("?") and arg[1:] not in roles for arg in needed.args):
            continue  # about a role this atom does not bind: "heat the apple" names no oven
        bound = Atom(needed.predicate, tuple(roles.get(a[1:], a) if a.startswith("?") else a for a in needed.args))
        if bound not in scene.initial_state:
            return f"{bound} does not hold in this room"
    return ""


def _shown(value: object, limit: int = 60) -> str:
    text = value if isinstance(value, str) else json.dumps(value)
    return repr(text if len(text) <= limit else text[:limit] + "…")


# --- a reply ---------------------------------------------------------------------------------


def goals_from_reply(reply: str, scene: Scene) -> tuple[tuple[Atom, ...], ...]:
    """The stages of goal atoms of a model's reply text, each atom checked (`check_atom`); else ModelReplyRejected."""
    text = reply.strip()
    fenced = _FENCE.match(text)
    if fenced:
        text = fenced.group(1).strip()
    try:
        data = json.loads(text)
    except ValueError:
        raise ModelReplyRejected(f"the reply is not one JSON object: {_shown(reply)}") from None
    if not isinstance(data, dict) or "goals" not in data:
        raise ModelReplyRejected(f'the reply has no "goals": {_shown(reply)}')
    others = sorted(str(key) for key in data if key != "goals")
    if others:
        raise ModelReplyRejected(f'the reply holds more than "goals" ({", ".join(map(repr, others))}); '
                                 "nothing else is taken from a reply")
    stages = data["goals"]
    if not isinstance(stages, list) or not all(isinstance(stage, list) for stage in stages):
        raise ModelReplyRejected('"goals" must be a list of stages, each a list of atoms')
    stages = [stage for stage in stages if stage]
    if not stages:
        raise ModelReplyRejected("the reply asks for nothing (no goal atoms)")
    if len(stages) > MAX_STAGES or any(len(stage) > MAX_ATOMS_PER_STAGE for stage in stages):
        raise ModelReplyRejected(f"the reply asks for more than {MAX_STAGES} stages or {MAX_ATOMS_PER_STAGE} "
                                 "atoms in a stage")
    shapes = goal_shapes(scene)
    checked = []
    for stage in stages:
        atoms: list[Atom] = []
        for text in stage:
            atom = check_atom(text, scene, shapes)
            clash = next((a for a in atoms if a != atom and goal_slots(a, scene) & goal_slots(atom, scene)), None)
            if clash is not None:
                raise ModelReplyRejected(f"{clash} and {atom} cannot both hold at once")
            if atom not in atoms:
                atoms.append(atom)
        checked.append(tuple(atoms))
    return tuple(checked)


# --- the prompt ------------------------------------------------------------------------------

_INSTRUCTIONS = """You translate a command for a household or warehouse robot into goal atoms in PDDL syntax.
Reply with one JSON object and nothing else: {"goals": [["(atom a b)", ...], ...]}.
"goals" is a list of stages in the order the command asks for them; each stage is a list of atoms
that must hold together after it. Use only the goal atoms listed, only the objects listed, each of
a type the goal allows. Write (not (atom ...)) only where a negated form is listed. Do not write a plan
or actions. If the command asks for nothing these goals can express, reply {"goals": []}."""


def mentions_in_goals(stages: Sequence[Sequence[Goal]]) -> tuple[Mention, ...]:
    """What the goal atoms the model read name, for "it" in a later command: each atom's first object
    (what is acted on) and, for a relation, where it goes; the last one named comes last."""
    mentions: list[Mention] = []
    for stage in stages:
        for goal in stage:
            if not isinstance(goal, Atom) or goal.negated or not goal.args:
                continue  # the model's goals are plain atoms; a negated one names nothing to go on with
            mentions.append(Mention((goal.args[0],), False, "object"))
            if len(goal.args) > 1:
                mentions.append(Mention((goal.args[-1],), False, "target"))
    return tuple(mentions)


def build_messages(command: str, scene: Scene, state: WorldState) -> list[dict]:
    """The chat messages asking for `command`'s goal stages in `scene` as `state` has it."""
    domain = scene.domain
    objects = [f"{obj.name}: {obj.type}" + (f" ({obj.noun})" if obj.noun and obj.noun != obj.name else "")
               for obj in scene.objects.values()]
    context = "\n".join([
        f"Domain: {domain.name}. {domain.description}".strip(),
        "Types (type: supertype): " + ", ".join(f"{k}: {v}" for k, v in sorted(domain.parents.items())),
        "Goal atoms allowed:", *(f"  {line}" for line in describe_goal_predicates(scene)),
        "Objects (name: type):", *(f"  {line}" for line in objects),
        "Facts that hold now:", *(f"  {fact}" for fact in state.sorted_strings()),
        "",
        f"Command: {command}",
    ])
    return [{"role": "system", "content": _INSTRUCTIONS}, {"role": "user", "content": context}]


# --- asking ----------------------------------------------------------------------------------


def read_with_model(command: str, scene: Scene, state: WorldState | None = None,
                    config: ModelConfig | None = None) -> tuple[tuple[Atom, ...], ...]:
    """Ask the model for `command`'s stages of goal atoms and check them; a ModelReaderFailed says why not."""
    config = config or ModelConfig.from_environment()
    try:
        reply = _ask(build_messages(command, scene, state or scene.initial_state), config)
        return goals_from_reply(reply, scene)
    except ModelReaderFailed as failure:
        raise type(failure)(_redact(failure.message, config.api_key)) from None


def _ask(messages: list[dict], config: ModelConfig) -> str:
    """The text of the model's first choice, within the time limit and retries of `config`."""
    if not config.model:
        raise ModelReaderFailed("no model named: set COGPLAN_LLM_MODEL (and OPENAI_BASE_URL for a local server)")
    if not config.base_url and not config.api_key:
        raise ModelReaderFailed("no endpoint: set OPENAI_BASE_URL (e.g. http://localhost:11434/v1) or OPENAI_API_KEY")
    try:
        import openai
    except ImportError:
        raise ModelReaderFailed("the llm reader needs the openai client: pip install 'cogplan[llm]'") from None
    deadline = time.monotonic() + config.timeout
    client = openai.OpenAI(base_url=config.base_url, api_key=config.api_key or "unused", max_retries=0,
                           timeout=config.timeout)
    where = config.base_url or "the OpenAI API"
    attempt = 0
    while True:
        remaining = deadline - time.monotonic()
        try:
            if remaining <= 0:
                raise ModelReaderFailed(f"{where} gave no reply within {config.timeout:g} s")
            body = _post(client, messages, config, remaining, deadline)
            break
        except openai.APITimeoutError:
            failure = f"{where} gave no reply within {config.timeout:g} s"
        except openai.APIConnectionError as exc:
            failure = f"cannot reach {where}: {exc.__cause__ or exc}"
        except openai.APIStatusError as exc:
            failure = f"{where} answered HTTP {exc.status_code}"
            if exc.status_code < 500 and exc.status_code != 429:
                raise ModelReaderFailed(failure) from None
        except ModelReaderFailed:
            raise
        except Exception as exc:  # the client or its transport failed midway: the rules answer instead
            failure = f"reading the reply of {where} failed ({type(exc).__name__})"
        attempt += 1
        if attempt > config.retries or deadline - time.monotonic() <= 0:
            raise ModelReaderFailed(failure + (f" (after {attempt} attempts)" if attempt > 1 else ""))
    return _reply_text(body, where)


def _post(client, messages: list[dict], config: ModelConfig, remaining: float, deadline: float) -> bytes:
    """The response body, read no further than `config.max_reply_bytes` and no later than `deadline`."""
    chunks, size = [], 0
    request = client.chat.completions.with_streaming_response.create(
        model=config.model, messages=messages, temperature=0, timeout=remaining)
    with request as response:
        for chunk in response.iter_bytes():
            size += len(chunk)
            if size > config.max_reply_bytes:
                raise ModelReplyRejected(f"the reply is longer than {config.max_reply_bytes} bytes; not read further")
            if time.monotonic() > deadline:
                raise ModelReaderFailed(f"the reply took longer than {config.timeout:g} s; not read further")
            chunks.append(chunk)
    return b"".join(chunks)


def _reply_text(body: bytes, where: str) -> str:
    try:
        data = json.loads(body)
        content = data["choices"][0]["message"]["content"]
    except (ValueError, KeyError, IndexError, TypeError):
        raise ModelReplyRejected(f"{where} did not answer as a chat-completions endpoint does") from None
    if not isinstance(content, str) or not content.strip():
        raise ModelReplyRejected(f"{where} answered with no text")
    return content


def _redact(text: str, key: str | None) -> str:
    """`text` without the key, in any case (atoms are read in lower case)."""
    return re.sub(re.escape(key), "<OPENAI_API_KEY>", text, flags=re.I) if key else text
