"""``lalight calibrate``: which advisor ``auto`` runs on a network (``advisors.calibration``)."""

from __future__ import annotations

import argparse
import shlex
import sys
from collections.abc import Sequence
from pathlib import Path
from statistics import mean

from advisors.calibration import CANDIDATES, SEEDS, Calibration, choose, metric_of, user_folder
from sumo_runtime.errors import InputError
from sumo_runtime.run_setup import output_folder
from sumo_runtime.run_spec import add_run_arguments, from_args
from sumo_runtime.sources import file_sha256, network_name, resolve_network


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "calibrate",
        help="run each candidate advisor on a network (normal, unreported seeds) and record "
        "the best, which --advisor auto then uses",
    )
    add_run_arguments(p, single_run=False)
    p.add_argument("--network", dest="net", required=True, help="a bundled name or a .sumocfg file")
    p.add_argument(
        "--seeds",
        default=",".join(map(str, SEEDS)),
        help="comma separated; keep them apart from the seeds you report",
    )
    p.add_argument("--jobs", type=int, default=2, help="runs in parallel, one process each")
    p.add_argument("--out", default=None, help="sweep folder (default runs/calibration/NAME)")
    p.add_argument(
        "--record-dir",
        default=None,
        help="where the record goes (default: $LALIGHT_CALIBRATION_DIR or "
        "~/.cache/lalight/calibration)",
    )
    return p


def cmd_calibrate(args: argparse.Namespace, argv: Sequence[str] | None = None) -> int:
    from benchmarks.harness import failed_rows, run_sweep

    from .bench_command import split_list
    from .run_command import run_controller

    try:
        seeds = [int(s) for s in split_list(args.seeds)]
    except ValueError:
        raise InputError(f"--seeds must be comma separated integers, got {args.seeds!r}") from None
    if not seeds:
        raise InputError("no seed given; e.g. --seeds 1001,1002")
    if args.jobs < 1:
        raise InputError(f"jobs must be at least 1, got {args.jobs}")
    base = from_args(args, network=args.net, routes=(), scenario="normal", seed=seeds[0])
    network = resolve_network(args.net).model(base.phases, base.timing)
    out = output_folder(args.out or f"runs/calibration/{network_name(args.net)}")
    command = list(argv if argv is not None else sys.argv)
    rows = run_sweep(
        [args.net], ["normal"], list(CANDIDATES), seeds, base, args.jobs, out,
        run_controller, progress=False, command=command,
    )  # fmt: skip
    for r in failed_rows(rows):
        print(f"  FAILED {r['controller']}/seed{r['seed']}: {r['error']}", file=sys.stderr)
    scores: dict[str, dict[str, float]] = {"att": {}, "delay": {}}
    for name in CANDIDATES:  # a candidate counts only with every seed finished
        runs = [r for r in rows if r["controller"] == name and r["status"] != "failed"]
        if len(runs) == len(seeds):
            for metric, values in scores.items():
                values[name] = round(mean(float(r[metric]) for r in runs), 3)
    metric = metric_of(network.regime)
    record = Calibration(
        network=network.name,
        net_sha256=file_sha256(network.path),
        chosen=choose(scores[metric]),
        att=scores["att"],
        seeds=tuple(seeds),
        horizon=int(base.horizon),
        command=shlex.join(["lalight", *command[1:]]),
        regime=network.regime,
        delay=scores["delay"] if metric == "delay" else {},
    )
    path = record.write(Path(args.record_dir) if args.record_dir else user_folder())
    listing = ", ".join(f"{name} {value:.1f} s" for name, value in scores[metric].items())
    under = f" under {network.regime}" if network.regime else ""
    print(f"{network.name}{under}: auto runs {record.chosen} (mean {metric} {listing})")
    print(f"  wrote {path}")
    return 1 if failed_rows(rows) else 0
