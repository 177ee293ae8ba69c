"""LPG as a temporal engine: up-lpg's engine reading back the time-stamped plans LPG-td writes.

LPG-td 1.4 ends each step of a temporal plan with "])" (``0.0003: (NAVIGATE KITCHEN COUNTER)
[2.5952])``), which up-lpg 0.1.3's reader refuses ("Error parsing plan"); this reader takes the
lines up to their closing bracket and reads them as up-lpg does. Imported only where up-lpg is.
"""

from __future__ import annotations

import re
from fractions import Fraction

import unified_planning as up
from up_lpg.lpg_planner import LPGEngine

ENGINE_NAME = "lpg-temporal"
_STEP = re.compile(r"^\s*([\d.]+):\s*\(\s*([\w?-]+)((?:\s+[\w?-]+)*)\s*\)\s*\[(?:D:)?([\d.]+)")


class LPGTemporal(LPGEngine):
    """up-lpg's LPG, its time-stamped plans read back (see the module's docstring)."""

    @property
    def name(self) -> str:
        return ENGINE_NAME

    def _plan_from_file(self, problem, plan_filename, get_item_named):
        if "CONTINUOUS_TIME" not in problem.kind.features:
            return super()._plan_from_file(problem, plan_filename, get_item_named)
        steps = []
        with open(plan_filename) as plan:
            for line in plan:
                if re.match(r"^\s*(;.*)?$", line):
                    if steps:
                        break  # LPG writes the plan twice: the first copy is it
                    continue
                found = _STEP.match(line.lower())
                if found is None:
                    return None
                start, action, args, duration = found.groups()
                objects = [problem.environment.expression_manager.ObjectExp(get_item_named(a)) for a in args.split()]
                steps.append((Fraction(start), up.plans.ActionInstance(get_item_named(action), tuple(objects)),
                              Fraction(duration)))
        return up.plans.TimeTriggeredPlan(steps)
