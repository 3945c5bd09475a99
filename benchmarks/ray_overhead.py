"""What Ray costs before machines are added (not a test).

``python -m benchmarks.ray_overhead [--networks shanghai] [--scenarios normal,emv,rbi,so]
[--controllers max_pressure,unitsa] [--seeds 1,2,3] [--jobs 2] [--horizon 3600] [--out FILE]``

One sweep (by default 24 one-hour runs: shanghai, the paper's 18-junction network, in every
scenario, under MaxPressure and UniTSA, seeds 1-3) once with the local executor (``--jobs``
processes) and once as Ray tasks on a local Ray with ``--jobs`` CPUs started for it, in one
run of this script, each as the ``lalight bench`` command a user runs. Reports both wall
times (Ray's includes starting and stopping Ray: about 5 s here, which a short sweep feels
most), their ratio, and whether the two results.csv are byte-identical.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from benchmarks.result_file import report


def timed_sweep(args: argparse.Namespace, executor: str, out: Path) -> float:
    """Wall time of ``lalight bench`` with ``executor``, as a user runs it."""
    argv = [
        sys.executable, "-m", "lalight.cli", "bench", "--networks", args.networks,
        "--scenarios", args.scenarios, "--controllers", args.controllers, "--seeds", args.seeds,
        "--horizon", f"{args.horizon:g}", "--jobs", str(args.jobs), "--executor", executor,
        "--no-progress", "--out", str(out),
    ]  # fmt: skip
    started = time.perf_counter()
    subprocess.run(argv, check=True, capture_output=True)
    return time.perf_counter() - started


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.ray_overhead")
    parser.add_argument("--networks", default="shanghai")
    parser.add_argument("--scenarios", default="normal,emv,rbi,so")
    parser.add_argument("--controllers", default="max_pressure,unitsa")
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--horizon", type=float, default=3600.0)
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    sizes = [len(getattr(args, k).split(",")) for k in ("networks", "scenarios", "controllers")]
    with tempfile.TemporaryDirectory(prefix="lalight-ray-bench-") as tmp:
        local = timed_sweep(args, "local", Path(tmp) / "local")
        ray = timed_sweep(args, "ray", Path(tmp) / "ray")
        same = (Path(tmp) / "local" / "results.csv").read_bytes() == (
            Path(tmp) / "ray" / "results.csv"
        ).read_bytes()
    return report(
        {
            "sweep": {k: getattr(args, k) for k in ("networks", "scenarios", "controllers")},
            "seeds": args.seeds,
            "runs": sizes[0] * sizes[1] * sizes[2] * len(args.seeds.split(",")),
            "jobs": args.jobs,
            "horizon": args.horizon,
            "local_wall_s": round(local, 1),
            "ray_wall_s": round(ray, 1),
            "ray_over_local": round(ray / local, 3),
            "results_identical": same,
        },
        args.out,
    )


if __name__ == "__main__":
    raise SystemExit(main())
