"""The scene keys the language passes read: each declared with its meaning (cogplan's catalog, or domain.toml), an undeclared one refused."""

import dataclasses
import re
from pathlib import Path

import pytest

from goal_layer import parse_command

import cogplan.language as language
from cogplan.errors import UsageError
from cogplan.language.words.scene_keys import catalog, declared_keys, scene_value
from cogplan.world import load_scene

LANGUAGE = Path(language.__file__).parent
KITCHEN = Path(language.__file__).parents[1] / "domains" / "household" / "scenes" / "kitchen.toml"
# Calls that read a scene key by its literal name; place_by/place_inside read theirs through _places_said.
_READS = re.compile(r"""(?:scene_value|has_scene_key)\(scene, [\w\[\]0-9]+, "(\w+)"|_places_said\([^)]*"(\w+)"|PLACED_BY = \{([^}]*)\}""")


def _keys_read() -> set[str]:
    found: set[str] = set()
    for path in LANGUAGE.rglob("*.py"):
        for match in _READS.finditer(path.read_text()):
            if match.group(3):
                found.update(re.findall(r'"(\w+)":', match.group(3)))
            else:
                found.add(match.group(1) or match.group(2))
    return found


def test_every_key_the_passes_read_is_declared_with_a_meaning(kitchen):
    read = _keys_read()
    assert {"beside", "under", "inside", "takes", "takes_words", "otherwise", "carries_along"} <= read
    declared = catalog()
    assert read <= set(declared), f"read but not declared in scene_keys.toml: {read - set(declared)}"
    assert all(len(meaning.split()) >= 4 for meaning in declared.values())
    assert set(declared_keys(kitchen)) == set(declared)  # the household domain adds none of its own


def test_no_pass_reads_a_scene_table_but_through_scene_keys():
    for path in LANGUAGE.rglob("*.py"):
        if path.name != "scene_keys.py":
            assert ".properties" not in path.read_text(), f"{path.name} reads a scene table directly"


def test_reading_an_undeclared_key_is_a_usage_error_naming_it(kitchen):
    with pytest.raises(UsageError) as caught:
        scene_value(kitchen, "sink", "beneath")
    assert caught.value.kind == "usage"
    assert "'beneath'" in str(caught.value) and "[scene_keys]" in str(caught.value)


def _kitchen_with(tmp_path, sink_table: str):
    """The kitchen scene, its sink's table given `sink_table`'s lines."""
    text = KITCHEN.read_text().replace('[furniture.sink]\n', f'[furniture.sink]\n{sink_table}\n')
    path = tmp_path / "kitchen.toml"
    path.write_text(text)
    return load_scene(path)


def test_a_declared_key_of_the_scene_decides_where_things_go(tmp_path):
    scene = _kitchen_with(tmp_path, 'beside = "counter"')
    (stage,) = parse_command("put the apple next to the sink", scene).stages
    assert [(i.obj, i.target) for i in stage] == [("apple", "counter")]


def test_a_key_a_domain_declares_of_its_own_can_be_read(tmp_path):
    scene = _kitchen_with(tmp_path, 'beneath = "cabinet"')
    with pytest.raises(UsageError, match="'beneath'"):
        scene_value(scene, "sink", "beneath")
    keys = {**scene.domain.scene_keys, "beneath": "where what is put beneath this object goes"}
    declaring = dataclasses.replace(scene, domain=dataclasses.replace(scene.domain, scene_keys=keys))
    assert scene_value(declaring, "sink", "beneath") == "cabinet"
    assert declared_keys(declaring)["beneath"].startswith("where what is put beneath")
