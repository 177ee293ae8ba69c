"""Phrases naming a set: categories, an example naming the kind, what a thing is for, the rest, everything else."""

import pytest

from cogplan.errors import AmbiguousReference
from cogplan.session import understand


def goals(text, scene):
    return understand(text, scene).goals.as_strings()


@pytest.mark.parametrize("command, expected", [
    ("give me something to eat", [["(or (delivered apple) (delivered tomato))"]]),
    ("bring me something to read", [["(or (delivered blue_book) (delivered red_book))"]]),
    ("put the dishes in the sink", [["(in red_cup sink)", "(in blue_cup sink)", "(in bowl sink)"]]),
    ("grab a utensil", [["(or (holding spoon) (holding knife))"]]),
    ("put the food in the fridge", [["(in apple fridge)", "(in tomato fridge)"]]),
    ("bring me some food", [["(or (delivered apple) (delivered tomato))"]]),
    ("put writing instruments like pens in the drawer", [["(in pen drawer)"]]),
    ("bring me a utensil like a spoon", [["(delivered spoon)"]]),
])
def test_categories_examples_and_purposes_name_their_things(kitchen, command, expected):
    assert goals(command, kitchen) == expected


def test_the_scene_own_words_come_before_a_category(kitchen):
    assert goals("grab the dish", kitchen) == [["(holding bowl)"]]  # the kitchen says a dish is its bowl
    assert goals("put the fruit on the table", kitchen) == [["(on apple table)"]]


def test_one_of_a_category_where_several_fit_is_asked_back(kitchen):
    with pytest.raises(AmbiguousReference) as asked:
        understand("bring me the utensil", kitchen)
    assert set(asked.value.candidates) == {"spoon", "knife"}


@pytest.mark.parametrize("command, expected", [
    ("put the red cup in the sink and the rest on the table", [["(in red_cup sink)", "(on blue_cup table)"]]),
    ("put the red book on the shelf and the rest of the books on the sofa",
     [["(on red_book bookshelf)", "(on blue_book sofa)"]]),
    ("put the tomato in the fridge and everything else on the counter in the sink",
     [["(in tomato fridge)", "(in red_cup sink)", "(in bowl sink)"]]),
])
def test_the_rest_is_every_one_named_but_those_named_before(kitchen, command, expected):
    assert goals(command, kitchen) == expected
