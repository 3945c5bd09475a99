"""``lalight serve`` / ``python -m server``: the MCP server over stdio or Streamable HTTP."""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from advisors import ADVISORS
from sumo_runtime.run_spec import add_run_arguments, from_args

from .errors import UserError
from .session import check_network
from .settings import ServerSettings


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_run_arguments(p, network_default="four_way")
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


def settings_from(args: argparse.Namespace) -> ServerSettings:
    return ServerSettings(
        autopilot=args.autopilot,
        default_advisor=args.advisor,
        out_dir=Path(args.out) if args.out else None,
    )


def serve(args: argparse.Namespace) -> int:
    # stdout belongs to the protocol: all logging goes to stderr
    logging.basicConfig(stream=sys.stderr, level=logging.INFO, format="%(name)s: %(message)s")
    from .app import build_server  # the MCP SDK loads only when a server is wanted
    from .http_transport import load_token, serve_http

    spec = from_args(args)
    check_network(spec)
    server = build_server(spec, settings_from(args))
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
