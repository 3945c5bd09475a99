"""The ``lalight`` command."""

from __future__ import annotations

import argparse
import json
import os
import shlex
import sys
import tempfile
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path

from client_examples.errors import ClientInputError
from client_examples.llm_backends import LLM_HELP
from client_examples.modes import MODES
from server.cli_serve import add_arguments as add_serve_arguments
from server.cli_serve import add_gui_argument, innermost, serve, telling_members
from server.host_config import HOSTS, absolute_paths, host_config
from server.settings import AUTOPILOT
from sumo_runtime.errors import InputError
from sumo_runtime.run_setup import output_folder
from sumo_runtime.run_spec import add_run_arguments, from_args

from .bench_command import add_parser as add_bench_parser
from .bench_command import cmd_bench
from .calibrate_command import add_parser as add_calibrate_parser
from .calibrate_command import cmd_calibrate
from .controllers import check_controller, controller_names


class OneLineParser(argparse.ArgumentParser):
    """Usage mistakes end in one error line naming what was wrong, not a usage dump."""

    def error(self, message: str):  # type: ignore[override]
        command = self.prog.removeprefix("lalight").strip()
        where = f" ({command})" if command else ""
        self.exit(2, f"lalight: error: {message}{where}\n")


def picture_count(text: str) -> int:
    """``--pictures``: a whole number, 0 or more."""
    try:
        count = int(text)
    except ValueError:
        count = -1
    if count < 0:
        raise argparse.ArgumentTypeError(f"must be a whole number, 0 or more, got {text!r}")
    return count


def show_defaults(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Every option's default in its --help line, where the help does not say it already
    (argparse's own formatter skips options without a help text)."""
    for action in parser._actions:  # argparse keeps no public list
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                show_defaults(sub)
            continue
        default = action.default
        if default in (None, False, "", argparse.SUPPRESS) or not action.option_strings:
            continue
        if "default" not in (action.help or ""):
            action.help = (
                f"{action.help} (default: %(default)s)" if action.help else ("default: %(default)s")
            )
    return parser


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineParser(prog="lalight", description="LA-Light over SUMO")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=OneLineParser)
    run = sub.add_parser("run", help="run one controller on one scenario")
    add_run_arguments(run)
    run.add_argument("--controller", default="static", help=", ".join(controller_names()))
    run.add_argument("--out", default="runs/latest", help="output folder")
    add_gui_argument(run)
    run.add_argument(
        "--view",
        action="store_true",
        help="serve the live web view of the run on a free loopback port and print its URL",
    )
    run.add_argument(
        "--pace",
        type=float,
        default=None,
        help="at most this many simulated seconds per wall second, to watch the run "
        "(default: as fast as it goes)",
    )
    add_bench_parser(sub)
    add_calibrate_parser(sub)
    agent = sub.add_parser("agent", help="run the bundled LA-Light agent over MCP")
    add_run_arguments(agent, network_required=False, network_help=" (not needed with --url)")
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
        type=float,
        default=20.0,
        help="seconds per decision before the fallback",
    )
    agent.add_argument("--concurrency", type=int, default=4, help="junctions decided at once")
    pacing = agent.add_mutually_exclusive_group()
    pacing.add_argument(
        "--realtime",
        action="store_true",
        help="--mode network: run the simulation at wall-clock speed, not waiting for the LLM; "
        "its deadline is the decision interval, a late answer leaves the lights to the autopilot",
    )
    pacing.add_argument(
        "--pace",
        type=float,
        default=None,
        help="--mode network: as --realtime at this many simulated seconds per wall second",
    )
    agent.add_argument(
        "--no-snapshot", action="store_true", help="hide get_junction_snapshot from the LLM"
    )
    agent.add_argument(
        "--autopilot", default=AUTOPILOT, help="advisor for junctions the agent leaves alone"
    )
    agent.add_argument(
        "--images",
        action="store_true",
        help="show the LLM a picture of the junction with each task (multimodal models; "
        "the rule reasoner ignores it)",
    )
    agent.add_argument(
        "--pictures",
        type=picture_count,
        default=0,
        help="keep render_junction's picture of the N most interesting decisions in "
        "OUT/pictures (lalight report --pictures lists them)",
    )
    agent.add_argument(
        "--view",
        action="store_true",
        help="serve the run over HTTP on a free loopback port and print its live-view URL",
    )
    add_gui_argument(agent)
    agent.add_argument("--out", default="runs/agent", help="output folder")
    report = sub.add_parser("report", help="summarise a decision trace and plot it")
    report.add_argument("trace", help="trace.jsonl written by lalight agent")
    report.add_argument("--out", default=None, help="folder for the PNG plots")
    report.add_argument(
        "--pictures",
        type=picture_count,
        default=0,
        help="list (and copy to --out) the N most interesting decisions' pictures, taken by "
        "lalight agent --pictures",
    )
    train = sub.add_parser("train", help="train an RL advisor and ship its weights")
    train.add_argument("--advisor", default="unitsa")
    train.add_argument("--steps", type=int, default=150_000)
    train.add_argument("--jobs", type=int, default=2, help="environments, one SUMO process each")
    add_run_arguments(
        train,
        network_default="four_way",
        network_help="; unitsa takes several, comma separated, one drawn per training hour, "
        "such as its training shapes four_way,cross_2lane,t_2lane,cross_3x2,grid2x2",
    )
    train.add_argument(
        "--out",
        default=None,
        help="weights folder (default: the user's, $LALIGHT_WEIGHTS or "
        "~/.local/share/lalight/weights, where runs look before the package's; a baseline's "
        "in a folder named after its network)",
    )
    train.add_argument("--tensorboard", default=None, help="TensorBoard log folder")
    train.add_argument(
        "--imitate",
        default=None,
        help="warm start by DAgger imitation of this teacher first: cyclic_pressure (the "
        "default for unitsa), an advisor name, or none",
    )
    train.add_argument(
        "--seeds",
        default=None,
        help="comma separated: train one candidate per seed and ship the best on the "
        "validation hours (every candidate is kept under OUT/candidates/)",
    )
    train.add_argument(
        "--executor",
        default="local",
        choices=("local", "ray"),
        help="where candidates train: here one after the other, or as Ray tasks",
    )
    train.add_argument(
        "--ray-address", default=None, help="with --executor ray: auto or ray://HOST:PORT"
    )
    train.add_argument(
        "--eval-every",
        type=int,
        default=10_000,
        help="steps between validation hours; the best policy seen is the one saved",
    )
    train.add_argument(
        "--resume",
        action="store_true",
        help="continue the interrupted training of the same command from its last "
        "validation (the resume point kept beside the weights in --out)",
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
    return show_defaults(parser)


def _cmd_agent(args: argparse.Namespace) -> int:
    from .agent_command import AgentOptions, default_llm, run_agent

    if args.network is None and args.url is None:
        raise InputError("--network is needed (or --url, to drive a server's own run)")
    # with --url the server runs its own scenario; the spec only carries the timings here
    spec = from_args(args, network=args.network or "four_way")
    options = AgentOptions(
        mode=args.mode,
        llm=args.llm or default_llm(),
        url=args.url,
        deadline=args.deadline,
        concurrency=args.concurrency,
        use_snapshot=not args.no_snapshot,
        base_url=args.base_url,
        autopilot=args.autopilot,
        transport="http" if args.view else "stdio",
        images=args.images,
        pictures=args.pictures,
        gui=args.gui,
        pace=1.0 if args.realtime else args.pace,
    )
    started_at = 0.0
    if options.url:  # before --out is touched: is it the run asked for, and how far along
        from sumo_runtime.sources import network_name

        from .agent_command import check_served_run, served_run

        served, started_at = served_run(options)
        given = {
            "network": None if args.network is None else network_name(args.network),
            "scenario": None if args.scenario == "normal" else args.scenario,
            "seed": None if args.seed == 1 else args.seed,
            "horizon": None if args.horizon == 3600 else f"{args.horizon:g}",
        }
        served["horizon"] = f"{float(served['horizon']):g}"
        check_served_run({k: v for k, v in given.items() if v is not None}, served, options.url)
    out = output_folder(args.out)
    summary = run_agent(spec, options, out, started_at)
    print(summary.text())
    print(f"  wrote {out}/summary.json, trace.jsonl ({summary.wall_seconds:.2f} s wall)")
    agent = summary.agent
    if agent is not None and options.llm != "rule" and agent.decisions:
        made = agent.decisions - agent.fallbacks
        if made / agent.decisions < LLM_SHARE_BAR:  # the run is mostly not the LLM's
            print(
                f"lalight: warning: {agent.llm} made {made} of {agent.decisions} decisions; "
                f"the rest fell back (why: {out}/trace.jsonl), so this is not an LLM's run",
                file=sys.stderr,
            )
            return LOW_LLM_SHARE_EXIT
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    from client_examples.trace_report import report

    out = output_folder(args.out) if args.out is not None else None
    print(report(Path(args.trace), out, args.pictures))
    return 0


def _candidate_seeds(args: argparse.Namespace, seed: int) -> list[int]:
    """The seeds of the candidate trainings (--seeds, else the run's seed)."""
    from .bench_command import split_list

    try:
        seeds = [int(k) for k in split_list(args.seeds or str(seed))]
    except ValueError:
        raise InputError(f"--seeds must be comma separated integers, got {args.seeds!r}") from None
    if args.executor == "ray":
        from benchmarks.ray_executor import ray_module

        ray_module()  # one clear error naming the extra when Ray is not installed
    return seeds


def _cmd_train(args: argparse.Namespace) -> int:
    # UniTSA trains one model over several networks: --network four_way,cross_2lane,...
    first, *networks = [n.strip() for n in args.network.split(",") if n.strip()] or [""]
    spec = from_args(args, network=first)
    candidates = args.seeds is not None or args.executor == "ray"
    seeds = _candidate_seeds(args, spec.seed) if candidates else []
    if args.ray_address is not None and args.executor != "ray":
        raise InputError("--ray-address needs --executor ray")
    if args.resume and candidates:
        raise InputError(
            "--resume continues one training; candidates (--seeds, --executor ray) start afresh"
        )
    out = output_folder(args.out) if args.out is not None else None
    from rl_training.train import train, weights_folder  # torch loads only when training

    out = out or weights_folder(args.advisor, spec)

    if candidates:
        from rl_training.train import own_command

        from .train_command import TrainJob, train_candidates

        job = TrainJob(
            args.advisor,
            args.steps,
            args.jobs,
            spec,
            args.imitate,
            args.eval_every,
            own_command(),
            tuple(networks),
        )
        record = train_candidates(job, seeds, out, args.executor, args.ray_address)
        print(json.dumps(record, indent=1))
        return 0
    record = train(
        args.advisor,
        args.steps,
        args.jobs,
        spec,
        out,
        args.tensorboard,
        args.imitate,
        args.eval_every,
        resume=args.resume,
        networks=networks,
    )
    print(json.dumps(record, indent=1))
    return 0


class _Refusing(argparse.ArgumentParser):
    """A parser whose mistakes are raised, not printed with an exit."""

    def error(self, message: str):
        raise InputError(message)


def _cmd_mcp_config(args: argparse.Namespace) -> int:
    from server.session import check_network
    from sumo_runtime.scenarios import bundled_names

    serve_args = absolute_paths(args.serve_args or ["--network", "four_way"], bundled_names())
    # parsed and checked as serve would, so that the host gets a server that starts
    serve_parser = _Refusing(prog="lalight serve", add_help=False)
    add_serve_arguments(serve_parser)
    try:
        parsed = serve_parser.parse_args(serve_args)
    except ValueError as exc:
        raise InputError(f"the serve arguments: {exc}") from None
    check_network(from_args(parsed), (parsed.autopilot, parsed.advisor))
    print(host_config(args.host, serve_args))
    return 0


def _cmd_run(args: argparse.Namespace) -> int:
    from .run_command import Watching, run_controller

    spec = from_args(args)
    check_controller(args.controller)
    watching = Watching(gui=args.gui, view=args.view, pace=args.pace)
    out = output_folder(args.out)
    summary = run_controller(spec, args.controller, out, watching)
    print(summary.text())
    print(
        f"  wrote {out}/summary.json, tripinfo.xml, events.json ({summary.wall_seconds:.2f} s wall)"
    )
    return 0


COMMANDS: dict[str, Callable[[argparse.Namespace], int]] = {
    "run": _cmd_run,
    "bench": cmd_bench,
    "calibrate": cmd_calibrate,
    "serve": serve,
    "mcp-config": _cmd_mcp_config,
    "agent": _cmd_agent,
    "report": _cmd_report,
    "train": _cmd_train,
}
LLM_SHARE_BAR = 0.5  # below this share of its decisions, an LLM run ends in a warning
LOW_LLM_SHARE_EXIT = 3
INTERRUPTED = {
    "train": "; the same command with --resume continues from the last validation",
    "bench": "; the same command again keeps the runs that finished and runs the rest",
}
# the caller's mistakes (each names what is wrong and what is valid); anything else is a bug
# the caller's mistakes: everything else that escapes (a SUMO crash, a bug, an error inside
# numpy) is an internal error, logged with its traceback
USER_ERRORS = (InputError, ClientInputError)


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


def internal_error(exc: BaseException, argv: Sequence[str]) -> str:
    """Write the command and the traceback of ``exc`` to a new log file (in the temp folder:
    --out may be what failed); the line to print about it."""
    fd, log = tempfile.mkstemp(prefix="lalight-error-", suffix=".log")
    with os.fdopen(fd, "w") as f:
        f.write(f"lalight {shlex.join(argv)}\n")
        f.write("".join(traceback.format_exception(exc)))
    error = innermost(exc)
    return f"internal error: {type(error).__name__}: {_one_line(error)} (traceback in {log})"


def main(argv: list[str] | None = None) -> int:
    """0 on success; 2 for a mistake of the caller, 1 for an internal error (a bug), each
    told in one line on stderr."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return COMMANDS[args.command](args)
    except KeyboardInterrupt:  # Ctrl-C: what the command keeps for a rerun, not a traceback
        print(f"lalight: interrupted{INTERRUPTED.get(args.command, '')}", file=sys.stderr)
        return 130
    except Exception as exc:
        error = innermost(exc)
        # a caller's mistake only when nothing else went wrong beside it (a task group)
        if all(isinstance(e, USER_ERRORS) for e in telling_members(exc)):
            print(f"lalight: error: {_one_line(error)}", file=sys.stderr)
            return 2
        from .agent_command import ServerStopped  # loaded already when it raised one

        if isinstance(error, ServerStopped):
            print(f"lalight: error: {_one_line(error)}", file=sys.stderr)
            return 1
        line = internal_error(exc, sys.argv[1:] if argv is None else argv)
        print(f"lalight: {line}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    raise SystemExit(main())
