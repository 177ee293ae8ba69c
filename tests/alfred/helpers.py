"""A small ALFRED kitchen task the tests write, and the training split in ../shared."""

import gzip
import json

from paths import PROJECT_ROOT

TRAIN = PROJECT_ROOT.parent / "shared" / "alfred" / "train.jsonl.gz"
SCORE = PROJECT_ROOT.parent / "shared" / "alfred" / "score.py"


def small_task(**changes) -> dict:
    """A kitchen with a closed fridge, a counter, a sink and its faucet; an apple in the fridge, one on the counter."""
    task = {
        "id": "train/pick_and_place_simple-Apple-None-CounterTop-1/trial_T1",
        "floorplan": "FloorPlan1", "room": "kitchen",
        "receptacles": [
            {"name": "counter_top_1", "type": "CounterTop", "openable": False},
            {"name": "fridge_1", "type": "Fridge", "openable": True},
            {"name": "microwave_1", "type": "Microwave", "openable": True},
            {"name": "sink_basin_1", "type": "SinkBasin", "openable": False},
            {"name": "faucet_1", "type": "Faucet", "openable": False, "appliance": True},
            {"name": "dining_table_1", "type": "DiningTable", "openable": False},
        ],
        "items": [
            {"name": "apple_1", "type": "Apple", "at": "fridge_1"},
            {"name": "apple_2", "type": "Apple", "at": "counter_top_1"},
            {"name": "mug_1", "type": "Mug", "at": "counter_top_1"},
            {"name": "knife_1", "type": "Knife", "at": "dining_table_1"},
            {"name": "dish_sponge_1", "type": "DishSponge", "at": "sink_basin_1"},
        ],
        "descriptions": ["Put an apple on the table.", "Put an apple on the table."],
        "goal": {"task_type": "pick_and_place_simple", "object": "Apple", "receptacle": "DiningTable",
                 "movable": "", "sliced": False, "toggle": ""},
    }
    task.update(changes)
    return task


def write_tasks(path, tasks) -> str:
    path.write_text("".join(json.dumps(task) + "\n" for task in tasks))
    return str(path)


def train_tasks(count: int) -> list[dict]:
    with gzip.open(TRAIN, "rt") as lines:
        return [json.loads(next(lines)) for _ in range(count)]
