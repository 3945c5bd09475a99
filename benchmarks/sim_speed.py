"""Simulation speed benchmark (a script, not a test).

    PYTHONPATH=. python -m benchmarks.sim_speed [--repeats 3] [--horizon 3600] [--out FILE]

Times one simulated hour of four_way and of shanghai under ``static``, and four_way under
``max_pressure``, each ``--repeats`` times in a fresh ``python -m lalight.cli run``
process. The methods are interleaved (and their order rotated every repeat) so that
machine noise hits all of them alike. Two clocks per run:

* run wall: the ``wall_seconds`` the run reports (the simulation loop only, no
  interpreter start-up or network preparation); read from summary.json when it holds
  the key, else from the CLI's "(X s wall)" line, which has 0.01 s resolution;
* process wall: the whole subprocess, start-up included.

Prints the medians and the ratio of medians max_pressure / static on four_way.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass
from pathlib import Path

WALL_LINE = re.compile(r"\(([0-9.]+) s wall\)")


@dataclass(frozen=True)
class Method:
    name: str
    network: str
    controller: str


METHODS: tuple[Method, ...] = (
    Method("four_way/static", "four_way", "static"),
    Method("four_way/max_pressure", "four_way", "max_pressure"),
    Method("shanghai/static", "shanghai", "static"),
)
RATIO = ("four_way/max_pressure", "four_way/static")


@dataclass(frozen=True)
class Sample:
    method: str
    repeat: int
    run_wall_s: float
    process_wall_s: float
    run_wall_source: str  # "summary" or "stdout"


def run_once(method: Method, horizon: float, out: Path, repeat: int) -> Sample:
    cmd = [
        sys.executable,
        "-m",
        "lalight.cli",
        "run",
        "--network",
        method.network,
        "--controller",
        method.controller,
        "--horizon",
        f"{horizon:g}",
        "--out",
        str(out),
    ]
    started = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    process_wall = time.perf_counter() - started
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
    summary = json.loads((out / "summary.json").read_text())
    if "wall_seconds" in summary:
        run_wall, source = float(summary["wall_seconds"]), "summary"
    else:
        match = WALL_LINE.search(proc.stdout)
        if match is None:
            raise RuntimeError(f"no wall time in the output of {' '.join(cmd)}")
        run_wall, source = float(match.group(1)), "stdout"
    return Sample(method.name, repeat, run_wall, round(process_wall, 3), source)


def schedule(repeats: int) -> list[tuple[int, Method]]:
    """Interleaved and rotated: repeat r starts with method r mod 3."""
    order = []
    for r in range(repeats):
        k = r % len(METHODS)
        order += [(r, m) for m in METHODS[k:] + METHODS[:k]]
    return order


def summarise(samples: list[Sample]) -> dict:
    medians: dict[str, dict[str, float]] = {}
    for m in METHODS:
        mine = [s for s in samples if s.method == m.name]
        medians[m.name] = {
            "run_wall_s": statistics.median(s.run_wall_s for s in mine),
            "process_wall_s": statistics.median(s.process_wall_s for s in mine),
        }
    num, den = (medians[n] for n in RATIO)
    ratios = {
        k: (num[k] / den[k] if den[k] > 0 else float("nan"))
        for k in ("run_wall_s", "process_wall_s")
    }
    return {"medians": medians, "ratio_of_medians": {"of": " / ".join(RATIO), **ratios}}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.sim_speed")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--horizon", type=float, default=3600.0)
    parser.add_argument("--out", default=None, help="write the results to this json file")
    args = parser.parse_args(argv)
    if args.repeats < 1:
        parser.error("--repeats must be at least 1")
    samples: list[Sample] = []
    with tempfile.TemporaryDirectory(prefix="sim_speed_") as tmp:
        for i, (repeat, method) in enumerate(schedule(args.repeats)):
            sample = run_once(method, args.horizon, Path(tmp) / f"run{i}", repeat)
            samples.append(sample)
            print(
                f"  {method.name:<22} repeat {repeat + 1}: run {sample.run_wall_s:.2f} s, "
                f"process {sample.process_wall_s:.2f} s",
                file=sys.stderr,
            )
    result = summarise(samples)
    for name, med in result["medians"].items():
        print(
            f"{name:<22} median run wall {med['run_wall_s']:.2f} s, "
            f"process wall {med['process_wall_s']:.2f} s"
        )
    ratio = result["ratio_of_medians"]
    print(
        f"ratio {ratio['of']}: run wall {ratio['run_wall_s']:.2f}, "
        f"process wall {ratio['process_wall_s']:.2f}"
    )
    if args.out:
        record = {
            "repeats": args.repeats,
            "horizon": args.horizon,
            "python": platform.python_version(),
            "machine": platform.machine(),
            "cpu_count": os.cpu_count(),
            **result,
            "samples": [asdict(s) for s in samples],
        }
        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        Path(args.out).write_text(json.dumps(record, indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
