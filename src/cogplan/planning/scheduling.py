"""Schedules of partially ordered plans: when each step starts and ends, with the robot doing one thing at a time.

A step that reads or changes the robot's own state (`DomainSpec.needs_robot`) needs the robot, which
does one such step at a time; the others, an appliance's own work (heating, chilling), run beside
it. Steps start when the steps they are ordered after (`ordering.plan_order`) have ended. The
robot's steps are put in turn by list scheduling on the critical path: of the steps it could do
next, the one that can start first, and among those the one with the longest chain of work after
it, so that the robot starts an appliance before doing what needs no appliance. Durations are
the domain's ([actions] duration), a drive's from its length on the laid-out floor.
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass
from typing import Mapping, Sequence

from cogplan.planning.ordering import Edge
from cogplan.world import GroundAction, Scene
from cogplan.world.domain import DISTANCE

DEFAULT_DURATION_S = 5.0  # an action the domain gives no duration
DRIVE_ACTIONS = ("navigate",)  # whose last two arguments are where from and where to


@dataclass(frozen=True)
class Schedule:
    """Each step's start and end (seconds from the plan's start), and the order the robot does its steps in."""

    starts: tuple[float, ...]
    ends: tuple[float, ...]
    robot_order: tuple[int, ...]  # the robots' steps in the order they begin
    performers: tuple = ()  # by step: who does it (a robot's name, True for the one robot, or nothing)

    @property
    def makespan_s(self) -> float:
        return max(self.ends, default=0.0)

    def robot_edges(self) -> tuple[Edge, ...]:
        """Each robot's steps one after another, as edges (either way round: a robot may reorder its steps)."""
        edges = []
        last: dict = {}
        for step in self.robot_order:
            who = self.performers[step] if self.performers else True
            if who in last:
                edges.append((last[who], step))
            last[who] = step
        return tuple(edges)

    def to_json(self) -> list[dict]:
        return [{"step": i, "start": round(s, 2), "end": round(e, 2)} for i, (s, e) in enumerate(zip(self.starts, self.ends))]


def schedule_plan(durations: Sequence[float], order: Sequence[Edge], needs_robot: Sequence[bool | str | None]
                  ) -> Schedule:
    """The schedule of steps with these durations, kept in `order`, each robot doing one step at a time.

    `needs_robot` says, by step, who does it: a robot's name (`performers`), True for the one robot,
    or nothing (False, None) for an appliance's work."""
    count = len(durations)
    before: dict[int, set[int]] = {step: set() for step in range(count)}
    after: dict[int, set[int]] = {step: set() for step in range(count)}
    for i, j in order:
        before[j].add(i)
        after[i].add(j)
    tail = _tails(durations, after)
    starts, ends = [0.0] * count, [0.0] * count
    placed: set[int] = set()
    free: dict = {}  # when each robot is next free
    robot_order: list[int] = []
    while len(placed) < count:
        ready = [s for s in range(count) if s not in placed and before[s] <= placed]
        for step in (s for s in ready if not needs_robot[s]):  # an appliance's work starts as soon as it may
            starts[step] = max((ends[p] for p in before[step]), default=0.0)
            ends[step] = starts[step] + durations[step]
            placed.add(step)
        ready = [s for s in ready if needs_robot[s]]
        if not ready:
            continue
        earliest = {s: max([free.get(needs_robot[s], 0.0), *(ends[p] for p in before[s])]) for s in ready}
        step = min(ready, key=lambda s: (earliest[s], -tail[s], s))
        starts[step], ends[step] = earliest[step], earliest[step] + durations[step]
        free[needs_robot[step]] = ends[step]
        robot_order.append(step)
        placed.add(step)
    return Schedule(tuple(starts), tuple(ends), tuple(robot_order), tuple(needs_robot))


def sequential_schedule(durations: Sequence[float]) -> Schedule:
    """Every step after the one before it, as the plan lists them: what a run with `--sequential` does."""
    starts = tuple(sum(durations[:i]) for i in range(len(durations)))
    return Schedule(starts, tuple(s + d for s, d in zip(starts, durations)), tuple(range(len(durations))),
                    (True,) * len(durations))


def _tails(durations: Sequence[float], after: Mapping[int, set[int]]) -> dict[int, float]:
    """Each step's duration plus the longest chain of work after it (its critical path to the end)."""
    tail: dict[int, float] = {}

    def of(step: int) -> float:
        if step not in tail:
            tail[step] = durations[step] + max((of(j) for j in after[step]), default=0.0)
        return tail[step]

    for step in range(len(durations)):
        of(step)
    return tail


def step_durations(actions: Sequence[GroundAction], scene: Scene) -> tuple[float, ...]:
    """How long each action takes, by the domain's [actions] durations; drives by their length."""
    durations = []
    for action in actions:
        declared = declared_duration(scene, action.name)
        durations.append(drive_duration(scene, *action.args[-2:]) if declared is None else declared)
    return tuple(durations)


def declared_duration(scene: Scene, action: str) -> float | None:
    """The seconds the domain gives `action` (DEFAULT_DURATION_S if none); None for a drive, timed by its length."""
    spec = scene.domain.actions.get(action)
    declared = spec.duration if spec is not None else None
    if declared == DISTANCE or (declared is None and action in DRIVE_ACTIONS):
        return None
    return float(declared) if declared is not None else DEFAULT_DURATION_S


def drive_duration(scene: Scene, *ends: str) -> float:
    """How long a drive between two places takes at [schedule]'s speed; [schedule]'s unknown_drive when
    either has no position on the laid-out floor."""
    schedule = scene.domain.schedule
    where = [place_positions(scene).get(end) for end in ends]
    if len(where) != 2 or not all(where):
        return schedule.get("unknown_drive", 6.0)
    return schedule.get("drive_overhead", 1.5) + math.dist(*where) / schedule.get("drive_speed", 0.6)


def place_positions(scene: Scene) -> dict[str, tuple[float, float]]:
    """`_positions(scene)`, kept while the scene lives: laying a large home out takes a while. The scene
    is held by a weak reference, so a session's scenes are freed with it and a freed one's id, taken by
    a later scene, never finds its positions."""
    for held, positions in _POSITIONS:
        if held() is scene:
            return positions
    _POSITIONS[:] = [(held, positions) for held, positions in _POSITIONS if held() is not None]
    positions = _positions(scene)
    _POSITIONS.append((weakref.ref(scene), positions))
    return positions


_POSITIONS: list[tuple[weakref.ref, dict[str, tuple[float, float]]]] = []


def _positions(scene: Scene) -> dict[str, tuple[float, float]]:
    """Where each place with a position in the scene's layout stands on the floor: furniture by its
    position, a room by the middle of its furniture. The operator's spot has none (it moves)."""
    from cogplan.world.layout import laid_out

    try:
        tables = laid_out(scene).layout
    except Exception:  # noqa: BLE001 - a scene that cannot be laid out is scheduled with default drives
        return {}
    positions: dict[str, tuple[float, float]] = {}
    rooms: dict[str, list[tuple[float, float]]] = {}
    for name, table in tables.get("furniture", {}).items():
        position = table.get("position") if isinstance(table, Mapping) else None
        if isinstance(position, (list, tuple)) and len(position) >= 2:
            positions[name] = (float(position[0]), float(position[1]))
            if table.get("room"):
                rooms.setdefault(str(table["room"]), []).append(positions[name])
    for room, points in rooms.items():
        positions.setdefault(room, (sum(x for x, _ in points) / len(points), sum(y for _, y in points) / len(points)))
    return positions


def branch_layout(actions: Sequence[GroundAction], edges: Sequence[Edge],
                  scene: Scene) -> tuple[tuple[Edge, ...], tuple[int, ...], frozenset[int]]:
    """How a parallel tree lays `actions` out, ordered by `edges`: the edges its branches wait on (each
    robot's turns added to them), its steps by scheduled start (the order to tick the branches in), and
    the steps that need a robot."""
    robot = performers(actions, scene)
    schedule = schedule_plan(step_durations(actions, scene), edges, robot)
    kept = tuple(sorted(set(edges) | set(schedule.robot_edges())))
    by_start = tuple(sorted(range(len(actions)), key=lambda i: (schedule.starts[i], i)))
    return kept, by_start, frozenset(i for i, needs in enumerate(robot) if needs)


def plan_orderer(scene: Scene):
    """For the executor (`trees.executor.Orderer`): a plan's actions -> `branch_layout` of its partial order."""
    from cogplan.planning.ordering import plan_order

    def order(actions: Sequence[GroundAction]) -> tuple[tuple[Edge, ...], tuple[int, ...], frozenset[int]]:
        return branch_layout(actions, plan_order(actions), scene)

    return order


def performers(actions: Sequence[GroundAction], scene: Scene) -> list:
    """Who does each step: the robot it names when the scene has several, True for its one robot, None for
    an appliance's work (a step reading no robot fact)."""
    from cogplan.world.robots import robot_of

    return [(robot_of(action.args, scene.robots) or True) if scene.domain.needs_robot(action) else None
            for action in actions]


def overlapped_order(stages: Sequence[Sequence[GroundAction]], needs_robot: Sequence[bool]) -> tuple[Edge, ...]:
    """The order a command's stages run in when an appliance's work may go on into the next stage: the steps'
    own `plan_order` over the whole command, and every step of a stage after the robot's steps of the stages
    before (`ordering.staged_order` puts it after all of them). A stage of appliance work alone ("chill the
    apple and ...") holds the next back only where `plan_order` orders them, as the executor lets such a
    stage go at once. `needs_robot` is by step, over all stages."""
    from cogplan.planning.ordering import plan_order, transitive_reduction

    actions = [action for stage in stages for action in stage]
    edges = set(plan_order(actions))
    offset, previous = 0, []
    for stage in stages:
        steps = range(offset, offset + len(stage))
        edges |= {(i, j) for i in previous for j in steps}
        robot = [i for i in steps if needs_robot[i]]
        previous = robot or previous
        offset += len(stage)
    return transitive_reduction(len(actions), edges)
