"""Finding the head of a noun phrase and the candidate objects it names, in tiers.

The head is the longest scene name ending the phrase ("kitchen table") or else a noun, through
the synonyms ("mug" -> cup); a noun before "of" that names something is the head ("a bowl of
water", "the drawer of the desk"), a part before it is not ("the top of the counter"), nor is a
plural that makes a name plural ("bottles of soap": every soap bottle). Candidates come in tiers:
objects the head names exactly, then objects whose noun it is (for a count the name cannot meet:
"two salt shakers" with one salt shaker), so "the table" is the table but "the table in the
living room" can be the coffee table. "thing", "everything" are any object of the domain's ``graspable`` type; a
part ("the fridge door") names its whole; "the door" alone is one of the things the domain's
``openable`` predicate holds for, one named in the command first; a phrase with no noun ("the
blue one") borrows the noun named nearby.
"""

from __future__ import annotations

import difflib
from dataclasses import dataclass

from cogplan.language.records.annotated import Word
from cogplan.language.records.references import GroundingContext, noun_of
from cogplan.language.words.categories import category_named, members
from cogplan.language.words.function_words import ANY_ITEM_NOUNS, COLOURS, OPENING_PARTS, PART_NOUNS
from cogplan.world import Scene


@dataclass(frozen=True)
class Head:
    """A phrase's head: its candidates in tiers (exact names first), the noun for questions, and why."""

    tiers: tuple[tuple[str, ...], ...]
    noun: str
    why: str
    start: int  # index in main where the head phrase begins
    plural: bool
    usual: bool = False  # the first tier is what the word usually means, the rest what else it may


def find_head(main: list[Word], context: GroundingContext, definite: bool = False) -> Head | None:
    """The head of `main`; `definite`: a determiner says the phrase picks out one thing ("the knife"), so a
    word that is one kind's own name means that kind, where "a knife" (or a bare "put knife in mug") may be
    any knife, as people usually meant."""
    command, scene = context.command, context.scene
    head = (_possessed_head(main, context) or _measure_head(main, context)
            or _find_whole_head(main, context, definite))
    if head is None and len(main) > 1 and main[-1].lower in PART_NOUNS:
        whole = _find_whole_head(main[:-1], context)
        if whole is not None:
            return Head(whole.tiers, whole.noun, f"{whole.why} ('{main[-1].text}' is part of it)", whole.start, whole.plural)
    if head is None and main[-1].lower in OPENING_PARTS:
        return _opening_part_head(main, context)
    if head is None and len(main) > 1 and _unknown(main[-1], context):
        # A noun followed by a word the scene does not know: "the counter space", "the island bar"
        shorter = _find_whole_head(main[:-1], context)
        if shorter is not None and shorter.noun != "thing":
            return Head(shorter.tiers, shorter.noun, f"{shorter.why} ('{main[-1].text}' left out)", shorter.start, shorter.plural)
    if head is None and _unknown(main[-1], context):
        return _misspelt_head(main, context)
    return head


def _measure_head(main: list[Word], context: GroundingContext) -> Head | None:
    """ "a bowl of water", "the drawer of the desk": a thing named before "of", whatever it holds or is part
    of, unless what follows names some of the same things more closely ("the light of the tall lamp")."""
    spans = context.command.name_spans
    for k in range(1, len(main) - 1):
        if main[k].lower != "of" or any(s <= main[k].i < e for s, e in spans) or main[k - 1].lower in PART_NOUNS:
            continue
        if main[k - 1].lower in context.scene.domain.states:
            continue  # "a slice of cabbage": a state of what follows
        before = _find_whole_head(main[:k], context)
        if before is None or before.noun == "thing":
            continue
        plural_name = _plural_of_name(main, k - 1, context)
        if plural_name is not None:
            return plural_name
        after = _find_whole_head(main[k + 1 :], context)
        if after is None or not set(after.tiers[0]) & {n for tier in before.tiers for n in tier}:
            said = " ".join(w.text for w in main[k:])
            return Head(before.tiers, before.noun, f"{before.why} ('{said}' left out)", before.start, before.plural)
    return None


def _possessed_head(main: list[Word], context: GroundingContext) -> Head | None:
    """ "the floor lamp's light", "the fridge's door": what is owned names the owner itself or a part of it,
    so the owner is what the phrase names ("the boy's cup" is the cup: what follows names something else)."""
    k = next((k for k, w in enumerate(main) if w.tag == "POS" and 0 < k < len(main) - 1), None)
    if k is None:
        return None
    owner = _find_whole_head(main[:k], context)
    if owner is None or owner.noun == "thing":
        return None
    owned = main[k + 1 :]
    after = None if owned[-1].lower in PART_NOUNS else _find_whole_head(owned, context)
    if after is not None and not {n for tier in after.tiers for n in tier} & {n for tier in owner.tiers for n in tier}:
        return None
    said = " ".join(w.text for w in main[k:])
    return Head(owner.tiers, owner.noun, f"{owner.why} ('{said}' is of it)", owner.start, owner.plural)


def _plural_of_name(main: list[Word], start: int, context: GroundingContext) -> Head | None:
    """ "bottles of soap", "boxes of tissues": a name whose first noun is said in the plural, every one it names."""
    first, words = main[start], main[start:]
    if first.lower == first.lemma:
        return None
    said = " ".join([first.lemma, *(w.lower for w in words[1:])])
    names = context.command.vocabulary.name_phrases.get(said)
    if not names:
        return None
    return Head((names,), noun_of(names[0], context.scene), f"plural of the name '{said}'", start, True)


def _unknown(word: Word, context: GroundingContext) -> bool:
    vocabulary = context.command.vocabulary
    return not (vocabulary.noun_for(word.lower) or vocabulary.noun_for(word.lemma) or word.lower in ANY_ITEM_NOUNS
                or word.lower in vocabulary.usual
                or word.lower in COLOURS or any(start <= word.i < end for start, end in context.command.name_spans))


def _misspelt_head(main: list[Word], context: GroundingContext) -> Head | None:
    """A word spelled very like one noun of the scene: "the self" for the shelf, "a plan" for a pan."""
    vocabulary = context.command.vocabulary
    word = main[-1].lower
    if len(word) < 4:
        return None
    words = [w for w in (*vocabulary.nouns, *vocabulary.synonyms) if " " not in w and vocabulary.noun_for(w)]
    close = difflib.get_close_matches(word, words, n=2, cutoff=0.85)
    nouns = {vocabulary.noun_for(c) for c in close}
    if len(nouns) != 1:
        return None
    noun = nouns.pop()
    tier = vocabulary.nouns.get(noun) or (noun,)
    return Head((tier,), noun, f"'{word}' read as '{close[0]}', spelled alike", len(main) - 1, main[-1].is_plural_noun)


def _opening_part_head(main: list[Word], context: GroundingContext) -> Head | None:
    """ "the door" alone: something the domain's openable predicate holds for, one named in the command first."""
    predicate = context.scene.domain.role("openable")
    openable = tuple(
        o.name for o in context.scene.objects.values() if predicate and context.scene.initial_state.matching(predicate, o.name)
    )
    if not openable:
        return None
    mentioned = {n for m in context.mentions for n in m.names}
    mentioned.update(n for names in context.command.name_spans.values() for n in names)
    first = tuple(n for n in openable if n in mentioned)
    rest = tuple(n for n in openable if n not in first)
    tiers = (first, rest) if first and rest else (openable,)
    why = f"'{main[-1].text}' is part of something {predicate}" + (f", {', '.join(first)} named in the command" if first else "")
    return Head(tiers, "door", why, len(main) - 1, main[-1].lower == "doors")


def _category_head(main: list[Word], context: GroundingContext) -> Head | None:
    """ "a fruit", "the dishes", "cleaning supplies": the things of a category the domain declares, unless the
    scene's own words name something by that word ("the dish" where the scene says a dish is its bowl)."""
    vocabulary = context.command.vocabulary
    for n in (3, 2, 1):
        if len(main) < n:
            continue
        said = " ".join(w.lower for w in main[-n:])
        if said in vocabulary.name_phrases or (n == 1 and (said in vocabulary.nouns or said in vocabulary.synonyms)):
            return None
        named = category_named(context.scene, said, main[-1].is_plural_noun)
        if named is None:
            continue
        things = members(context.scene, named.category)
        if not things:
            return None
        why = f"'{said}' names the {named.category} here"
        return Head((things,), named.category, why, len(main) - n, named.plural)
    return None


def _find_whole_head(main: list[Word], context: GroundingContext, definite: bool = False) -> Head | None:
    command, scene = context.command, context.scene
    vocabulary = command.vocabulary
    category = _category_head(main, context)
    if category is not None:
        return category
    last = main[-1]
    indices = [w.i for w in main]
    best: tuple[int, int] | None = None
    for (start, end), _names in command.name_spans.items():
        if end == last.i + 1 and start in indices and indices[-(end - start):] == list(range(start, end)):
            if best is None or end - start > best[1] - best[0]:
                best = (start, end)
    head_noun = vocabulary.noun_for(last.lower) or vocabulary.noun_for(last.lemma)
    plural = last.is_plural_noun or (vocabulary.noun_for(last.lower) is None and head_noun is not None and last.lower != last.lemma)
    noun_tier: tuple[str, ...] = ()
    noun_why = ""
    if head_noun is None and best is None:
        elided = _elided_head(main, context)
        if elided is not None:
            return elided
    if head_noun is not None:
        if head_noun in vocabulary.nouns:
            noun_tier = vocabulary.nouns[head_noun]
            word = last.lower if vocabulary.noun_for(last.lower) else last.lemma
            noun_why = f"noun {head_noun}" if word == head_noun else f"'{word}' means {head_noun}"
        else:  # a synonym naming one object: "lounge" -> living_room
            noun_tier = (head_noun,)
            noun_why = f"'{last.lower}' names {head_noun}"
    elif last.lower in ANY_ITEM_NOUNS or last.lemma in ANY_ITEM_NOUNS:
        noun_tier = graspable_names(scene)
        head_noun = "thing"
        noun_why = f"'{last.lower}' fits any graspable object"
        plural = plural or last.lower in ("everything", "things", "objects", "items", "ones", "stuff")
    if definite and best is None and not plural:
        own = _own_kind_head(last.lower, noun_tier, head_noun, len(main) - 1, context)
        if own is not None:
            return own
    if best is None and not plural and last.lower in vocabulary.usual:
        return _usual_head(last.lower, noun_tier, head_noun, len(main) - 1, context)
    if best is None and not plural and vocabulary.synonyms.get(last.lower) in vocabulary.name_phrases:
        # A synonym of a name reads as that name: "the desk" is "the table", so the kitchen table first.
        said = vocabulary.synonyms[last.lower]
        names = vocabulary.name_phrases[said]
        rest = tuple(n for n in noun_tier if n not in names)
        why = f"'{last.lower}' means '{said}', an exact name"
        return Head((names, rest) if rest else (names,), head_noun or noun_of(names[0], scene), why, len(main) - 1, False)
    if best is None and (plural or last.lower != last.lemma):  # "salt shakers", "salts": the plural of a name, every one it names
        for n in (3, 2) if head_noun else (3, 2, 1):  # "the tables" are every table, not the one named "table"
            said = " ".join([*(w.lower for w in main[-n:-1]), last.lemma])
            if len(main) >= n and said in vocabulary.name_phrases:
                names = vocabulary.name_phrases[said]
                # others of its noun come after, for a count the name cannot meet: "two salt shakers"
                noun = head_noun or noun_of(names[0], scene)
                rest = tuple(n for n in noun_tier or vocabulary.nouns.get(noun, ()) if n not in names)
                return Head((names, rest) if rest else (names,), noun,
                            f"plural of the name '{said}'", len(main) - n, True)
    if best is None and plural and last.lemma in vocabulary.usual:  # "two towels": of the usual kind, if there are two
        return _usual_head(last.lemma, noun_tier, head_noun, len(main) - 1, context)
    if best is not None:  # a name is what it names, even in the plural: "the keys", "tomato slices"
        names = command.name_spans[best]
        phrase = " ".join(w.lower for w in main if best[0] <= w.i < best[1])
        # Only a bare noun that is also a name ("table") may fall back to others of that noun.
        rest = tuple(n for n in noun_tier if n not in names) if best[1] - best[0] == 1 else ()
        noun = head_noun or noun_of(names[0], scene)
        said = [w for w in main if best[0] <= w.i < best[1]]
        several = said[0].is_plural_noun and any(w.lower == "of" for w in said)  # "the heads of lettuce"
        return Head((names, rest) if rest else (names,), noun, f"exact name '{phrase}'", indices.index(best[0]), several)
    if noun_tier:
        return Head((noun_tier,), head_noun or "object", noun_why, len(main) - 1, plural)
    if last.lower in COLOURS:  # "the red" / "the red one" with "one" taken as filler
        return Head((graspable_names(scene),), "thing", "any graspable object", len(main), plural)
    return None


def _usual_head(word: str, noun_tier: tuple[str, ...], noun: str | None, start: int, context: GroundingContext) -> Head:
    """ "the table" in a room with a coffee table and a side table: the kind the word usually means
    first, then the others it names ("the table by the sofa" may still be the side table)."""
    usual = context.command.vocabulary.usual[word]
    rest = tuple(n for n in noun_tier if n not in usual)
    why = f"'{word}' usually means {', '.join(usual)} here"
    return Head((usual, rest) if rest else (usual,), noun or noun_of(usual[0], context.scene), why, start, False, usual=True)


def _own_kind_head(word: str, noun_tier: tuple[str, ...], noun: str | None, start: int, context: GroundingContext) -> Head | None:
    """ "the knife" where a knife and a butter knife lie: the word is the own name of one kind among those of its
    noun, and a definite phrase with it means that kind (one meaning the butter knife would have said so); how
    often people meant the other (the usual tables) does not outvote it."""
    own = tuple(n for n in context.command.vocabulary.kinds.get(word, ()) if n in noun_tier)
    if not own or len(own) == len(noun_tier):
        return None
    rest = tuple(n for n in noun_tier if n not in own)
    why = f"'{word}' is the own name of {', '.join(own)}"
    return Head((own, rest), noun or noun_of(own[0], context.scene), why, start, False, usual=True)


def graspable_names(scene: Scene) -> tuple[str, ...]:
    kind = scene.domain.role("graspable")
    return tuple(o.name for o in scene.of_type(kind)) if kind else ()


def _elided_head(main: list[Word], context: GroundingContext) -> Head | None:
    """ "the blue one", "the red" next to "the blue cup", "a slice" after "slice a potato": the head is the noun said nearby."""
    noun = context.elided_noun
    nouns = context.command.vocabulary.nouns
    last = main[-1].lower
    state = last in context.scene.domain.states  # "slice a potato and heat a slice": a slice of it
    modifier = last in COLOURS or state or main[-1].pos == "ADJ"  # "an empty and a full roll"
    if noun not in nouns or not (last in ("one", "ones") or modifier):
        return None
    if state and len(main) > 1 and not _unknown(main[-2], context):
        return None  # "a cabbage slice": the slice is of the noun before it
    start = len(main) if modifier else len(main) - 1
    return Head((nouns[noun],), noun, f"'{last}' stands for '{noun}', named nearby", start, last == "ones")
