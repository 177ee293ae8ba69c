"""Scenes that give no poses, laid out and built in physics: an imported ALFRED kitchen and generated homes.

Judged on the bodies: where they start, the item really in the hand, really hot from the
simulated oven, really resting on the table; and on the state perceived at the end.
"""

from __future__ import annotations

import pytest

from alfred.helpers import small_task
from cogplan.alfred.scenes import load_catalog, scene_tables, scene_text
from cogplan.backends.pybullet import PyBulletBackend
from cogplan.backends.pybullet.appliances import appliances_of
from cogplan.goals import tidy_goals
from cogplan.planning import plan_for_goals
from cogplan.trees import execute_stages
from cogplan.world import goal_objects, load_scene, parse_atom
from cogplan.world.generate import generate_scene_tables, scene_toml

from checks import finger_contacts, lying_in, position, resting_on

pytestmark = [pytest.mark.pybullet, pytest.mark.slow]


@pytest.fixture(scope="module")
def alfred_kitchen(tmp_path_factory):
    path = tmp_path_factory.mktemp("alfred") / "kitchen.toml"
    path.write_text(scene_text(scene_tables(small_task(), load_catalog(), name="kitchen")))
    return load_scene(path)


def carry_out(scene, backend, stages):
    goals = [[parse_atom(text) for text in stage] for stage in stages]
    named = goal_objects(atom for stage in goals for atom in stage)
    report = execute_stages(
        goals, backend, lambda state, stage_goals: plan_for_goals(scene, state, stage_goals, timeout=60),
        recoverable=scene.domain.recovers,
        tidy=lambda state, stage_goals: tidy_goals(scene, scene.initial_state, state, stage_goals, named),
    )
    assert report.success, report.error
    return report


def test_an_imported_room_starts_as_its_facts_say(alfred_kitchen):
    with PyBulletBackend(alfred_kitchen, seed=0) as backend:
        assert lying_in(backend, "apple_1", "fridge_1")
        assert resting_on(backend, "apple_2", "counter_top_1") and resting_on(backend, "mug_1", "counter_top_1")
        assert resting_on(backend, "knife_1", "dining_table_1")
        assert lying_in(backend, "dish_sponge_1", "sink_basin_1")
        wanted = {a for a in alfred_kitchen.initial_state if a.predicate in ("on", "in", "open")}
        assert wanted <= set(backend.perceive_state())


def test_an_apple_from_the_laid_out_fridge_is_heated_and_set_on_the_table(alfred_kitchen):
    with PyBulletBackend(alfred_kitchen, seed=1) as backend:
        report = carry_out(alfred_kitchen, backend, [["(hot apple_1)"], ["(hot apple_1)", "(on apple_1 dining_table_1)"]])
        assert "(take-out apple_1 fridge_1)" in report.executed and "(heat apple_1 microwave_1)" in report.executed
        assert appliances_of(backend.ctx).is_hot("apple_1")  # the simulated temperature, not the plan's effect
        assert resting_on(backend, "apple_1", "dining_table_1")
        perceived = report.final_state
        left_open = [a for a in perceived if a.predicate == "open" and parse_atom(f"(openable {a.args[0]})") in perceived]
        assert not left_open, perceived.sorted_strings()


def test_the_red_cup_is_carried_to_the_table_in_a_generated_home(tmp_path):
    path = tmp_path / "home.toml"
    path.write_text(scene_toml(generate_scene_tables(40, seed=2)))
    home = load_scene(path)
    with PyBulletBackend(home, seed=0) as backend:
        assert resting_on(backend, "red_cup", "counter")
        carry_out(home, backend, [["(on red_cup table)"]])
        assert resting_on(backend, "red_cup", "table")
        assert len(backend.world.rooms) > 2 and backend.world.floor is not None


def behind_doors(home) -> list[tuple[str, str]]:
    """(item, container) for every item the home starts with inside a piece closed by a hinged door."""
    with PyBulletBackend(home, seed=0) as backend:
        doors = {name for name, furn in backend.world.furniture.items()
                 if furn.shape.model.moving is not None and furn.shape.model.moving.joint_type == "revolute"}
    return sorted((a.args[0], a.args[1]) for a in home.initial_state if a.predicate == "in" and a.args[1] in doors)


@pytest.mark.parametrize("objects, seed", [(60, 1), (60, 3), (80, 4)])
def test_every_item_behind_a_door_in_a_generated_home_is_taken_out(tmp_path, objects, seed):
    """The open door's leaf may stand on the floor straight out from an item laid inside (the
    kitchen's fridge opens to 1.5 rad): the base then stands aside, within the arm's reach."""
    path = tmp_path / "home.toml"
    path.write_text(scene_toml(generate_scene_tables(objects, seed)))
    home = load_scene(path)
    inside = behind_doors(home)
    assert ("apple", "fridge") in inside and len(inside) >= 2
    for item, container in inside:
        with PyBulletBackend(home, seed=0) as backend:
            assert lying_in(backend, item, container)
            low = position(backend, item)[2]
            report = carry_out(home, backend, [[f"(holding {item})"]])
            assert f"(take-out {item} {container})" in report.executed
            assert all(finger_contacts(backend, item)), (item, container)  # in both fingers, read from the bodies
            assert position(backend, item)[2] > low + 0.1, (item, container)  # and carried up out of it
