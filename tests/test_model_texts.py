"""The compact texts carry every fact their tool's description promises (detail=true adds
only structure), and the times get_phase_id and set_phase report agree."""

from __future__ import annotations

import copy
import random
from pathlib import Path

import anyio
import pytest
from mcp import Client
from pydantic import TypeAdapter, ValidationError

from server.control_models import MetricsReport
from server.decision_models import ActionOption, AvailableActions
from server.perception_models import IntersectionLayout, MovementLayout, PhaseState
from server.settings import ServerSettings
from server.tool_arguments import PhaseId
from sumo_runtime.interlock import InterlockConfig, SignalInterlock
from sumo_runtime.run_spec import RunSpec

from .server_helpers import MonitoredServer

METRICS = {
    "att": 85.2,
    "awt": 14.1,
    "aett": 80.0,
    "aewt": 9.0,
    "vehicles": 120,
    "emergency_vehicles": 2,
    "finished": 100,
    "unfinished": 20,
    "stuck_vehicles": 0,
    "stuck_emergency": 0,
    "longest_stop": 40.0,
    "stuck_share": 0.0,
    "delay": 31.25,
}


def option(
    phase: str,
    movements: list[str],
    blocked: list[str],
    *,
    at: float = 308.0,
    full: bool = False,
    current: bool = False,
) -> ActionOption:
    return ActionOption(
        phase_id=phase,
        movements=movements,
        blocked_movements=blocked,
        fully_blocked=full,
        earliest_green=at,
        current=current,
    )


def test_available_actions_text_names_the_blocked_movements() -> None:
    actions = AvailableActions(
        junction_id="J",
        time=300.0,
        actions=[
            option("P1", ["E1-s", "E3-s"], [], at=120.0, current=True),
            option("P2", ["E1-l", "E3-l"], ["E1-l"]),
            option("P3", ["E2-s", "E4-s"], ["E2-s", "E4-s"], full=True),
        ],
    )
    # before: "P2 (E1-l + E3-l) from t=308", the block only in the JSON
    assert actions.to_text().splitlines() == [
        "P1 (E1-s + E3-s) from t=120 CURRENT",
        "P2 (E1-l + E3-l; blocked: E1-l) from t=308",
        "P3 (E2-s + E4-s) from t=308 ALL BLOCKED",
    ]


def test_metrics_text_says_whether_final_and_how_many_trips_finished() -> None:
    live = MetricsReport(time=600.0, final=False, **METRICS).to_text()
    # before: "t=600: ATT 85.2 s, ... over 120 vehicles", live and final read alike
    assert live == (
        "t=600 so far (final at the horizon): ATT 85.2 s, AWT 14.1 s over 120 vehicles "
        "(100 finished, 20 running); AETT 80.0 s, AEWT 9.0 s over 2 emergency vehicles; "
        "delay 31.2 s"
    )
    stuck = {"stuck_vehicles": 3, "stuck_emergency": 1, "longest_stop": 420.0}
    final = MetricsReport(
        time=900.0,
        final=True,
        **(METRICS | stuck | {"stuck_share": 0.35}),
        stuck_at=[("J", 3)],
    ).to_text()
    assert final.startswith("t=900 final (SUMO trip records): ")
    assert "(100 finished, 20 unfinished)" in final
    assert final.endswith(
        "; 3 stuck (1 emergency; longest stop 420 s, 35% of all waiting), most at J (3)"
    )


def test_layout_text_says_what_each_movement_feeds() -> None:
    layout = IntersectionLayout(
        junction_id="J",
        movements={
            "E1-r": MovementLayout(
                direction="r",
                number_of_lanes=1,
                lanes=["E1_0"],
                feeds=["-E4"],
                permissive=True,
                shares_lane_with=["E1-s"],
            ),
            "E1-s": MovementLayout(
                direction="s",
                number_of_lanes=2,
                lanes=["E1_0", "E1_1"],
                feeds=["-E3", "-E3b"],
                permissive=False,
                shares_lane_with=[],
            ),
        },
    )
    # before: "E1-s: s, 2 lane(s)", the outgoing edges only in the JSON
    assert layout.to_text().splitlines() == [
        "E1-r: r, 1 lane(s) to -E4 (permissive), lane shared with E1-s",
        "E1-s: s, 2 lane(s) to -E3, -E3b",
    ]


def test_phase_state_times_are_those_set_phase_reports() -> None:
    """At every second of a run with random requests, the green a request for any phase
    would report (tried on a copy) is the state's green_at for the phase shown or switched to
    and its next_green_at for every other; the text says both."""
    rng = random.Random(7)
    il = SignalInterlock(["GGrr", "rrGG", "rGrG"], InterlockConfig(yellow=3, all_red=1))
    for now in range(200):
        il.advance(float(now))
        state = PhaseState.of("J", il, float(now))
        for phase in range(il.num_phases):
            result = copy.deepcopy(il).request(phase, float(now))
            expected = state.green_at if phase == il.phase else state.next_green_at
            assert result.green_at == expected, (now, phase, result, state)
        text = state.to_text()
        assert f"(another phase green at t={state.next_green_at:g})" in text
        if state.in_yellow:
            assert f"(yellow/all-red), green at t={state.green_at:g}" in text
        if rng.random() < 0.3:
            il.request(rng.randrange(il.num_phases), float(now))


def test_phase_state_in_yellow_says_when_its_green_starts() -> None:
    """The issue's case: set_phase said green at t=1503 and get_phase_id, asked at once,
    only said earliest switch t=1508 (the minimum green of that green ending)."""
    il = SignalInterlock(["GGrr", "rrGG", "rGrG"], InterlockConfig(yellow=3))
    il.advance(1500.0)
    applied = il.request(1, 1500.0)
    assert applied.status == "applied" and applied.green_at == 1503
    text = PhaseState.of("J", il, 1500.0).to_text()
    assert text == (
        "changing to P2 (yellow/all-red), green at t=1503; earliest switch t=1508 "
        "(another phase green at t=1511)"
    )
    assert il.request(2, 1500.0).green_at == 1511


def test_one_phase_signal_has_no_other_green() -> None:
    state = PhaseState.of("J", SignalInterlock(["GG"], InterlockConfig()), 10.0)
    assert state.next_green_at is None and state.green_at == 0
    assert state.to_text() == "P1 green for 10 s; earliest switch t=10"


def test_phase_number_zero_is_refused_by_the_schema() -> None:
    """A bare number n means Pn, so numbers start at 1 (P0 never exists)."""
    phase_id = TypeAdapter(PhaseId)
    assert phase_id.validate_python(1) == 1
    with pytest.raises(ValidationError):
        phase_id.validate_python(0)


def test_a_client_sees_phase_zero_refused_and_the_times_agree(tmp_path: Path) -> None:
    srv = MonitoredServer(RunSpec(horizon=60), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(srv.server) as c:
            listed = {t.name: t for t in (await c.list_tools()).tools}
            zero = await c.call_tool("set_phase", {"junction_id": "J", "phase_id": 0})
            await c.call_tool("step", {"seconds": 10})
            applied = await c.call_tool("set_phase", {"junction_id": "J", "phase_id": 2})
            state = await c.call_tool("get_phase_id", {"junction_id": "J"})
            other = await c.call_tool(
                "set_phase", {"junction_id": "J", "phase_id": "P3", "detail": True}
            )
            return listed["set_phase"], zero, applied, state, other

    tool, zero, applied, state, other = anyio.run(go)
    number = tool.input_schema["properties"]["phase_id"]["anyOf"][1]
    assert number["minimum"] == 1
    # before: the schema allowed 0, then the call failed with "junction J has no phase '0'"
    assert zero.is_error and zero.content[0].text.startswith(
        "set_phase: phase_id=0 is not valid; expected"
    )
    assert "an integer from 1 to 999" in zero.content[0].text
    assert applied.content[0].text.startswith("P2 applied (green at t=13)")
    assert state.content[0].text.startswith("changing to P2 (yellow/all-red), green at t=13;")
    green_at = other.structured_content["green_at"]
    assert other.structured_content["status"] == "deferred"
    assert f"(another phase green at t={green_at:g})" in state.content[0].text
    assert srv.violations == []
