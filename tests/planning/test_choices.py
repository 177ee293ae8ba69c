"""Choices: a choice made stays made, and options alike but for objects in the same situation are planned once."""

from cogplan.planning import plan_for_goals
from cogplan.world import AnyOf, parse_atom


def atoms(*texts):
    return tuple(parse_atom(t) for t in texts)


def test_a_choice_made_stays_made():
    from cogplan.planning import settle_choices
    from cogplan.world import WorldState

    heated = WorldState(frozenset(atoms("(hot egg_2)")))
    linked = AnyOf((atoms("(hot egg_1)", "(on egg_1 table)"), atoms("(hot egg_2)", "(on egg_2 table)"),
                    atoms("(hot egg_3)", "(on egg_3 table)")))
    assert settle_choices([linked], heated) == atoms("(hot egg_2)", "(on egg_2 table)")  # the egg heated
    either = AnyOf((atoms("(on egg_1 table)"), atoms("(on egg_2 table)")))
    on_table = WorldState(frozenset(atoms("(on egg_2 table)")))
    assert settle_choices([either], on_table) == atoms("(on egg_2 table)")
    assert settle_choices([either], heated) == (either,)  # nothing done yet: every option stays


def test_options_alike_but_for_objects_in_the_same_situation_are_planned_once(tmp_path):
    from cogplan.planning import settle_choices
    from cogplan.world import load_scene

    path = tmp_path / "room.toml"
    path.write_text('domain = "household"\n[rooms.kitchen]\n[furniture.table]\ntype = "surface"\nroom = "kitchen"\n'
                    '[furniture.sink]\ntype = "container"\nroom = "kitchen"\n'
                    '[items.egg_1]\nnoun = "egg"\n[items.egg_2]\nnoun = "egg"\n[items.egg_3]\nnoun = "egg"\n'
                    '[state]\nfacts = ["(robot-at kitchen)", "(hand-empty)", "(on egg_1 table)", "(on egg_2 table)", '
                    '"(in egg_3 sink)"]\n')
    scene = load_scene(path)
    eggs = AnyOf(tuple(atoms(f"(hot egg_{k})") for k in (1, 2, 3)), tuple(frozenset({f"egg_{k}"}) for k in (1, 2, 3)))
    (settled,) = settle_choices([eggs], scene.initial_state, scene)
    assert settled.options == (atoms("(hot egg_1)"), atoms("(hot egg_3)"))  # egg_2 is where egg_1 is, as egg_1 is


def test_any_of_goal_takes_the_cheapest_option(kitchen):
    from cogplan.world import AnyOf

    # The blue cup stands on the table; the red one would need a trip to the counter first.
    goal = AnyOf(((parse_atom("(on red_cup table)"),), (parse_atom("(on blue_cup coffee_table)"),),
                  (parse_atom("(holding blue_cup)"),)))
    result = plan_for_goals(kitchen, kitchen.initial_state, [goal])
    assert result.as_strings() == ["(navigate kitchen table)", "(pick blue_cup table)"]
    state = kitchen.initial_state
    for action in result.actions:
        state = action.apply(state)
    assert state.holds(goal)


def test_any_of_goal_skips_options_that_cannot_be_reached(kitchen):
    from cogplan.world import AnyOf

    goal = AnyOf(((parse_atom("(sliced ball)"),), (parse_atom("(sliced tomato)"),)))  # a ball cannot be sliced
    result = plan_for_goals(kitchen, kitchen.initial_state, [goal])
    assert "(slice tomato counter knife)" in result.as_strings()
