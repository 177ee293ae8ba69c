"""Categories from the domain's data: what each kind is, and which of a room's objects a category word names."""

import pytest

from cogplan.errors import UsageError
from cogplan.language.words.categories import categories_of, category_for, category_named, members
from cogplan.world.domain import _categories, _kinds


def test_a_kind_is_in_its_categories_and_the_broader_ones(kitchen):
    assert categories_of(kitchen, "apple") == {"fruit", "food"}
    assert categories_of(kitchen, "red_cup") == {"dish"}
    assert categories_of(kitchen, "table") == frozenset()  # furniture is of no category here
    assert members(kitchen, "food") == ("apple", "tomato") and members(kitchen, "utensil") == ("spoon", "knife")


def test_a_category_is_named_by_its_words_and_by_what_it_is_for(kitchen):
    assert category_named(kitchen, "Cleaning  Supplies", True).category == "cleaning tool"
    assert category_named(kitchen, "utensil", False).plural is False  # "utensils" is its plural: one
    assert category_named(kitchen, "cutlery", False).plural is True  # a mass noun: all of it
    assert category_named(kitchen, "food", False).plural is True  # declared mass: "the food" is all of it
    assert category_named(kitchen, "spaceship", False) is None
    assert category_for(kitchen, "eat") == "food" and category_for(kitchen, "write") == "writing instrument"


def test_a_scene_item_may_carry_its_own_categories(tmp_path):
    from cogplan.world import load_scene

    text = (load_scene("kitchen").path.read_text()
            .replace('[items.ball]\nnoun = "ball"', '[items.ball]\nnoun = "ball"\nis = ["decoration"]'))
    path = tmp_path / "scenes" / "own.toml"
    path.parent.mkdir()
    path.write_text(text.replace('name = "kitchen"', 'name = "own"', 1))
    scene = load_scene(path)
    assert categories_of(scene, "ball") == {"decoration"} and "ball" not in members(scene, "toy")


def test_a_category_the_domain_does_not_declare_is_an_error():
    with pytest.raises(ValueError, match="'sweets', which"):
        _categories({"food": {"words": ["food"], "within": ["sweets"]}})
    with pytest.raises(ValueError, match="a cup is a crockery"):
        _kinds({"cup": ["crockery"]}, {"dish": {}})


def test_the_domain_loads_its_categories_and_refuses_an_undeclared_one(kitchen, tmp_path):
    from cogplan.world.domain import read_tables

    domain = kitchen.domain
    assert domain.categories["fruit"].within == ("food",) and "eat" in domain.categories["food"].purposes
    assert domain.kinds["pen"] == ("writing instrument",) and domain.categories["food"].mass == ("food", "produce")
    path = tmp_path / "domain.toml"
    path.write_text(domain.path.read_text().replace('apple = ["fruit"]', 'apple = ["fruits"]'))
    with pytest.raises(UsageError, match="malformed.*an apple is a fruits|malformed.*a apple is a fruits"):
        read_tables(path, "domain declaration", lambda data: _kinds(data["kinds"], data["categories"]))
