"""Emergency vehicles followed through the lights of their routes: approaching and left once
per light, an ETA from the queue and the speed, the lights ahead, holds that last until a
vehicle has left."""

from __future__ import annotations

import multiprocessing
import statistics
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import anyio
from mcp import Client

from benchmarks.emergency_tracking import check, eta_errors, follow, percentile
from server.app import build_server
from server.settings import ServerSettings
from server.situation_models import EmergencyInfo
from sumo_runtime.emergency_route import arrival_eta, lights_on_route
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.situation import ApproachingEmergency

from .conftest import needs_shared, shared_config
from .test_decision_checks import JUNCTION

CITY_LIMIT = 13.89  # m/s, 50 km/h
ACCEL = 2.6  # m/s², SUMO's default passenger car


def test_a_light_over_several_nodes_is_crossed_once() -> None:
    # L controls two nodes joined by the inner edge "in"; K is a light after it
    movements = {("a", "in"): ("L", "a-s"), ("in", "b"): ("L", "in-s"), ("b", "c"): ("K", "b-l")}
    lights = lights_on_route(["a", "in", "b", "c"], movements)
    assert [(x.light, x.movement, x.arrive, x.leave) for x in lights] == [
        ("L", "a-s", 0, 2),
        ("K", "b-l", 2, 3),
    ]


def test_the_eta_counts_the_queue_ahead_and_the_speed() -> None:
    # the replies the issue quotes, and what they said
    queued = arrival_eta(54.0, 0.0, CITY_LIMIT, ACCEL, queued=7, red_s=0.0)
    assert queued >= 2 + 7 * 2 > 4  # "54 m, stopped behind 7 veh, ETA 4 s"
    crawling = arrival_eta(32.0, 1.0, CITY_LIMIT, ACCEL, queued=4, red_s=0.0)
    assert crawling >= 2 + 4 * 2 > 2  # "32 m, 1 m/s, 4 veh ahead, ETA 2 s"
    cruising = arrival_eta(168.0, 13.0, CITY_LIMIT, ACCEL, queued=0, red_s=0.0)
    assert 168 / 13.0 - 0.1 < cruising < 20  # "168 m, 13 m/s … ETA 8 s"
    # its light red for 6 s more: no earlier than that green
    assert arrival_eta(10.0, 10.0, CITY_LIMIT, ACCEL, queued=0, red_s=6.0) == 6.0


def test_a_vehicle_waiting_at_the_light_before_says_where_it_is() -> None:
    # the issue: "h3531c1:3 on 136436466-s 53 m via 30624898" while it was 38 m before
    # 30624898 on 315358251#1
    e = ApproachingEmergency(
        "emv4",
        "E2-s",
        53.0,
        0.0,
        3.7,
        lane="315358251#1_0",
        via="cluster_12_34",
        edge="315358251#1",
        via_distance=38.0,
        clear=3.7,
    )
    text = EmergencyInfo.of(e, JUNCTION, {JUNCTION.id: "J", "cluster_12_34": "L2"}).to_text()
    assert text.startswith("EMERGENCY emv4 for E2-s 53 m via L2 (on 315358251#1, 38 m before it)")
    assert " on E2-s" not in text


@needs_shared("ingolstadt21")
def test_ingolstadt21_emergency_vehicles_are_told_as_they_really_go() -> None:
    """Seeds 1-3, 1,800 s, every light held for each vehicle from its "approaching" until
    its "left": each "left" after the vehicle cleared the light (SUMO's roads, second by
    second), none twice, each approach told 10 s ahead where the route gives that warning,
    and the ETAs within 3 s (median) and 10 s (90th percentile) of the real arrivals."""
    errors: list[float] = []
    config = str(shared_config("ingolstadt21"))
    # a process per seed: SUMO runs one simulation per process
    with ProcessPoolExecutor(3, mp_context=multiprocessing.get_context("spawn")) as pool:
        runs = pool.map(follow, [config] * 3, (1, 2, 3), [1800.0] * 3, [True] * 3)
        for seed, f in zip((1, 2, 3), runs, strict=True):
            assert len(f.crossings) > 50 and len(f.events) >= 2 * len(f.crossings) - 2, seed
            assert check(f) == [], seed
            errors += [abs(e) for e in eta_errors(f)]
    assert statistics.median(errors) <= 3.0, statistics.median(errors)
    assert percentile(errors, 0.9) <= 10.0, percentile(errors, 0.9)


async def _call(c: Client, tool: str, **args) -> dict:
    reply = await c.call_tool(tool, {**args, "detail": True})
    assert not reply.is_error, reply.content[0].text
    return reply.structured_content


def test_a_hold_lasts_until_its_time_and_says_so(tmp_path: Path) -> None:
    server = build_server(RunSpec(horizon=300), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(server) as c:
            held = await _call(c, "set_phase", junction_id="J", phase_id="P2", hold_s=22)
            listed = (await c.call_tool("list_junctions", {})).content[0].text
            steps = [await _call(c, "step") for _ in range(6)]  # 5 s each
            after = (await c.call_tool("list_junctions", {})).content[0].text
            return held, listed, steps, after

    held, listed, steps, after = anyio.run(go)
    assert "J is yours until t=22" in held["holds"]
    assert "held P2" in listed and "until t=22" in listed
    # before: the autopilot took the junction back after the first step; now from the
    # first decision interval past t=22
    assert [s["autopilot_drove"] for s in steps[:5]] == [[], [], [], [], []]
    assert "hold on J ended: t=22 reached" in steps[5]["new_events"]
    assert steps[5]["autopilot_drove"] == ["J"] and "held" not in after


def test_a_hold_until_an_emergency_vehicle_has_left(tmp_path: Path) -> None:
    server = build_server(RunSpec(scenario="emv", horizon=900), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(server) as c:
            wrong = await c.call_tool(
                "set_phase", {"junction_id": "J", "phase_id": 1, "until_left": "nobody"}
            )
            events: list[str] = []
            while not any(e.endswith(" approaching J") for e in events):
                events = (await _call(c, "step"))["new_events"]
            vehicle = next(e for e in events if e.endswith(" approaching J")).split()[0]
            situation = await _call(c, "get_junction_situation", junction_id="J")
            ev = next(e for e in situation["emergency_vehicles"] if e["vehicle"] == vehicle)
            phase = ev["freed_by"][0]
            held = await _call(c, "set_phase", junction_id="J", phase_id=phase, until_left=vehicle)
            drove, states = [], []
            while True:
                step = await _call(c, "step")
                drove.append("J" in step["autopilot_drove"])
                states.append((await _call(c, "get_phase_id", junction_id="J"))["phase_id"])
                if f"{vehicle} left J" in step["new_events"]:
                    break
            after = await _call(c, "step")
            return wrong, vehicle, ev, phase, held, drove, states, after

    wrong, vehicle, ev, phase, held, drove, states, after = anyio.run(go)
    assert wrong.is_error
    assert "until_left: 'nobody' is no emergency vehicle with J ahead" in wrong.content[0].text
    assert ev["then"] == [] and ev["eta_s"] is not None  # the only light of four_way
    assert f"until {vehicle} has left" in held["holds"]
    assert len(drove) > 1 and not any(drove)  # one call held it over several steps
    assert set(states) == {phase}
    assert f"hold on J ended: {vehicle} left" in after["new_events"]
    assert "J" in after["autopilot_drove"]
