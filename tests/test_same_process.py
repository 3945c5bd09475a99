"""A scenario reloaded in one server repeats a fresh process's run of it."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import anyio
import pytest
from mcp import Client

from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .conftest import COLOGNE1, ROOT, needs_cologne1

# cologne1, seeds 1 and 3: SUMO's results there depend on its memory layout, and reloads in
# one thread gave 42.639 s and 43.078 s (seed 1) before each run got a thread of its own
# (sumo_runtime/simulation_thread.py)
CASES = [
    pytest.param("four_way", "emv", 1, 900.0, id="four_way"),
    *(
        pytest.param(str(COLOGNE1 / "cologne1.sumocfg"), "normal", seed, 3600.0,
                     id=f"cologne1-seed{seed}", marks=needs_cologne1)
        for seed in (1, 3)
    ),
]  # fmt: skip


def fresh_run(network: str, scenario: str, seed: int, horizon: float, out: Path) -> dict:
    """``lalight run`` in a process of its own; the server's autopilot is max_pressure."""
    argv = [
        sys.executable, "-m", "lalight.cli", "run", "--network", network,
        "--scenario", scenario, "--seed", str(seed), "--horizon", f"{horizon:g}",
        "--controller", "max_pressure", "--out", str(out),
    ]  # fmt: skip
    subprocess.run(argv, cwd=ROOT, check=True, capture_output=True, timeout=600)
    return json.loads((out / "summary.json").read_text())


@pytest.mark.slow
@pytest.mark.parametrize(("network", "scenario", "seed", "horizon"), CASES)
def test_reloaded_scenario_repeats_a_fresh_run(
    network: str, scenario: str, seed: int, horizon: float, tmp_path: Path
) -> None:
    spec = RunSpec(network=network, scenario=scenario, seed=seed, horizon=horizon)
    settings = ServerSettings(autopilot="max_pressure", out_dir=tmp_path / "served")
    server = build_server(spec, settings, log_level="WARNING")
    load = {"network": network, "scenario": scenario, "seed": seed, "horizon": horizon}

    async def run_to_end(c: Client) -> dict:
        while not (await c.call_tool("step", {"detail": True, "seconds": 300})).structured_content[
            "done"
        ]:
            pass
        metrics = (await c.call_tool("get_metrics", {"detail": True})).structured_content
        return {k: v for k, v in metrics.items() if k not in ("time", "final")}

    async def go() -> list[dict]:
        async with Client(server) as c:
            runs = [await run_to_end(c)]
            for _ in range(3):
                assert not (await c.call_tool("load_scenario", load)).is_error
                runs.append(await run_to_end(c))
            return runs

    first, *reloads = anyio.run(go)
    fresh = fresh_run(network, scenario, seed, horizon, tmp_path / "fresh")
    assert all(run == first for run in reloads)
    assert first == {k: fresh[k] for k in first}
