"""The server's resources and prompts as a model reads them on a big map: small by default,
filtered on request, offering only what works on the served network (issue 27)."""

from __future__ import annotations

import json
from pathlib import Path

import anyio
import pytest
from mcp import Client
from mcp.shared.exceptions import MCPError
from mcp.types import INVALID_PARAMS

from server.decision_log import DecisionLog, LogEntry
from server.errors import UserError
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .conftest import needs_shared, shared_config
from .server_helpers import PROMPT_SECTIONS, MonitoredServer


def _city(tmp_path: Path) -> MonitoredServer:
    """A server over ingolstadt21 (21 lights, clustered ones with ids of 166 characters)."""
    spec = RunSpec(network=str(shared_config("ingolstadt21")), horizon=60)
    return MonitoredServer(spec, ServerSettings(out_dir=tmp_path))


def _busy_log() -> DecisionLog:
    """An hour of a big map's autopilot at three lights, with a few client decisions."""
    log = DecisionLog()
    for t in range(0, 3600, 5):
        for j in ("L1", "L2", "gneJ7"):
            why = f"P3 has the highest pressure 4.5 (P1 1, P2 1, P3 4.5) at t={t}"
            log.record(LogEntry(float(t), j, "autopilot", "P3", "applied", why))
        if t % 600 == 0:
            log.record(LogEntry(float(t), "L2", "set_phase", "P1", "applied", "emv1", "claude"))
            log.record(LogEntry(float(t), "L2", "justify", "P1", "recorded", "emv1 first"))
    return log


def _entries(text: str) -> tuple[dict, list[dict]]:
    """The first line when it counts what is left out, and the entries."""
    lines = [json.loads(line) for line in text.splitlines()]
    head = lines[0] if lines and "time" not in lines[0] else {}
    return head, lines[bool(head) :]


def test_the_decision_log_reads_small_by_default_and_filters() -> None:
    log = _busy_log()
    text = log.text()
    head, newest = _entries(text)
    assert len(text) <= 8_000 and len(newest) >= 20
    assert newest[-1]["time"] == 3595.0 and newest[-1]["junction_id"] == "gneJ7"
    kept = {"dropped": 172, "kept": 2000, "cap": 2000}  # of 2,172 entries, the oldest dropped
    assert head == {**kept, "matched": 2000, "shown": len(newest)}

    _, chosen = _entries(log.text(source="set_phase"))
    assert [e["time"] for e in chosen] == [600.0, 1200.0, 1800.0, 2400.0, 3000.0]  # t=0's dropped
    assert all(e["client"] == "claude" for e in chosen)
    head, chosen = _entries(log.text(junction="gneJ7", since="3500", limit="5"))
    assert head == {**kept, "matched": 20, "shown": 5}
    assert [e["time"] for e in chosen] == [3575.0, 3580.0, 3585.0, 3590.0, 3595.0]
    assert {e["junction_id"] for e in chosen} == {"gneJ7"}
    assert len(_entries(log.text(limit="2000"))[1]) == 2000  # a limit lifts the 8 KB

    for args, expected in (
        ({"source": "oracle"}, "unknown source 'oracle'; valid: set_phase, justify, autopilot"),
        ({"since": "soon"}, "since='soon' is not valid; expected a number of seconds >= 0"),
        ({"since": "nan"}, "expected a number of seconds >= 0"),
        ({"limit": "0"}, "limit='0' is not valid; expected a whole number from 1 to 2000"),
        ({"limit": "2.5"}, "expected a whole number from 1 to 2000"),
    ):
        with pytest.raises(UserError) as err:
            log.text(**args)
        assert expected in str(err.value), args


def test_the_decision_log_resource_takes_filters(tmp_path: Path) -> None:
    srv = MonitoredServer(RunSpec(horizon=60), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(srv.server) as c:
            for phase, why in (("P3", "E2 queue"), ("P1", "emv1")):
                await c.call_tool("set_phase", {"junction_id": "J", "phase_id": phase})
                await c.call_tool(
                    "justify_decision_logic",
                    {"junction_id": "J", "phase_id": phase, "explanation": why},
                )
                await c.call_tool("step", {"seconds": 10})

            async def read(query: str) -> str:
                return (await c.read_resource(f"lalight://decision-log{query}")).contents[0].text

            texts = [await read(q) for q in ("", "?source=justify", "?junction=J&limit=1")]
            with pytest.raises(MCPError) as bad:
                await read("?source=oracle")
            templates = (await c.list_resource_templates()).resource_templates
            return texts, bad.value.error, templates

    (everything, justified, newest), bad, templates = anyio.run(go)
    assert len(everything.splitlines()) == 4  # set_phase and justify, twice (J held)
    explained = [json.loads(line)["explanation"] for line in justified.splitlines()]
    assert explained == ["E2 queue", "emv1"]
    head, entries = _entries(newest)
    assert head == {"matched": 4, "shown": 1}
    assert [(e["source"], e["phase_id"], e["time"]) for e in entries] == [("justify", "P1", 10)]
    assert bad.code == INVALID_PARAMS
    assert "valid: set_phase, justify, autopilot" in bad.message
    [template] = [t for t in templates if t.uri_template.startswith("lalight://decision-log")]
    for name in ("junction", "source", "since", "limit"):
        assert name in template.uri_template and name in (template.description or "")


@needs_shared("ingolstadt21")
def test_the_scenario_resource_is_small_on_a_big_map(tmp_path: Path) -> None:
    srv = _city(tmp_path)

    async def go() -> str:
        async with Client(srv.server) as c:
            return (await c.read_resource("lalight://scenario")).contents[0].text

    text = anyio.run(go)
    assert len(text) <= 8_000, len(text)  # was 46 KB: every junction's layout, indented
    scenario = json.loads(text)
    assert scenario["scenario"]["network"] == "ingolstadt21"
    junctions = scenario["junctions"]
    assert len(junctions) == 21 and any(len(j["sumo_id"]) > 100 for j in junctions.values())
    for j in junctions.values():
        phases, movements = j["phases"], j["movements"]
        assert list(phases) == [f"P{k}" for k in range(1, len(phases) + 1)]
        # every movement a phase greens is listed under its approach edge
        for movement in " ".join(phases.values()).split():
            edge, direction = movement.rsplit("-", 1)
            assert direction in {m[0] for m in movements[edge].split()}, movement


@needs_shared("ingolstadt21")
def test_load_scenario_keeps_the_served_network_and_horizon_and_takes_its_name(
    tmp_path: Path,
) -> None:
    srv = _city(tmp_path)

    async def go() -> list[dict]:
        async with Client(srv.server) as c:
            loads = [{"scenario": "emv"}, {"network": "ingolstadt21", "seed": 2}]
            replies = [await c.call_tool("load_scenario", {**a, "detail": True}) for a in loads]
            assert not any(r.is_error for r in replies), [r.content[0].text for r in replies]
            return [r.structured_content for r in replies]

    emv, named = anyio.run(go)
    assert (emv["network"], emv["scenario"], emv["horizon"]) == ("ingolstadt21", "emv", 60)
    assert (named["network"], named["seed"], named["horizon"]) == ("ingolstadt21", 2, 60)
    assert len(named["junctions"]) == 21


@needs_shared("ingolstadt21")
def test_only_the_advisors_usable_on_the_served_network_are_offered(tmp_path: Path) -> None:
    srv = _city(tmp_path)

    async def go():
        async with Client(srv.server) as c:
            tools = {t.name: t for t in (await c.list_tools()).tools}
            asked = await c.call_tool(
                "get_auxiliary_decision", {"junction_id": "L12", "advisor": "presslight"}
            )
            return tools["get_auxiliary_decision"].input_schema, asked

    schema, asked = anyio.run(go)
    offered = schema["properties"]["advisor"]["enum"]  # null, its default, is left out
    assert offered == [
        "fixed_time",
        "webster",
        "sotl",
        "max_pressure",
        "max_wave",
        "unitsa",
        "auto",
    ]
    assert asked.is_error and '"max_wave", "unitsa", "auto"' in asked.content[0].text


def _prompt(tmp_path: Path, name: str, args: dict[str, str]) -> tuple[str, list[str], str]:
    """Prompt ``name`` on four_way, the prompts listed and the server's instructions."""
    srv = MonitoredServer(RunSpec(horizon=60), ServerSettings(out_dir=tmp_path))

    async def go() -> tuple[str, list[str]]:
        async with Client(srv.server) as c:
            listed = [p.name for p in (await c.list_prompts()).prompts]
            return (await c.get_prompt(name, args)).messages[0].content.text, listed

    text, listed = anyio.run(go)
    return " ".join(text.split()), listed, srv.server.instructions or ""


def test_the_junction_prompt_leaves_normal_traffic_to_the_autopilot(tmp_path: Path) -> None:
    one, _, _ = _prompt(tmp_path, "la_light", {"junction_id": "J"})
    assert "follow it" not in one  # it said: in normal traffic follow it (the advisor)
    assert "in normal traffic leave the junction to it (do not set_phase it)" in one
    assert "sotl+emergency (auto), calibrated best on this map, with emergency service" in one


def test_a_network_prompt_supervises_every_light_beside_the_autopilot(tmp_path: Path) -> None:
    every, listed, instructions = _prompt(tmp_path, "la_light_network", {})
    assert listed == ["la_light", "la_light_network"]
    assert "la_light_network" in instructions
    for part in (
        *PROMPT_SECTIONS,
        "get_network_situation",
        '"approaching" or "left"',
        "set_phase(..., hold_s=N) or until_left=<vehicle>",
        "do not set_phase it",
        '{"junction_id": "<name>", "phase_id": "P<n>", "explanation"',
    ):
        assert part in every, part
    assert len(every) < 3_000  # it costs tokens at every turn
