"""`cogplan memory list|forget X|export FILE|import FILE`: what a household told, shown, forgotten, saved, restored.

The household is the scene's (`--scene`), in the memory `run`, `shell`, `serve` and `ros2` use
(`--memory PATH`, else $COGPLAN_MEMORY, else the state directory's); the work is
`cogplan.session.household.HouseholdMemory`'s.
"""

from __future__ import annotations

import argparse
import json

from cogplan.cli import options
from cogplan.errors import UsageError

ACTIONS = {
    "list": "what the household told: its habits, the names it gives places, its preferences",
    "forget": "forget what was told about a thing as you would say it ('red cup', 'the fruit bowl'), or --all",
    "export": "write the household's memory to a JSON file",
    "import": "add what an exported JSON file holds to the household's memory",
}


def add_parser(commands) -> None:
    p = commands.add_parser("memory", help="the household memory: list, forget, export or import what was told")
    actions = p.add_subparsers(dest="action", metavar="ACTION")
    for name, help_text in ACTIONS.items():
        a = actions.add_parser(name, help=help_text, description=help_text)
        if name == "forget":
            a.add_argument("what", nargs="?", default="", help="the thing, as a person says it ('red cup', 'mugs')")
            a.add_argument("--all", action="store_true", help="forget everything the household told")
        elif name == "export":
            a.add_argument("file", type=options.FILE_OUT, help="the JSON file to write")
        elif name == "import":
            a.add_argument("file", help="a JSON file `cogplan memory export` wrote")
        a.add_argument("--scene", default=options.DEFAULT_SCENE,
                       help=f"whose household: a scene name or .toml file (default: {options.DEFAULT_SCENE})")
        a.add_argument("--memory", metavar="PATH", default=None,
                       help="the memory file (default: $COGPLAN_MEMORY, else memory.sqlite3 in "
                       "$XDG_STATE_HOME/cogplan)")
        options.json_output(a)


def run(args: argparse.Namespace, out) -> int:
    from cogplan.memory.households import memory_path
    from cogplan.session.household import HouseholdMemory, entry_text
    from cogplan.world import load_scene

    if args.action is None:
        raise UsageError(f"say what to do with the memory: {', '.join(ACTIONS)} (see cogplan memory --help)")
    path = memory_path(args.memory, False)
    if path is None:
        raise UsageError("$COGPLAN_MEMORY is off, so there is no household memory; name one with --memory PATH")
    memory = HouseholdMemory(path, load_scene(args.scene))
    if args.action == "list":
        listing = memory.listing()
        _say(out, args.json, listing, _listing_text(listing))
    elif args.action == "forget":
        if not args.what.strip() and not args.all:
            raise UsageError("say what to forget (cogplan memory forget 'red cup'), or forget everything with --all")
        dropped = memory.forget("" if args.all else args.what)
        texts = [entry_text(entry) for entry in dropped]
        said = "\n".join(f"forgotten: {text}" for text in texts) or f"nothing was known about {args.what!r}"
        _say(out, args.json, {"forgotten": [{**entry.to_json(), "text": text} for entry, text in zip(dropped, texts)],
                              **memory.listing()}, said)
    elif args.action == "export":
        written = memory.export(args.file)
        counts = {kind: len(entries) for kind, entries in _kinds(memory.listing()).items()}
        _say(out, args.json, {"exported": str(written), "counts": counts},
             f"wrote {_counted(counts)} of the {memory.household.scene} household to {written}")
    else:
        imported = memory.import_from(args.file)
        _say(out, args.json, {**imported.to_json(), **memory.listing()},
             f"imported {_counted(imported.counts)} into the {memory.household.scene} household")
    return 0


def _say(out, json_mode: bool, payload: dict, text: str) -> None:
    print(json.dumps(payload) if json_mode else text, file=out)


def _kinds(listing: dict) -> dict:
    return {"habit": listing["habits"], "place": listing["places"], "preference": listing["preferences"]}


def _counted(counts: dict) -> str:
    return ", ".join(f"{n} {kind}{'' if n == 1 else 's'}" for kind, n in counts.items())


def _listing_text(listing: dict) -> str:
    lines = [f"household memory of {listing['household']['scene']} ({listing['memory']})"]
    for title, entries in (("habits", listing["habits"]), ("named places", listing["places"]),
                           ("preferences", listing["preferences"])):
        lines.append(f"{title}:" if entries else f"{title}: none")
        lines += [f"  {entry['text']}" + (f"  (said: {entry['said']!r})" if entry.get("said") else "")
                  for entry in entries]
    return "\n".join(lines)
