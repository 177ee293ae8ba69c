"""The tree dumps in trees/ are regenerated and must match, so a compiler change shows in review."""

from cogplan.examples import HOUSEHOLD_COMMANDS, SEED_COMMANDS, dump_name, render_example_trees

from paths import PROJECT_ROOT


def test_tree_dumps_are_up_to_date():
    stale = []
    for name, content in render_example_trees().items():
        path = PROJECT_ROOT / "trees" / name
        if not path.is_file() or path.read_text() != content:
            stale.append(name)
    assert not stale, f"trees/ is stale for {stale}: run `make trees` and review the diff"


def test_every_seed_command_has_every_dump():
    for command in SEED_COMMANDS + HOUSEHOLD_COMMANDS:
        for suffix in (".txt", ".dot", ".xml"):
            assert (PROJECT_ROOT / "trees" / f"{dump_name(command)}{suffix}").is_file()
