"""Goal stages: what must hold after each, the lasting results of earlier ones kept."""

from cogplan.goals import GoalStages
from cogplan.world import parse_atom


def atoms(*texts):
    return tuple(parse_atom(t) for t in texts)


def test_later_stages_keep_lasting_results_and_drop_superseded_ones(kitchen):
    stages = GoalStages((
        atoms("(holding red_cup)"),
        atoms("(on red_cup table)"),
        atoms("(holding blue_cup)"),
        atoms("(on blue_cup counter)", "(robot-at kitchen)"),
        atoms("(robot-at living_room)"),
    ), kitchen)
    cumulative = [[str(a) for a in stage] for stage in stages.cumulative()]
    assert cumulative[0] == ["(holding red_cup)"]
    assert cumulative[1] == ["(on red_cup table)"]
    assert cumulative[2] == ["(on red_cup table)", "(holding blue_cup)"]
    assert cumulative[3] == ["(on red_cup table)", "(on blue_cup counter)", "(robot-at kitchen)"]
    assert cumulative[4] == ["(on red_cup table)", "(on blue_cup counter)", "(robot-at living_room)"]


def test_holding_lasts_until_the_hand_or_the_object_is_needed_elsewhere(kitchen):
    stages = GoalStages((atoms("(open fridge)"), atoms("(holding apple)"), atoms("(not (open fridge))")), kitchen)
    assert [str(a) for a in stages.final] == ["(holding apple)", "(not (open fridge))"]
    swapped = GoalStages((atoms("(holding red_cup)"), atoms("(holding blue_cup)")), kitchen)
    assert [str(a) for a in swapped.final] == ["(holding blue_cup)"]


def test_what_must_hold_at_the_end_is_worked_out_once(kitchen):
    stages = GoalStages((atoms("(holding red_cup)"), atoms("(on red_cup table)")), kitchen)
    assert stages.final is stages.final
    assert stages.cumulative() == stages.cumulative() and stages.cumulative() is not stages.cumulative()
    assert [str(a) for a in stages.final] == ["(on red_cup table)"]
