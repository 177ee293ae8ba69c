"""The frame pass: one group of a clause's words read into its object, destination and recipient.

How the words are read depends on the verb's kind (senses.py). Where a group has several
prepositions ("put the cup on the counter in the sink") each split into object and destination is
grounded, its places resolved (places.py) and its vessel's contents split off (vessels.py), and the
split whose destination fits the verb and whose object is found wins, a destination that can take
the object ("the table in the living room") before one that cannot ("the living room"). A put verb
that names no place goes to its intent's declared destination ("throw away the can": a bin). "take
X" is the ``take`` role, "take X to the table" ``put``, "take X to me" ``give``, "take X to the
kitchen" ``take`` then ``go``, "move to the kitchen" ``go``; "for me" after most verbs is politeness,
after the domain's fetching verbs a recipient. "into pieces" after an act says what it makes of the
object; "a slice of it" is the pronoun's object, sliced; "where it came from", "in its original spot"
and "put it back" say the place is where the object was; "place to cups in a drawer" is two cups.
"""

from __future__ import annotations

from dataclasses import replace

from cogplan.language.grounding.noun_phrases import ground_noun_phrase
from cogplan.language.grounding.pronouns import operator_grounding
from cogplan.language.passes.acts import read_act
from cogplan.language.passes.phrases import ground, pronoun_at, pronoun_that_can, with_mentions
from cogplan.language.passes.places import (
    PLACED_BY,
    from_anywhere,
    one_to_another,
    place_by,
    place_inside,
    place_that_takes,
    unsaid_destination,
    what_it_takes,
    where_it_was,
)
from cogplan.language.passes.vessels import carried_in, chained_destination, split_contents, with_contents
from cogplan.language.records.annotated import Word, preposition_at, says_relation, without_instrument
from cogplan.language.records.arguments import Arguments
from cogplan.language.records.discourse import Discourse
from cogplan.language.records.references import Grounding
from cogplan.language.words.function_words import (
    BARE_DESTINATION_WORDS,
    CARRYING_PREPOSITIONS,
    CONTENT_STATE_WORDS,
    DATIVE_KINDS,
    DETERMINERS,
    ORIGIN_CLAUSES,
    ORIGIN_NOUNS,
    ORIGIN_OWNERS,
    PARTICLES,
    QUANTIFIERS,
    RECIPIENT_PREPOSITIONS,
    RECIPIENT_WORDS,
    SOURCE_WORDS,
    TARGET_PREPOSITIONS,
)
from cogplan.language.words.senses import (
    CARRYING_KINDS,
    PLACE_KINDS,
    VerbSense,
    declared_intent,
    destination_types,
    takes_objects,
)
from cogplan.world import Scene
from cogplan.world.queries import is_graspable


def read_group(words: list[Word], sense: VerbSense, context: Discourse) -> Arguments:
    """The group's arguments, with the states what it says its object holds asks for ("a bowl of water"),
    and, for "put it back" with no place said, where the object was."""
    words = _without_result(words, context.grounding.scene)
    words, said_states = _contents_states(words, context.grounding.scene)
    words, part_states = _part_of_pronoun(words, context.grounding.scene)
    said_states = (*said_states, *part_states)
    words, origin = _without_origin(words)
    args = _read_words(words, sense, context)
    if said_states and args.obj is not None and args.obj.ok:
        args = replace(args, obj=replace(args.obj, states=tuple(dict.fromkeys((*args.obj.states, *said_states)))))
    if args.target is None and args.obj is not None and args.obj.ok and (origin or _puts_back(words, sense, context.grounding.scene)):
        args = replace(args, target=where_it_was(args.obj, context), placed=(*args.placed, "back"))
    if sense.kind == "act" and args.obj is not None and args.obj.ok and args.obj.reason.startswith("pronoun"):
        args = replace(args, obj=pronoun_that_can(args.obj, sense, context))
    return args


def _contents_states(words: list[Word], scene: Scene) -> tuple[list[Word], tuple[str, ...]]:
    """ "a bowl of water", "a mug filled with water": the words without what it holds, when that is a state word."""
    states = scene.domain.states
    for k in range(1, len(words) - 1):
        if words[k].lower in ("with", "of") and words[k + 1].lower in states:
            if k + 2 < len(words) and words[k + 2].pos in ("NOUN", "PROPN"):
                continue  # "a pan with sliced potato": the state is the potato's
            start = k - 1 if words[k - 1].lower in CONTENT_STATE_WORDS and k > 1 else k
            return [*words[:start], *words[k + 2 :]], (states[words[k + 1].lower],)
    return words, ()


def _without_result(words: list[Word], scene: Scene) -> list[Word]:
    """ "cut an apple in a pan into pieces": "into" a state word says what the act makes of it, not where it goes."""
    states = scene.domain.states
    for k in range(1, len(words) - 1):
        if words[k].lower != "into":
            continue
        end = k + 1
        while end < len(words) - 1 and (words[end].lower in QUANTIFIERS or words[end].lower in DETERMINERS):
            end += 1  # "into two pieces"
        if words[end].lower in states and words[end].lower not in ("water",):
            return [*words[:k], *words[end + 1 :]]
    return words


def _part_of_pronoun(words: list[Word], scene: Scene) -> tuple[list[Word], tuple[str, ...]]:
    """ "cook a slice of it", "a piece of them": the pronoun, with the state its part noun names (sliced)."""
    states = scene.domain.states
    for k in range(1, len(words) - 1):
        if words[k].lower == "of" and words[k + 1].lower in ("it", "them") and words[k - 1].lower in states:
            if all(w.lower in DETERMINERS or w.lower in QUANTIFIERS for w in words[: k - 1]):
                return words[k + 1 :], (states[words[k - 1].lower],)
    return words, ()


def _without_origin(words: list[Word]) -> tuple[list[Word], bool]:
    """ "... in the sink where it came from", "... in its original spot": the words without where the object
    was, and whether they said it (the place, if none is left, is where it was)."""
    said = [w.lower for w in words]
    for k in range(1, len(words)):
        if tuple(said[k:]) in ORIGIN_CLAUSES:
            return words[:k], True
    for k in range(1, len(words) - 1):
        if preposition_at(words, k, TARGET_PREPOSITIONS) is None or said[k + 1] not in ORIGIN_OWNERS:
            continue
        end = k + 2 + (said[k + 2 : k + 3] == ["'s"])  # "it 's spot"
        end += said[end : end + 1] == ["original"]
        if end < len(words) and said[end] in ORIGIN_NOUNS:
            if end + 1 < len(words) and preposition_at(words, end + 1, TARGET_PREPOSITIONS):
                return [*words[:k], *words[end + 1 :]], False  # "in its spot on the table": on the table
            return [*words[:k], *words[end + 1 :]], True
    return words, False


def _puts_back(words: list[Word], sense: VerbSense, scene: Scene) -> bool:
    """ "put it back", "return the knife", "replace it": to where it was."""
    said_back = any(w.lower == "back" for w in words) or sense.words[0] in scene.domain.verbs("returning")
    return sense.kind in ("put", "carry") and said_back


def _read_words(words: list[Word], sense: VerbSense, context: Discourse) -> Arguments:
    """The arguments of a group's words by the verb's kind; for a destination, the best-scoring split."""
    kind = sense.kind
    recipient = False
    if words and words[-2:] and [w.lower for w in words[-2:]] == ["for", "me"] and not _names_recipient(sense, context.grounding.scene):
        words = words[:-2]  # "for me" after most verbs is politeness
    if len(words) > 1 and words[0].lower in RECIPIENT_WORDS and kind in DATIVE_KINDS:
        recipient, words = True, words[1:]
    if kind == "act":
        return read_act(words, sense, context)
    if kind in ("take", "carry") and _names_only_a_source(words, context):
        words = [pronoun_at(words[0]), *words]  # "put it in the fridge, remove from fridge": remove it
    words, held, held_relation = split_contents(words) if kind in CARRYING_KINDS | {"take"} else (words, [], None)
    words = without_instrument(_to_for_two(words) if kind in CARRYING_KINDS else words)
    if kind in PLACE_KINDS:
        return _read_destination_only(words, sense, context)
    if kind in CARRYING_KINDS and (elsewhere := one_to_another(words, sense, context)) is not None:
        return replace(elsewhere, recipient=recipient, placed=("another",))
    if kind == "find":
        if len(words) > 1 and words[0].lower in ("at", "for"):
            words = words[1:]  # "look at the book"
        sought = next((k for k, w in enumerate(words) if w.lower == "for" and k > 0), None)
        if sought is not None:  # "search the kitchen for the spoon": what is sought follows "for"
            words = words[sought + 1 :]
        return Arguments(ground(words, sense, context), None, None, recipient)
    if words and preposition_at(words, 0, TARGET_PREPOSITIONS):
        return _split_at(words, 0, sense, context, recipient)  # no object: "move to the kitchen"
    # A put verb needs a place in the words, unless it declares where things go: "throw away the tube on the toilet"
    splits: list[int | None] = [None] if kind != "put" or declared_intent(sense, context.grounding.scene).destination else []
    if len(words) > 1 and words[-1].lower in BARE_DESTINATION_WORDS and kind != "take":
        splits.append(len(words) - 1)  # "put the ball there"
    inside_preposition = 0  # "to" of "next to" is no preposition of its own
    for k in range(len(words)):
        found = preposition_at(words, k, TARGET_PREPOSITIONS) if k >= inside_preposition else None
        if found is None:
            continue
        key, length = found
        inside_preposition = k + length
        loose = kind == "take" or (kind in ("carry", "give") and sense.words[0] not in context.grounding.scene.domain.verbs("putting"))
        if loose and key not in CARRYING_PREPOSITIONS and key not in RECIPIENT_PREPOSITIONS:
            continue  # "take the mug on the table": "on" says which mug, not where it goes
        if key in RECIPIENT_PREPOSITIONS and not _names_recipient(sense, context.grounding.scene):
            continue
        if k == 0 and kind != "put":
            continue
        if k > 1 and words[0].lower in ("it", "them") and says_relation(words, 1, "in"):
            continue  # "put it inside the pot onto the sink": a pronoun takes no place after it to say which
        splits.append(k)
    if not splits:
        splits = [None]
    best: tuple[tuple, Arguments] | None = None
    for position, split in enumerate(splits):
        args = _split_at(words, split, sense, context, recipient)
        score = _score(args, position, context, sense)
        if best is None or score > best[0]:
            best = (score, args)
    assert best is not None
    return with_contents(best[1], held, held_relation, sense, context)


def _to_for_two(words: list[Word]) -> list[Word]:
    """ "place to cups in a drawer", "move to white rags to a shelf": "to" before a plural noun with a place
    still to come is a slip for "two"."""
    if len(words) < 4 or words[0].lower != "to" or not any(w.is_plural_noun for w in words[1:3]):
        return words
    if words[1].lower in DETERMINERS or not any(preposition_at(words, k, TARGET_PREPOSITIONS) for k in range(2, len(words))):
        return words
    return [replace(words[0], text="two", lower="two", lemma="two", pos="NUM", tag="CD"), *words[1:]]


def _names_only_a_source(words: list[Word], context: Discourse) -> bool:
    """ "from the fridge": where the object comes from, and nothing graspable; not "from the fridge the egg"."""
    if len(words) < 2 or words[0].lower not in SOURCE_WORDS:
        return False
    place = ground_noun_phrase(words[1:], with_mentions(context))
    scene = context.grounding.scene
    return place.ok and not any(is_graspable(n, scene) for n in place.names)


def _names_recipient(sense: VerbSense, scene: Scene) -> bool:
    """Whether a trailing "for me" names who receives the object rather than being polite."""
    return sense.kind == "give" or sense.words[0] in scene.domain.verbs("fetching")


def _read_destination_only(words: list[Word], sense: VerbSense, context: Discourse) -> Arguments:
    found = preposition_at(words, 0, TARGET_PREPOSITIONS) if words else None
    if found is not None:
        words = words[found[1] :]
    if all(w.lower in PARTICLES for w in words):  # "come back", "come over"
        if sense.kind == "come":
            operator = operator_grounding("", f"'{sense.words[0]}'", context.grounding.scene)
            return Arguments(None, operator, None, False)
        return Arguments(None, None, None, False)
    return Arguments(None, ground(words, sense, context), None, False)


def _split_at(words: list[Word], split: int | None, sense: VerbSense, context: Discourse, recipient: bool) -> Arguments:
    """The arguments when the words split at `split` (a preposition; None: no destination said)."""
    if split is None:
        unsaid = unsaid_destination(sense, context) if sense.kind == "put" else None
        obj = ground(words, sense, context) if words else None
        placed = ("destination",) if unsaid is not None else ()
        if obj is not None and obj.ok and unsaid is not None and unsaid.ok:
            taking = place_that_takes(obj, unsaid, context)  # "put away the fork": in a drawer
            placed, unsaid = (*placed, *(("otherwise",) if taking is not unsaid else ())), taking
        return Arguments(obj, unsaid, None, recipient, unsaid_target=unsaid is not None, placed=placed)
    found = preposition_at(words, split, TARGET_PREPOSITIONS) if split < len(words) - 1 else None
    if found is None:  # a bare destination: "there", "here", "inside"
        key, object_words, target_words = (), words[:split], words[split:]
    else:
        key, length = found
        object_words, target_words = words[:split], words[split + length :]
    obj = ground(object_words, sense, context) if object_words else None
    relation = TARGET_PREPOSITIONS.get(key)
    scene = context.grounding.scene
    target = ground_noun_phrase(target_words, with_mentions(context), destination_types(scene)) if target_words else None
    if target is not None and not target.names and target.error is None:
        target = None
    placed: tuple[str, ...] = ()
    said = target
    if target is not None and target.ok and relation in PLACED_BY:
        placed, target, relation = (relation,), place_by(target, relation, context), None
    if target is not None and target.ok and relation == "in":
        target, placed = _placed(target, place_inside(target, context), placed, "inside")
    if obj is not None and obj.ok and target is not None and target.ok:
        obj, placed = _placed(obj, what_it_takes(obj, target, context), placed, "takes")
        target, placed = _placed(target, place_that_takes(obj, target, context), placed, "otherwise")
    if target is not None and (target.error is not None or target.relaxed) and sense.kind in CARRYING_KINDS:
        chained = chained_destination(target_words, context)
        if chained is not None:
            return Arguments(obj, chained[0], relation, recipient, onward=chained[1], placed=(*placed, "onward"),
                             said_target=said)
    misplaced = obj is not None and (obj.error is not None or obj.relaxed)
    if misplaced and target is not None and target.ok and sense.kind in CARRYING_KINDS:
        # only before "to": "put the box on a plate on the table" is the plate's own destination
        carried = carried_in(object_words, sense, context) if key in CARRYING_PREPOSITIONS else None
        if carried is not None:  # "move a knife in a mug to the sink" with no knife in a mug
            return Arguments(carried[0], target, relation, recipient, contents=carried[1], contents_relation=carried[2],
                             placed=placed, said_target=said)
        if obj.error is not None:
            obj, placed = _placed(obj, from_anywhere(object_words, sense, context) or obj, placed, "source left out")
    return Arguments(obj, target, relation, recipient, placed=placed, said_target=said)


def _placed(before: Grounding, after: Grounding, placed: tuple[str, ...], rule: str) -> tuple[Grounding, tuple[str, ...]]:
    """`after`, and the place rules so far with `rule` added when it changed what `before` named."""
    return after, (*placed, rule) if after is not before else placed


def _score(args: Arguments, position: int, context: Discourse, sense: VerbSense) -> tuple:
    """How good a split is: no errors, a destination found, then one that can take the object ("the
    table in the living room" over "the living room", "the counter next to the bowl" over "the
    bowl"), one of a type the verb's own intent takes ("throw away the tube on the toilet": not the
    toilet), a settled object and destination, lateness."""
    no_errors = all(g is None or g.error is None for g in (args.obj, args.target))
    target_fits = args.target is not None and args.target.ok
    scene = context.grounding.scene
    holds_things = target_fits and all(takes_objects(n, scene) for n in args.target.names)
    object_settled = args.obj is not None and args.obj.ok and not args.obj.ambiguous
    target_settled = args.target is not None and args.target.ok and not args.target.ambiguous
    # where the object was said to be is kept before where its destination was ("two CDs inside of the
    # safe on the ground": the safe, wherever it stands)
    exact = tuple(g is None or not g.relaxed for g in (args.obj, args.target))
    own_types = declared_intent(sense, context.grounding.scene).target_types
    verb_fits = not (target_fits and own_types) or all(scene.is_a(n, *own_types) for n in args.target.names)
    return (no_errors, exact, target_fits, holds_things, verb_fits, object_settled, target_settled, position)
