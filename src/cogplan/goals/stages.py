"""A command's goals in the user's ordered stages: what must hold after each, choices linked across them."""

from __future__ import annotations

import functools
from dataclasses import dataclass

from cogplan.world import AnyOf, Atom, Goal, Scene
from cogplan.world.slots import goal_slots


@dataclass(frozen=True)
class GoalStages:
    """Goal atoms in the order the user gave them; `stages[i]` is what clause i asks for."""

    stages: tuple[tuple[Goal, ...], ...]
    scene: Scene | None = None  # whose domain says which atoms exclude each other

    def as_strings(self) -> list[list[str]]:
        return [[str(atom) for atom in stage] for stage in self.stages]

    def cumulative(self) -> list[tuple[Goal, ...]]:
        """What must hold after each stage: its own atoms plus earlier lasting ones it leaves alone."""
        return list(self._cumulative)

    @functools.cached_property
    def _cumulative(self) -> tuple[tuple[Goal, ...], ...]:
        # Worked out once: the stages and the scene are frozen (cached_property writes the
        # instance's __dict__ directly, which a frozen dataclass allows).
        kept: list[Goal] = []
        result = []
        for stage in self.stages:
            stage, kept = self._link_choices(stage, kept)
            taken = set().union(*(self._slots(atom) for atom in stage))
            kept = [atom for atom in kept if not (self._slots(atom) & taken) and self._lasting(atom)]
            kept += [atom for atom in stage if atom not in kept]
            result.append(tuple(kept))
        return tuple(result)

    def _link_choices(self, stage: tuple[Goal, ...], kept: list[Goal]) -> tuple[tuple[Goal, ...], list[Goal]]:
        """AnyOfs choosing among the same objects are one choice ("heat an egg and put it on the
        table": the egg heated is the one put there; "put two plates on a table": the same table).
        A stage's AnyOf linked to an earlier one, kept from a stage before or of this stage, becomes
        one AnyOf of the pairs of options that choose alike; from a stage before, only the lasting
        atoms the later option leaves alone stay."""
        kept, linked = list(kept), []
        for goal in stage:
            earlier = next((k for k in reversed([*kept, *linked]) if _same_choice(k, goal)), None)
            if earlier is None:
                linked.append(goal)
                continue
            before = any(k is earlier for k in kept)
            options, over = [], []
            for chosen, option in zip(goal.over, goal.options):
                taken = set().union(*(self._slots(atom) for atom in option))
                for earlier_chosen, earlier_option in zip(earlier.over, earlier.options):
                    clash = not before and any(a not in option and self._slots(a) & taken for a in earlier_option)
                    if not chosen & earlier_chosen or clash:
                        continue  # "a cup in the sink and a cup on the table": not the same cup
                    carried = [a for a in earlier_option if a not in option and (
                        not before or (not (self._slots(a) & taken) and self._lasting(a)))]
                    options.append(tuple(dict.fromkeys((*carried, *option))))
                    over.append(chosen | earlier_chosen)
            if not options:
                linked.append(goal)
                continue
            merged = one_choice(options, tuple(over))
            if before:
                kept = [k for k in kept if k is not earlier]
                linked.extend(merged)
            else:
                at = next(i for i, g in enumerate(linked) if g is earlier)
                linked[at : at + 1] = merged
        return tuple(linked), kept

    @property
    def final(self) -> tuple[Goal, ...]:
        return self._cumulative[-1] if self.stages else ()

    def _slots(self, goal: Goal) -> set[tuple[str, ...]]:
        return goal_slots(goal, self.scene)

    def _lasting(self, goal: Goal) -> bool:
        passing = self.scene.domain.passing if self.scene is not None else ()
        atoms = goal.atoms if isinstance(goal, AnyOf) else (goal,)
        return not all(atom.predicate in passing for atom in atoms)


def _same_choice(earlier: Goal, later: Goal) -> bool:
    """Whether two AnyOfs choose among shared objects, each later option agreeing with some earlier one."""
    if not (isinstance(earlier, AnyOf) and isinstance(later, AnyOf) and earlier.over and later.over):
        return False
    return all(any(chosen & other for other in earlier.over) for chosen in later.over)


def one_choice(options: list[tuple[Atom, ...]], over: tuple[frozenset[str], ...] = ()) -> list[Goal]:
    """The goals of a choice among `options`: the atoms of the only one, else one AnyOf of them all."""
    if len(options) == 1:
        return list(options[0])
    return [AnyOf(tuple(options), over)]
