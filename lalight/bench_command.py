"""``lalight bench``: the controller sweep of ``benchmarks.harness`` from the command line."""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from sumo_runtime.errors import InputError
from sumo_runtime.events import EVENT_KINDS
from sumo_runtime.run_setup import output_folder
from sumo_runtime.run_spec import RunSpec, add_run_arguments, from_args

from .controllers import check_controller, check_weights, controller_names

DEFAULT_NETWORKS = "three_way,four_way,shanghai"
DEFAULT_SCENARIOS = ",".join(["normal", *EVENT_KINDS])
DEFAULT_SEEDS = "1,2,3"


@dataclass(frozen=True)
class BenchConfig:
    networks: list[str]
    scenarios: list[str]
    controllers: list[str]
    seeds: list[int]
    base: RunSpec  # horizon and timings of every run
    jobs: int
    out: Path
    progress: bool
    executor: str
    ray_address: str | None


def _default_controllers() -> str:
    """The conventional controllers plus the rule-based LA-Light agent: all runnable without
    an LLM (vanilla-llm needs one and is only run when asked for)."""
    return ",".join(c for c in controller_names() if c not in ("vanilla-llm", "event-triggered"))


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "bench", help="run every network x scenario x controller x seed; tables and charts"
    )
    p.add_argument(
        "--networks",
        default=DEFAULT_NETWORKS,
        help="comma separated: bundled names or .sumocfg files",
    )
    p.add_argument(
        "--scenarios",
        default=DEFAULT_SCENARIOS,
        help="comma separated, e.g. normal,emv,emv+so",
    )
    p.add_argument(
        "--controllers",
        default=None,
        help="comma separated (default: all but vanilla-llm and event-triggered)",
    )
    p.add_argument("--seeds", default=DEFAULT_SEEDS, help="comma separated integers")
    add_run_arguments(p, single_run=False)
    p.add_argument(
        "--jobs",
        default=str(os.cpu_count() or 1),
        help="runs in parallel, one process each (default: CPU count)",
    )
    p.add_argument(
        "--executor",
        default="local",
        help="local (processes on this machine) or ray (Ray tasks; pip install -e '.[cluster]')",
    )
    p.add_argument(
        "--ray-address",
        default=None,
        help="with --executor ray: auto or ray://HOST:PORT (default: a local Ray with --jobs "
        "CPUs, started for the sweep)",
    )
    p.add_argument("--out", default="runs/bench", help="sweep folder (resumed if it exists)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    return p


def split_list(text: str) -> list[str]:
    """Comma separated, blanks dropped, duplicates dropped keeping the first."""
    return list(dict.fromkeys(p.strip() for p in text.split(",") if p.strip()))


def _number(kind: str, text: str, cast: type) -> float | int:
    try:
        return cast(text)
    except ValueError:
        what = "an integer" if cast is int else "a number"
        raise InputError(f"{kind} must be {what}, got {text!r}") from None


def parse_config(args: argparse.Namespace) -> BenchConfig:
    """Turn the parsed arguments into a validated config; ValueError says what is wrong."""
    from benchmarks.harness import EXECUTORS, check_networks, plan

    networks = split_list(args.networks)
    scenarios = split_list(args.scenarios)
    controllers = split_list(args.controllers or _default_controllers())
    seeds = [int(_number("seed", s, int)) for s in split_list(args.seeds)]
    if not seeds:
        raise InputError("no seed given; e.g. --seeds 1,2,3")
    base = from_args(args)
    jobs = int(_number("jobs", str(args.jobs), int))
    if jobs < 1:
        raise InputError(f"jobs must be at least 1, got {jobs}")
    if args.executor not in EXECUTORS:
        raise InputError(f"unknown executor {args.executor!r}; valid: {', '.join(EXECUTORS)}")
    if args.ray_address is not None and args.executor != "ray":
        raise InputError("--ray-address needs --executor ray")
    if args.executor == "ray":
        from benchmarks.ray_executor import ray_module

        ray_module()  # one clear error naming the extra when Ray is not installed
    check_networks(networks)
    for c in controllers:
        check_controller(c)
    plan(networks, scenarios, controllers, seeds, base)  # a bad scenario or seed fails here
    check_weights(networks, controllers, base.phases)
    return BenchConfig(
        networks,
        scenarios,
        controllers,
        seeds,
        base,
        jobs,
        Path(args.out),
        not args.no_progress,
        args.executor,
        args.ray_address,
    )


def cmd_bench(args: argparse.Namespace, argv: Sequence[str] | None = None) -> int:
    """Run the sweep; 0 when every run succeeded, 1 when any failed."""
    from benchmarks.harness import failed_rows, run_sweep

    from .run_command import run_controller

    cfg = parse_config(args)
    output_folder(args.out)  # not cleared: a sweep folder is resumed
    rows = run_sweep(
        cfg.networks,
        cfg.scenarios,
        cfg.controllers,
        cfg.seeds,
        cfg.base,
        cfg.jobs,
        cfg.out,
        run_controller,
        progress=cfg.progress,
        command=list(argv if argv is not None else sys.argv),
        executor=cfg.executor,
        ray_address=cfg.ray_address,
    )
    ran = sum(r["status"] == "ran" for r in rows)
    resumed = sum(r["status"] == "resumed" for r in rows)
    failed = failed_rows(rows)
    print(f"{len(rows)} runs: {ran} ran, {resumed} resumed, {len(failed)} failed")
    print(f"  wrote {cfg.out}/results.csv, timings.csv, tables.md, sweep.json and the charts")
    for r in failed:
        print(
            f"  FAILED {r['network']}/{r['scenario']}/{r['controller']}/seed{r['seed']}: "
            f"{r['error']}",
            file=sys.stderr,
        )
    return 1 if failed else 0
