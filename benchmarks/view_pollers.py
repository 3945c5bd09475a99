"""Watched pages against a stepping MCP client (not a test).

``python -m benchmarks.view_pollers [--network shanghai] [--pollers 20] [--seconds 25]
[--rounds 3] [--out FILE]``

One HTTP server (``lalight serve --transport http``) and one MCP client that steps 5 s at a
time. Each round runs the client from the scenario's start for ``--seconds`` unwatched, then from
the start again as long with
``--pollers`` threads each asking what an open page asks once a second: ``/view/state`` and
the selected junction's picture (the first junction, as the page selects it). Reported: the
client's steps in each, the watched/unwatched ratio per round and its median (the bar is
0.8), and the pollers' answers and worst latency.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

import anyio
import httpx2
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

from benchmarks.result_file import report
from server.local_port import free_port, wait_listening

ROOT = Path(__file__).resolve().parent.parent
STEP_S = 5


class Pollers:
    """``count`` threads polling as a page does, until stopped."""

    def __init__(self, base: str, count: int):
        self.base, self.stop = base, threading.Event()
        self.latencies: list[float] = []
        self.errors = 0
        self._lock = threading.Lock()
        with httpx2.Client(timeout=30) as http:
            self.junction = next(iter(http.get(base + "/view/network").json()["junctions"]))
        self.threads = [threading.Thread(target=self._poll, daemon=True) for _ in range(count)]

    def _poll(self) -> None:
        with httpx2.Client(timeout=30) as http:
            while not self.stop.wait(1.0):
                for path, params in (
                    ("/view/state", {}),
                    ("/view/junction", {"name": self.junction}),
                ):
                    started = time.perf_counter()
                    status = http.get(self.base + path, params=params).status_code
                    with self._lock:
                        self.latencies.append(time.perf_counter() - started)
                        self.errors += status != 200

    def __enter__(self) -> Pollers:
        for t in self.threads:
            t.start()
        return self

    def __exit__(self, *_: object) -> None:
        self.stop.set()
        for t in self.threads:
            t.join()


async def steps_in(client: Client, seconds: float) -> int:
    """Steps of STEP_S the client makes in ``seconds`` of wall time, from the scenario's
    start (loaded again, so that watched and unwatched cover the same traffic)."""
    await client.call_tool("load_scenario", {"detail": True})
    deadline, steps = time.perf_counter() + seconds, 0
    while time.perf_counter() < deadline:
        result = await client.call_tool("step", {"seconds": STEP_S, "detail": True})
        steps += 1
        if result.structured_content["done"]:
            await client.call_tool("load_scenario", {"detail": True})
    return steps


async def measure(base: str, args: argparse.Namespace) -> dict:
    rounds = []
    http = httpx2.AsyncClient(timeout=120)
    async with http, Client(streamable_http_client(base + "/mcp", http_client=http)) as client:
        listed = await client.call_tool("list_junctions", {"detail": True})
        first = listed.structured_content["junctions"][0]["junction_id"]
        await client.call_tool("render_junction", {"junction_id": first})  # the drawing loaded
        for _ in range(args.rounds):
            alone = await steps_in(client, args.seconds)
            with Pollers(base, args.pollers) as pollers:
                watched = await steps_in(client, args.seconds)
            lat = sorted(pollers.latencies)
            rounds.append(
                {
                    "unwatched_steps": alone,
                    "watched_steps": watched,
                    "ratio": round(watched / alone, 3),
                    "poll_answers": len(lat),
                    "poll_errors": pollers.errors,
                    "poll_median_s": round(statistics.median(lat), 3) if lat else None,
                    "poll_worst_s": round(lat[-1], 3) if lat else None,
                }
            )
    return {
        "network": args.network,
        "pollers": args.pollers,
        "seconds": args.seconds,
        "rounds": rounds,
        "median_ratio": statistics.median(r["ratio"] for r in rounds),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.view_pollers")
    parser.add_argument("--network", default="shanghai")
    parser.add_argument("--pollers", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=25.0)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    port = free_port()
    command = [sys.executable, "-m", "server", "--transport", "http",
               "--port", str(port), "--network", args.network, "--horizon", "3600"]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen(command, cwd=ROOT, env=env, stderr=subprocess.DEVNULL)
    try:
        if not wait_listening(port):
            raise SystemExit("the server did not start")
        result = anyio.run(measure, f"http://127.0.0.1:{port}", args)
    finally:
        proc.terminate()
        proc.wait(timeout=60)
    return report(result, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
