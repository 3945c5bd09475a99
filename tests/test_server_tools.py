from __future__ import annotations

import functools
import json
from pathlib import Path

import anyio
import pytest
from mcp import Client

from advisors.controller import AdvisorController
from benchmarks.mcp_latency import follow_max_pressure
from server.settings import ServerSettings
from sumo_runtime.controller_loop import run_to_horizon
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec

from .server_helpers import PROMPT_SECTIONS, READ_ONLY, TOOLS, MonitoredServer


def run_async(fn):
    return anyio.run(fn)


def test_tool_list_is_complete_described_and_small(tmp_path: Path) -> None:
    srv = MonitoredServer(RunSpec(horizon=60), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(srv.server) as c:
            listed = await c.list_tools()
            schemas = (await c.read_resource("lalight://schemas")).contents[0].text
            return listed, json.loads(schemas)

    listed, schemas = run_async(go)
    tools = listed.tools
    assert [t.name for t in tools] == list(TOOLS)
    for t in tools:
        for part in ("Description:", "Input:", "Output:", "Example:"):
            assert part in t.description, (t.name, part)
        # results are text unless detail is asked for: their schemas are listed once, apart
        assert t.output_schema is None and schemas[t.name].get("properties"), t.name
        assert "detail" in t.input_schema["properties"], t.name
        assert "title" not in json.dumps(t.input_schema), t.name
        assert t.annotations is not None
        assert t.annotations.read_only_hint is (t.name in READ_ONLY), t.name
    size = len(listed.model_dump_json(by_alias=True, exclude_none=True))
    assert size <= 11_500, size  # the budget
    by_name = {t.name: t for t in tools}
    step_schema = by_name["step"].input_schema["properties"]["seconds"]
    assert '"maximum": 3600' in str(step_schema).replace("'", '"')


class _Recorded:
    """Calls a tool with detail, asserting it answers without error; keeps each result."""

    def __init__(self, client: Client):
        self.client = client
        self.out: dict = {}

    async def __call__(self, name: str, **args: object) -> dict:
        r = await self.client.call_tool(name, {**args, "detail": True})
        assert not r.is_error, (name, r.content[0].text)
        self.out[name] = r
        return r.structured_content


async def _perceive_and_consult(call: _Recorded) -> None:
    """The perception and decision-support tools, at t=700."""
    layout = await call("get_intersection_layout", junction_id="J")
    assert layout["movements"]["E1-s"] == {
        "direction": "s",
        "number_of_lanes": 2,
        "lanes": ["E1_0", "E1_1"],
        "feeds": ["-E3"],
        "permissive": False,
        "shares_lane_with": ["E1-r"],  # the right turn uses its outer lane
    }
    phases = await call("get_signal_phase_structure", junction_id="J")
    assert phases["phases"]["P2"] == ["E1-l", "E3-l"]
    await call("step", seconds=700)
    occ = await call("get_occupancy", junction_id="J")
    assert set(occ["occupancy"]) == set(layout["movements"])
    await call("get_queue_length", junction_id="J")
    state = await call("get_phase_id", junction_id="J")
    assert state["phase_id"] in phases["phases"]
    sit = await call("get_junction_situation", junction_id="J")
    assert sit["time"] == 700
    aux = await call("get_auxiliary_decision", junction_id="J", advisor="webster")
    assert aux["phase_id"] in phases["phases"] and aux["rationale"]
    acts = await call("get_available_actions", junction_id="J")
    assert [a["phase_id"] for a in acts["actions"]] == ["P1", "P2", "P3", "P4"]


async def _check_decide_and_control(call: _Recorded) -> None:
    """The evaluation and control tools, the decision log, the prompt and the metrics."""
    ok = await call(
        "evaluate_action_feasibility",
        junction_id="J",
        decision='Decision: {"phase_id": "P3", "explanation": "queue"}',
    )
    assert ok["feasible"] and ok["phase_id"] == "P3"
    bad = await call("evaluate_action_feasibility", junction_id="J", decision='{"phase_id": "P7"}')
    assert not bad["feasible"] and len(bad["problems"]) == 1 and bad["warnings"]
    just = await call(
        "justify_decision_logic",
        junction_id="J",
        phase_id="P3",
        explanation="E2 through queue is longest",
    )
    assert just["serves"] == ["E2-s", "E4-s"] and just["recorded"]
    res = await call("set_phase", junction_id="J", phase_id=3)
    assert res["status"] in ("applied", "kept", "deferred") and res["phase_id"] == "P3"
    snap = await call("get_junction_snapshot", junction_id="J")
    assert snap["phase"]["phase_id"] == "P3"
    await call("step")
    live = await call("get_metrics")
    assert not live["final"] and live["vehicles"] > 100
    log = (await call.client.read_resource("lalight://decision-log")).contents[0].text
    assert '"source": "justify"' in log and '"source": "set_phase"' in log
    prompt = (await call.client.get_prompt("la_light", {"junction_id": "J"})).messages[0]
    for part in (*PROMPT_SECTIONS, "P1: E1-s + E3-s"):
        assert part in prompt.content.text
    await call("step", seconds=195)
    final = await call("get_metrics")
    assert final["final"] and final["emergency_vehicles"] >= 1


async def _every_tool(srv: MonitoredServer) -> dict:
    async with Client(srv.server) as c:
        call = _Recorded(c)
        await _perceive_and_consult(call)
        await _check_decide_and_control(call)
    return call.out


@pytest.mark.slow
def test_every_tool_answers_on_four_way(tmp_path: Path) -> None:
    spec = RunSpec(scenario="emv+rbi+so", horizon=900)
    srv = MonitoredServer(spec, ServerSettings(out_dir=tmp_path))
    out = run_async(functools.partial(_every_tool, srv))
    # compact text renderings, not JSON dumps
    assert out["get_occupancy"].content[0].text.startswith("E1-r: ")
    occupancy = out["get_occupancy"]
    failed = [m for m, v in occupancy.structured_content["occupancy"].items() if v < 0]
    for movement in failed:  # a failed sensor renders as the paper's -100%
        assert f"{movement}: -100%" in occupancy.content[0].text
    assert srv.violations == []


@pytest.mark.parametrize(
    "name, args, expected",
    [
        ("get_occupancy", {"junction_id": "nope"}, "valid junction ids: J"),
        ("set_phase", {"junction_id": "J", "phase_id": "P9"}, "valid: P1, P2, P3, P4"),
        ("set_phase", {"junction_id": "J", "phase_id": "left"}, "not of the form P<n>"),
        (
            "step",
            {"seconds": 5000},
            "step: seconds=5000 is not valid; expected an integer from 1 to 3600",
        ),
        ("step", {"seconds": 120}, "only 60 s remain"),
        ("get_auxiliary_decision", {"junction_id": "J", "advisor": "oracle"}, "max_pressure"),
        ("load_scenario", {"network": "/etc/passwd"}, "valid: four_way, shanghai, three_way"),
        ("load_scenario", {"network": "four_way", "scenario": "fog"}, "valid: normal, emv"),
    ],
)
def test_user_mistakes_are_clear_tool_errors(name, args, expected, tmp_path: Path) -> None:
    srv = MonitoredServer(RunSpec(horizon=60), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(srv.server) as c:
            r = await c.call_tool(name, args)
            after = await c.call_tool("get_phase_id", {"detail": True, "junction_id": "J"})
            return r, after

    r, after = run_async(go)
    assert r.is_error
    assert expected in r.content[0].text
    assert r.content[0].text != f"Error executing tool {name}"  # not the sanitized message
    assert not after.is_error and after.structured_content["time"] == 0  # untouched


def test_mcp_driven_run_reproduces_in_process_run(tmp_path: Path) -> None:
    """Ten simulated minutes driven purely by MCP calls equal the in-process advisor run."""
    horizon = 600
    srv = MonitoredServer(
        RunSpec(scenario="emv+so", seed=3, horizon=horizon),
        ServerSettings(out_dir=tmp_path / "mcp", autopilot="fixed_time"),
    )

    async def go():
        async with Client(srv.server) as c:
            await follow_max_pressure(c)
            return (await c.call_tool("get_metrics", {"detail": True})).structured_content

    via_mcp = run_async(go)
    prepared = prepare_run(RunSpec(scenario="emv+so", seed=3, horizon=horizon), tmp_path / "direct")
    direct = run_to_horizon(
        prepared.simulation(), AdvisorController("max_pressure", prepared.network)
    )
    assert via_mcp.pop("final") is True and via_mcp.pop("time") == horizon
    assert via_mcp == direct.as_dict()
    assert srv.violations == []


def test_default_steps_end_exactly_at_an_odd_horizon(tmp_path: Path) -> None:
    srv = MonitoredServer(RunSpec(horizon=62), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(srv.server) as c:
            times = []
            while True:
                r = await c.call_tool("step", {"detail": True})
                assert not r.is_error, r.content[0].text
                times.append(r.structured_content["time"])
                if r.structured_content["done"]:
                    return times, (
                        await c.call_tool("get_metrics", {"detail": True})
                    ).structured_content

    times, metrics = run_async(go)
    assert times[-2:] == [60.0, 62.0] and metrics["final"]


def test_autopilot_keeps_a_deferred_client_request(tmp_path: Path) -> None:
    from sumo_runtime.interlock import InterlockConfig

    srv = MonitoredServer(
        RunSpec(horizon=120, interlock=InterlockConfig(min_green=15)),
        ServerSettings(out_dir=tmp_path, autopilot="fixed_time"),
    )

    async def go():
        async with Client(srv.server) as c:
            await c.call_tool("step", {"detail": True, "seconds": 5})
            r = await c.call_tool(
                "set_phase", {"detail": True, "junction_id": "J", "phase_id": "P3"}
            )
            assert r.structured_content["status"] == "deferred"
            # fixed_time (30 s greens) would keep P1 at t=10 and so cancel the request
            await c.call_tool("step", {"detail": True, "seconds": 15})
            return (
                await c.call_tool("get_phase_id", {"detail": True, "junction_id": "J"})
            ).structured_content

    state = run_async(go)
    assert state["phase_id"] == "P3" and not state["in_yellow"] and state["time"] == 20


def test_feasibility_survives_deeply_nested_json(tmp_path: Path) -> None:
    srv = MonitoredServer(RunSpec(horizon=60), ServerSettings(out_dir=tmp_path))
    decision = '{"phase_id": ' + "[" * 3000 + "]" * 3000 + "}"

    async def go():
        async with Client(srv.server) as c:
            return await c.call_tool(
                "evaluate_action_feasibility",
                {"detail": True, "junction_id": "J", "decision": decision},
            )

    r = run_async(go)
    assert not r.is_error and not r.structured_content["feasible"]
    assert "nested too deeply" in r.structured_content["problems"][0]


@pytest.mark.slow
def test_live_metrics_agree_with_the_final_ones(tmp_path: Path) -> None:
    srv = MonitoredServer(RunSpec(scenario="emv", horizon=1200), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(srv.server) as c:
            await c.call_tool("step", {"detail": True, "seconds": 1199})
            live = (await c.call_tool("get_metrics", {"detail": True})).structured_content
            await c.call_tool("step", {"detail": True, "seconds": 1})
            return live, (await c.call_tool("get_metrics", {"detail": True})).structured_content

    live, final = run_async(go)
    assert not live["final"] and final["final"]
    assert live["emergency_vehicles"] == final["emergency_vehicles"] >= 5
    assert abs(live["att"] - final["att"]) < 1.5 and abs(live["awt"] - final["awt"]) < 1.5
    assert abs(live["aewt"] - final["aewt"]) < 1.5
    assert abs(live["vehicles"] - final["vehicles"]) <= 3
