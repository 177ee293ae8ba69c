"""Answering "which one?" without a person: the candidate whose plan is cheapest.

The language layer asks a chooser ``choose(question, names, descriptions) -> name`` when a
definite phrase ("the egg") fits several objects. `nearest_chooser` answers by planning the
whole command once per candidate, from the scene's initial state, with that candidate chosen
(and any later question answered by the first name in order); the candidate with the fewest
steps wins, ties going to the first name in order, so the answer is deterministic. A
candidate whose command cannot be planned costs more than any that can; candidates in the same
situation (alike in type, names and every initial fact about them) are planned once.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Sequence

from cogplan.errors import CogplanError
from cogplan.world import Scene
from cogplan.world.queries import situation


@dataclass(frozen=True)
class Choice:
    """One question answered: the candidates and the cost of each (steps; inf when unplannable)."""

    question: str
    chosen: str
    costs: tuple[tuple[str, float], ...]

    def to_json(self) -> dict:
        return {"question": self.question, "chosen": self.chosen,
                "costs": {name: (None if math.isinf(cost) else int(cost)) for name, cost in self.costs}}


@dataclass
class NearestChooser:
    """A chooser that plans each candidate; `choices` keeps every answer it gave, in order."""

    command: str
    scene: Scene
    planner: str
    timeout: float  # the time all candidates of one question may take together
    choices: list[Choice] = field(default_factory=list)

    def __call__(self, question: str, names: Sequence[str], descriptions: Sequence[str] = ()) -> str:
        answered = [choice.chosen for choice in self.choices]
        started = time.monotonic()
        costs = []
        planned: dict[tuple, float] = {}  # candidates alike in every fact cost the same: plan one of them
        for name in sorted(names):
            alike = situation(name, self.scene, self.scene.initial_state)
            if alike not in planned:
                remaining = self.timeout - (time.monotonic() - started)
                planned[alike] = self._cost([*answered, name], remaining) if remaining > 0 else math.inf
            costs.append((name, planned[alike]))
        chosen = min(costs, key=lambda pair: pair[1])[0]  # min keeps the first of equal costs: name order
        self.choices.append(Choice(question, chosen, tuple(costs)))
        return chosen

    def _cost(self, answers: list[str], timeout: float) -> float:
        from cogplan.session.plans import plan_command

        try:
            plan = plan_command(self.command, self.scene, self.planner, timeout, choose=_answering(answers))
        except CogplanError:
            return math.inf
        return float(len(plan.actions))


def _answering(answers: Sequence[str]):
    """A chooser giving `answers` to the questions in the order they come, then the first name in order."""
    asked = iter(answers)

    def choose(question: str, names: Sequence[str], descriptions: Sequence[str] = ()) -> str:
        answer = next(asked, None)
        return answer if answer in names else sorted(names)[0]

    return choose


def nearest_chooser(command: str, scene: Scene, planner: str, timeout: float) -> NearestChooser:
    """A chooser for `command` in `scene` that picks the candidate with the cheapest plan."""
    return NearestChooser(command, scene, planner, timeout)
