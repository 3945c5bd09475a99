"""``lalight serve`` / ``python -m server``: the MCP server over stdio or Streamable HTTP."""

from __future__ import annotations

import argparse
import asyncio
import logging
import sys
from collections.abc import Iterator

from advisors import advisor_names, controller_advisor_names
from sumo_runtime.run_setup import clear_outputs, output_folder
from sumo_runtime.run_spec import RunSpec, add_run_arguments, from_args
from sumo_runtime.sources import resolve_network

from .errors import UserError
from .session import check_network
from .settings import ADVISOR, AUTOPILOT, ServerSettings

SERVE_ERROR = "lalight serve: error: "  # the one line python -m server ends with on a mistake


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_run_arguments(p, network_default="four_way")
    p.add_argument(
        "--autopilot",
        default=AUTOPILOT,
        choices=controller_advisor_names(),
        help="advisor driving the junctions no client sets a phase on (+emergency: it also "
        "serves emergency vehicles; auto: the advisor calibrated best on the network)",
    )
    p.add_argument(
        "--advisor",
        default=ADVISOR,
        choices=advisor_names(),
        help="default advisor of get_auxiliary_decision (auto: the one calibrated best on "
        "the network)",
    )
    p.add_argument("--transport", default="stdio", choices=["stdio", "http"])
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=port_number, default=8765)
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
    add_gui_argument(p)
    p.add_argument(
        "--session-idle-timeout",
        type=float,
        default=300.0,
        help="seconds after which an idle HTTP session is closed",
    )
    p.add_argument(
        "--request-timeout",
        type=float,
        default=30.0,
        help="seconds an HTTP client has to send a request's body",
    )
    p.add_argument(
        "--max-sessions",
        type=int,
        default=100,
        help="HTTP sessions open at once; a client beyond them is refused (503) until one "
        "closes or idles out (default 100)",
    )


def add_gui_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--gui",
        action="store_true",
        help="run SUMO in sumo-gui (over TraCI) instead of libsumo: the same run, interlock "
        "and tools, slower; needs a display (xvfb-run -a gives a virtual one)",
    )


def port_number(text: str) -> int:
    try:
        port = int(text)
    except ValueError:
        port = 0
    if not 1 <= port <= 65535:
        raise argparse.ArgumentTypeError(f"must be a port number from 1 to 65535, got {text!r}")
    return port


def innermost(exc: BaseException) -> BaseException:
    """What went wrong, from inside nested exception groups (task groups of the MCP SDK and
    anyio wrap it, and a server that dies fails several tasks at once): of their members,
    the first that is no cancellation and says something, else the first; ``exc`` itself
    when it is no group."""
    told = telling_members(exc)
    return next((e for e in told if str(e).strip()), told[0])


def telling_members(exc: BaseException) -> list[BaseException]:
    """The exceptions inside nested exception groups, less cancellations (unless nothing
    else is there); ``[exc]`` when it is no group."""
    leaves = list(_leaves(exc))
    return [e for e in leaves if not isinstance(e, asyncio.CancelledError)] or leaves


def _leaves(exc: BaseException) -> Iterator[BaseException]:
    if isinstance(exc, BaseExceptionGroup):
        for member in exc.exceptions:
            yield from _leaves(member)
    else:
        yield exc


def settings_from(args: argparse.Namespace, spec: RunSpec) -> ServerSettings:
    out = None
    if args.out is not None:
        out = output_folder(args.out)
        clear_outputs(out, resolve_network(spec.network, list(spec.routes)).files())
    return ServerSettings(
        autopilot=args.autopilot, default_advisor=args.advisor, out_dir=out, gui=args.gui
    )


def serve(args: argparse.Namespace) -> int:
    # stdout belongs to the protocol: all logging goes to stderr
    logging.basicConfig(stream=sys.stderr, level=logging.INFO, format="%(name)s: %(message)s")
    from .app import build_server  # the MCP SDK loads only when a server is wanted
    from .http_transport import HttpLimits, load_token, serve_http

    spec = from_args(args)
    check_network(spec, (args.autopilot, args.advisor))
    settings = settings_from(args, spec)
    token = load_token(args.token_file) if args.transport == "http" else None
    server = build_server(spec, settings)
    try:
        if args.transport == "stdio":
            server.run("stdio")
        else:
            extra = tuple(h for h in args.allowed_hosts.split(",") if h)
            limits = HttpLimits(args.session_idle_timeout, args.request_timeout, args.max_sessions)
            serve_http(server, args.host, args.port, token, extra, limits)
    except Exception as exc:  # loading the scenario failed: say so as the caller's mistake
        error = innermost(exc)
        if isinstance(error, UserError):
            raise error from None
        raise
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m server", description=__doc__)
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        return serve(args)
    except (UserError, ValueError) as exc:
        print(SERVE_ERROR + " ".join(str(exc).split()), file=sys.stderr)
        return 2
