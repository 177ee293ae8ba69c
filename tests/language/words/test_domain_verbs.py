"""The language layer reads its verbs, kinds, roles and types from the domain's declaration."""

import pytest

from goal_layer import parse_command

from cogplan.errors import AmbiguousReference, InvalidGoal, UnparseableCommand
from cogplan.goals import intents_to_goals
from cogplan.language.intent import Intent
from cogplan.language.words.senses import capabilities, verb_senses
from cogplan.world import load_scene, parse_atom


def goals(text, scene, **kwargs):
    return intents_to_goals(parse_command(text, scene, **kwargs).stages, scene).as_strings()


def stages(text, scene, **kwargs):
    return parse_command(text, scene, **kwargs).stages


# A second domain with its own verbs, types, roles and position predicate.
GARDEN_PDDL = """
(define (domain garden)
  (:requirements :strips :typing)
  (:types spot plant - object bed shed - spot pot - plant)
  (:constants gardener - spot)
  (:predicates (rover-at ?s - spot) (carrying ?p - plant) (planted ?p - plant ?b - spot)
               (watered ?p - plant) (pruned ?p - plant) (prunable ?p - plant) (handed ?p - plant))
  (:action drive :parameters (?a - spot ?b - spot) :precondition (rover-at ?a)
    :effect (and (rover-at ?b) (not (rover-at ?a)))))
"""
GARDEN_TOML = """
name = "garden"
[types]
spot = "a spot"
bed = "a flower bed"
plant = "a plant"
[roles]
graspable = "plant"
room = "shed"
operator = "gardener"
take = "lift"
put = "plant"
give = "handover"
go = "drive"
[predicates]
static = ["prunable"]
position = ["planted"]
[slots]
carrying = ["where ?1", "hand"]
planted = ["where ?1"]
[intents.lift]
kind = "take"
words = ["lift", "dig up"]
object = ["plant"]
goals = ["(carrying ?object)"]
[intents.plant]
kind = "put"
words = ["plant", "replant"]
object = ["plant"]
target = ["bed"]
goals = ["(planted ?object ?target)"]
[intents.drive]
kind = "go"
words = ["drive", "roll"]
target = ["spot"]
goals = ["(rover-at ?target)"]
[intents.return]
kind = "come"
words = ["come", "return"]
[intents.move]
kind = "carry"
words = ["move", "haul"]
[intents.prune]
kind = "act"
words = ["prune", "trim"]
object = ["plant"]
goals = ["(pruned ?object)"]
requires = ["(prunable ?object)"]
[intents.handover]
kind = "give"
words = ["hand", "bring"]
object = ["plant"]
goals = ["(handed ?object)"]
[verbs]
putting = ["move"]
"""
GARDEN_SCENE = """
name = "plot"
domain = "garden"
[objects.north_bed]
type = "bed"
noun = "bed"
names = ["north bed"]
room = "yard"
[objects.south_bed]
type = "bed"
noun = "bed"
names = ["south bed"]
room = "yard"
[objects.yard]
type = "shed"
noun = "yard"
[objects.gardener]
type = "spot"
noun = "gardener"
[objects.red_rose]
type = "plant"
noun = "rose"
colour = "red"
[objects.white_rose]
type = "pot"
noun = "rose"
colour = "white"
[objects.fern]
type = "plant"
noun = "fern"
[state]
facts = ["(rover-at yard)", "(planted red_rose north_bed)", "(planted white_rose north_bed)",
         "(planted fern south_bed)", "(prunable red_rose)"]
"""


@pytest.fixture(scope="module")
def garden(tmp_path_factory):
    folder = tmp_path_factory.mktemp("domains") / "garden"
    (folder / "scenes").mkdir(parents=True)
    (folder / "domain.pddl").write_text(GARDEN_PDDL)
    (folder / "domain.toml").write_text(GARDEN_TOML)
    (folder / "scenes" / "plot.toml").write_text(GARDEN_SCENE)
    return load_scene(folder / "scenes" / "plot.toml")


def test_verbs_read_in_a_way_of_their_own_come_from_the_domain_not_the_lexicon(kitchen, garden):
    import cogplan.language.words.function_words as lexicon

    assert not [name for name in vars(lexicon) if name.endswith("_VERBS") and name != "CONTENT_VERBS"]
    assert kitchen.domain.verbs("returning") == {"return", "replace"} and "move" in kitchen.domain.verbs("putting")
    assert garden.domain.verbs("putting") == {"move"} and garden.domain.verbs("returning") == frozenset()
    # a putting verb reads "on the north bed" as where the fern goes
    assert goals("move the fern on the north bed", garden) == [["(planted fern north_bed)"]]


def test_verb_senses_are_the_domains_words_with_their_intent_and_kind(kitchen):
    senses = {" ".join(s.words): (s.intent, s.kind) for s in verb_senses(kitchen.domain)}
    assert senses["turn on"] == ("switch-on", "act")
    assert senses["rinse"] == ("clean", "act")
    assert senses["take"] == ("carry", "carry")
    assert senses["get"] == ("pick", "take")


@pytest.mark.parametrize(
    "text, expected",
    [
        ("dig up the fern", [Intent("lift", "fern")]),
        ("haul the fern to the north bed", [Intent("plant", "fern", "north_bed")]),
        ("move the fern to the yard", [Intent("lift", "fern"), Intent("drive", None, "yard")]),
        ("bring me the fern", [Intent("handover", "fern")]),
        ("haul the fern to me", [Intent("handover", "fern")]),
        ("roll to the south bed", [Intent("drive", None, "south_bed")]),
        ("come back", [Intent("drive", None, "gardener")]),
        ("trim the rose", [Intent("prune", "red_rose")]),  # the only prunable rose
        ("lift a rose", [Intent("lift", "red_rose", any_of=("red_rose", "white_rose"))]),  # a pot is a plant
        ("lift the fern from the south bed", [Intent("lift", "fern")]),
    ],
)
def test_a_second_domain_is_understood_without_changing_the_language_layer(garden, text, expected):
    assert [i for stage in stages(text, garden) for i in stage] == expected


def test_a_second_domains_words_and_refusals_are_its_own(garden):
    with pytest.raises(UnparseableCommand) as caught:
        parse_command("pick up the fern", garden)
    assert "lift X" in caught.value.message and "pick up" not in caught.value.message
    with pytest.raises(AmbiguousReference):
        parse_command("lift the rose", garden)
    assert goals("replant the fern in the north bed", garden) == [["(planted fern north_bed)"]]


def test_capabilities_are_a_sentence_from_the_domains_intents(kitchen, garden):
    sentence = capabilities(kitchen.domain)
    for phrase in ("pick up X", "put X on/in Y", "go to a place", "heat X", "turn on X", "bring me X"):
        assert phrase in sentence
    assert capabilities(garden.domain).startswith("lift X, plant X at Y, drive to a spot")


@pytest.mark.parametrize(
    "text, intent, goal",
    [
        ("heat the tomato in the microwave", Intent("heat", "tomato", "microwave", "in"), "(hot tomato)"),
        ("warm up the tomato", Intent("heat", "tomato"), "(hot tomato)"),
        ("chill the tomato", Intent("cool", "tomato"), "(cold tomato)"),
        ("cool the apple in the fridge", Intent("cool", "apple", "fridge", "in"), "(cold apple)"),
        ("wash the red cup", Intent("clean", "red_cup"), "(clean red_cup)"),
        ("rinse the red cup in the sink", Intent("clean", "red_cup", "sink", "in"), "(clean red_cup)"),
        ("heat the tomato with the microwave", Intent("heat", "tomato", "microwave", "with"), "(hot tomato)"),
        ("wash the red cup with the sponge", Intent("clean", "red_cup"), "(clean red_cup)"),  # a tool, not where
        ("slice the tomato", Intent("slice", "tomato"), "(sliced tomato)"),
        ("turn on the lamp", Intent("switch-on", "lamp"), "(switched-on lamp)"),
        ("switch off the faucet", Intent("switch-off", "faucet"), "(not (switched-on faucet))"),
    ],
)
def test_act_verbs_name_their_intent_and_keep_where_they_act_out_of_the_goal(kitchen, text, intent, goal):
    assert stages(text, kitchen) == ((intent,),)
    assert goals(text, kitchen) == [[goal]]


def test_a_place_that_does_not_fit_an_act_verb_narrows_its_object(kitchen):
    assert stages("clean the table in the living room", kitchen) == ((Intent("clean", "coffee_table"),),)


def test_of_several_candidates_the_ones_the_goal_makes_sense_for_and_does_not_hold_for(kitchen):
    parsed = parse_command("rinse the cup in the sink", kitchen)  # the blue cup is clean already
    assert parsed.stages == ((Intent("clean", "red_cup", "sink", "in"),),)
    assert "blue_cup already cleaned" in parsed.explanation.phrases[0].why
    assert goals("slice the red thing", kitchen) == [["(sliced tomato)"]]  # the only sliceable red thing
    with pytest.raises(AmbiguousReference):
        parse_command("heat the cup", kitchen)  # neither is hot


@pytest.mark.parametrize(
    "split, joined",
    [("turn the lamp on", "turn on the lamp"), ("switch the faucet off", "switch off the faucet"),
     ("switch the microwave on, then heat the tomato in it", "switch on the microwave, then heat the tomato in it"),
     ("could you turn the lamp on for me", "turn on the lamp")],
)
def test_a_verbs_particle_may_follow_its_object(kitchen, split, joined):
    assert stages(split, kitchen) == stages(joined, kitchen)


def test_a_verb_that_has_a_sense_alone_keeps_it_whatever_particle_follows(kitchen):
    assert stages("get the ball over", kitchen) == ((Intent("pick", "ball"),),)  # not "get over" (go)


def test_a_separable_verb_without_its_particle_is_no_verb(kitchen):
    with pytest.raises(UnparseableCommand) as caught:
        parse_command("turn the lamp", kitchen)
    assert "'turn'" in caught.value.message


def test_impossible_acts_are_invalid_goals(kitchen):
    for text in ("slice the red cup", "turn on the sofa", "wash the lamp", "heat the table"):
        with pytest.raises(InvalidGoal):
            goals(text, kitchen)


@pytest.mark.parametrize("place", ["sofa", "counter", "microwave", "lamp", "kitchen", "living_room"])
def test_going_to_furniture_goes_to_it_not_to_its_room(kitchen, place):
    said = place.replace("_", " ")
    assert stages(f"go to the {said}", kitchen) == ((Intent("go", None, place),),)


def test_me_and_here_are_the_operator(kitchen):
    assert stages("come here", kitchen) == ((Intent("go", None, "user"),),)
    assert stages("take the ball to me", kitchen) == ((Intent("bring", "ball"),),)


def test_bringing_two_things_is_one_stage_of_deliveries(kitchen):
    assert goals("bring me the apple and the ball", kitchen) == [["(delivered apple)", "(delivered ball)"]]
    assert goals("get me the ball and the pen", kitchen) == [["(delivered ball)", "(delivered pen)"]]
    assert goals("grab me the ball, then the pen", kitchen) == [["(delivered ball)"], ["(delivered pen)"]]


def test_thing_means_the_graspable_type_with_its_subtypes(kitchen):
    on_counter = [i.obj for stage in stages("find everything on the counter", kitchen) for i in stage]
    assert on_counter == ["red_cup", "bowl", "tomato"]  # cups and bowls are vessels, vessels are items


def test_the_door_alone_is_what_the_openable_predicate_holds_for(kitchen):
    with pytest.raises(AmbiguousReference) as caught:
        parse_command("open the door", kitchen)
    assert set(caught.value.candidates) == {"fridge", "drawer", "microwave"}


def test_a_domain_without_an_operator_refuses_to_hand_things_over():
    warehouse = load_scene("warehouse")
    assert goals("move the blue crate to dock 1", warehouse) == [["(stored blue_crate dock_1)"]]
    with pytest.raises(InvalidGoal, match="no one to hand things to"):
        parse_command("bring me the red crate", warehouse)


def test_there_can_be_a_vessel_something_was_put_in(kitchen):
    assert goals("put the apple in the bowl, then put the spoon in there", kitchen) == [["(in apple bowl)"], ["(in spoon bowl)"]]
    with pytest.raises(InvalidGoal, match="itself"):
        parse_command("put the apple in the bowl and put the bowl there", kitchen)
