"""Settling a grounded phrase on the objects meant: every one, any one, or the one the user picks.

A plural phrase means every candidate. Of several candidates for a singular one, an intent whose
goal is known keeps those its goal makes sense for and does not hold for yet ("prune the rose":
the prunable one; "rinse the cup": the one not clean); what its goal is, the goal layer says
(`goals_of`, handed in: the language layer imports no goals). Then an indefinite phrase ("a cup") lets
any of them do, as one group; a definite one ("the cup") asks `choose`, or raises
AmbiguousReference; either takes the household's preferred one when it stated one of exactly that kind
among the candidates ("bring me a cup": the blue cup, the preferred cup); one that no candidate can play its role keeps the first, so that the goal
layer says why (InvalidGoal) rather than asking "which one?".
"""

from __future__ import annotations

from typing import Sequence

from cogplan.errors import AmbiguousReference, CogplanError
from cogplan.language.intent import Intent
from cogplan.language.records.discourse import Chooser, GoalsOf, Preferred
from cogplan.language.records.references import Grounding, GroundingContext
from cogplan.world import Scene
from cogplan.world.queries import describe_object

PREFERRED_MARK = "the household's preference: "  # in a phrase's reason, where a preference chose the thing


def settle_grounding(
    grounding: Grounding, context: GroundingContext, choose: Chooser | None, intent: str | None = None,
    goals_of: GoalsOf | None = None, preferred: Sequence[Preferred] = (),
) -> tuple[tuple[tuple[str, ...], ...], str]:
    """The objects a phrase settles on, each group one any of whose names will do, and why; `intent`'s goal
    (by `goals_of`) narrows several candidates to those it makes sense for, and `preferred` picks one."""
    if grounding.error is not None:
        raise grounding.error
    names = grounding.names
    why = grounding.reason
    if intent is not None and goals_of is not None and len(names) > 1 and not grounding.plural:
        names, note = _meaningful_candidates(intent, names, context, goals_of)
        why += note
    if len(names) <= 1 or grounding.plural:
        return tuple((n,) for n in names), why
    nouns = [context.scene.object(name).noun for name in names]
    for preference in preferred:
        if preference.settles(names, nouns) and grounding.fits_role:
            return ((preference.thing,),), why + f"; {PREFERRED_MARK}{preference.why}"
    if grounding.indefinite:
        return (names,), why
    if not grounding.fits_role:
        return ((names[0],),), why
    question = _question(grounding, names)
    if choose is None:
        raise AmbiguousReference(question, candidates=list(names))
    chosen = choose(question, list(names), [describe_object(n, context.scene, context.state) for n in names])
    if chosen not in names:
        raise AmbiguousReference(f"{question} ({chosen!r} is not one of them)", candidates=list(names))
    return ((chosen,),), why + f"; the user chose {chosen}"


def _meaningful_candidates(
    intent: str, names: tuple[str, ...], context: GroundingContext, goals_of: GoalsOf
) -> tuple[tuple[str, ...], str]:
    """Of several candidates, those the intent's goal makes sense for and does not hold for yet.

    "prune the rose" is the prunable one, "rinse the cup" the one not clean; when the goal makes
    sense for none, the first is kept so that the goal layer says why (InvalidGoal).
    """
    scene, state = context.scene, context.state
    goals = {}
    for name in names:
        try:
            goals[name] = goals_of(Intent(intent, name))
        except CogplanError:
            pass
    if not goals:
        return names[:1], ""
    note = ""
    possible = tuple(n for n in names if n in goals)
    if len(possible) < len(names):
        note += f"; only {', '.join(possible)} can be {_participle(intent, scene)}"
    undone = tuple(n for n in possible if not state.holds_all(goals[n]))
    if undone and len(undone) < len(possible):
        note += f"; {', '.join(n for n in possible if n not in undone)} already {_participle(intent, scene)}"
        return undone, note
    return possible, note


def _participle(intent: str, scene: Scene) -> str:
    spec = scene.domain.intents.get(intent)
    return spec.refusal if spec is not None and "{" not in spec.refusal else f"{intent}ed"


def _question(grounding: Grounding, names: Sequence[str]) -> str:
    listed = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]
    return f"Which {grounding.noun}: {listed}?"
