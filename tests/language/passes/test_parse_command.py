"""parse_command on the seed commands and the patterns every release must keep."""

import pytest

from goal_layer import parse_command

from cogplan.errors import AmbiguousReference, UnknownObject, UnparseableCommand
from cogplan.goals import intents_to_goals
from cogplan.language.intent import Intent


def goals(text, scene, **kwargs):
    return intents_to_goals(parse_command(text, scene, **kwargs).stages, scene).as_strings()


@pytest.mark.parametrize(
    "text, expected",
    [
        ("pick up the red cup, then put it in the sink", [["(holding red_cup)"], ["(in red_cup sink)"]]),
        (
            "open the fridge, take the apple and close the fridge",
            [["(open fridge)"], ["(holding apple)"], ["(not (open fridge))"]],
        ),
        ("Pick up the red cup and place it on the table", [["(holding red_cup)"], ["(on red_cup table)"]]),
        ("put both cups in the sink", [["(in red_cup sink)", "(in blue_cup sink)"]]),
        ("Go to the living room and find the blue book", [["(robot-at living_room)"], ["(found blue_book)"]]),
        ("bring me the red book", [["(delivered red_book)"]]),
        (
            "Put the red cup on the table and the blue cup on the counter",
            [["(on red_cup table)", "(on blue_cup counter)"]],
        ),
    ],
)
def test_seed_examples(kitchen, text, expected):
    assert goals(text, kitchen) == expected


@pytest.mark.parametrize("verb", ["move to", "go to", "approach", "navigate to"])
def test_every_way_of_going(kitchen, verb):
    assert goals(f"{verb} the sofa", kitchen) == [["(robot-at sofa)"]]


@pytest.mark.parametrize("verb", ["pick up", "grasp", "grab", "get", "take"])
def test_every_way_of_picking_up(kitchen, verb):
    assert goals(f"{verb} the apple", kitchen) == [["(holding apple)"]]


@pytest.mark.parametrize(
    "text, atom",
    [
        ("put the apple on the counter", "(on apple counter)"),
        ("place the apple in the sink", "(in apple sink)"),
        ("put the apple at the bookshelf", "(on apple bookshelf)"),
    ],
)
def test_every_way_of_placing(kitchen, text, atom):
    assert goals(text, kitchen) == [[atom]]


@pytest.mark.parametrize("verb", ["clean", "wipe", "clean up", "wipe down", "scrub"])
def test_every_way_of_cleaning(kitchen, verb):
    assert goals(f"{verb} the counter", kitchen) == [["(clean counter)"]]


def test_clean_is_a_verb_though_the_model_tags_it_an_adjective(kitchen):
    parsed = parse_command("Clean the kitchen counter", kitchen)
    assert parsed.stages == ((Intent("clean", "counter"),),)


def test_stages_are_tuples_of_intents_in_the_users_order(kitchen):
    parsed = parse_command("Go to the living room and find the blue book", kitchen)
    assert parsed.stages == ((Intent("go", None, "living_room"),), (Intent("find", "blue_book"),))


def test_after_puts_the_later_clause_first(kitchen):
    assert goals("close the fridge after you take the apple", kitchen) == [["(holding apple)"], ["(not (open fridge))"]]
    assert goals("Before you go to the living room, pick up the ball", kitchen) == [
        ["(holding ball)"],
        ["(robot-at living_room)"],
    ]


def test_politeness_and_for_me(kitchen):
    assert goals("Hey robot, could you please pick up the bowl for me?", kitchen) == [["(holding bowl)"]]
    assert goals("fetch the bowl for me", kitchen) == [["(delivered bowl)"]]


def test_case_punctuation_and_whitespace_do_not_matter(kitchen):
    assert goals("  PUT   the Blue Cup   in the SINK!! ", kitchen) == [["(in blue_cup sink)"]]


def test_ambiguous_cup_lists_both(kitchen):
    with pytest.raises(AmbiguousReference) as caught:
        parse_command("pick up the cup", kitchen)
    assert set(caught.value.candidates) == {"red_cup", "blue_cup"}
    assert caught.value.message == "Which cup: red_cup or blue_cup?"


def test_unknown_place(kitchen):
    with pytest.raises(UnknownObject) as caught:
        parse_command("go to the garage", kitchen)
    assert "garage" in caught.value.message
    assert caught.value.candidates


@pytest.mark.parametrize("text", ["asdf qwerty", "what's the weather", "", "sing a song"])
def test_no_robot_action_is_unparseable_with_a_hint(kitchen, text):
    with pytest.raises(UnparseableCommand) as caught:
        parse_command(text, kitchen)
    assert "pick up" in caught.value.message


def test_for_me_please_after_fetch_still_names_the_receiver(kitchen):
    assert parse_command("fetch the red book for me please", kitchen).stages == ((Intent("bring", "red_book"),),)
    assert parse_command("pick up the bowl for me please", kitchen).stages == ((Intent("pick", "bowl"),),)


@pytest.mark.parametrize(
    "text",
    ["robot: open the drawer", "would it be possible to open the drawer", "could you do me a favour and open the drawer"],
)
def test_more_ways_of_asking_politely(kitchen, text):
    assert parse_command(text, kitchen).stages == ((Intent("open", "drawer"),),)


def test_a_stage_repeating_the_one_before_is_dropped(kitchen):
    assert parse_command("where is the ball? find it", kitchen).stages == ((Intent("find", "ball"),),)


def test_them_after_coordinated_objects_means_all_of_them(kitchen):
    parsed = parse_command("find the red book and the blue book and put them on the sofa", kitchen)
    assert sorted(intent.obj for intent in parsed.stages[1]) == ["blue_book", "red_book"]


@pytest.mark.parametrize(
    "text, expected",
    [
        ("To cool the tomato.", ((Intent("cool", "tomato"),),)),
        ("The robot should pick up the apple.", ((Intent("pick", "apple"),),)),
        ("look at the red book", ((Intent("examine", "red_book"),),)),
        ("chill the tomato briefly", ((Intent("cool", "tomato"),),)),
        ("Briefly chill the tomato.", ((Intent("cool", "tomato"),),)),
        ("put 2 books on the sofa", ((Intent("place", "blue_book", "sofa", "on"), Intent("place", "red_book", "sofa", "on")),)),
        ("put the bowl with the apple in it in the sink", ((Intent("place", "apple", "bowl", "in"), Intent("place", "bowl", "sink", "in")),)),
        ("place a bowl containing an apple on the table", ((Intent("place", "apple", "bowl", "in"), Intent("place", "bowl", "table", "on")),)),
        ("put the knife with the spoon in the drawer", ((Intent("place", "knife", "drawer", "in"),),)),
    ],
)
def test_ways_people_write_tasks_down(kitchen, text, expected):
    assert parse_command(text, kitchen).stages == expected


def test_a_colour_is_ignored_only_where_the_scene_gives_nothing_a_colour(kitchen, tmp_path):
    from cogplan.world import load_scene

    (tmp_path / "scenes").mkdir()
    scene_file = tmp_path / "scenes" / "plain.toml"
    scene_file.write_text(
        'name = "plain"\ndomain = "warehouse"\n'
        '[objects.rack_a]\ntype = "rack"\nnoun = "rack"\n'
        '[objects.crate]\ntype = "crate"\nnoun = "crate"\n'
        '[state]\nfacts = ["(robot-in rack_a)", "(forks-free)", "(stored crate rack_a)"]\n'
    )
    plain = load_scene(scene_file)
    assert parse_command("lift the grey crate", plain).stages == ((Intent("lift", "crate"),),)
    with pytest.raises(UnknownObject):
        parse_command("put the red cup on the green table", kitchen)  # the kitchen knows its colours


def test_while_keeps_two_clauses_in_one_stage(kitchen):
    parsed = parse_command("turn on the lamp while holding the red book", kitchen)
    assert parsed.stages == ((Intent("switch-on", "lamp"), Intent("pick", "red_book")),)
    parsed = parse_command("while holding the pen, switch on the lamp", kitchen)
    assert parsed.stages == ((Intent("pick", "pen"), Intent("switch-on", "lamp")),)


def test_state_words_and_examine(kitchen):
    parsed = parse_command("put a chilled apple in the sink", kitchen)
    assert parsed.stages == ((Intent("place", "apple", "sink", "in", states=("(cold ?object)",)),),)
    parsed = parse_command("examine the pen under the lamp", kitchen)
    assert parsed.stages == ((Intent("examine", "pen", "lamp", "under"),),)


def test_a_count_of_fewer_than_fit_is_any_that_many(kitchen):
    (intent,) = parse_command("put two things on the sofa", kitchen).stages[0]
    assert intent.count == 2 and len(intent.any_of) > 2 and intent.target == "sofa"
