"""What a real LLM client met on the MCP surface, scripted: each trap once in memory and once
over Streamable HTTP (a server process of its own). Each test starts from load_scenario, so
one HTTP server serves them all."""

from __future__ import annotations

import json
from collections.abc import AsyncIterator, Callable
from contextlib import asynccontextmanager
from pathlib import Path
from typing import Any

import anyio
import httpx2
import pytest
from mcp import Client
from mcp.client.streamable_http import streamable_http_client
from mcp.shared.exceptions import MCPError
from mcp.types import INVALID_PARAMS

from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .conftest import needs_shared, shared_config
from .server_helpers import start_http_server

SCENARIO = {"network": "four_way", "scenario": "emv+rbi", "seed": 1, "horizon": 900}
TRANSPORTS = ["memory", pytest.param("http", marks=pytest.mark.slow)]


@pytest.fixture(scope="module")
def http_url():
    proc, url = start_http_server("--horizon", "900")
    yield url
    proc.terminate()
    proc.wait(timeout=20)


@pytest.fixture
def connect(request, tmp_path: Path) -> Callable[[], Any]:
    """An MCP client of the chosen transport, on a freshly loaded SCENARIO."""

    @asynccontextmanager
    async def open_client() -> AsyncIterator[Client]:
        if request.param == "memory":
            server = build_server(RunSpec(), ServerSettings(out_dir=tmp_path / "served"))
            async with Client(server) as c:
                yield await loaded(c)
        else:
            url = request.getfixturevalue("http_url")
            http = httpx2.AsyncClient(timeout=60)
            async with http, Client(streamable_http_client(url, http_client=http)) as c:
                yield await loaded(c)

    return open_client


async def loaded(c: Client) -> Client:
    assert not (await c.call_tool("load_scenario", SCENARIO)).is_error
    return c


async def data(c: Client, name: str, **args: Any) -> dict:
    r = await c.call_tool(name, {**args, "detail": True})
    assert not r.is_error, r.content[0].text
    return r.structured_content


async def text(c: Client, name: str, **args: Any) -> tuple[str, bool]:
    r = await c.call_tool(name, args)
    return r.content[0].text, bool(r.is_error)


def run(connect, script) -> Any:
    async def go():
        async with connect() as c:
            return await script(c)

    return anyio.run(go)


def log_entries(raw: str) -> list[dict]:
    return [json.loads(line) for line in raw.splitlines() if line.startswith("{")]


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_a_set_phase_holds_through_a_long_step_and_the_autopilot_resumes_after(connect) -> None:
    async def script(c: Client):
        await data(c, "step", seconds=10)
        held = await data(c, "set_phase", junction_id="J", phase_id="P3")
        long = await data(c, "step", seconds=120)
        state = await data(c, "get_phase_id", junction_id="J")
        after = await data(c, "step", seconds=60)
        log = (await c.read_resource("lalight://decision-log")).contents[0].text
        return held, long, state, after, log_entries(log)

    held, long, state, after, log = run(connect, script)
    # before: the autopilot took J over after the first 5 s interval of the step
    assert not [e for e in log if e["source"] == "autopilot" and 10 <= e["time"] < 130]
    assert state["phase_id"] == "P3"
    assert (
        "J is yours until the next step ends, then autopilot sotl+emergency (auto)" in held["holds"]
    )
    assert long["autopilot_drove"] == [] and long["autopilot_switches"] == []
    assert after["autopilot_drove"] == ["J"] and after["autopilot"] == "sotl+emergency (auto)"


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_the_autopilot_is_named_in_the_listing_the_resource_and_the_prompt(connect) -> None:
    async def script(c: Client):
        listing, _ = await text(c, "list_junctions")
        scenario = (await c.read_resource("lalight://scenario")).contents[0].text
        prompt = (await c.get_prompt("la_light", {"junction_id": "J"})).messages[0].content.text
        return listing, json.loads(scenario), prompt

    listing, scenario, prompt = run(connect, script)
    assert "autopilot sotl+emergency (auto) drives every junction not set before a step" in listing
    assert scenario["scenario"]["autopilot"] == "sotl+emergency (auto)"
    assert "driven by the autopilot (sotl+emergency (auto))" in prompt
    assert "no advisor sees emergency vehicles or incidents" in prompt
    assert "a failed sensor looks like an empty road to the pressure advisors" in prompt


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_a_replaced_pending_request_says_so_in_p_terms(connect) -> None:
    async def script(c: Client):
        await data(c, "step", seconds=10)
        first = await data(c, "set_phase", junction_id="J", phase_id="P2")
        during = await data(c, "set_phase", junction_id="J", phase_id="P3")
        replaced = await data(c, "set_phase", junction_id="J", phase_id="P4")
        return first, during, replaced

    first, during, replaced = run(connect, script)
    assert first["status"] == "applied"
    # before: "a transition to phase 1 is running" (0-based) and the P3 request vanished
    assert during["status"] == "deferred" and "a transition to P2 is running" in during["reason"]
    assert "replaces the queued request for P3" in replaced["reason"]
    for reply in (first, during, replaced):
        assert "phase 1" not in reply["reason"] and "phase 2" not in reply["reason"]


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_unknown_arguments_are_rejected_naming_the_valid_ones(connect) -> None:
    async def script(c: Client):
        stepped = await text(c, "step", junction_id="J")
        metrics = await text(c, "get_metrics", junk=1)
        state = await data(c, "get_phase_id", junction_id="J")
        return stepped, metrics, state

    (step_text, step_error), (metrics_text, metrics_error), state = run(connect, script)
    # before: step {"junction_id": "J"} stepped every junction
    assert step_error and step_text == (
        "step: unknown argument 'junction_id'; valid arguments: seconds, detail"
    )
    assert metrics_error and "unknown argument 'junk'" in metrics_text
    assert state["time"] == 0


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_a_boolean_is_not_a_phase_id(connect) -> None:
    async def script(c: Client):
        await data(c, "step", seconds=10)
        await data(c, "set_phase", junction_id="J", phase_id="P3")
        await data(c, "step", seconds=20)
        answers = [await text(c, "set_phase", junction_id="J", phase_id=b) for b in (True, False)]
        numbers = [await text(c, "step", seconds=True), await text(c, "load_scenario", seed=True)]
        assert all(error and "=true is not valid" in reply for reply, error in numbers), numbers
        return answers, await data(c, "get_phase_id", junction_id="J")

    answers, phase = run(connect, script)
    # before: true was read as 1, so P1, and switched the signal away from P3
    for (reply, error), shown in zip(answers, ("true", "false"), strict=True):
        assert error and reply.startswith(f"set_phase: phase_id={shown} is not valid; expected")
    assert phase["phase_id"] == "P3" and not phase["in_yellow"]


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_step_reports_emergency_vehicles_reaching_and_leaving_the_junction(connect) -> None:
    async def script(c: Client):
        events = []
        for _ in range(60):
            events += (await data(c, "step", seconds=10))["new_events"]
            if any(" left J" in e for e in events):
                break
        return events

    events = run(connect, script)
    arrived = [e.split()[0] for e in events if e.endswith(" approaching J")]
    left = [e.split()[0] for e in events if e.endswith(" left J")]
    assert arrived and left and left[0] in arrived


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_prompt_mistakes_are_invalid_params_with_one_line(connect) -> None:
    async def script(c: Client):
        errors = []
        for name, args in (
            ("la_light", {"junction_id": "nope"}),
            ("la_light", {"junction_id": "J", "extra": "x"}),
            ("no_such_prompt", {}),
        ):
            with pytest.raises(MCPError) as caught:
                await c.get_prompt(name, args)
            errors.append(caught.value.error)
        return errors

    unknown_junction, extra, unknown_prompt = run(connect, script)
    # before: each was -32603 Internal server error
    for error in (unknown_junction, extra, unknown_prompt):
        assert error.code == INVALID_PARAMS and "\n" not in error.message
    assert "unknown junction 'nope'; valid junction ids: J" in unknown_junction.message
    assert "unknown argument 'extra'; valid arguments: junction_id" in extra.message
    assert "unknown prompt 'no_such_prompt'; valid prompts: la_light" in unknown_prompt.message


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_type_errors_are_one_line_without_pydantic(connect) -> None:
    async def script(c: Client):
        return [
            await text(c, "step", seconds="ten"),
            await text(c, "set_phase", junction_id="J"),
            await text(c, "get_auxiliary_decision", junction_id="J", advisor="oracle"),
            await text(c, "load_scenario", seed=-1),
        ]

    answers = run(connect, script)
    for reply, error in answers:
        assert error and "\n" not in reply and "pydantic" not in reply, reply
    assert (
        answers[0][0]
        == 'step: seconds="ten" is not valid; expected an integer from 1 to 3600 or null'
    )
    assert answers[1][0] == "set_phase: missing required argument 'phase_id'"
    assert 'advisor="oracle" is not valid; expected one of "fixed_time", ' in answers[2][0]
    assert answers[3][0].startswith(
        "load_scenario: seed=-1 is not valid; expected an integer from 0"
    )


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_feasibility_takes_every_form_set_phase_takes(connect) -> None:
    async def script(c: Client):
        await data(c, "step", seconds=30)
        return [
            await data(c, "evaluate_action_feasibility", junction_id="J", decision=d)
            for d in (
                "P3",
                {"phase_id": "P3", "explanation": "queue"},
                '{"phase_id": 3, "explanation": "q"}',
            )
        ]

    bare, as_object, as_text = run(connect, script)
    for verdict in (bare, as_object, as_text):
        assert verdict["feasible"] and verdict["phase_id"] == "P3"
        assert verdict["green_at"] >= 30 and verdict["strands"] >= 0
    assert as_object["explanation"] == "queue" and bare["explanation"] is None


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_a_roadblock_is_reported_cleared_in_the_step_that_stops_showing_it(connect) -> None:
    async def script(c: Client):
        shown_before, checks = set(), []
        while True:
            stepped = await data(c, "step", seconds=1)
            if stepped["done"]:
                return checks
            situation = await data(c, "get_junction_situation", junction_id="J")
            shown = {b["incident"] for b in situation["blocked_movements"]}
            cleared = {e.split()[1] for e in stepped["new_events"] if e.endswith(" cleared")}
            # before: the block vanished from the situation a step before "cleared" came
            checks.append((shown_before - shown, cleared))
            shown_before = shown

    checks = run(connect, script)
    assert any(cleared for _, cleared in checks)
    for vanished, cleared in checks:
        assert vanished == cleared


def test_the_network_overview_is_small_when_nothing_is_wrong_and_names_trouble(
    tmp_path: Path,
) -> None:
    server = build_server(
        RunSpec(network="shanghai", scenario="emv", horizon=1800),
        ServerSettings(out_dir=tmp_path),
    )

    async def go():
        async with Client(server) as c:
            quiet = await c.call_tool("get_network_situation", {})
            for _ in range(120):
                busy = await data(c, "get_network_situation")
                if any("EMERGENCY" in line for line in busy["unusual"].values()):
                    return quiet, busy
                await data(c, "step", seconds=10)
            raise AssertionError("no emergency vehicle reached a junction in 1,200 s")

    quiet, busy = anyio.run(go)
    assert len(quiet.model_dump_json(by_alias=True, exclude_none=True)) < 1024
    assert quiet.content[0].text.startswith("t=0: all 18 junctions normal")
    assert busy["junctions"] == 18 and 1 <= len(busy["unusual"]) < 18


@pytest.mark.slow
@needs_shared("ingolstadt21")
def test_long_sumo_ids_get_short_names_accepted_beside_the_ids(tmp_path: Path) -> None:
    spec = RunSpec(network=str(shared_config("ingolstadt21")), horizon=60)
    server = build_server(spec, ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(server) as c:
            listed = (await data(c, "list_junctions"))["junctions"]
            long = next(j for j in listed if len(j["sumo_id"]) > 100)
            by_name = await data(c, "get_phase_id", junction_id=long["junction_id"])
            by_id = await data(c, "get_phase_id", junction_id=long["sumo_id"])
            return listed, long, by_name, by_id

    listed, long, by_name, by_id = anyio.run(go)
    assert len(listed) == 21 and all(len(j["junction_id"]) <= 12 for j in listed)
    assert long["junction_id"].startswith("L")
    assert by_name == by_id and by_name["junction_id"] == long["junction_id"]


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_a_snapshot_comes_once_and_small_and_marks_shared_lanes(connect) -> None:
    async def script(c: Client):
        await data(c, "step", seconds=60)
        plain = await c.call_tool("get_junction_snapshot", {"junction_id": "J"})
        queues, _ = await text(c, "get_queue_length", junction_id="J")
        detailed = await c.call_tool("get_junction_snapshot", {"junction_id": "J", "detail": True})
        return plain, queues, detailed

    plain, queues, detailed = run(connect, script)
    # before: every result came twice, text and structure, 2.4 KB for one snapshot
    assert plain.structured_content is None and len(plain.content) == 1
    assert len(plain.model_dump_json(by_alias=True, exclude_none=True)) <= 1024
    assert detailed.structured_content["queues"]["E1-r"]["shared_with"] == ["E1-s"]
    # the right turn shares the through lane: the reading says the vehicles are the same
    assert "E1-r:" in queues and "lane shared with E1-s" in queues


@pytest.mark.parametrize("connect", TRANSPORTS, indirect=True)
def test_a_whole_number_written_as_a_float_is_that_number(connect) -> None:
    """``step`` refused seconds=600.0, which models write; 60.5 is still no whole number."""

    async def script(c: Client):
        stepped = await data(c, "step", seconds=60.0)
        held = await data(c, "set_phase", junction_id="J", phase_id="P2", hold_s=30.0)
        return stepped, held, await text(c, "step", seconds=60.5)

    stepped, held, (half, error) = run(connect, script)
    assert stepped["time"] == 60 and "until t=90" in held["holds"]
    assert error and "seconds=60.5 is not valid" in half
