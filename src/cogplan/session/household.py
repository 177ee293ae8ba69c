"""A session's household memory: the habits, named places and preferences of its scene's household, kept in the
store (`cogplan.memory`) and handed to the language layer as its own values.

The language layer reads all three off commands and uses them: habits ("we keep the mugs in the
cabinet") send things where they belong; named places ("the bowl is our fruit bowl": a name a
household gives one of the room's things) ground that name to the thing; a stated preference ("I
prefer the blue cup") settles which one of a kind is meant where one will do ("bring me a cup").
`HouseholdMemory` keeps them in the store, where every process naming the file sees them; a session
without a memory (`--no-memory`) keeps them for its length in a `ToldInSession`. Both are listed,
forgotten, exported and imported alike (`cogplan memory`, `:habits`, `:forget`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from cogplan.errors import CogplanError, UsageError
from cogplan.language.readers.habits import Habit, forget, in_force, singular
from cogplan.language.readers.naming import NamedPlace
from cogplan.language.records.discourse import Preferred
from cogplan.memory import Entry, HouseholdStore, MemoryFile, household_of, read_memory_file, write_memory_file
from cogplan.memory.store import KINDS
from cogplan.world import Scene
from cogplan.world.queries import is_graspable

_LEADING = re.compile(r"^(?:(?:the|our|my|a|an)\s+)+")
_PREFERRING = re.compile(r"\b(?:favou?rite|preferred)\b")  # "forget my preferred cup": the preference about cups


@dataclass(frozen=True)
class Imported:
    """How many entries of each kind an import added or changed, and the file's household."""

    counts: dict
    source: str

    def to_json(self) -> dict:
        return {"imported": self.counts, "from_household": self.source}


class HouseholdMemory:
    """The memory of `scene`'s household in the file at `path`: every read goes to the file, so what
    another process told is seen at once; every write is committed before it returns."""

    def __init__(self, path: str | Path, scene: Scene) -> None:
        self.store = HouseholdStore(path)
        self.scene = scene
        self.household = household_of(scene)

    @property
    def path(self) -> Path:
        return self.store.path

    # --- habits ---------------------------------------------------------------------------------

    def habits(self) -> tuple[Habit, ...]:
        """The habits in force, those that name things this scene still has."""
        return tuple(habit for habit in map(habit_of, self.store.entries(self.household, "habit"))
                     if self._fits(habit))

    def tell(self, stated: Sequence[Habit], told: Sequence[NamedPlace | Preferred] = ()) -> tuple[Habit, ...]:
        """Keep what `stated` says, each replacing older habits about the same things, and the names and
        preferences `told`; the habits in force."""
        def revise(now: tuple[Entry, ...]) -> list[Entry]:
            return [habit_entry(habit) for habit in in_force([habit_of(entry) for entry in now], stated)]
        if stated:
            self.store.change(self.household, "habit", revise)
        for item in told:
            if isinstance(item, NamedPlace):
                self.name_place(item.name, item.thing, item.said)
            else:
                self.state_preference(item.about, item.text, item.said, thing=item.thing)
        return self.habits()

    def told(self) -> tuple[NamedPlace | Preferred, ...]:
        """The names and preferences in force: those about things this scene still has."""
        places = [NamedPlace(e.value["name"], e.value["thing"], str(e.value.get("said", ""))) for e in self.places()]
        preferred = [Preferred(e.value["about"], e.value["thing"], str(e.value.get("said", "")))
                     for e in self.preferences() if isinstance(e.value.get("thing"), str)]
        return tuple(item for item in (*places, *preferred) if item.thing in self.scene.objects)

    def known(self) -> dict:
        """What the household told, as `understand` takes it: `habits`, `places`, `preferred`."""
        return {"habits": self.habits(), **as_known(self.told())}

    # --- named places and preferences ----------------------------------------------------------------

    def name_place(self, name: str, thing: str, said: str = "") -> Entry:
        """Remember that this household calls `thing` (an object of the room) `name` ("the fruit bowl")."""
        if thing not in self.scene.objects:
            raise UsageError(f"there is no {thing!r} in scene {self.scene.name} to call {name!r}",
                             sorted(self.scene.objects))
        entry = Entry("place", spoken_key(name), {"name": name.strip(), "thing": thing, "said": said})
        return self._put(entry)

    def state_preference(self, about: str, preference: str, said: str = "", thing: str = "") -> Entry:
        """Remember what this household prefers about something ("coffee": "black, in the blue cup"); `thing`,
        an object of the room, when it prefers one of a kind ("cup": blue_cup), which commands then use."""
        if not spoken_key(about) or not preference.strip():
            raise UsageError("a preference needs what it is about and what is preferred")
        if thing and thing not in self.scene.objects:
            raise UsageError(f"there is no {thing!r} in scene {self.scene.name} to prefer", sorted(self.scene.objects))
        return self._put(Entry("preference", spoken_key(about), {"about": about.strip(), "preference": preference.strip(),
                                                                "said": said, **({"thing": thing} if thing else {})}))

    def places(self) -> tuple[Entry, ...]:
        return self.store.entries(self.household, "place")

    def preferences(self) -> tuple[Entry, ...]:
        return self.store.entries(self.household, "preference")

    def _put(self, entry: Entry) -> Entry:
        now = self.store.change(self.household, entry.kind,
                                lambda entries: [e for e in entries if e.key != entry.key] + [entry])
        return next(e for e in now if e.key == entry.key)

    # --- forgetting ----------------------------------------------------------------------------------

    def forget(self, what: str = "") -> tuple[Entry, ...]:
        """Forget what is told about `what` as a person says it ("red cup", "the fruit bowl"), all when empty;
        what was forgotten. A name the household gave a place or a preference's subject is forgotten as
        said; otherwise `what` is grounded in the room and the habits that would send those things
        somewhere go (the cups' habit for "red cup"), with the places naming them; a phrase naming nothing
        here is matched by its words as the habits reader does ("mugs")."""
        what = _PREFERRING.sub(" ", what)
        key = spoken_key(what)
        if not what.strip():
            return self._drop(lambda entry: True)
        if not key:  # "!!!", "the": no thing named, nothing forgotten
            return ()
        named = [entry for entry in (*self.places(), *self.preferences()) if entry.key == key]
        if named:
            return self._drop(lambda entry: entry in named)
        things = _grounded(what, self.scene)
        nouns = {self.scene.object(name).noun for name in things if is_graspable(name, self.scene)}
        if nouns:
            def about(entry: Entry) -> bool:
                if entry.kind == "habit":
                    return bool(nouns & set(entry.value.get("nouns", ())))
                if entry.kind == "place":
                    return entry.value.get("thing") in things
                return bool(nouns & {singular(word) for word in key.split()})
            return self._drop(about)
        habits = tuple(map(habit_of, self.store.entries(self.household, "habit")))
        kept = set(forget(habits, what))
        words = {singular(word) for word in key.split()}
        return self._drop(lambda entry: (habit_of(entry) not in kept) if entry.kind == "habit" else
                          bool(words & {singular(word) for word in entry.key.split()}))

    def _drop(self, chosen) -> tuple[Entry, ...]:
        dropped: list[Entry] = []
        for kind in KINDS:
            gone: list[Entry] = []

            def revise(now: tuple[Entry, ...], gone: list[Entry] = gone) -> list[Entry]:
                gone[:] = [entry for entry in now if chosen(entry)]  # afresh if the write is tried again
                return [entry for entry in now if entry not in gone]
            self.store.change(self.household, kind, revise)
            dropped += gone
        return tuple(dropped)

    # --- the whole memory ----------------------------------------------------------------------------

    def listing(self) -> dict:
        """Everything the household told, as `cogplan memory list --json` gives it."""
        return {"memory": str(self.path), "household": {"key": self.household.key, "scene": self.household.scene},
                "habits": [habit_of(entry).to_json() for entry in self.store.entries(self.household, "habit")],
                "places": [{**entry.value, "text": entry_text(entry)} for entry in self.places()],
                "preferences": [{**entry.value, "text": entry_text(entry)} for entry in self.preferences()]}

    def export(self, path: str | Path) -> Path:
        """Write the household's memory to a file `import_from` reads back."""
        return write_memory_file(MemoryFile(self.household, self.store.entries(self.household)), path)

    def import_from(self, path: str | Path) -> Imported:
        """Add what an exported file holds: its habits as if told now (each replacing older ones about the
        same things), its places and preferences by name. Everything is checked against the room first:
        a file naming what the room lacks is refused whole."""
        memory = read_memory_file(path)
        habits = [self._checked_habit(entry, path) for entry in memory.of("habit")]
        for entry in memory.of("place"):
            if entry.value.get("thing") not in self.scene.objects or not isinstance(entry.value.get("name"), str):
                raise UsageError(f"{path}: the place {entry.key!r} names no thing of scene {self.scene.name}")
        counts = {"habit": len(habits), "place": 0, "preference": 0}
        if habits:
            self.tell(habits)
        for kind in ("place", "preference"):
            entries = memory.of(kind)
            counts[kind] = len(entries)
            if entries:
                keys = {entry.key for entry in entries}
                self.store.change(self.household, kind,
                                  lambda now: [e for e in now if e.key not in keys] + list(entries))
        return Imported(counts, memory.household.key)

    def _checked_habit(self, entry: Entry, path) -> Habit:
        try:
            habit = habit_of(entry)
        except (KeyError, TypeError, ValueError):
            raise UsageError(f"{path}: the habit {entry.key!r} lacks what, nouns, where or relation") from None
        if not self._fits(habit):
            raise UsageError(f"{path}: the habit {habit.text!r} names what scene {self.scene.name} does not have "
                             f"(exported from another home?)")
        return habit

    def _fits(self, habit: Habit) -> bool:
        nouns = {obj.noun for obj in self.scene.objects.values()}
        return habit.where in self.scene.objects and bool(set(habit.nouns) & nouns)


class ToldInSession:
    """What a household told a session that keeps no memory (`--no-memory`): for the session's length only."""

    def __init__(self, scene: Scene) -> None:
        self.scene = scene
        self._habits: tuple[Habit, ...] = ()
        self._told: tuple[NamedPlace | Preferred, ...] = ()

    def habits(self) -> tuple[Habit, ...]:
        return self._habits

    def known(self) -> dict:
        return {"habits": self._habits, **as_known(self._told)}

    def tell(self, stated: Sequence[Habit], told: Sequence[NamedPlace | Preferred] = ()) -> tuple[Habit, ...]:
        """As `HouseholdMemory.tell`: each habit, name or preference replaces an older one about the same."""
        self._habits = in_force(self._habits, stated)
        self._told = tuple(old for old in self._told if all(told_key(old) != told_key(new) for new in told)) + tuple(told)
        return self._habits

    def forget(self, what: str = "") -> tuple:
        """The habits about `what` (all when empty), and the names and preferences about it; what was forgotten."""
        kept = forget(self._habits, _PREFERRING.sub(" ", what))
        key, things = spoken_key(_PREFERRING.sub(" ", what)), set(_grounded(what, self.scene))
        gone = tuple(item for item in self._told if not what.strip() or told_key(item).split(":")[1] == key
                     or item.thing in things or (isinstance(item, Preferred) and item.about in key.split()))
        dropped, self._habits = tuple(h for h in self._habits if h not in kept), kept
        self._told = tuple(item for item in self._told if item not in gone)
        return dropped + gone


def known_to(path: str | None, scene: Scene) -> dict:
    """What the household of `scene` told, in the memory at `path` (nothing without one), as `understand` takes it."""
    return HouseholdMemory(path, scene).known() if path else {}


def _grounded(what: str, scene: Scene) -> tuple[str, ...]:
    from cogplan.language.readers.phrases import ground_phrase

    try:
        return ground_phrase(what, scene, scene.initial_state).names if what.strip() else ()
    except CogplanError:  # not a phrase the room can ground: matched by its words instead
        return ()


def as_known(told: Sequence[NamedPlace | Preferred]) -> dict:
    """Names and preferences as `understand` takes them: `places` and `preferred`."""
    return {"places": tuple(t for t in told if isinstance(t, NamedPlace)),
            "preferred": tuple(t for t in told if isinstance(t, Preferred))}


def told_key(item: NamedPlace | Preferred) -> str:
    """What a name or preference replaces an older one by: "place:fruit bowl", "preference:cup"."""
    return f"place:{item.words}" if isinstance(item, NamedPlace) else f"preference:{spoken_key(item.about)}"


def habit_entry(habit: Habit) -> Entry:
    """A habit as the store keeps it, keyed by the things it covers and its condition (one habit each: `in_force`)."""
    key = " ".join(filter(None, (habit.condition, "/".join(habit.nouns))))
    value = {name: item for name, item in habit.to_json().items() if name != "text"}
    return Entry("habit", key, {**value, "things": list(habit.things)})


def habit_of(entry: Entry) -> Habit:
    """A stored habit as the language layer's value."""
    value = entry.value
    nouns = value["nouns"]
    if not isinstance(nouns, list) or not nouns or not all(isinstance(noun, str) for noun in nouns):
        raise ValueError("nouns")
    fields = [value[name] for name in ("what", "where", "relation")]
    if not all(isinstance(field, str) and field for field in fields):
        raise ValueError("what, where, relation")
    return Habit(fields[0], tuple(nouns), fields[1], fields[2], str(value.get("condition", "")),
                 str(value.get("said", "")), tuple(value.get("things", ())))


def entry_text(entry: Entry) -> str:
    """What an entry says, in words: "cups go in drawer", "bowl is called 'the fruit bowl'", "coffee: black"."""
    if entry.kind == "habit":
        return habit_of(entry).text
    if entry.kind == "place":
        return f"{entry.value['thing']} is called {entry.value['name']!r}"
    return f"{entry.value['about']}: {entry.value['preference']}"


def spoken_key(said: str) -> str:
    """How a name is compared: lower case, its words alone, without "the", "our" …: "The Fruit Bowl": "fruit bowl"."""
    return _LEADING.sub("", " ".join(re.findall(r"[a-z0-9']+", said.lower())))
