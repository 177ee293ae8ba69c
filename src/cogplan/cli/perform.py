"""`cogplan perform`: a ROS 2 performer that carries out a `cogplan ros2 --performers remote` node's actions in its own world."""

from __future__ import annotations

import argparse
import json
import sys

from cogplan.cli import options
from cogplan.cli.ros2 import discovery


def add_parser(commands) -> None:
    p = commands.add_parser("perform", help="a ROS 2 performer: carries out the actions of `cogplan ros2 --performers "
                            "remote` in a world of its own, with a heartbeat (needs pip install 'cogplan[ros2]')")
    p.add_argument("--scene", default=options.DEFAULT_SCENE, help=f"scene name or .toml file (default: {options.DEFAULT_SCENE})")
    options.backend_choice(p, "where to act (default: the scene's or the domain's, pybullet for the household)")
    p.add_argument("--name", default="robot", help="the performer's name, as the node's --performer (default: robot)")
    p.add_argument("--namespace", default="", metavar="NS", help="the node's namespace, as its --namespace (default: none)")
    p.add_argument("--action-time", type=options.number(float, 0.0, "a number of seconds, 0 or more"), default=0.0,
                   metavar="SECONDS", help="each action takes at least this long: a stand-in for a slow robot "
                   "(default: 0)")
    p.add_argument("--fail", action="append", default=[], metavar="ACTION[=N]",
                   help="symbolic backend: make ACTION fail N times (default 1); repeatable")
    options.injecting(p, "this seeded world")
    p.add_argument("--seed", type=int, default=0, help="pybullet: random seed (default: 0)")
    p.add_argument("--gui", action="store_true", help="pybullet: open the simulator window")
    discovery(p)
    p.add_argument("--json", action="store_true", help="print one JSON line once the performer is up")


def run(args: argparse.Namespace, out) -> int:
    from cogplan.ros2.perform import run_performer
    from cogplan.ros2.protocol import check_name, check_namespace
    from cogplan.world import load_scene

    name, namespace = check_name(args.name), check_namespace(args.namespace)
    config = options.config_from(args)
    scene = load_scene(config.scene)
    backend = config.backend_for(scene)
    backend_options = config.backend_options(backend)
    if backend == "pybullet":
        from cogplan.world.layout import laid_out

        laid_out(scene)  # a room the physics cannot lay out is a usage error now

    def announce(ready: dict) -> None:
        print(f"cogplan perform: performer {name!r} (boot {ready['boot']}) up on ROS_DOMAIN_ID={ready['domain']}, "
              f"acting on the {backend} backend in {scene.name}; requests on {ready['request']}; "
              "SIGTERM or Ctrl-C stops", file=sys.stderr, flush=True)
        if args.json:
            print(json.dumps(ready), file=out, flush=True)

    status = run_performer(scene, backend, backend_options, name, namespace, args.action_time, args.discovery, announce)
    print(f"cogplan perform: performer {name!r} stopped", file=sys.stderr, flush=True)
    return status
