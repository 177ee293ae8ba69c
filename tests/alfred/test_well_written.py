"""Commands written well, in training tasks' rooms, are read right: the corpus of tests/data/well_written.jsonl
run as `alfred eval` runs descriptions (symbolic backend, lenient scoring)."""

import gzip
import json

from alfred.helpers import TRAIN
from paths import PROJECT_ROOT

from cogplan.alfred.evaluate import EvalOptions, default_workers, evaluate

CORPUS = PROJECT_ROOT / "tests" / "data" / "well_written.jsonl"
TASK_TYPES = ("pick_and_place_simple", "pick_two_obj_and_place", "pick_and_place_with_movable_recep",
              "pick_clean_then_place_in_recep", "pick_heat_then_place_in_recep", "pick_cool_then_place_in_recep",
              "look_at_obj_in_light")


def corpus_tasks() -> list[dict]:
    """The corpus's tasks from the training split, each with the corpus's commands as its descriptions."""
    commands: dict[str, list[str]] = {}
    for line in CORPUS.read_text().splitlines():
        entry = json.loads(line)
        commands.setdefault(entry["id"], []).append(entry["command"])
    tasks = []
    with gzip.open(TRAIN, "rt") as lines:
        for line in lines:
            task = json.loads(line)
            if task["id"] in commands:
                tasks.append({**task, "descriptions": commands[task["id"]]})
    assert len(tasks) == len(commands), "every corpus task is in the training split"
    return tasks


def test_the_corpus_has_forty_commands_of_each_task_type_in_many_rooms():
    tasks = corpus_tasks()
    per_type = {t: sum(len(task["descriptions"]) for task in tasks if task["goal"]["task_type"] == t) for t in TASK_TYPES}
    assert all(count >= 40 for count in per_type.values()), per_type
    assert sum(per_type.values()) >= 300 and len({task["floorplan"] for task in tasks}) >= 100


def test_well_written_commands_reach_their_tasks_goals():
    run = evaluate(corpus_tasks(), EvalOptions(timeout=20), workers=default_workers())
    misses = [r for r in run.results if not r["achieved"]]
    share = 1 - len(misses) / len(run.results)
    report = "\n".join(f"  {r['description']!r} ({r['id'].split('/')[1]}): "
                       f"{(r['error'] or {}).get('message') or r['goals']}" for r in misses)
    assert share >= 0.98, f"{len(run.results) - len(misses)}/{len(run.results)} read right; misses:\n{report}"
