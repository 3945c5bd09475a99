"""MCP overhead benchmark (not a test).

``python -m benchmarks.mcp_latency [--calls 300] [--horizon 3600] [--out FILE]``

1. p50/p95 latency of ``get_occupancy`` in memory and over a real stdio subprocess.
2. Wall time of a MaxPressure hour on four_way driven by MCP calls
   (get_auxiliary_decision, set_phase, step every 5 s), in memory and over stdio, against the
   same hour run in-process; reported as ratios measured in this one run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import anyio
from mcp import Client, StdioServerParameters

from advisors.controller import AdvisorController
from benchmarks.result_file import report
from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.controller_loop import run_to_horizon
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec

ROOT = Path(__file__).resolve().parent.parent


def _stdio(horizon: float) -> StdioServerParameters:
    return StdioServerParameters(
        command=sys.executable,
        args=["-m", "server", "--network", "four_way", "--horizon", f"{horizon:g}"],
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        cwd=str(ROOT),
    )


def _percentiles(samples: list[float]) -> dict[str, float]:
    ordered = sorted(samples)
    return {
        "p50_ms": round(1000 * statistics.median(ordered), 3),
        "p95_ms": round(1000 * ordered[int(0.95 * (len(ordered) - 1))], 3),
    }


async def _latency(target, calls: int) -> dict[str, float]:
    async with Client(target) as c:
        await c.call_tool("step", {"detail": True, "seconds": 300})  # some traffic on the detectors
        samples = []
        for _ in range(calls):
            t = time.perf_counter()
            r = await c.call_tool("get_occupancy", {"detail": True, "junction_id": "J"})
            samples.append(time.perf_counter() - t)
            assert not r.is_error
    return _percentiles(samples)


async def follow_max_pressure(c: Client) -> None:
    """Drives four_way's junction J to the end of the run by MCP calls alone: every 5 s, the
    phase MaxPressure advises."""
    done = False
    while not done:
        aux = await c.call_tool(
            "get_auxiliary_decision",
            {"detail": True, "junction_id": "J", "advisor": "max_pressure"},
        )
        phase = aux.structured_content["phase_id"]
        await c.call_tool("set_phase", {"detail": True, "junction_id": "J", "phase_id": phase})
        done = (await c.call_tool("step", {"detail": True, "seconds": 5})).structured_content[
            "done"
        ]


async def _driven_hour(target) -> tuple[float, dict]:
    async with Client(target) as c:
        started = time.perf_counter()
        await follow_max_pressure(c)
        wall = time.perf_counter() - started
        metrics = (await c.call_tool("get_metrics", {"detail": True})).structured_content
    return wall, metrics


def _in_process_hour(horizon: float, out: Path) -> tuple[float, dict]:
    prepared = prepare_run(RunSpec(horizon=horizon), out)
    started = time.perf_counter()
    metrics = run_to_horizon(
        prepared.simulation(), AdvisorController("max_pressure", prepared.network)
    )
    return time.perf_counter() - started, metrics.as_dict()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.mcp_latency")
    parser.add_argument("--calls", type=int, default=300)
    parser.add_argument("--horizon", type=float, default=3600.0)
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    tmp = Path(tempfile.mkdtemp(prefix="lalight-bench-"))

    def memory(h: float):
        return build_server(RunSpec(horizon=h), ServerSettings(out_dir=tmp / f"mem{h:g}"))

    result: dict = {
        "get_occupancy_in_memory": anyio.run(_latency, memory(3600.0), args.calls),
        "get_occupancy_stdio": anyio.run(_latency, _stdio(3600.0), args.calls),
    }
    direct_wall, direct = _in_process_hour(args.horizon, tmp / "direct")
    mem_wall, mem_metrics = anyio.run(_driven_hour, memory(args.horizon))
    stdio_wall, stdio_metrics = anyio.run(_driven_hour, _stdio(args.horizon))
    for m in (mem_metrics, stdio_metrics):
        m.pop("final"), m.pop("time")
    result["hour"] = {
        "in_process_s": round(direct_wall, 2),
        "mcp_in_memory_s": round(mem_wall, 2),
        "mcp_stdio_s": round(stdio_wall, 2),
        "ratio_in_memory": round(mem_wall / direct_wall, 2),
        "ratio_stdio": round(stdio_wall / direct_wall, 2),
        "same_metrics": mem_metrics == direct and stdio_metrics == direct,
    }
    return report(result, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
