"""Phrases that name a set by what it leaves out or by an example: "the rest (of the cups)", "everything else",
"cleaning tools like plungers" (the example names the kind), "something to eat" (what it is for names a
category of the domain's)."""

from __future__ import annotations

from dataclasses import replace
from typing import Callable, Sequence

from cogplan.errors import UnknownObject
from cogplan.language.grounding.heads import graspable_names
from cogplan.language.records.annotated import Word, phrase_text
from cogplan.language.records.references import Grounding, GroundingContext
from cogplan.language.words.categories import category_for
from cogplan.language.words.function_words import DETERMINERS


def the_rest(text: str, body: list[Word], context: GroundingContext, role_types: Sequence[str] | None,
             ground: Callable[..., Grounding]) -> Grounding:
    """ "the rest (of the cups)", "everything else (on the counter)": every one the words name but those named
    before; a bare "the rest" is of the noun named nearby, else of everything that can be moved."""
    mentioned = {n for m in context.mentions if not m.indefinite for n in m.names}
    if body[0].lower == "else" or (len(body) > 1 and body[1].lower == "else"):
        grounding = ground([body[0], *body[2:]], context, role_types)
    elif len(body) > 2 and body[1].lower == "of":
        grounding = ground(body[2:], context, role_types)
    else:
        noun = context.elided_noun
        names = context.command.vocabulary.nouns.get(noun or "", ()) or graspable_names(context.scene)
        grounding = Grounding(text, names, plural=True, noun=noun or "thing", reason=f"the {noun or 'thing'}s")
    if not grounding.ok:
        return grounding
    left = tuple(n for n in grounding.names if n not in mentioned)
    if not left:
        return Grounding(text, error=UnknownObject(f"'{text}': nothing is left besides what was named before", []))
    return replace(grounding, phrase=text, names=left, plural=True, indefinite=False,
                   reason=f"{grounding.reason}; the rest: not one named before")


def example_and_purpose(body: list[Word], context: GroundingContext) -> tuple[list[Word], str | None, str]:
    """ "cleaning tools like plungers": the example names the kind (the plungers); "something to eat": what a
    thing is for names a category (food). The words left to read, the category, and a note on the example."""
    scene = context.scene
    for k in range(1, len(body) - 1):
        after = 2 if body[k].lower == "such" and body[k + 1].lower == "as" else 1 if body[k].lower == "like" else 0
        example = [w for w in body[k + after:] if w.lower not in DETERMINERS] if after else []
        if example:
            return example, None, f"'{phrase_text(body[:k])}' read by its example, '{phrase_text(example)}'"
    for k in range(1, len(body) - 1):
        if body[k].lower == "to" and body[k + 1].pos in ("VERB", "AUX", "NOUN"):
            category = category_for(scene, body[k + 1].lemma) or category_for(scene, body[k + 1].lower)
            if category is not None:
                return body[:k], category, ""
    return body, None, ""
