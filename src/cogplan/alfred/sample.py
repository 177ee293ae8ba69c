"""A fixed sample of descriptions, spread evenly over the task types, among those the symbolic backend achieves.

The physics is slow next to the symbolic backend, so a physics evaluation runs on a sample: with
`random.Random(seed)` each task type's (task, description) pairs are shuffled, and each is run on
the symbolic backend in turn until the type has its share of achieved ones. What is left is a
list of tasks holding only the drawn descriptions, for `evaluate` to run in physics; the sample
then measures the physics alone, the language and planning having been shown to work on it.
"""

from __future__ import annotations

import random
from dataclasses import replace
from typing import Any, Callable, Mapping, Sequence

from cogplan.alfred.evaluate import EvalOptions, distinct, make_jobs, run_task, score_result
from cogplan.alfred.goals import TASK_TYPES


def sample_tasks(
    tasks: Sequence[Mapping[str, Any]], size: int, seed: int = 0, options: EvalOptions = EvalOptions(),
    progress: Callable[[int, int], None] | None = None,
) -> list[dict]:
    """About `size` descriptions (a whole number per task type) the symbolic backend achieves, as tasks."""
    rng = random.Random(seed)
    by_type: dict[str, list[tuple[int, str]]] = {}
    for index, task in enumerate(tasks):
        kind = (task.get("goal") or {}).get("task_type")
        if kind in TASK_TYPES:
            by_type.setdefault(kind, []).extend((index, text) for text in distinct(task["descriptions"]))
    if not by_type:
        return []
    share = max(1, -(-size // len(by_type)))
    symbolic = replace(options, backend="symbolic")
    chosen: dict[int, list[str]] = {}
    drawn = 0
    for kind in sorted(by_type):
        pairs = by_type[kind]
        rng.shuffle(pairs)
        taken = 0
        for index, text in pairs:
            if taken == share:
                break
            job = {**make_jobs([tasks[index]])[0], "index": index, "descriptions": [text]}
            result = score_result(tasks[index], run_task(job, symbolic)[0])
            if result.get("achieved"):
                chosen.setdefault(index, []).append(text)
                taken += 1
                drawn += 1
                if progress is not None:
                    progress(drawn, share * len(by_type))
    return [{**tasks[index], "descriptions": texts} for index, texts in sorted(chosen.items())]
