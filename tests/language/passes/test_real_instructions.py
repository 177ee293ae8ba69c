"""Constructs of crowd-written household instructions, in a small ALFRED-like room the test writes."""

import pytest

from goal_layer import parse_command

from cogplan.alfred.scenes import load_catalog, scene_tables, scene_text
from cogplan.goals import intents_to_goals
from cogplan.world import load_scene

_TASK = {
    "room": "living_room",
    "receptacles": [
        {"name": "desk_1", "type": "Desk", "openable": False},
        {"name": "sofa_1", "type": "Sofa", "openable": False},
        {"name": "dresser_1", "type": "Dresser", "openable": False},
        {"name": "shelf_1", "type": "Shelf", "openable": False},
        {"name": "desk_lamp_1", "type": "DeskLamp", "openable": False, "appliance": True},
    ],
    "items": [
        {"name": "key_chain_1", "type": "KeyChain", "at": "sofa_1"},
        {"name": "mug_1", "type": "Mug", "at": "desk_1"},
        {"name": "pencil_1", "type": "Pencil", "at": "desk_1"},
        {"name": "watch_1", "type": "Watch", "at": "sofa_1"},
        {"name": "watch_2", "type": "Watch", "at": "desk_1"},
        {"name": "watch_3", "type": "Watch", "at": "shelf_1"},
    ],
    "descriptions": [],
}


def _written(tmp_path_factory, task: dict, name: str):
    path = tmp_path_factory.mktemp("alfred") / f"{name}.toml"
    path.write_text(scene_text(scene_tables(task, load_catalog(), name=name)))
    return load_scene(path)


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    return _written(tmp_path_factory, _TASK, "room")


def goals(text, scene):
    parsed = parse_command(text, scene, choose=lambda question, names, descriptions: names[0])
    return intents_to_goals(parsed.stages, scene).as_strings()


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Examine the keys under the lamp.", [["(holding key_chain_1)", "(switched-on desk_lamp_1)"]]),
        ("look at the keys by the light of the lamp", [["(holding key_chain_1)", "(switched-on desk_lamp_1)"]]),
        ("Turn on the lamp on the chest of drawers by the door.", [["(switched-on desk_lamp_1)"]]),
        ("turn on the lamp while holding the keys", [["(switched-on desk_lamp_1)", "(holding key_chain_1)"]]),
        ("Put the pencil in the mug and the mug on the sofa.", [["(in pencil_1 mug_1)", "(on mug_1 sofa_1)"]]),
        ("put a mug with a pencil in it on the sofa", [["(in pencil_1 mug_1)", "(on mug_1 sofa_1)"]]),
        ("put the keys on the self", [["(on key_chain_1 shelf_1)"]]),
    ],
)
def test_crowd_constructs(room, text, expected):
    assert goals(text, room) == expected


@pytest.mark.parametrize("text", ["put two watches on the sofa", "put both watches on the sofa"])
def test_two_of_three_watches_is_any_pair(room, text):
    (stage,) = goals(text, room)
    (goal,) = stage
    assert goal.startswith("(or (and") and goal.count("(and") == 3


def _room_task(room: str, receptacles: str, items: str) -> dict:
    """A task from "name:Type" words (a trailing "+" opens, a trailing "!" switches) and "name:Type@place" words."""
    def receptacle(word: str) -> dict:
        name, kind = word.rstrip("+!").split(":")
        return {"name": name, "type": kind, "openable": word.endswith("+"), **({"appliance": True} if word.endswith("!") else {})}

    placed = [word.replace("@", ":").split(":") for word in items.split()]
    return {"room": room, "receptacles": [receptacle(w) for w in receptacles.split()],
            "items": [{"name": n, "type": t, "at": at} for n, t, at in placed], "descriptions": []}


_KITCHEN = _room_task(
    "kitchen",
    "counter_top_1:CounterTop dining_table_1:DiningTable side_table_1:SideTable cabinet_1:Cabinet+ "
    "sink_basin_1:SinkBasin microwave_1:Microwave+ fridge_1:Fridge+ garbage_can_1:GarbageCan faucet_1:Faucet! "
    "desk_lamp_1:DeskLamp! floor_lamp_1:FloorLamp!",
    "egg_1:Egg@counter_top_1 egg_2:Egg@dining_table_1 bowl_1:Bowl@dining_table_1 plate_1:Plate@counter_top_1 plate_2:Plate@counter_top_1 "
    "tissue_box_1:TissueBox@counter_top_1 tomato_1:Tomato@counter_top_1 pepper_shaker_1:PepperShaker@counter_top_1 "
    "salt_shaker_1:SaltShaker@cabinet_1 salt_shaker_2:SaltShaker@counter_top_1 "
    "soap_bottle_1:SoapBottle@counter_top_1 soap_bottle_2:SoapBottle@side_table_1 spray_bottle_1:SprayBottle@counter_top_1 "
    "spray_bottle_2:SprayBottle@counter_top_1",
)


@pytest.fixture(scope="module")
def kitchen(tmp_path_factory):
    return _written(tmp_path_factory, _KITCHEN, "kitchen")


def final_goals(text, scene):
    parsed = parse_command(text, scene, choose=lambda question, names, descriptions: names[0])
    return [str(goal) for goal in intents_to_goals(parsed.stages, scene).final]


@pytest.mark.parametrize(
    "text, expected",
    [
        # a verb whose destination goes without saying, and its particle after the object
        ("Throw away the tissue box.", [["(in tissue_box_1 garbage_can_1)"]]),
        ("throw the tissue box out", [["(in tissue_box_1 garbage_can_1)"]]),
        ("discard the tomato in the sink", [["(in tomato_1 sink_basin_1)"]]),
        ("Throw away the tissue box on the counter.", [["(in tissue_box_1 garbage_can_1)"]]),
        # a state word standing for what was named nearby; a verb sharing the object of the next
        ("Slice the tomato and heat up a slice.", [["(sliced tomato_1)"], ["(hot tomato_1)", "(sliced tomato_1)"]]),
        ("Chill then place the tomato on the side table.", [["(cold tomato_1)"], ["(on tomato_1 side_table_1)"]]),
        # where a place stands, which no fact tests, is left out: the cabinet, not the sink
        ("Put the tissue box in the cabinet under the sink.", [["(in tissue_box_1 cabinet_1)"]]),
        ("put the tissue box on the counter to the left of the sink", [["(on tissue_box_1 counter_top_1)"]]),
        # next to a piece of furniture: where its scene says things beside it stand
        ("Put the tissue box by the sink.", [["(on tissue_box_1 counter_top_1)"]]),
        ("Place the tissue box in front of the microwave.", [["(on tissue_box_1 counter_top_1)"]]),
        ("Put the tissue box on the counter between the sinks.", [["(on tissue_box_1 counter_top_1)"]]),
        ("Put the tissue box on either side of the sink.", [["(on tissue_box_1 counter_top_1)"]]),
        # a name that opens with a verb is a place after "to", not a purpose
        ("Move the tissue box to trash can.", [["(in tissue_box_1 garbage_can_1)"]]),
        # "left of" after a comma opens a phrase, not the verb "leave"
        ("Put the tissue box on the dining table, left of the egg.", [["(on tissue_box_1 dining_table_1)"]]),
        # what a phrase's object is for, a vessel's contents, a stray control character: none of them says which
        ("Heat the egg on the table for breakfast.", [["(hot egg_2)"]]),
        ("Chill the tomato to be sliced.", [["(cold tomato_1)"]]),
        # a count says how many; where they were said to be may fit none
        ("Put two eggs from the fridge on the side table.", [["(on egg_1 side_table_1)", "(on egg_2 side_table_1)"]]),
        ("Put two eggs from the counter on the side table.", [["(on egg_1 side_table_1)", "(on egg_2 side_table_1)"]]),
        ("put two eggs inside of the cabinet on the floor", [["(in egg_1 cabinet_1)", "(in egg_2 cabinet_1)"]]),
        # what goes into a vessel goes where the vessel goes next
        ("Put the tissue box in the bowl and place on the side table.",
         [["(in tissue_box_1 bowl_1)"], ["(on bowl_1 side_table_1)"]]),
        ("pick up the tissue box turn on the tall lamp", [["(holding tissue_box_1)"], ["(switched-on floor_lamp_1)"]]),
        ("Examine the tissue box by the light of the tall lamp.", [["(holding tissue_box_1)", "(switched-on floor_lamp_1)"]]),
        ("Put a plate of eggs in the sink.", [["(or (in plate_1 sink_basin_1) (in plate_2 sink_basin_1))"]]),
        ("Put the tissue box in the cabinet of the kitchen counter.", [["(in tissue_box_1 cabinet_1)"]]),
        ("Put the tissue box on the top of the counter.", [["(on tissue_box_1 counter_top_1)"]]),
        ("\x08Put the tomato in the sink.", [["(in tomato_1 sink_basin_1)"]]),
        ("Move two saltshakers to the side table.", [["(on salt_shaker_1 side_table_1)", "(on salt_shaker_2 side_table_1)"]]),
        # "inside" is the last thing things go inside; holding several is a way to where they go
        ("Move the bowl to the side table and put the tissue box inside.",
         [["(on bowl_1 side_table_1)"], ["(in tissue_box_1 bowl_1)"]]),
        ("Pick up the eggs and put them in the fridge.", [["(in egg_1 fridge_1)", "(in egg_2 fridge_1)"]]),
        # commas inside one phrase: modifiers, contents, a vessel's own destination
        ("Put a cooked, sliced tomato on the side table.",
         [["(on tomato_1 side_table_1)", "(hot tomato_1)", "(sliced tomato_1)"]]),
        ("Put the bowl, with the tissue box in it, on the side table.",
         [["(in tissue_box_1 bowl_1)", "(on bowl_1 side_table_1)"]]),
        ("Put the tissue box in the bowl, on the side table.", [["(in tissue_box_1 bowl_1)", "(on bowl_1 side_table_1)"]]),
        ("robot should put the tomato in the sink", [["(in tomato_1 sink_basin_1)"]]),
        # a vessel destination that is not where the words say goes there too
        ("Place the tissue box on the plate on the dining table.",
         [["(in tissue_box_1 plate_1)", "(on plate_1 dining_table_1)"]]),
        ("Put the tissue box on a plate on the dining table.",
         [["(or (in tissue_box_1 plate_1) (in tissue_box_1 plate_2))",
           "(or (on plate_1 dining_table_1) (on plate_2 dining_table_1))"]]),
        # a vessel named with a smaller thing going to one place carries it there
        ("Move the bowl and the tissue box to the side table.", [["(in tissue_box_1 bowl_1)", "(on bowl_1 side_table_1)"]]),
        ("put the tissue box and a plate in the sink", [["(in tissue_box_1 plate_1)", "(in plate_1 sink_basin_1)"]]),
        ("Move the tissue box in the bowl to the side table.", [["(in tissue_box_1 bowl_1)", "(on bowl_1 side_table_1)"]]),
        ("Put the bowl with the egg and the tissue box in the fridge.",
         [["(in egg_1 bowl_1)", "(in bowl_1 fridge_1)", "(in tissue_box_1 bowl_1)"]]),
        ("Put the bowl, containing the tissue box, on the side table.",
         [["(in tissue_box_1 bowl_1)", "(on bowl_1 side_table_1)"]]),
        # the plural of a name: of its first noun ("bottles of soap"), or one too few for its count
        ("Put two bottles of soap on the counter.", [["(on soap_bottle_1 counter_top_1)", "(on soap_bottle_2 counter_top_1)"]]),
        ("Put two dispensers on the counter.", [["(on soap_bottle_1 counter_top_1)", "(on soap_bottle_2 counter_top_1)"]]),
        ("Put two pepper shakers on the side table.", [["(on salt_shaker_1 side_table_1)", "(on salt_shaker_2 side_table_1)"]]),
        # coordinated phrases name different things
        ("Put the plate and a dish in the sink.", [["(in plate_1 sink_basin_1)", "(in plate_2 sink_basin_1)"]]),
        # where a thing carried somewhere came from, fitting nothing, is left out
        ("Move the tissue box from the fridge to the side table.", [["(on tissue_box_1 side_table_1)"]]),
    ],
)
def test_kitchen_constructs(kitchen, text, expected):
    assert goals(text, kitchen) == expected


def test_the_egg_heated_is_the_egg_put_on_the_table(kitchen):
    assert final_goals("Heat an egg and put it on the side table.", kitchen) == [
        "(or (and (hot egg_1) (on egg_1 side_table_1)) (and (hot egg_2) (on egg_2 side_table_1)))"]


def test_two_plates_on_a_table_are_on_the_same_table(kitchen):
    assert final_goals("Put two plates on a table.", kitchen) == ["(on plate_1 side_table_1)", "(on plate_2 side_table_1)"]


@pytest.mark.parametrize(
    "text, expected",
    [
        # a bare "table" is the kind of table people usually mean, a or the
        ("Put the tissue box on the table.", [["(on tissue_box_1 side_table_1)"]]),
        ("Put the tissue box on a table.", [["(on tissue_box_1 side_table_1)"]]),
        # what the phrase says of it can make it another table
        ("Pick up the egg from the table.", [["(holding egg_2)"]]),
        ("Put the tissue box on the white table.", [["(on tissue_box_1 dining_table_1)"]]),
        ("Put the tissue box on the kitchen table.", [["(on tissue_box_1 dining_table_1)"]]),
        # a word no other object answers to can still name the usual kind: "island" is the dining table here
        ("Put the tissue box on the island.", [["(on tissue_box_1 dining_table_1)"]]),
        # two of a bare noun are two of its usual kind, when it has two; a name still names its own
        ("Put two bottles on the side table.", [["(on soap_bottle_1 side_table_1)", "(on soap_bottle_2 side_table_1)"]]),
        ("Put two spray bottles on the side table.", [["(on spray_bottle_1 side_table_1)", "(on spray_bottle_2 side_table_1)"]]),
    ],
)
def test_a_bare_noun_means_its_usual_kind(kitchen, text, expected):
    assert goals(text, kitchen) == expected


def test_one_names_any_one(kitchen):
    assert goals("Place one egg in the sink.", kitchen) == [["(or (in egg_1 sink_basin_1) (in egg_2 sink_basin_1))"]]


def test_two_of_a_noun_are_two_of_one_kind(kitchen):
    assert final_goals("Put two shakers on the side table.", kitchen) == [  # not the pepper shaker
        "(on salt_shaker_1 side_table_1)", "(on salt_shaker_2 side_table_1)"]


def test_heating_ends_being_cold(kitchen):
    assert final_goals("Chill the tomato, then heat it.", kitchen) == ["(hot tomato_1)"]


def test_a_vessel_settled_once_is_the_one_its_contents_go_with(kitchen):
    asked = []
    parsed = parse_command("Put the tissue box in the plate and place on the side table.", kitchen,
                           choose=lambda question, names, descriptions: asked.append(question) or names[-1])
    assert intents_to_goals(parsed.stages, kitchen).as_strings() == [
        ["(in tissue_box_1 plate_2)"], ["(on plate_2 side_table_1)"]]
    assert len(asked) == 1


_STATES_KITCHEN = _room_task(
    "kitchen",
    "counter_top_1:CounterTop side_table_1:SideTable cabinet_1:Cabinet+ drawer_1:Drawer+ sink_basin_1:SinkBasin microwave_1:Microwave+ "
    "fridge_1:Fridge+ coffee_machine_1:CoffeeMachine garbage_can_1:GarbageCan faucet_1:Faucet!",
    "mug_1:Mug@counter_top_1 tomato_1:Tomato@side_table_1 pan_1:Pan@fridge_1 egg_1:Egg@fridge_1 bowl_1:Bowl@counter_top_1 "
    "lettuce_1:Lettuce@counter_top_1 spoon_1:Spoon@cabinet_1",
)


@pytest.fixture(scope="module")
def states_kitchen(tmp_path_factory):
    return _written(tmp_path_factory, _STATES_KITCHEN, "states_kitchen")


@pytest.mark.parametrize(
    "text, expected",
    [
        # a kitchen without a shelf calls its side table one
        ("Put the mug on the black shelf.", [["(on mug_1 side_table_1)"]]),
        ("Put the mug on a small shelving unit.", [["(on mug_1 side_table_1)"]]),
        ("Put the mug in the cupboard.", [["(in mug_1 cabinet_1)"]]),  # a drawer's stand-in, but the cabinet's word
        # under a coffee maker is on its tray; under the sink is in a cabinet
        ("Put the mug under the coffee maker.", [["(on mug_1 coffee_machine_1)"]]),
        ("place the mug under the spout of the coffee maker", [["(on mug_1 coffee_machine_1)"]]),
        ("Put the tomato under the sink.", [["(in tomato_1 cabinet_1)"]]),
        ("Put the bowl in the cabinet beneath the mug.", [["(in bowl_1 cabinet_1)"]]),  # nothing goes under a mug
        # ALFRED's cabinets take no cutlery, its drawers no dishes: what a place does not take goes where it can
        ("Put the spoon in the cabinet.", [["(in spoon_1 drawer_1)"]]),
        ("Put away the spoon.", [["(in spoon_1 drawer_1)"]]),
        ("Put the bowl in the drawer.", [["(in bowl_1 cabinet_1)"]]),
        # between two things is where they are
        ("Put the egg between the mug and the bowl.", [["(on egg_1 counter_top_1)"]]),
        ("place the egg on the side table in between two tomatoes", [["(on egg_1 side_table_1)"]]),
        # words for kinds of food
        ("Cut a slice of a vegetable, put the slice on a counter.",
         [["(sliced lettuce_1)"], ["(on lettuce_1 counter_top_1)", "(sliced lettuce_1)"]]),
        # where an ALFRED scene puts an item is a guess: "from the fridge" may be said of the mug on the counter
        ("Heat the mug from the fridge.", [["(hot mug_1)"]]),
        # what a vessel is said to hold may be a state: water has been under the tap; a particle after a state word
        ("Put the mug filled with water on the side table.", [["(on mug_1 side_table_1)", "(clean mug_1)"]]),
        ("Put a bowl of water in the sink.", [["(in bowl_1 sink_basin_1)", "(clean bowl_1)"]]),
        ("place a cooled off mug in the sink", [["(in mug_1 sink_basin_1)", "(cold mug_1)"]]),
        ("Put a cool mug in the microwave.", [["(in mug_1 microwave_1)", "(cold mug_1)"]]),
        ("Take the mug and fill with water.", [["(holding mug_1)"], ["(clean mug_1)"]]),
        # back where it was, with no place said
        ("Take the pan, wash it, then put it back.", [["(holding pan_1)"], ["(clean pan_1)"], ["(in pan_1 fridge_1)"]]),
        ("Heat the egg and replace it.", [["(hot egg_1)"], ["(in egg_1 fridge_1)"]]),
        ("Wash the mug and return to the side table.", [["(clean mug_1)"], ["(on mug_1 side_table_1)"]]),
        ("Chill and return the tomato to the side table.", [["(cold tomato_1)"], ["(on tomato_1 side_table_1)"]]),
        # an act verb's place that its object is not at, and that is no instrument, is where it goes after
        ("Heat the egg inside the bin.", [["(hot egg_1)", "(in egg_1 garbage_can_1)"]]),
        ("Heat the mug on the counter.", [["(hot mug_1)"]]),
        # after a join, an inflected state word before a noun describes the next object; a verb before "it"
        ("Put egg and cooked tomato inside the sink.", [["(in egg_1 sink_basin_1)", "(in tomato_1 sink_basin_1)", "(hot tomato_1)"]]),
        ("Put an egg and rinsed slice of cabbage into the sink.",
         [["(in egg_1 sink_basin_1)", "(in lettuce_1 sink_basin_1)", "(clean lettuce_1)", "(sliced lettuce_1)"]]),
        ("take the tomato to the fridge chill it then put it on the side table",
         [["(in tomato_1 fridge_1)", "(cold tomato_1)"], ["(cold tomato_1)"], ["(on tomato_1 side_table_1)"]]),
        # what a place does to what passes through it on the way elsewhere
        ("put the tomato in the fridge and then in the bin", [["(in tomato_1 fridge_1)", "(cold tomato_1)"],
                                                              ["(in tomato_1 garbage_can_1)"]]),
        ("Move the mug to the microwave then into the cabinet", [["(in mug_1 microwave_1)", "(hot mug_1)"],
                                                                 ["(in mug_1 cabinet_1)"]]),
        ("Put the tomato in the fridge.", [["(in tomato_1 fridge_1)"]]),
        # a graspable thing a verb without instruments is done with is held meanwhile
        ("Turn on the faucet with the mug.", [["(switched-on faucet_1)", "(holding mug_1)"]]),
        # "put away" with no place said goes in a cabinet
        ("Heat the mug and put it away.", [["(hot mug_1)"], ["(in mug_1 cabinet_1)"]]),
        # a purpose whose verb a later particle completes; "followed by"; a side with no landmark
        ("Pick up the mug near the sink to turn off the faucet.", [["(holding mug_1)"], ["(not (switched-on faucet_1))"]]),
        ("Heat the egg followed by throwing it away.", [["(hot egg_1)"], ["(in egg_1 garbage_can_1)"]]),
        ("Put the tomato in the cabinet under the sink to the left.", [["(in tomato_1 cabinet_1)"]]),
        # a state word after a noun the scene has no name for: a slice of it
        ("Put the egg and a cabbage slice in the sink.",
         [["(in egg_1 sink_basin_1)", "(in lettuce_1 sink_basin_1)", "(sliced lettuce_1)"]]),
    ],
)
def test_alfred_kitchen_constructs(states_kitchen, text, expected):
    assert goals(text, states_kitchen) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        # a purpose verb naming only where, after a verb of taking: it puts what was taken
        ("Gather the mug & the spoon to place in the sink.", [["(in spoon_1 mug_1)", "(in mug_1 sink_basin_1)"]]),
        ("Pick up the mug to put in the cabinet.", [["(in mug_1 cabinet_1)"]]),
        ("Pick up the spoon and the egg to place them on the counter.", [["(on spoon_1 counter_top_1)", "(on egg_1 counter_top_1)"]]),
        ("Gather the egg and the tomato to be placed in the sink.", [["(in egg_1 sink_basin_1)", "(in tomato_1 sink_basin_1)"]]),
        # a purpose after coordinated objects; "use X to" names what the act is done with
        ("Heat the mug and the egg to put the egg in the sink.", [["(hot mug_1)", "(hot egg_1)"], ["(in egg_1 sink_basin_1)"]]),
        ("Use the sink to wash the mug.", [["(clean mug_1)"]]),
        # "as well as" joins clauses
        ("To heat the mug, as well as place it on the side table.", [["(hot mug_1)"], ["(on mug_1 side_table_1)"]]),
        # "a slice of it": the pronoun's object, sliced; "into pieces" is how it is cut, not where
        ("Cut the tomato, cool a slice of it.", [["(sliced tomato_1)"], ["(cold tomato_1)", "(sliced tomato_1)"]]),
        ("Cut the tomato in the sink into two pieces.", [["(sliced tomato_1)"]]),
    ],
)
def test_description_constructions(states_kitchen, text, expected):
    assert goals(text, states_kitchen) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        # "them both" is them; a side of a piece of furniture is on it
        ("Put the spoon in the mug and place them both in the sink.", [["(in spoon_1 mug_1)"], ["(in mug_1 sink_basin_1)"]]),
        ("Put the mug on the right side of the side table.", [["(on mug_1 side_table_1)"]]),
        # "from one table to another": a table other than the one the mug is on
        ("Move the mug from one table to another.", [["(on mug_1 side_table_1)"]]),
        # which side each goes on is no fact of the state
        ("Place the egg and the tomato inside the sink, one on the left and one on the right.",
         [["(in egg_1 sink_basin_1)", "(in tomato_1 sink_basin_1)"]]),
        # where it came from, its original spot: where it was
        ("Put a chilled mug back into the sink where it came from.", [["(in mug_1 sink_basin_1)", "(cold mug_1)"]]),
        ("Put the egg back in it's original spot.", [["(in egg_1 fridge_1)"]]),
        # a comma between modifiers; "and slice of" after a join names a slice; verbs in a row share an object
        ("Put a warm mug on the small, white side table.", [["(on mug_1 side_table_1)", "(hot mug_1)"]]),
        ("Put the spoon and slice of tomato in the mug.", [["(in spoon_1 mug_1)", "(in tomato_1 mug_1)", "(sliced tomato_1)"]]),
        ("Slice, chill and place the tomato on the side table.",
         [["(sliced tomato_1)"], ["(cold tomato_1)"], ["(on tomato_1 side_table_1)"]]),
        # "in it" after a vessel said to hold something is in that vessel
        ("Put a pan with a spoon and tomato in it on the counter.",
         [["(in spoon_1 pan_1)", "(on pan_1 counter_top_1)", "(in tomato_1 pan_1)"]]),
        ("Place a pan with a spoon and slice of lettuce in it, in the fridge.",
         [["(in spoon_1 pan_1)", "(in pan_1 fridge_1)", "(in lettuce_1 pan_1)", "(sliced lettuce_1)"]]),
        # a vessel with several things in it carries them all where it goes
        ("Put a pan with a spoon and a lettuce slice in the fridge.",
         [["(in spoon_1 pan_1)", "(in pan_1 fridge_1)", "(in lettuce_1 pan_1)", "(sliced lettuce_1)"]]),
        # several things put in one place with a vessel among them go in it, "them" too
        ("Take the pan and the spoon, put them in the sink.", [["(in pan_1 sink_basin_1)", "(in spoon_1 pan_1)"]]),
        ("Put the spoon, the lettuce and the pan in the sink.",
         [["(in pan_1 sink_basin_1)", "(in spoon_1 pan_1)", "(in lettuce_1 pan_1)"]]),
        ("Put away the spoon and the pan in the cupboard.", [["(in spoon_1 pan_1)", "(in pan_1 cabinet_1)"]]),
        # a thing put somewhere with a vessel goes in it, and the vessel there
        ("Put the spoon with the pan in the sink.", [["(in spoon_1 pan_1)", "(in pan_1 sink_basin_1)"]]),
        # "it inside the pan" is no phrase saying which: the pan is where it goes, and the pan goes on
        ("slice the lettuce, put it inside the pan into the fridge",
         [["(sliced lettuce_1)"], ["(in lettuce_1 pan_1)", "(in pan_1 fridge_1)"]]),
        # "with sliced lettuce": the state is the lettuce's, the pan still holds it
        ("Put a pan with sliced lettuce inside in the fridge.",
         [["(in lettuce_1 pan_1)", "(sliced lettuce_1)", "(in pan_1 fridge_1)"]]),
        # "and" for "an"
        ("Slice and tomato.", [["(sliced tomato_1)"]]),
    ],
)
def test_description_constructions_of_places_and_joins(states_kitchen, text, expected):
    assert goals(text, states_kitchen) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        # a corner beside a landmark says which cabinet; "use it" between acts names what they use
        ("place the egg in the cabinet to the bottom left of the sink", [["(in egg_1 cabinet_1)"]]),
        ("Pick up the spoon, use it, throw into trash.", [["(holding spoon_1)"], ["(in spoon_1 garbage_can_1)"]]),
        # a purpose no verb of the domain's names is left out; "to" before a plural noun is "two"
        ("warming up the tomato to eat", [["(hot tomato_1)"]]),
        ("Place to eggs inside of the fridge", [["(in egg_1 fridge_1)"]]),
        # an opening "with" phrase is what its verb is done with
        ("With a mug in hand, turn on the faucet.", [["(switched-on faucet_1)", "(holding mug_1)"]]),
        ("With a mug in hand turn the faucet on.", [["(switched-on faucet_1)", "(holding mug_1)"]]),
        # an act's pronoun is the last thing mentioned it can be done to
        ("put the tomato in the pan and slice it", [["(in tomato_1 pan_1)"], ["(sliced tomato_1)"]]),
        # a particle after its verb's object, then where that object is
        ("Turn the faucet on behind the sink while holding the mug.", [["(switched-on faucet_1)", "(holding mug_1)"]]),
        # a taking verb that names only where from takes what was named last
        ("put the tomato in the fridge, remove from fridge, place on counter",
         [["(in tomato_1 fridge_1)", "(cold tomato_1)"], ["(holding tomato_1)"], ["(on tomato_1 counter_top_1)"]]),
        # "after it is cut and washed": states the object reaches first
        ("Put the lettuce from the counter into the fridge after it is cut and washed.",
         [["(sliced lettuce_1)"], ["(clean lettuce_1)"], ["(in lettuce_1 fridge_1)"]]),
        ("Put the egg in the cabinet once it is rinsed off.", [["(clean egg_1)"], ["(in egg_1 cabinet_1)"]]),
    ],
)
def test_description_constructions_of_order_and_sources(states_kitchen, text, expected):
    assert goals(text, states_kitchen) == expected


_BEDROOM = _room_task("bedroom", "desk_1:Desk drawer_1:Drawer+ bed_1:Bed", "pencil_1:Pencil@bed_1")


@pytest.fixture(scope="module")
def bedroom(tmp_path_factory):
    return _written(tmp_path_factory, _BEDROOM, "bedroom")


@pytest.mark.parametrize(
    "text, expected",
    [
        ("Put the pencil in the desk.", [["(in pencil_1 drawer_1)"]]),  # in what it has room in: its drawer
        ("Put the pencil on the desk.", [["(on pencil_1 desk_1)"]]),
    ],
)
def test_in_a_desk_is_in_its_drawer(bedroom, text, expected):
    assert goals(text, bedroom) == expected


_TABLE_BEDROOM = _room_task("bedroom", "dining_table_1:DiningTable side_table_1:SideTable bed_1:Bed",
                            "pencil_1:Pencil@bed_1")


def test_a_kind_of_room_orders_a_word_its_own_way(tmp_path_factory, kitchen):
    # a bedroom's bare "table" is its dining table; elsewhere a side table comes before a dining table
    bedroom = _written(tmp_path_factory, _TABLE_BEDROOM, "table_bedroom")
    assert goals("Put the pencil on the table.", bedroom) == [["(on pencil_1 dining_table_1)"]]
    assert goals("Put the pencil on the side table.", bedroom) == [["(on pencil_1 side_table_1)"]]
    assert goals("Put the tissue box on the table.", kitchen) == [["(on tissue_box_1 side_table_1)"]]


_BATHROOM = _room_task("bathroom", "cart_1:Cart shelf_1:Shelf counter_top_1:CounterTop",
                       "candle_1:Candle@counter_top_1")


@pytest.mark.parametrize(
    "text, expected",
    [
        # a bathroom's metal cart is the shelf people mean; the shelf is still there by its own name
        ("Put the candle on the shelf.", [["(on candle_1 cart_1)"]]),
        ("Put the candle on the wall shelf.", [["(on candle_1 shelf_1)"]]),
        ("Put the candle on the rack.", [["(on candle_1 cart_1)"]]),
    ],
)
def test_a_bathroom_shelf_is_its_cart(tmp_path_factory, text, expected):
    assert goals(text, _written(tmp_path_factory, _BATHROOM, "bathroom")) == expected


_COFFEE_KITCHEN = _room_task(
    "kitchen", "counter_top_1:CounterTop coffee_machine_1:CoffeeMachine sink_basin_1:SinkBasin fridge_1:Fridge+",
    "cup_1:Cup@counter_top_1 mug_1:Mug@sink_basin_1")


@pytest.fixture(scope="module")
def coffee_kitchen(tmp_path_factory):
    return _written(tmp_path_factory, _COFFEE_KITCHEN, "coffee_kitchen")


@pytest.mark.parametrize(
    "text, expected",
    [
        # a coffee machine takes mugs: a "cup" put there is a mug, anywhere else the cup
        ("Put the cup in the coffee machine.", [["(on mug_1 coffee_machine_1)"]]),
        ("Put the cup in the sink.", [["(in cup_1 sink_basin_1)"]]),
        # where a later clause puts it says what the cup was from the start
        ("Chill the cup, then put it on the coffee maker.", [["(cold mug_1)"], ["(on mug_1 coffee_machine_1)"]]),
        ("Chill the cup, then put it in the sink.", [["(cold cup_1)"], ["(in cup_1 sink_basin_1)"]]),
    ],
)
def test_a_place_that_takes_only_mugs_reads_a_cup_as_a_mug(coffee_kitchen, text, expected):
    assert goals(text, coffee_kitchen) == expected
