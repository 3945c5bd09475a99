"""The ``lalight`` command."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from benchmarks.cli_bench import add_parser as add_bench_parser
from benchmarks.cli_bench import cmd_bench
from client_examples.llm_backends import LLM_HELP
from client_examples.modes import MODES
from server.cli_serve import add_arguments as add_serve_arguments
from server.cli_serve import serve
from server.host_config import HOSTS, host_config
from server.live_run import UserError
from sumo_runtime.interlock import InterlockConfig
from sumo_runtime.network_model import NetworkError
from sumo_runtime.scenarios import bundled_names
from sumo_runtime.simulation import SimulationError

from .controllers import controller_names


class CliError(Exception):
    pass


def _positive(kind: str):
    def parse(text: str) -> float:
        try:
            value = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{kind} must be a number, got {text!r}") from None
        if value <= 0:
            raise argparse.ArgumentTypeError(f"{kind} must be positive, got {text}")
        return value

    return parse


def _add_simulation_args(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--network",
        required=True,
        help=f"{', '.join(bundled_names())}, a .sumocfg file, or a .net.xml file with --routes",
    )
    p.add_argument("--routes", default="", help="route files (comma separated) for a .net.xml")
    p.add_argument("--scenario", default="normal", help="normal, emv, rbi, so, or e.g. emv+so")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--horizon", type=_positive("horizon"), default=3600.0, help="seconds")
    p.add_argument(
        "--interval", type=_positive("interval"), default=5.0, help="decision interval in seconds"
    )
    p.add_argument("--yellow", type=_positive("yellow"), default=3.0)
    p.add_argument("--all-red", type=float, default=0.0)
    p.add_argument("--min-green", type=_positive("min green"), default=5.0)
    p.add_argument("--max-green", type=_positive("max green"), default=None)


class OneLineParser(argparse.ArgumentParser):
    """Usage mistakes end in one error line naming what was wrong, not a usage dump."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="lalight", description="LA-Light over SUMO")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    run = sub.add_parser("run", help="run one controller on one scenario")
    _add_simulation_args(run)
    run.add_argument("--controller", default="static", help=", ".join(controller_names()))
    run.add_argument("--out", default="runs/latest", help="output folder")
    add_bench_parser(sub)
    agent = sub.add_parser("agent", help="run the bundled LA-Light agent over MCP")
    _add_simulation_args(agent)
    agent.add_argument(
        "--llm", default=None, help=f"{LLM_HELP} (default: $LALIGHT_LLM, else rule = no LLM)"
    )
    agent.add_argument("--mode", default="la-light", choices=MODES)
    agent.add_argument(
        "--url",
        default=None,
        help="an MCP server already running (Streamable HTTP, bearer token from "
        "$LALIGHT_TOKEN); it keeps its own scenario. Default: start one over stdio",
    )
    agent.add_argument("--base-url", default=None, help="OpenAI-compatible endpoint URL")
    agent.add_argument(
        "--deadline",
        type=_positive("deadline"),
        default=20.0,
        help="seconds per decision before the fallback",
    )
    agent.add_argument("--concurrency", type=int, default=4, help="junctions decided at once")
    agent.add_argument(
        "--no-snapshot", action="store_true", help="hide get_junction_snapshot from the LLM"
    )
    agent.add_argument(
        "--autopilot", default="max_pressure", help="advisor for junctions the agent leaves alone"
    )
    agent.add_argument("--out", default="runs/agent", help="output folder")
    report = sub.add_parser("report", help="summarise a decision trace and plot it")
    report.add_argument("trace", help="trace.jsonl written by lalight agent")
    report.add_argument("--out", default=None, help="folder for the PNG plots")
    train = sub.add_parser("train", help="train an RL advisor and ship its weights")
    train.add_argument("--advisor", default="unitsa")
    train.add_argument("--steps", type=int, default=150_000)
    train.add_argument("--jobs", type=int, default=2, help="environments, one SUMO process each")
    train.add_argument("--seed", type=int, default=1)
    train.add_argument("--network", default="four_way", help="the network trained on")
    train.add_argument("--out", default=None, help="weights folder (default: the package's)")
    train.add_argument("--tensorboard", default=None, help="TensorBoard log folder")
    train.add_argument(
        "--imitate",
        default=None,
        help="warm start by DAgger imitation of this teacher first: cyclic_pressure (the "
        "default for unitsa), an advisor name, or none",
    )
    train.add_argument(
        "--eval-every",
        type=int,
        default=10_000,
        help="steps between validation hours; the best policy seen is the one saved",
    )
    serve = sub.add_parser("serve", help="run the MCP server (stdio or Streamable HTTP)")
    add_serve_arguments(serve)
    config = sub.add_parser("mcp-config", help="print an MCP host configuration for this install")
    config.add_argument("--host", default="claude-desktop", choices=HOSTS)
    config.add_argument(
        "serve_args",
        nargs="*",
        metavar="SERVE_ARG",
        help="arguments for lalight serve, after --, e.g. -- --network shanghai",
    )
    return parser


def _cmd_agent(args: argparse.Namespace) -> int:
    from .agent_command import AgentRequest, default_llm, run_agent_request
    from .run_command import human_summary

    if args.concurrency < 1:
        raise CliError("--concurrency must be at least 1")
    req = AgentRequest(
        network=args.network,
        scenario=args.scenario,
        seed=args.seed,
        horizon=args.horizon,
        mode=args.mode,
        llm=args.llm or default_llm(),
        out=Path(args.out),
        url=args.url,
        routes=tuple(r for r in args.routes.split(",") if r),
        interval=args.interval,
        interlock=_interlock(args),
        deadline=args.deadline,
        concurrency=args.concurrency,
        use_snapshot=not args.no_snapshot,
        base_url=args.base_url,
        autopilot=args.autopilot,
    )
    summary = run_agent_request(req)
    print(human_summary(summary))
    print(f"  wrote {req.out}/summary.json, trace.jsonl ({summary['wall_seconds']:.2f} s wall)")
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from client_examples.trace_report import report

    print(report(Path(args.trace), Path(args.out) if args.out else None))
    return 0


def _cmd_train(args: argparse.Namespace) -> int:
    from rl_training.train import WEIGHTS, train

    record = train(
        args.advisor,
        args.steps,
        args.jobs,
        args.seed,
        args.network,
        Path(args.out) if args.out else WEIGHTS,
        args.tensorboard,
        args.imitate,
        args.eval_every,
    )
    print(json.dumps(record, indent=1))
    return 0


def _cmd_mcp_config(args: argparse.Namespace) -> int:
    print(host_config(args.host, args.serve_args or ["--network", "four_way"]))
    return 0


def _interlock(args: argparse.Namespace) -> InterlockConfig:
    try:
        return InterlockConfig(
            yellow=args.yellow,
            all_red=args.all_red,
            min_green=args.min_green,
            max_green=args.max_green,
        )
    except ValueError as exc:
        raise CliError(str(exc)) from None


def _cmd_run(args: argparse.Namespace) -> int:
    from .run_command import RunRequest, human_summary, run

    if args.controller not in controller_names():
        raise CliError(
            f"unknown controller {args.controller!r}; valid: {', '.join(controller_names())}"
        )
    req = RunRequest(
        network=args.network,
        scenario=args.scenario,
        controller=args.controller,
        seed=args.seed,
        horizon=args.horizon,
        out=Path(args.out),
        routes=tuple(r for r in args.routes.split(",") if r),
        interval=args.interval,
        interlock=_interlock(args),
    )
    summary = run(req)
    print(human_summary(summary))
    print(
        f"  wrote {req.out}/summary.json, tripinfo.xml, events.json "
        f"({summary['wall_seconds']:.2f} s wall)"
    )
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return {
            "run": _cmd_run,
            "bench": cmd_bench,
            "serve": serve,
            "mcp-config": _cmd_mcp_config,
            "agent": _cmd_agent,
            "report": _cmd_report,
            "train": _cmd_train,
        }[args.command](args)
    except (CliError, NetworkError, SimulationError, UserError, ValueError) as exc:
        print(f"lalight: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
