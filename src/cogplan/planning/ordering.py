"""Partial orders of validated plans: which steps must come before which, so that the rest may run in any order.

A plan's steps interfere when one changes an atom the other needs or changes: it adds or deletes an
atom the other's preconditions read (causal links, and threats to them), or both change the same
atom. Interfering steps keep the plan's order; the others are unordered, and any order of the steps
that keeps the edges is a plan reaching the same state. It is the rule unified-planning's
`SequentialPlan.convert_to(PARTIAL_ORDER_PLAN)` follows (tests/planning/test_ordering.py holds the
two to the same order), worked out on cogplan's ground actions, without the problem, networkx or
unified-planning's expression walkers. Stages stay in turn: a stage's goals hold when it ends, so
every step of a stage comes after every step of the stage before.
"""

from __future__ import annotations

from typing import Iterable, Sequence

from cogplan.world import Atom, GroundAction

Edge = tuple[int, int]


def plan_order(actions: Sequence[GroundAction]) -> tuple[Edge, ...]:
    """The edges (i, j), i < j, that `actions` needs kept, none implied by the others (a transitive reduction)."""
    reads = [reads_of(action) for action in actions]
    writes = [frozenset(action.add_effects) | frozenset(action.delete_effects) for action in actions]
    needed = {(i, j) for j in range(len(actions)) for i in range(j)
              if writes[i] & (reads[j] | writes[j]) or reads[i] & writes[j]}
    return transitive_reduction(len(actions), needed)


def staged_order(stages: Sequence[Sequence[GroundAction]]) -> tuple[Edge, ...]:
    """`plan_order` of each stage, numbered over the whole plan, with each stage after the one before it."""
    edges: set[Edge] = set()
    offset, previous = 0, range(0)
    for actions in stages:
        steps = range(offset, offset + len(actions))
        edges |= {(offset + i, offset + j) for i, j in plan_order(actions)}
        edges |= {(i, j) for i in previous for j in steps}
        if steps:
            previous = steps
        offset += len(actions)
    return transitive_reduction(offset, edges)


def may_run_together(count: int, order: Iterable[Edge]) -> list[list[int]]:
    """The steps in layers: each layer's steps wait only for earlier layers, so they may run at once."""
    before: dict[int, set[int]] = {step: set() for step in range(count)}
    for i, j in order:
        before[j].add(i)
    layers, placed = [], set()
    while len(placed) < count:
        layer = sorted(step for step in range(count) if step not in placed and before[step] <= placed)
        layers.append(layer)
        placed |= set(layer)
    return layers


def transitive_reduction(count: int, edges: set[Edge]) -> tuple[Edge, ...]:
    """`edges` less each one that a path through other edges implies; steps are in topological order already."""
    after: dict[int, set[int]] = {step: set() for step in range(count)}
    for i, j in edges:
        after[i].add(j)
    reach: dict[int, set[int]] = {}
    for step in reversed(range(count)):  # what each step reaches, last steps first
        reach[step] = set().union(*(reach[j] | {j} for j in after[step])) if after[step] else set()
    kept = {(i, j) for i, j in edges
            if not any(j in reach[k] for k in after[i] if k != j)}
    return tuple(sorted(kept))


def reads_of(action: GroundAction) -> frozenset[Atom]:
    """The atoms `action`'s preconditions read, whether they need them true or false."""
    return frozenset(atom.positive for atom in action.preconditions)
