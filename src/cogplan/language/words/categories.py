"""Categories of things, from the domain's data: which of a scene's objects "a fruit", "the dishes", "cleaning
tools" or "something to eat" name.

An object's categories are its table's own (the scene key ``is``, which the ALFRED importer writes from
the catalog), else those the domain's ``[kinds]`` gives its noun, each with the broader ones it is
``within`` (a fruit is food). A category is named by its ``words`` ("fruits", "cleaning supplies") or
by what its things are ``for`` ("something to eat").
"""

from __future__ import annotations

from dataclasses import dataclass

from cogplan.language.words.scene_keys import scene_value
from cogplan.world import Scene
from cogplan.world.queries import is_graspable


@dataclass(frozen=True)
class CategoryWords:
    """A phrase that names a category, and whether it names all its things (a plural or a mass noun)."""

    category: str
    plural: bool


def categories_of(scene: Scene, name: str) -> frozenset[str]:
    """The categories object `name` belongs to, the broader ones included."""
    domain = scene.domain
    own = scene_value(scene, name, "is")
    direct = tuple(own) if own is not None else domain.kinds.get(scene.object(name).noun.lower(), ())
    found: set[str] = set()
    todo = list(direct)
    while todo:
        category = todo.pop()
        if category in found or category not in domain.categories:
            continue
        found.add(category)
        todo.extend(domain.categories[category].within)
    return frozenset(found)


def members(scene: Scene, category: str) -> tuple[str, ...]:
    """The graspable objects of `category`, in the scene's order."""
    return tuple(name for name in scene.objects if is_graspable(name, scene) and category in categories_of(scene, name))


def category_named(scene: Scene, phrase: str, plural_noun: bool) -> CategoryWords | None:
    """The category `phrase` names ("cleaning tools"), if one does; `plural_noun`: its last word is a plural."""
    phrase = " ".join(phrase.lower().split())
    for category in scene.domain.categories.values():
        if phrase in category.words:
            countable = any(_plural_of(phrase, other) for other in category.words) and phrase not in category.mass
            return CategoryWords(category.name, plural_noun or not countable)
    return None


def category_for(scene: Scene, verb: str) -> str | None:
    """The category whose things are for `verb` ("eat": food), if one is."""
    return next((c.name for c in scene.domain.categories.values() if verb.lower() in c.purposes), None)


def _plural_of(singular: str, other: str) -> bool:
    """Whether `other` is the plural of `singular` by English spelling ("fruit" -> "fruits", "toy" -> "toys")."""
    forms = {singular + "s", singular + "es"}
    if singular.endswith("y"):
        forms.add(singular[:-1] + "ies")
    return other in forms
