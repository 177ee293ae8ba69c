"""`cogplan scene`: a scene's objects and facts, a picture of it, its layout spelled out, or a made-up home."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cogplan.cli import options
from cogplan.cli.output import progress
from cogplan.errors import UsageError

# The largest home `scene --generate` makes. On the 2-core machine of BENCHMARKS.md, `cogplan plan "put the red
# cup on the table"` takes 6 s in a generated home of 1,000 objects and 2 minutes in one of 10,000, and the
# physics lays out homes of up to about 300: a larger home could be written but no command planned in it.
MAX_GENERATED_OBJECTS = 10_000
GENERATE_PROGRESS_FROM = 2_000  # homes this large take a second or more: say what is being done


def add_parser(commands) -> None:
    p = commands.add_parser("scene", help="show the scene's objects and facts")
    options.scene_and_json(p)
    p.add_argument("--snapshot", type=options.FILE_OUT_MAKING_FOLDERS, metavar="FILE.png",
                   help="render the scene with the physics backend to a PNG")
    p.add_argument("--generate", type=options.number(int, 7, "a whole number of at least 7"), metavar="N",
                   help="write a made-up household scene of N objects (the kitchen's, then more rooms) instead")
    p.add_argument("--layout", action="store_true",
                   help="write the scene laid out, every room, piece of furniture and item with its pose, to adjust by hand")
    p.add_argument("--seed", type=int, default=0,
                   help="with --generate: random seed; with --layout: the layout's seed (default: 0, or the scene's layout_seed)")
    p.add_argument("-o", "--output", type=options.FILE_OUT, metavar="FILE",
                   help="with --generate or --layout: write the scene to FILE, not standard output")


def run(args: argparse.Namespace, out) -> int:
    from cogplan.world import load_scene

    if args.generate is not None:
        return _generate_scene(args, out)
    scene = load_scene(args.scene)
    if args.layout:
        return _write_layout(scene, args, out)
    if args.snapshot:
        from cogplan.backends.pybullet import render_scene_snapshot

        render_scene_snapshot(scene, Path(args.snapshot))
        print(f"wrote {args.snapshot}", file=sys.stderr)
    if args.json:
        print(json.dumps({
            "scene": scene.name,
            "domain": str(scene.domain_path),
            "objects": {obj.name: {"type": obj.type, "noun": obj.noun, "colour": obj.colour, "room": obj.room,
                                   "names": list(obj.names)} for obj in scene.objects.values()},
            "facts": scene.initial_state.sorted_strings(),
        }), file=out)
        return 0
    print(f"Scene {scene.name}: {scene.layout.get('description', '')}", file=out)
    print(f"Domain: {scene.domain_path}", file=out)
    by_type: dict[str, list[str]] = {}
    for obj in scene.objects.values():
        label = obj.name + (f" ({obj.room})" if obj.room else "")
        by_type.setdefault(obj.type, []).append(label)
    for kind, names in by_type.items():
        print(f"  {kind + ':':11} {', '.join(names)}", file=out)
    print("Facts:", file=out)
    for fact in scene.initial_state.sorted_strings():
        print(f"  {fact}", file=out)
    return 0


def _write_scene_text(text: str, output: str | None, out) -> bool:
    """Write a scene file to `output`, or print it when there is none; whether a file was written."""
    if not output:
        print(text, end="", file=out)
        return False
    try:
        Path(output).write_text(text)
    except OSError as exc:
        raise UsageError(f"cannot write {output}: {exc.strerror}") from exc
    return True


def _write_layout(scene, args: argparse.Namespace, out) -> int:
    """The scene with every pose spelled out, to standard output or -o FILE."""
    from cogplan.world.generate import scene_toml
    from cogplan.world.layout import laid_out

    text = scene_toml(laid_out(scene, seed=args.seed if args.seed else None).layout, "cogplan scene --layout")
    if not _write_scene_text(text, args.output, out):
        return 0
    print(json.dumps({"scene": scene.name, "output": args.output, "success": True, "error": None}) if args.json
          else f"wrote {args.output}", file=out)
    return 0


def _generate_scene(args: argparse.Namespace, out) -> int:
    from cogplan.world import load_scene
    from cogplan.world.generate import generate_scene_tables, scene_toml

    if args.generate > MAX_GENERATED_OBJECTS:
        raise UsageError(
            f"--generate makes at most {MAX_GENERATED_OBJECTS:,} objects, not {args.generate:,}: planning a command "
            f"takes about 2 minutes among 10,000 (6 s among 1,000) and the physics lays out homes of about 300")
    say = (lambda message: progress(args, message)) if args.generate >= GENERATE_PROGRESS_FROM else (lambda m: None)
    say(f"making a home of {args.generate:,} objects (seed {args.seed})...")
    text = scene_toml(generate_scene_tables(args.generate, args.seed))
    say(f"writing {args.output}..." if args.output else "printing it...")
    if not _write_scene_text(text, args.output, out):
        return 0
    say(f"reading {args.output} back...")
    scene = load_scene(args.output)  # what was written reads back as a scene
    if args.json:
        print(json.dumps({"scene": args.output, "objects": len(scene.objects), "seed": args.seed,
                          "backend": scene.layout.get("backend"), "success": True, "error": None}), file=out)
    else:
        print(f"wrote {args.output}: {len(scene.objects)} objects, seed {args.seed}; runs on --backend symbolic "
              "(its default) or pybullet (laid out automatically)", file=out)
    return 0
