"""The network as a model sees it over MCP: get_network_situation ranks congestion in a few
lines, list_junctions says which lights feed which, and a step costs a line, not a list."""

from __future__ import annotations

from pathlib import Path

import anyio
import pytest
from mcp import Client

from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .conftest import needs_shared, shared_config

SHARED_MAPS = ["cologne1", "ingolstadt21", "arterial4x4", "grid4x4"]


def _server(tmp_path: Path, network: str, scenario: str = "normal", horizon: float = 3600):
    spec = RunSpec(network=network, scenario=scenario, horizon=horizon)
    return build_server(spec, ServerSettings(out_dir=tmp_path))


async def _text(c: Client, tool: str, **args) -> str:
    reply = await c.call_tool(tool, args)
    assert not reply.is_error, reply.content[0].text
    return reply.content[0].text


@pytest.mark.parametrize("name", [pytest.param(n, marks=needs_shared(n)) for n in SHARED_MAPS])
def test_the_network_situation_is_small_when_all_is_well(tmp_path: Path, name: str) -> None:
    async def go():
        async with Client(_server(tmp_path, str(shared_config(name)))) as c:
            return await _text(c, "get_network_situation")

    text = anyio.run(go)
    assert len(text.encode()) <= 1000, len(text.encode())
    assert "junctions normal" in text and "longest queues: none" in text


@needs_shared("arterial4x4")
def test_the_network_situation_ranks_queues_and_those_reaching_back(tmp_path: Path) -> None:
    async def go():
        async with Client(_server(tmp_path, str(shared_config("arterial4x4")))) as c:
            await c.call_tool("step", {"seconds": 2100})
            text = await _text(c, "get_network_situation")
            data = (await c.call_tool("get_network_situation", {"detail": True})).structured_content
            return text, data

    text, data = anyio.run(go)
    # before: "all 16 junctions normal" and nothing else, however long the queues
    queues = data["longest_queues"]
    assert len(queues) == 3 and f"longest queues: {', '.join(queues)}" in text
    counts = [int(q.split()[-2]) for q in queues]
    assert counts == sorted(counts, reverse=True) and counts[0] >= 10
    assert data["reaching_back"] and "queues back to the light before: " in text
    light, link, seen, _, length, _, _, upstream = data["reaching_back"][0].split()
    assert float(seen) >= min(float(length), 150) - 10 and upstream.startswith("nt")
    assert link == f"{upstream}_{light}:"  # arterial4x4 names a link by its two lights
    assert len(text.encode()) <= 1500


@needs_shared("ingolstadt21")
def test_lights_say_which_lights_they_feed_and_a_long_step_stays_short(tmp_path: Path) -> None:
    async def go():
        config = str(shared_config("ingolstadt21"))
        async with Client(_server(tmp_path, config, "emv", horizon=600)) as c:
            listed = await _text(c, "list_junctions")
            step = await c.call_tool("step", {"seconds": 600, "detail": True})
            return listed, step.content[0].text, step.structured_content

    listed, text, data = anyio.run(go)
    rows = listed.splitlines()[1:]
    assert len(rows) == 21
    assert sum("; feeds " in row for row in rows) >= 15
    # 243641585 feeds gneJ257, 27 m downstream on ingolstadt21
    assert any(row.startswith("243641585:") and "feeds gneJ257" in row for row in rows)
    # before: 5.6 KB for 1,800 s, every autopilot switch and every event named
    assert len(text.encode()) <= 1000, len(text.encode())
    assert len(data["new_events"]) > 12 and f"{len(data['new_events']) - 12} more" in text
    assert f"{len(data['autopilot_switches'])} switches" in text
    assert not any(s in text for s in data["autopilot_switches"][:3])
