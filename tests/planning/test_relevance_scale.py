"""Relevance pruning on generated scenes of several sizes: fewer objects, and every pruned plan valid in full."""

import random

import pytest
from unified_planning.plans import ActionInstance, SequentialPlan
from unified_planning.shortcuts import PlanValidator

from cogplan.planning import build_problem, domain_shape, plan_for_goals, relevant_objects
from cogplan.world import load_scene, parse_atom
from cogplan.world.generate import generate_scene_tables, scene_toml

SIZES = (20, 60, 150)


@pytest.fixture(scope="module", params=SIZES, ids=lambda n: f"{n}-objects")
def generated(request, tmp_path_factory):
    path = tmp_path_factory.mktemp("scenes") / f"generated-{request.param}.toml"
    path.write_text(scene_toml(generate_scene_tables(request.param, seed=request.param)))
    return load_scene(path)


def goals_for(scene) -> list[list[str]]:
    """The kitchen's goals, and a few over what the generator added, drawn with a fixed seed."""
    goals = [["(on red_cup table)"], ["(hot tomato)", "(on tomato table)"] if "tomato" in scene.objects else ["(holding red_cup)"]]
    rng = random.Random(len(scene.objects))
    kitchen = load_scene("kitchen").objects
    made = [o for o in scene.objects.values() if o.name not in kitchen]
    items = sorted(o.name for o in made if o.type == "item")
    openable = sorted(o.name for o in made if o.properties.get("openable"))
    switchable = sorted(o.name for o in made if o.properties.get("switchable"))
    if items and openable:
        goals.append([f"(in {rng.choice(items)} {rng.choice(openable)})", f"(not (open {rng.choice(openable)}))"])
    if switchable:
        goals.append([f"(switched-on {rng.choice(switchable)})"])
    return goals


def validate_in_full(scene, goals, actions) -> str:
    problem = build_problem(scene, scene.initial_state, goals)
    steps = [ActionInstance(problem.action(a.name), [problem.object(arg) for arg in a.args]) for a in actions]
    plan = SequentialPlan(steps)
    with PlanValidator(problem_kind=problem.kind, plan_kind=plan.kind) as validator:
        return validator.validate(problem, plan).status.name


def test_generated_scenes_have_the_size_asked_and_the_kitchen_names(generated):
    assert len(generated.objects) == int(generated.name.split("-")[1])
    assert {"red_cup", "table", "counter", "kitchen"} <= set(generated.objects)
    assert generated.layout["backend"] == "symbolic"
    if len(generated.objects) > 40:
        rooms = generated.of_type("room")
        assert len(rooms) > 2
        assert {"surface", "container", "appliance", "vessel"} <= {o.type for o in generated.objects.values()}


def test_every_pruned_plan_is_valid_in_the_full_problem(generated):
    for texts in goals_for(generated):
        goals = [parse_atom(t) for t in texts]
        kept = relevant_objects(domain_shape(generated), generated, generated.initial_state, goals)
        assert len(kept) < len(generated.objects), texts
        result = plan_for_goals(generated, generated.initial_state, goals)
        assert result.actions, texts
        assert validate_in_full(generated, goals, result.actions) == "VALID", texts


def test_generation_is_deterministic_for_a_seed():
    assert scene_toml(generate_scene_tables(80, seed=3)) == scene_toml(generate_scene_tables(80, seed=3))
    assert scene_toml(generate_scene_tables(80, seed=3)) != scene_toml(generate_scene_tables(80, seed=4))


def test_the_kitchen_command_means_the_same_in_every_generated_scene(generated):
    from cogplan.session import understand

    understanding = understand("put the red cup on the table", generated)
    assert understanding.goals.as_strings()[-1] == ["(on red_cup table)"]


def test_the_scale_benchmark_gives_a_point_per_size_and_a_plot(tmp_path):
    from cogplan.bench.stages import bench_scale, plot_scale

    result = bench_scale(None, repeats=1, sizes=(20, 40), limit_s=20)
    assert [p["objects"] for p in result["points"]] == [20, 40]
    for point in result["points"]:
        assert point["pruned_s"] > 0 and point["kept_objects"] < point["objects"]
        assert point["unpruned_s"] is None or point["unpruned_s"] > 0
    picture = plot_scale({**result, "points": [*result["points"], {"objects": 80, "pruned_s": 0.3, "unpruned_s": None}]},
                         tmp_path / "scale.png")
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
