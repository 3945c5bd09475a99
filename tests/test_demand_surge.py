"""Demand surges (scenario part ``surge``): planned within their bounds, leaving the other
kinds' events alone; in a run, copies of the vehicles that pass the approach, told in the
situation, the step's events and the prompt; weighed by the rule reasoner."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from server.prompt import network_prompt
from sumo_runtime.event_kinds.demand_surge import SURGE_DURATION, SURGE_FACTOR
from sumo_runtime.events import SCENARIOS_HELP, build_schedule, parse_scenario
from sumo_runtime.interlock import InterlockConfig
from sumo_runtime.network_file import load_network
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.scenarios import BUNDLED
from sumo_runtime.situation import junction_situation

from .test_agent_parts import decide, snapshot

FOUR = load_network(BUNDLED["four_way"].net_file)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_surges_are_planned_within_bounds_and_leave_the_other_kinds_alone(seed: int) -> None:
    assert parse_scenario("emv+surge") == {"emv", "surge"} and "surge" in SCENARIOS_HELP
    with_surge = build_schedule(FOUR, "emv+rbi+so+surge", seed, 3600.0, driven={"E1", "E2"})
    without = build_schedule(FOUR, "emv+rbi+so", seed, 3600.0, driven={"E1", "E2"})
    assert with_surge.incidents == without.incidents and with_surge.outages == without.outages
    surges = with_surge.planned["surge"]
    assert (
        surges == build_schedule(FOUR, "surge", seed, 3600.0, driven={"E1", "E2"}).planned["surge"]
    )
    assert len(surges) == 2  # one per half hour
    spans = sorted((s.start, s.end) for s in surges)
    assert all(a[1] <= b[0] for a, b in zip(spans, spans[1:], strict=False))
    for s in surges:
        assert SURGE_DURATION[0] <= s.end - s.start <= SURGE_DURATION[1] + 1
        assert SURGE_FACTOR[0] <= s.factor <= SURGE_FACTOR[1]
        assert s.edge in {"E1", "E2"}  # only where the demand drives
        assert set(s.movements) == {m.id for m in FOUR.junctions["J"].movements if m.edge == s.edge}
    assert with_surge.to_json()["demand_surges"][0]["factor"] == surges[0].factor
    assert without.to_json()["demand_surges"] == []


def _run(scenario: str, folder: Path) -> tuple[list[list[str]], list[str], int, list, list]:
    """(the situation's surge texts each 10 s, the copies seen on the road, departures, the
    step's notes, the trips SUMO reports)"""
    prepared = prepare_run(RunSpec(scenario=scenario, seed=2, horizon=1200), folder)
    told, copies, notes = [], set(), []
    with prepared.simulation() as sim:
        while not sim.done:
            report = sim.step(10)
            notes += report.notes
            told.append([e.text for e in junction_situation(sim, "J").events])
            for v in sim.sumo.vehicle.getIDList():
                if v.startswith("surge0."):
                    copies.add(v)
                    surge = prepared.schedule.planned.get("surge", [None])[0]
                    assert surge.edge in sim.sumo.vehicle.getRoute(v)
        departed = sim.departed
    trips = ET.parse(folder / "tripinfo.xml").getroot().findall("tripinfo")
    return told, sorted(copies), departed, notes, trips


def test_a_surge_copies_the_vehicles_passing_its_approach_and_is_told(tmp_path: Path) -> None:
    told, copies, departed, notes, trips = _run("surge", tmp_path / "surge")
    plain_told, plain_copies, plain_departed, plain_notes, _ = _run("normal", tmp_path / "normal")
    surge = build_schedule(FOUR, "surge", 2, 1200.0).planned["surge"][0]
    assert plain_copies == [] and plain_notes == [] and not any(plain_told)
    # on four_way an approach is where its vehicles enter: (factor - 1) more for each one
    # that departs from it in the surge, give or take the draws
    made = {t.get("id") for t in trips if t.get("id").startswith("surge0.")}
    passing = sum(
        t.get("id") not in made
        and t.get("departLane").startswith(f"{surge.edge}_")
        and surge.start <= float(t.get("depart")) < surge.end
        for t in trips
    )
    assert set(copies) <= made
    extra = surge.factor - 1
    spread = 4 * (passing * extra * (1 - extra)) ** 0.5 + 5
    assert len(made) == pytest.approx(extra * passing, abs=spread), (len(made), passing)
    assert departed - plain_departed > 0.8 * len(copies) > 0
    for k, texts in enumerate(told):
        time = 10.0 * (k + 1)
        expected = [
            f"demand surge on {surge.edge}: arrivals x{surge.factor:g} until t={surge.end:g}"
        ]
        assert texts == (expected if surge.start <= time < surge.end else [])
    assert notes == [
        ("J", f"demand surge surge0 began on {surge.edge}"),
        ("J", f"demand surge surge0 ended on {surge.edge}"),
    ]


def test_the_reasoner_names_a_surge_and_leaves_it_to_the_advisor() -> None:
    surge = {"kind": "surge", "text": "demand surge on E1", "movements": ["E1-s", "E1-l"]}
    snap = snapshot({"E1-l": 4, "E2-s": 6}, phase="P1")
    snap["situation"]["events"] = [{**surge, "weight": 2.0}]
    for advised in ("P3", "P1"):  # a switch or a hold of the advisor's
        decision, _ = decide(snap, aux_phase=advised)
        assert decision.phase_id == advised
        assert decision.explanation.startswith("demand surge on E1: left to the advisor")
    # beside a failed sensor it is named too
    failing = snapshot({"E1-l": 4, "E2-s": 6}, phase="P1", failed=("E4-s",))
    failing["situation"]["events"] = [{**surge, "weight": 2.0}]
    assert "demand surge on E1" in decide(failing, aux_phase="P3")[0].explanation


def test_the_prompt_explains_surges_in_a_run_that_has_them() -> None:
    prompt = network_prompt(["J"], InterlockConfig(), "max_pressure", {"emv", "surge"})
    assert '6. A demand surge ("surge" under events)' in prompt
    assert "demand surge" not in network_prompt(["J"], InterlockConfig(), "max_pressure", {"emv"})
