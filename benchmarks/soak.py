"""Soak: one HTTP server under many reloads, mixed (partly hostile) calls and sessions that
hold their streams open.

    python -m benchmarks.soak [--loads 150] [--calls 20000] [--streams 100]
        [--session-idle-timeout 5] [--network four_way] [--out FILE]

The server runs in a process of its own with an independent safety monitor on every
junction (SUMO's displayed signal state checked every simulated second). One MCP client
over Streamable HTTP makes ``--calls`` calls: reads, hostile ``set_phase`` requests (valid,
unknown and malformed phases), justifications, feasibility checks and steps, with a
``load_scenario`` every ``calls / loads`` calls. Reported: the server's resident memory and
its temporary run folders (in a TMPDIR of its own) at the start and at the end, call
latencies, and the monitor's violations (expected: 0).

Meanwhile ``--streams`` sessions (the initialize handshake) each hold a ``GET /mcp`` stream
open and send nothing else, as many as the server admits at once (its ``--max-sessions``,
100); every 50 calls a newcomer initializes a session. Reported: the newcomers admitted and
refused, and the longest time newcomers were refused (a hog session's stream must end
``--session-idle-timeout`` after its last request), and the server's threads at the start and
the end (one per simulation loaded, at most ``server.session.MAX_THREADS``).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import random
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import anyio
import anyio.to_thread
import httpx2
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

from benchmarks.result_file import report
from server.local_port import free_port, wait_listening
from server.session import TEMP_PREFIX
from testkit.safety_monitor import SafetyMonitor

ROOT = Path(__file__).resolve().parent.parent
NEWCOMER_EVERY = 50  # calls between two newcomers' initialize
RSS_EVERY = 25  # loads between two readings of the server's memory and threads


def serve(network: str, port: int, report_path: Path, idle_timeout: float) -> None:
    """The server side: a monitored server over HTTP until SIGINT, then the monitors' count."""
    from server.app import build_server
    from server.http_transport import HttpLimits, serve_http
    from server.live_run import LiveRun
    from server.session import Session
    from sumo_runtime.run_spec import RunSpec

    monitors: list[SafetyMonitor] = []
    checked = [0]

    def attach(run: LiveRun) -> None:
        cfg = run.spec.interlock
        mine = {
            jid: SafetyMonitor([p.state for p in j.phases], cfg.yellow, cfg.min_green, cfg.all_red)
            for jid, j in run.network.junctions.items()
        }
        monitors.extend(mine.values())

        def check(sim) -> None:
            checked[0] += 1
            for jid, mon in mine.items():
                mon.observe(sim.time, sim.sumo.trafficlight.getRedYellowGreenState(jid))

        run.sim.on_second.append(check)

    session = Session(RunSpec(network=network, horizon=3600))
    session.on_load.append(attach)
    server = build_server(session.spec, session=session, log_level="WARNING")
    try:
        serve_http(server, "127.0.0.1", port, None, limits=HttpLimits(idle_timeout))
    finally:
        violations = [v for m in monitors for v in m.violations]
        report_path.write_text(
            json.dumps(
                {
                    "seconds_checked": checked[0],
                    "violations": len(violations),
                    "first_violations": [v.__dict__ for v in violations[:5]],
                }
            )
        )


def _status(pid: int, field: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(f"{field}:"):
            return int(line.split()[1])
    raise RuntimeError(f"no {field}")


def _rss_mb(pid: int) -> float:
    return round(_status(pid, "VmRSS") / 1024, 1)


def _snapshot(pid: int, tmp: Path) -> dict:
    return {
        "rss_mb": _rss_mb(pid),
        "threads": _status(pid, "Threads"),
        "temp_folders": len(_temp_folders(tmp)),
    }


HANDSHAKE = {"Accept": "application/json, text/event-stream", "Content-Type": "application/json"}


def initialize(url: str, name: str) -> httpx2.Response:
    """A new session's initialize request (the handshake protocol, which has sessions)."""
    body = {
        "jsonrpc": "2.0",
        "id": 1,
        "method": "initialize",
        "params": {
            "protocolVersion": "2025-06-18",
            "capabilities": {},
            "clientInfo": {"name": name, "version": "0"},
        },
    }
    return httpx2.post(url, json=body, headers=HANDSHAKE, timeout=30)


class Hogs:
    """Sessions that each hold their GET stream open and send nothing more, in threads."""

    def __init__(self, url: str, count: int):
        self.url, self.opened = url, 0
        self.threads = []
        for k in range(count):
            answer = initialize(url, f"hog{k}")
            if answer.status_code != 200:
                break
            self.opened += 1
            session = answer.headers["mcp-session-id"]
            thread = threading.Thread(target=self._hold, args=(session,), daemon=True)
            thread.start()
            self.threads.append(thread)

    def _hold(self, session: str) -> None:
        headers = {"Accept": "text/event-stream", "mcp-session-id": session}
        stream = httpx2.stream("GET", self.url, headers=headers, timeout=None)
        with contextlib.suppress(httpx2.HTTPError), stream as answer:
            for _ in answer.iter_bytes():
                pass


class Newcomers:
    """A new session now and then: which were admitted, and the longest refusal."""

    def __init__(self, url: str):
        self.url = url
        self.admitted = self.refused = 0
        self.refused_since: float | None = None
        self.longest_refusal_s = 0.0

    def knock(self) -> None:
        now = time.perf_counter()
        if initialize(self.url, "newcomer").status_code == 200:
            self.admitted += 1
            if self.refused_since is not None:
                self.longest_refusal_s = max(self.longest_refusal_s, now - self.refused_since)
            self.refused_since = None
        else:
            self.refused += 1
            self.refused_since = self.refused_since or now


def _temp_folders(tmp: Path) -> set[str]:
    return {p.name for p in tmp.glob(f"{TEMP_PREFIX}*")}


def _call(rng: random.Random, junctions: list[str]) -> tuple[str, dict]:
    """One mixed call: mostly reads, a fifth hostile or odd control requests."""
    jid = rng.choice(junctions)
    kind = rng.random()
    if kind < 0.1:
        return "step", {}
    if kind < 0.25:
        phase = rng.choice(["P1", "P2", "P3", "P4", "P9", "2", "X", "P0"])
        return "set_phase", {"junction_id": jid, "phase_id": phase, "explanation": "soak"}
    if kind < 0.3:
        bad = rng.choice([jid, "nowhere", "x" * 300])
        return "get_occupancy", {"junction_id": bad}
    if kind < 0.4:
        decision = rng.choice(['{"phase_id": "P2", "explanation": "soak"}', "{", "P1"])
        return "evaluate_action_feasibility", {"junction_id": jid, "decision": decision}
    if kind < 0.5:
        return "justify_decision_logic", {"junction_id": jid, "phase_id": "P1", "explanation": "s"}
    read = rng.choice(
        ["get_queue_length", "get_phase_id", "get_junction_situation", "get_available_actions"]
    )
    return read, {"junction_id": jid}


async def _drive(
    url: str, pid: int, calls: int, loads: int, network: str, seed: int, tmp: Path, streams: int
) -> dict:
    rng = random.Random(seed)
    latencies: list[float] = []
    errors = 0
    http = httpx2.AsyncClient(timeout=120)
    async with http, Client(streamable_http_client(url, http_client=http)) as c:
        listed = (await c.call_tool("list_junctions", {"detail": True})).structured_content
        junctions = [j["junction_id"] for j in listed["junctions"]]
        start = _snapshot(pid, tmp)
        by_loads: dict[int, dict] = {}  # the server after so many loads
        hogs = await anyio.to_thread.run_sync(Hogs, url, streams)
        newcomers = Newcomers(url)
        every = max(1, calls // loads)
        for k in range(calls):
            if k % NEWCOMER_EVERY == 0:
                await anyio.to_thread.run_sync(newcomers.knock)
            if k % every == 0:
                name, args = "load_scenario", {"network": network, "seed": k // every + 1}
                if (k // every) % RSS_EVERY == 0:
                    by_loads[k // every] = _snapshot(pid, tmp)
            else:
                name, args = _call(rng, junctions)
            started = time.perf_counter()
            result = await c.call_tool(name, {**args, "detail": True})
            latencies.append(time.perf_counter() - started)
            errors += result.is_error
            if name == "step" and not result.is_error and result.structured_content["done"]:
                await c.call_tool("load_scenario", {"detail": True, "network": network, "seed": k})
        end = _snapshot(pid, tmp)
    latencies.sort()
    return {
        "start": start,
        "end": end,
        "calls": calls,
        "loads": loads,
        "tool_errors": errors,  # the hostile calls, answered with a ToolError
        "by_loads": by_loads,
        "streams_held": hogs.opened,
        "newcomers": {
            "admitted": newcomers.admitted,
            "refused": newcomers.refused,
            "longest_refusal_s": round(newcomers.longest_refusal_s, 1),
            "refused_at_the_end": newcomers.refused_since is not None,
        },
        "latency_ms": {
            "median": round(statistics.median(latencies) * 1000, 2),
            "p99": round(latencies[int(0.99 * (len(latencies) - 1))] * 1000, 2),
        },
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.soak")
    parser.add_argument("--loads", type=int, default=150)
    parser.add_argument("--calls", type=int, default=20_000)
    parser.add_argument("--network", default="four_way")
    parser.add_argument("--streams", type=int, default=100)
    parser.add_argument("--session-idle-timeout", type=float, default=5.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default=None)
    parser.add_argument("--serve", type=int, default=None, help=argparse.SUPPRESS)
    parser.add_argument("--report", default=None, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.serve is not None:  # the server process
        serve(args.network, args.serve, Path(args.report), args.session_idle_timeout)
        return 0
    port = free_port()
    scratch = Path(tempfile.mkdtemp(prefix="lalight-soak-"))
    monitor_report = scratch / "monitor.json"
    server_tmp = scratch / "tmp"  # the server's own temporary folder: only its folders count
    server_tmp.mkdir()
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "benchmarks.soak",
            "--serve",
            str(port),
            "--report",
            str(monitor_report),
            "--network",
            args.network,
            "--session-idle-timeout",
            str(args.session_idle_timeout),
        ],  # fmt: skip
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(server_tmp)},
        stderr=subprocess.DEVNULL,
    )
    try:
        wait_listening(port)
        started = time.perf_counter()
        url = f"http://127.0.0.1:{port}/mcp"
        drive = (url, proc.pid, args.calls, args.loads, args.network, args.seed, server_tmp,
                 args.streams)  # fmt: skip
        result = anyio.run(_drive, *drive)
        result["wall_seconds"] = round(time.perf_counter() - started, 1)
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=60)
    result["rss_growth_mb"] = round(result["end"]["rss_mb"] - result["start"]["rss_mb"], 1)
    result["thread_growth"] = result["end"]["threads"] - result["start"]["threads"]
    result["temp_folders_left_after_exit"] = len(_temp_folders(server_tmp))
    result["safety_monitor"] = json.loads(monitor_report.read_text())
    return report(result, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
