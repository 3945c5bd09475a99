"""What the live view costs a run (not a test).

``python -m benchmarks.view_cost [--network shanghai] [--controller max_pressure]
[--rounds 5] [--horizon 3600]``

The same one-hour run, as ``lalight run`` commands a user types, in three ways, taken in
turn ``--rounds`` times in one run of this script: plain; with ``--view`` and no page open;
with ``--view`` and a page's worth of requests (the state every second and the selected
junction's picture with it). Reports the median run time of each (the wall time
the command prints: SUMO's hour, plus the view server's start and stop where there is one) and
the ratios to the plain run, and checks that the three give the same metrics.
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import threading
import time
from pathlib import Path

import httpx2

from benchmarks.timed_run import finish_run, start_run, timing_parser

WAYS = ("plain", "view, no page", "view, page open")


def poll(url: str, stop: threading.Event) -> int:
    """What an open page asks for, once a second, until ``stop``: the number of requests."""
    base = url.removesuffix("/view")
    sent = 0
    with httpx2.Client(timeout=10) as http:
        try:
            junction = next(iter(http.get(base + "/view/network").json()["junctions"]))
            while not stop.wait(1.0):
                http.get(base + "/view/state")
                http.get(base + "/view/junction", params={"name": junction})
                sent += 2
        except httpx2.HTTPError:  # the run ended and its server with it
            pass
    return sent


def one_run(args: argparse.Namespace, way: str, out: Path) -> dict:
    horizon = ["--horizon", f"{args.horizon:g}"]
    view = [] if way == "plain" else ["--view"]
    proc = start_run(args.network, args.controller, out, *horizon, *view)
    stop, poller = threading.Event(), None
    if way == "view, page open":
        for line in proc.stderr:  # the command prints the view's address first
            if line.startswith("live view: "):
                url = line.split(": ", 1)[1].strip()
                poller = threading.Thread(target=poll, args=(url, stop), daemon=True)
                poller.start()
                break
    try:
        wall = finish_run(proc)
    finally:
        stop.set()
    if poller is not None:
        poller.join()
    return {**json.loads((out / "summary.json").read_text()), "wall_seconds": wall}


def main(argv: list[str] | None = None) -> int:
    parser = timing_parser("python -m benchmarks.view_cost", rounds=5)
    parser.add_argument("--controller", default="max_pressure")
    parser.add_argument("--horizon", type=float, default=3600.0)
    args = parser.parse_args(argv)
    walls: dict[str, list[float]] = {way: [] for way in WAYS}
    metrics: dict[str, set[str]] = {way: set() for way in WAYS}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.rounds):
            for way in WAYS:
                s = one_run(args, way, Path(tmp) / f"{k}-{WAYS.index(way)}")
                walls[way].append(s["wall_seconds"])
                metrics[way].add(json.dumps({m: s[m] for m in ("att", "awt", "aett", "aewt")}))
    plain = statistics.median(walls["plain"])
    print(f"{args.network}, {args.controller}, {args.horizon:g} s, {args.rounds} rounds")
    for way in WAYS:
        median = statistics.median(walls[way])
        spread = f"{min(walls[way]):.2f}-{max(walls[way]):.2f}"
        print(f"  {way:16} median {median:6.2f} s ({spread})  ratio {median / plain:.3f}")
    same = len(set().union(*metrics.values())) == 1
    print(f"  same metrics in every run: {same}")
    return 0 if same else 1


if __name__ == "__main__":
    started = time.perf_counter()
    code = main()
    print(f"  ({time.perf_counter() - started:.0f} s)")
    raise SystemExit(code)
