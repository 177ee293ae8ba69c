"""Choices: a choice made stays made, and options alike but for objects in the same situation are planned once."""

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
