"""Goals: turns what a command asks for (intents) into PDDL goal atoms, in the user's ordered stages.

An `Intent` is one verb frame with its grounded objects: ``Intent("place", "red_cup",
"table", "on")``; `compiling` gives its goal atoms as the domain declares them (an intent on
any of several objects, "a cup", gives an `AnyOf`). Each clause of a command becomes one
stage; a stage keeps the lasting results of the stages before it (an object put somewhere
stays there) unless it changes them: the domain's [slots] say which atoms exclude each other.
AnyOfs choosing among the same objects, in one stage or successive ones, are one choice ("heat
a cup and put it in the sink": the same cup); `stages` links them. `tidying` says what to undo
at the end so that things are left as they were found. How a choice is made is the planner's
(`cogplan.planning.choices`).

The package may import `cogplan.world`, `cogplan.errors` and `cogplan.language.intent`, nothing else of cogplan.
"""

from cogplan.goals.compiling import MAX_COUNT_OPTIONS, intent_to_atoms, intents_to_goals
from cogplan.goals.stages import GoalStages, one_choice
from cogplan.goals.tidying import left_as_commanded, tidy_goals

__all__ = [
    "MAX_COUNT_OPTIONS",
    "GoalStages",
    "intent_to_atoms",
    "intents_to_goals",
    "left_as_commanded",
    "one_choice",
    "tidy_goals",
]
