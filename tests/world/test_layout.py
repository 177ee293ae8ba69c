"""The automatic layout: real scenes (an imported ALFRED room, generated homes, the kitchen) laid out and checked."""

import math
import tomllib

import pytest

from cogplan.alfred.scenes import load_catalog as load_alfred_catalog
from cogplan.alfred.scenes import scene_tables, scene_text
from cogplan.errors import UsageError
from cogplan.world import load_scene
from cogplan.world.generate import generate_scene_tables, scene_toml
from cogplan.world.bodies import item_radius
from cogplan.world.layout import LayoutParams, lay_out, laid_out, load_catalog, needs_layout
from cogplan.world.walls import reachable, wall_boxes
from cogplan.world.scene import domains_root

from alfred.helpers import train_tasks

PARAMS = LayoutParams()


@pytest.fixture(scope="module")
def catalog():
    return load_catalog(domains_root() / "household")


@pytest.fixture(scope="module")
def alfred_kitchen(tmp_path_factory):
    """The first kitchen task of the training split that has a fridge, a microwave and a sink, as a scene."""
    task = next(t for t in train_tasks(400) if t["room"] == "kitchen"
                and {"Fridge", "Microwave", "SinkBasin"} <= {r["type"] for r in t["receptacles"]})
    path = tmp_path_factory.mktemp("alfred") / "kitchen.toml"
    path.write_text(scene_text(scene_tables(task, load_alfred_catalog(), name="kitchen")))
    return load_scene(path)


def _footprint(table):
    (cx, cy), (sx, sy, _) = table["position"], table["size"]
    return (cx - sx / 2, cy - sy / 2, cx + sx / 2, cy + sy / 2)


def _overlap(a, b) -> bool:
    return a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]


def _distance(point, rect) -> float:
    dx = max(rect[0] - point[0], 0.0, point[0] - rect[2])
    dy = max(rect[1] - point[1], 0.0, point[1] - rect[3])
    return math.hypot(dx, dy)


def _check_layout(tables):
    """Every piece inside its room, no two overlapping, every approach point clear of all of them."""
    rooms = {n: r["extent"] for n, r in tables["rooms"].items()}
    placed = {n: t for n, t in tables["furniture"].items() if "position" in t and "faucet_of" not in t}
    prints = {n: _footprint(t) for n, t in placed.items()}
    for name, rect in prints.items():
        x0, y0, x1, y1 = rooms[placed[name]["room"]]
        assert x0 <= rect[0] and rect[2] <= x1 and y0 <= rect[1] and rect[3] <= y1, name
        for other, rect2 in prints.items():
            assert other == name or not _overlap(rect, rect2), (name, other)
    for name, table in placed.items():
        for other, rect in prints.items():
            assert _distance(table["approach"], rect) >= PARAMS.robot_radius - 1e-6, (name, other)
    return prints


def test_the_kitchen_keeps_its_hand_written_poses():
    kitchen = load_scene("kitchen")
    assert not needs_layout(kitchen.layout)
    assert laid_out(kitchen) is kitchen


def test_an_alfred_kitchen_is_laid_out_with_every_pose(alfred_kitchen, catalog):
    assert needs_layout(alfred_kitchen.layout)
    tables = lay_out(alfred_kitchen.layout, catalog, seed=0)
    assert not needs_layout(tables)
    _check_layout(tables)
    # Every piece is a model the physics builds, at least as wide as the model's default.
    for name, table in tables["furniture"].items():
        if table.get("model") in (None, "floor"):
            continue
        model = catalog.models[table["model"]]
        assert max(table["size"][:2]) >= model.size[1] - 1e-6 or table.get("faucet_of"), name
    # The faucet stands inside its basin's footprint, at its back.
    faucet = next(t for t in tables["furniture"].values() if t.get("alfred_type") == "Faucet")
    basin = _footprint(tables["furniture"][faucet["faucet_of"]])
    assert basin[0] <= faucet["position"][0] <= basin[2] and basin[1] <= faucet["position"][1] <= basin[3]


def _items_on_surfaces_apart(tables):
    """Every item on a surface stands within its top, and no two bodies there overlap."""
    on = {}
    for fact in tables["state"]["facts"]:
        words = fact.strip("()").split()
        if words[0] == "on" and tables["furniture"].get(words[2], {}).get("model") not in (None, "floor"):
            on.setdefault(words[2], []).append(words[1])
    for surface, names in on.items():
        table = tables["furniture"][surface]
        rect = _footprint(table)
        centres = []
        for name in names:
            item = tables["items"][name]
            x, y = table["position"][0] + item["at"][0], table["position"][1] + item["at"][1]
            assert rect[0] < x < rect[2] and rect[1] < y < rect[3], (name, surface)
            centres.append((x, y, name))
        for i, (x, y, a) in enumerate(centres):  # in one row or across rows
            for x2, y2, b in centres[i + 1:]:
                apart = item_radius(tables["items"][a]) + item_radius(tables["items"][b])
                assert math.hypot(x - x2, y - y2) >= apart - 1e-6, (surface, a, b)
    return on


def test_items_start_on_their_surface_apart_from_each_other(catalog):
    alfred = load_alfred_catalog()
    surfaces = 0
    for task in train_tasks(60):  # kitchens, living rooms, bedrooms and bathrooms
        surfaces += len(_items_on_surfaces_apart(lay_out(scene_tables(task, alfred, name="t"), catalog)))
    assert surfaces > 60


def test_the_layout_is_the_same_for_a_seed(alfred_kitchen, catalog):
    first = lay_out(alfred_kitchen.layout, catalog, seed=3)
    assert lay_out(alfred_kitchen.layout, catalog, seed=3) == first
    assert alfred_kitchen.layout == load_scene(alfred_kitchen.path).layout  # the input is not changed


@pytest.mark.parametrize("seed", [1, 2])
def test_a_generated_home_is_a_grid_of_rooms_every_piece_reachable(tmp_path, catalog, seed):
    tables = lay_out(generate_scene_tables(80, seed), catalog, seed=0)
    prints = _check_layout(tables)
    rooms = {n: tuple(r["extent"]) for n, r in tables["rooms"].items()}
    assert len({r[1] for r in rooms.values()}) > 1, "the rooms are not in a grid"
    walls = [(c[:2], s[:2]) for c, s in wall_boxes(rooms, tables["walls"])]
    targets = {n: t["approach"] for n, t in tables["furniture"].items() if "approach" in t}
    targets.update({n: r["waypoint"] for n, r in tables["rooms"].items()})
    bounds = (min(r[0] for r in rooms.values()) - 1, min(r[1] for r in rooms.values()) - 1,
              max(r[2] for r in rooms.values()) + 1, max(r[3] for r in rooms.values()) + 1)
    start = tables["rooms"]["kitchen"]["waypoint"]
    assert reachable(bounds, walls, list(prints.values()), start, targets, PARAMS.robot_radius) == []
    # Without its doorways the same home's rooms are cut off from each other.
    closed = [(c[:2], s[:2]) for c, s in wall_boxes(rooms, {**tables["walls"], "doorways": []})]
    assert reachable(bounds, closed, list(prints.values()), start, targets, PARAMS.robot_radius)


def test_a_shared_wall_is_built_once_with_its_doorway():
    rooms = {"a": (0.0, 0.0, 4.0, 3.0), "b": (4.0, 0.0, 8.0, 3.0)}
    boxes = wall_boxes(rooms, {"thickness": 0.1, "doorways": [[4.0, 1.0, 4.0, 2.0]]})
    inner = [(c, s) for c, s in boxes if abs(c[0] - 4.0) < 1e-9 and s[0] == 0.1]
    assert sorted(round(s[1], 3) for _, s in inner) == [1.0, 1.0]  # 0..1 and 2..3, the gap 1..2 between
    assert len(boxes) == 2 + 2 + len(inner)  # one south wall, one north wall, the outer ends, the inner pair


def test_a_laid_out_scene_written_out_reads_back_with_nothing_left_to_lay_out(tmp_path, alfred_kitchen):
    scene = laid_out(alfred_kitchen)
    path = tmp_path / "laid.toml"
    path.write_text(scene_toml(scene.layout, "cogplan scene --layout"))
    again = load_scene(path)
    assert not needs_layout(again.layout)
    assert again.initial_state == alfred_kitchen.initial_state
    assert tomllib.loads(path.read_text())["furniture"] == scene.layout["furniture"]


def test_bad_scenes_are_usage_errors(alfred_kitchen, catalog):
    tables = {**alfred_kitchen.layout, "furniture": {**alfred_kitchen.layout["furniture"]}}
    first = next(iter(tables["furniture"]))
    tables["furniture"][first] = {**tables["furniture"][first], "model": "spaceship"}
    with pytest.raises(UsageError, match="no furniture model 'spaceship'"):
        lay_out(tables, catalog)
    home = generate_scene_tables(30, 0)
    home["rooms"]["kitchen"]["extent"] = [0, 0, 5, 4]
    with pytest.raises(UsageError, match="give every room one, or none"):
        lay_out(home, catalog)


def _three_rooms(**grids):
    rooms = {name: {"names": [name], **({"grid": grids[name]} if name in grids else {})} for name in ("a", "b", "c")}
    furniture = {f"{room}_floor": {"type": "surface", "noun": "floor", "room": room} for room in rooms}
    furniture["thing"] = {"type": "surface", "noun": "gizmo", "alfred_type": "Gizmo", "room": "a"}
    return {"name": "three", "domain": "household", "rooms": rooms, "locations": {}, "furniture": furniture,
            "items": {"widget": {"type": "item", "noun": "widget"}},
            "state": {"facts": ["(robot-at a)", "(hand-empty)", "(on widget thing)"]}}


def test_rooms_stand_where_their_grid_cells_say_with_doorways_between_neighbours_only(catalog):
    tables = lay_out(_three_rooms(a=[0, 0], b=[0, 1], c=[1, 1]), catalog)
    a, b, c = (tables["rooms"][n]["extent"] for n in "abc")
    assert a[3] == b[1] and b[2] == c[0] and a[2] <= c[0]  # b above a, c right of b: an L
    doors = tables["walls"]["doorways"]
    assert len(doors) == 2  # a-b and b-c; a and c share no wall
    assert any(d[1] == d[3] == a[3] for d in doors) and any(d[0] == d[2] == b[2] for d in doors)


def test_types_the_catalogs_do_not_know_get_their_domain_type_default(catalog):
    tables = lay_out(_three_rooms(), catalog)
    thing, widget = tables["furniture"]["thing"], tables["items"]["widget"]
    assert thing["model"] == catalog.furniture_defaults["surface"]
    assert widget["shape"] == catalog.item_defaults["item"]["shape"]
    assert [f["model"] for n, f in tables["furniture"].items() if n.endswith("_floor")] == ["floor"] * 3
