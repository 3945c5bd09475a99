"""A scenario reloaded in one server repeats a fresh process's run of it."""

from __future__ import annotations

import ctypes
import json
import random
import subprocess
import sys
from pathlib import Path

import anyio
import pytest
from mcp import Client

from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .conftest import ROOT, needs_shared, shared_config

CASES = [
    pytest.param("four_way", "emv", 1, 900.0, id="four_way"),
    pytest.param(
        str(shared_config("cologne1")), "normal", 2, 3600.0, id="cologne1",
        marks=needs_shared("cologne1"),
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
    server = build_server(spec, ServerSettings(out_dir=tmp_path / "served"), log_level="WARNING")
    load = {"network": network, "scenario": scenario, "seed": seed, "horizon": horizon}

    async def run_to_end(c: Client) -> dict:
        while not (await c.call_tool("step", {"seconds": 300})).structured_content["done"]:
            pass
        metrics = (await c.call_tool("get_metrics", {})).structured_content
        return {k: v for k, v in metrics.items() if k not in ("time", "final")}

    async def go() -> list[dict]:
        async with Client(server) as c:
            runs = [await run_to_end(c)]
            for _ in range(2):
                assert not (await c.call_tool("load_scenario", load)).is_error
                runs.append(await run_to_end(c))
            return runs

    first, second, third = anyio.run(go)
    fresh = fresh_run(network, scenario, seed, horizon, tmp_path / "fresh")
    assert first == second == third
    assert first == {k: fresh[k] for k in first}


def churn_heap(seed: int) -> None:
    """Leave the C heap's free lists in another state, as any earlier work in a process
    would: a later run must not depend on it."""
    libc = ctypes.CDLL(None)
    libc.malloc.restype = ctypes.c_void_p
    libc.free.argtypes = [ctypes.c_void_p]
    rng = random.Random(seed)
    blocks = [
        libc.malloc(rng.choice((24, 56, 120, 248, 504, 1016))) for _ in range(500 + 3000 * seed)
    ]
    for b in rng.sample(blocks, len(blocks) // 2):
        libc.free(b)  # the other half stays allocated: holes all over the heap


@pytest.mark.slow
@needs_shared("cologne1")
def test_later_runs_in_one_process_repeat_a_fresh_run(tmp_path: Path) -> None:
    """The case that showed the fault: the static program on cologne1, seed 2, gave
    54.978 s fresh and 55.48 s as a later run of a process (libsumo's heap reused)."""
    from lalight.run_command import run_controller

    spec = RunSpec(network=str(shared_config("cologne1")), seed=2)
    argv = [
        sys.executable, "-m", "lalight.cli", "run", *spec.to_argv(),
        "--controller", "static", "--out", str(tmp_path / "fresh"),
    ]  # fmt: skip
    subprocess.run(argv, cwd=ROOT, check=True, capture_output=True, timeout=600)
    fresh = json.loads((tmp_path / "fresh" / "summary.json").read_text())
    for k in range(6):
        churn_heap(k)
        later = json.loads(
            json.dumps(run_controller(spec, "static", tmp_path / f"later{k}").as_dict())
        )
        assert later == fresh, k
