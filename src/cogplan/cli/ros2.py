"""`cogplan ros2`: the `cogplan` ROS 2 node, holding one session, its commands and progress over DDS (docs/ros2.md)."""

from __future__ import annotations

import argparse
import json
import sys

from cogplan.cli import options
from cogplan.cli.output import progress
from cogplan.errors import UsageError

QUEUE_DEFAULT = 10
PERFORMER_WAIT_DEFAULT = 60.0
HEARTBEAT_LIMIT_DEFAULT = 1.0


def add_parser(commands) -> None:
    p = commands.add_parser("ros2", help="a ROS 2 node taking commands on /cogplan/command and reporting on /cogplan/* "
                            "(needs pip install 'cogplan[ros2]'; see docs/ros2.md)")
    p.add_argument("--scene", default=options.DEFAULT_SCENE, help=f"scene name or .toml file (default: {options.DEFAULT_SCENE})")
    options.backend_choice(p, "where to act (default: the scene's or the domain's); with --performers remote, the "
                           "performer's own --backend says")
    options.planning(p)
    options.reading(p)
    options.choosing(p, default="ask")
    options.remembering(p)
    p.add_argument("--namespace", default="", metavar="NS",
                   help="the node's ROS 2 namespace: /NS/cogplan/command etc. (default: none, /cogplan/command)")
    p.add_argument("--queue", type=options.NOT_NEGATIVE, default=QUEUE_DEFAULT, metavar="N",
                   help=f"commands that wait while one runs; more are answered busy; 0: each is busy while one runs "
                        f"(default: {QUEUE_DEFAULT})")
    p.add_argument("--performers", choices=("local", "remote"), default="local",
                   help="local: the backend's own skills; remote: each ground action sent to a performer over ROS 2, "
                        "which perceives the world too (default: local)")
    p.add_argument("--performer", default="robot", metavar="NAME",
                   help="with --performers remote: the performer's name, as `cogplan perform --name` (default: robot)")
    p.add_argument("--heartbeat-limit", type=options.SECONDS, default=HEARTBEAT_LIMIT_DEFAULT, metavar="SECONDS",
                   help="a performer silent this long is lost and its action fails "
                        f"(default: {HEARTBEAT_LIMIT_DEFAULT:g})")
    p.add_argument("--performer-wait", type=options.SECONDS, default=PERFORMER_WAIT_DEFAULT, metavar="SECONDS",
                   help="how long a command waits for its performer to come up before it is answered "
                        f"backend_unavailable (default: {PERFORMER_WAIT_DEFAULT:g})")
    discovery(p)
    p.add_argument("--build-interfaces", action="store_true",
                   help="build the typed RunCommand action (the cogplan_interfaces package) into this Python "
                        "environment and exit; needs cmake and a C++ compiler")
    p.add_argument("--json", action="store_true", help="print one JSON line once the node is up (and for "
                   "--build-interfaces, what was built)")


def discovery(p: argparse.ArgumentParser) -> None:
    p.add_argument("--discovery", choices=("localhost", "subnet"), default="localhost",
                   help="where DDS looks for peers: this host only, or the subnet too; sets "
                        "ROS_AUTOMATIC_DISCOVERY_RANGE, whatever it was (default: localhost)")


def run(args: argparse.Namespace, out) -> int:
    if args.build_interfaces:
        return _build(args, out)
    from cogplan.ros2.node import NodeOptions, serve_node
    from cogplan.ros2.protocol import check_name, check_namespace

    if args.performers == "remote" and args.backend:
        raise UsageError("with --performers remote the performer acts in its own world: give --backend to "
                         "`cogplan perform`, not here")
    node_options = NodeOptions(namespace=check_namespace(args.namespace), queue_limit=args.queue,
                               performers=args.performers, performer=check_name(args.performer),
                               heartbeat_limit=args.heartbeat_limit, performer_wait=args.performer_wait,
                               discovery=args.discovery)
    config = options.config_from(args, durable_trace=False)
    progress(args, "loading the scene, the language model and the planner...")

    def announce(ready: dict) -> None:
        action = "served at /cogplan/run_command" if ready["action"] else \
            "not built (cogplan ros2 --build-interfaces); the String topics only"
        where = f"performer {ready['performer']!r}" if ready["performer"] else f"the {ready['backend']} backend"
        print(f"cogplan ros2: node {ready['node']} up on ROS_DOMAIN_ID={ready['domain']} "
              f"(discovery {ready['discovery'].lower()}), acting with {where}; typed action {action}; "
              "SIGTERM or Ctrl-C stops", file=sys.stderr, flush=True)
        if args.json:
            print(json.dumps(ready), file=out, flush=True)

    status = serve_node(config, node_options, announce)
    print("cogplan ros2: stopped", file=sys.stderr, flush=True)
    return status


def _build(args: argparse.Namespace, out) -> int:
    from cogplan.ros2.build import build_interfaces

    built = build_interfaces(say=lambda message: print(f"cogplan ros2: {message}", file=sys.stderr, flush=True))
    if args.json:
        print(json.dumps(built), file=out)
    return 0
