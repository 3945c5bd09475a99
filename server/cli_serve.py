"""``lalight serve`` / ``python -m server``: the MCP server over stdio or Streamable HTTP."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from advisors import ADVISORS
from sumo_runtime.interlock import InterlockConfig

from .live_run import LoadOptions, UserError, validate_options


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--network",
        default="four_way",
        help="three_way, four_way, shanghai, a .sumocfg, or a .net.xml with --routes",
    )
    p.add_argument("--routes", default="", help="route files (comma separated) for a .net.xml")
    p.add_argument("--scenario", default="normal", help="normal, emv, rbi, so, or e.g. emv+so")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--horizon", type=float, default=3600.0)
    p.add_argument("--interval", type=float, default=5.0, help="decision interval (s)")
    p.add_argument("--min-green", type=float, default=5.0)
    p.add_argument("--yellow", type=float, default=3.0)
    p.add_argument("--all-red", type=float, default=0.0)
    p.add_argument("--max-green", type=float, default=None)
    p.add_argument(
        "--autopilot",
        default="max_pressure",
        choices=sorted(ADVISORS),
        help="advisor driving the junctions no client sets a phase on",
    )
    p.add_argument(
        "--advisor",
        default="unitsa",
        choices=sorted(ADVISORS),
        help="default advisor of get_auxiliary_decision",
    )
    p.add_argument("--transport", default="stdio", choices=["stdio", "http"])
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8765)
    p.add_argument(
        "--token-file",
        default=None,
        help="file holding the bearer token for HTTP (else $LALIGHT_TOKEN)",
    )
    p.add_argument(
        "--allowed-hosts",
        default="",
        help="host names or addresses remote HTTP clients use to reach the server (comma "
        "separated); other Host headers are refused (DNS-rebinding protection)",
    )
    p.add_argument("--out", default=None, help="folder for SUMO outputs (default: a temp dir)")


def options_from(args: argparse.Namespace) -> LoadOptions:
    try:
        interlock = InterlockConfig(
            yellow=args.yellow,
            all_red=args.all_red,
            min_green=args.min_green,
            max_green=args.max_green,
        )
    except ValueError as exc:
        raise UserError(str(exc)) from None
    return LoadOptions(
        network=args.network,
        scenario=args.scenario,
        seed=args.seed,
        horizon=args.horizon,
        routes=tuple(r for r in args.routes.split(",") if r),
        interval=args.interval,
        interlock=interlock,
        autopilot=args.autopilot,
        default_advisor=args.advisor,
        out_dir=Path(args.out) if args.out else None,
    )


def serve(args: argparse.Namespace) -> int:
    # stdout belongs to the protocol: all logging goes to stderr
    logging.basicConfig(stream=sys.stderr, level=logging.INFO, format="%(name)s: %(message)s")
    from .app import build_server  # the MCP SDK loads only when a server is wanted
    from .http_transport import load_token, serve_http

    options = options_from(args)
    validate_options(options)
    server = build_server(options)
    if args.transport == "stdio":
        server.run("stdio")
    else:
        extra = tuple(h for h in args.allowed_hosts.split(",") if h)
        serve_http(server, args.host, args.port, load_token(args.token_file), extra)
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m server", description=__doc__)
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        return serve(args)
    except (UserError, ValueError) as exc:
        print(f"lalight serve: error: {exc}", file=sys.stderr)
        return 2
