from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import anyio
import httpx2
import pytest
from mcp import Client, StdioServerParameters
from mcp.client.streamable_http import streamable_http_client

from server.local_port import free_port, wait_listening
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .conftest import COLOGNE1, ROOT, needs_cologne1
from .server_helpers import MonitoredServer


def stdio_params(*args: str) -> StdioServerParameters:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return StdioServerParameters(
        command=sys.executable, args=["-m", "server", *args], env=env, cwd=str(ROOT)
    )


async def _drive(params: StdioServerParameters) -> dict:
    async with Client(params) as c:
        tools = {t.name for t in (await c.list_tools()).tools}
        junctions = (await c.call_tool("list_junctions", {"detail": True})).structured_content[
            "junctions"
        ]
        jid, sumo_id = junctions[0]["junction_id"], junctions[0]["sumo_id"]
        layout = await c.call_tool("get_intersection_layout", {"detail": True, "junction_id": jid})
        aux = await c.call_tool("get_auxiliary_decision", {"detail": True, "junction_id": jid})
        await c.call_tool(
            "set_phase",
            {"detail": True, "junction_id": jid, "phase_id": aux.structured_content["phase_id"]},
        )
        step = await c.call_tool("step", {"detail": True, "seconds": 60})
        metrics = await c.call_tool("get_metrics", {"detail": True})
        return {
            "tools": tools,
            "jid": jid,
            "sumo_id": sumo_id,
            "layout": layout.structured_content,
            "step": step.structured_content,
            "metrics": metrics.structured_content,
        }


@pytest.mark.slow
def test_stdio_subprocess_four_way() -> None:
    out = anyio.run(_drive, stdio_params("--network", "four_way", "--horizon", "600"))
    assert len(out["tools"]) == 18 and out["jid"] == "J"
    assert out["layout"]["movements"]["E2-l"]["number_of_lanes"] == 1
    assert out["step"]["time"] == 60 and out["metrics"]["vehicles"] > 0


@pytest.mark.slow
@needs_cologne1
def test_stdio_subprocess_cologne1() -> None:
    cfg = str(COLOGNE1 / "cologne1.sumocfg")
    out = anyio.run(_drive, stdio_params("--network", cfg, "--scenario", "so", "--horizon", "900"))
    # its SUMO id is 24 characters: replies name it by its short name, L1
    assert out["jid"] == "L1" and out["sumo_id"] == "GS_cluster_357187_359543"
    assert len(out["layout"]["movements"]) == 16
    assert out["step"]["time"] == 60 and out["metrics"]["vehicles"] > 0


@pytest.mark.slow
def test_cancelled_step_never_leaves_a_half_step(tmp_path: Path) -> None:
    srv = MonitoredServer(
        RunSpec(network="shanghai", horizon=1200), ServerSettings(out_dir=tmp_path)
    )

    async def go():
        async with Client(srv.server) as c:
            with anyio.CancelScope() as scope:

                async def cancel_on_progress(done: float, total: float, message) -> None:
                    scope.cancel()  # the step is certainly under way: give up on it

                await c.call_tool(
                    "step", {"detail": True, "seconds": 600}, progress_callback=cancel_on_progress
                )
            assert scope.cancel_called
            # the next call waits for the shielded step, which ends at the next decision
            # interval: whole intervals, and the lock is not held for the rest of the 600 s
            state = await c.call_tool("get_phase_id", {"detail": True, "junction_id": "J11"})
            return state.structured_content["time"]

    time = anyio.run(go)
    assert 60 <= time < 600 and time % 5 == 0
    assert srv.violations == []


@pytest.fixture
def http_server(tmp_path: Path):
    port = free_port()
    token = "test-token-123"
    token_file = tmp_path / "token"
    token_file.write_text(token)
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "server",
            "--transport",
            "http",
            "--port",
            str(port),
            "--token-file",
            str(token_file),
            "--horizon",
            "900",
        ],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    wait_listening(port)
    yield f"http://127.0.0.1:{port}/mcp", token
    proc.terminate()
    proc.wait(timeout=20)


@pytest.mark.slow
def test_http_requires_token_and_checks_host(http_server) -> None:
    url, token = http_server
    body = {"jsonrpc": "2.0", "id": 1, "method": "tools/list", "params": {}}
    headers = {"Accept": "application/json, text/event-stream", "Content-Type": "application/json"}
    assert httpx2.post(url, json=body, headers=headers).status_code == 401
    wrong = {**headers, "Authorization": "Bearer nope"}
    assert httpx2.post(url, json=body, headers=wrong).status_code == 401
    rebinding = {**headers, "Authorization": f"Bearer {token}", "Host": "evil.example:80"}
    assert httpx2.post(url, json=body, headers=rebinding).status_code == 421


@pytest.mark.slow
def test_two_http_clients_interleave_safely(http_server) -> None:
    url, token = http_server

    async def client(name: str, steps: int, results: dict) -> None:
        http = httpx2.AsyncClient(headers={"Authorization": f"Bearer {token}"}, timeout=60)
        async with http, Client(streamable_http_client(url, http_client=http)) as c:
            times = []
            for k in range(steps):
                await c.call_tool("get_occupancy", {"detail": True, "junction_id": "J"})
                await c.call_tool(
                    "set_phase", {"detail": True, "junction_id": "J", "phase_id": f"P{k % 4 + 1}"}
                )
                r = await c.call_tool("step", {"detail": True, "seconds": 5})
                assert not r.is_error
                times.append(r.structured_content["time"])
            results[name] = times

    async def go() -> dict:
        results: dict = {}
        async with anyio.create_task_group() as tg:
            tg.start_soon(client, "a", 20, results)
            tg.start_soon(client, "b", 20, results)
        return results

    results = anyio.run(go)
    every = sorted(results["a"] + results["b"])
    # 40 steps of 5 s each, serialized: every step saw a distinct, whole-step time
    assert every == [5.0 * k for k in range(1, 41)]


@pytest.mark.slow
def test_non_loopback_without_token_is_refused() -> None:
    env = {k: v for k, v in os.environ.items() if k != "LALIGHT_TOKEN"}
    env["PYTHONPATH"] = str(ROOT)
    proc = subprocess.run(
        [sys.executable, "-m", "server", "--transport", "http", "--host", "0.0.0.0"],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert proc.returncode == 2
    assert "needs a bearer token" in proc.stderr and proc.stdout == ""
