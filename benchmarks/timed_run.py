"""``lalight run`` as a benchmark starts it: a process of its own, its wall time as it prints
it (the run, without the interpreter's start), and the options every timing script shares."""

from __future__ import annotations

import argparse
import re
import subprocess
import sys
from pathlib import Path


def timing_parser(prog: str, rounds: int) -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog=prog)
    parser.add_argument("--network", default="shanghai")
    parser.add_argument("--rounds", type=int, default=rounds, help="runs of each way, in turn")
    return parser


def start_run(
    network: str, controller: str, out: Path, *extra: str, env: dict[str, str] | None = None
) -> subprocess.Popen:
    argv = [
        sys.executable, "-m", "lalight.cli", "run", "--network", network,
        "--controller", controller, "--out", str(out), *extra,
    ]  # fmt: skip
    return subprocess.Popen(
        argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env
    )


def finish_run(proc: subprocess.Popen) -> float:
    """Wait for the run; its wall time from the command's last line ("(3.48 s wall)")."""
    printed, errors = proc.communicate()
    if proc.returncode != 0:
        raise RuntimeError(f"lalight run failed: {errors[-500:]}")
    return float(re.search(r"\(([\d.]+) s wall\)", printed)[1])
