"""`cogplan serve`: a server holding the language model, the planner and the backends, its sessions over HTTP
and a live page of each run."""

from __future__ import annotations

import argparse
import json
import sys

from cogplan.cli import options
from cogplan.cli.output import progress


def add_parser(commands) -> None:
    p = commands.add_parser("serve", help="a server holding the language model, planner and backends: sessions over HTTP "
                            "and a live page of each run at /")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to listen on (default: 127.0.0.1, this machine only; any other needs --token)")
    p.add_argument("--port", type=options.NOT_NEGATIVE, default=8765, help="port (default: 8765; 0: any free one)")
    p.add_argument("--scene", default=options.DEFAULT_SCENE,
                   help=f"the sessions' scene unless they name one (default: {options.DEFAULT_SCENE})")
    options.backend_choice(p, "the sessions' backend unless they name one (default: the scene's or the domain's)")
    options.planning(p)
    options.sequencing(p)
    options.reading(p)
    options.remembering(p)
    p.add_argument("--token", default=None,
                   help="clients must send 'Authorization: Bearer TOKEN' (default: $COGPLAN_TOKEN, else the first line "
                   "of the file $COGPLAN_TOKEN_FILE names, which must be mode 0600; needed off loopback)")
    p.add_argument("--allowed-host", action="append", default=[], metavar="NAME",
                   help="a host name clients may reach the server by, besides localhost, 127.0.0.1, [::1] and the "
                   "address listened on; others are refused (421), against DNS rebinding; repeatable; '*': any "
                   "(only with --token)")
    p.add_argument("--allowed-origin", action="append", default=[], metavar="ORIGIN",
                   help="a site (https://HOST[:PORT]) whose web pages may drive the server, besides its own pages; "
                   "repeatable (default: none; programs that send no Origin are not concerned)")
    p.add_argument("--scene-dir", metavar="DIR", default=None,
                   help="requests may also name scene files under DIR by path (default: none, only named scenes "
                   "and scene TOML sent in the request)")
    p.add_argument("--tls-cert", metavar="FILE", default=None, help="serve HTTPS and WSS with this certificate (PEM)")
    p.add_argument("--tls-key", metavar="FILE", default=None, help="the private key of --tls-cert (PEM)")
    p.add_argument("--max-sessions", type=options.AT_LEAST_ONE, default=16, help="sessions open at once (default: 16)")
    p.add_argument("--max-body", type=options.AT_LEAST_ONE, default=64 * 1024, metavar="BYTES",
                   help="largest request body accepted (default: 65536; larger: 413)")
    p.add_argument("--access-log", action="store_true", help="log every request (a token in a URL hidden)")
    p.add_argument("--json", action="store_true", help="print the address as one JSON object once listening")


def run(args: argparse.Namespace, out) -> int:
    from cogplan.client import token_from_environment
    from cogplan.server.run import ServeConfig, Server

    token = args.token or token_from_environment()
    config = ServeConfig(host=args.host, port=args.port, token=token,
                         defaults=options.config_from(args, chooser="ask", durable_trace=False),
                         max_body_bytes=args.max_body, max_sessions=args.max_sessions, access_log=args.access_log,
                         allowed_hosts=tuple(args.allowed_host), allowed_origins=tuple(args.allowed_origin),
                         scene_dir=args.scene_dir, tls_cert=args.tls_cert, tls_key=args.tls_key)
    server = Server(config)
    progress(args, "loading the scene, the language model and the planner...")
    server.warm_up()
    print(f"cogplan serve: the live page at {server.url}/ and the API at {server.url}/docs; Ctrl-C stops",
          file=sys.stderr, flush=True)
    if args.json:
        print(json.dumps({"url": server.url, "docs": server.url + "/docs", "token": bool(token)}), file=out, flush=True)
    server.run()
    print("cogplan serve: stopped", file=sys.stderr)
    return 0
