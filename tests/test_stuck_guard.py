"""Vehicles standing still for 300 s or more are counted and shown, never hidden."""

from __future__ import annotations

import json
from pathlib import Path

from server.control_models import MetricsReport
from sumo_runtime.controller_loop import run_to_horizon
from sumo_runtime.metrics import STUCK_AFTER, Metrics
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.run_summary import RunSummary
from sumo_runtime.situation import junction_situation
from sumo_runtime.static_program import StaticProgram


def test_a_signal_that_never_changes_leaves_stuck_vehicles(tmp_path: Path) -> None:
    prepared = prepare_run(RunSpec(horizon=500), tmp_path)
    with prepared.simulation() as sim:  # nobody requests a phase: P1 stays green for good
        sim.step(480)
        situation = junction_situation(sim, "J")
        live = sim.live_metrics()
        metrics = sim.close()
    assert situation.stuck and all(v.seconds >= STUCK_AFTER for v in situation.stuck)
    # only movements P1 does not serve hold vehicles that never moved
    stuck_movements = {v.movement for v in situation.stuck if v.movement}
    assert stuck_movements and not stuck_movements & {"E1-s", "E3-s"}
    assert live.stuck_vehicles > 0
    assert metrics.stuck_vehicles >= len(situation.stuck) and metrics.longest_stop >= 400
    assert 0 < metrics.stuck_share <= 1 and metrics.stuck_emergency == 0
    # every one of them stands at the one light, on its approaches or inside the junction
    assert metrics.stuck_at == (("J", metrics.stuck_vehicles),)
    assert live.stuck_at == (("J", live.stuck_vehicles),)
    report = MetricsReport(time=480.0, final=True, **metrics.as_dict())  # get_metrics' answer
    assert report.stuck_at == [("J", metrics.stuck_vehicles)]
    assert f"most at J ({metrics.stuck_vehicles})" in report.to_text()


def test_the_places_of_stuck_vehicles_survive_summary_json(tmp_path: Path) -> None:
    metrics = Metrics(400.0, 300.0, 0.0, 0.0, 50, 0, 20, 30, 12, 0, 900.0, 0.8, (("J", 9),))
    summary = RunSummary("four_way", "normal", "static", 1, 3600.0, metrics, 1, 0, 0.0, False)
    path = summary.write(tmp_path)
    assert RunSummary.read(path).metrics == metrics
    assert "lights with the most of them: J (9)" in summary.text()
    older = json.loads(path.read_text())
    del older["stuck_at"]  # a summary written before the places were
    path.write_text(json.dumps(older))
    assert RunSummary.read(path).metrics.stuck_at == ()


def test_a_stuck_vehicle_is_placed_at_the_light_of_its_lane() -> None:
    """Approach lanes by the light's detection zones; a lane inside a junction by its node,
    which on a cluster is not the light's name."""
    from sumo_runtime.lane_lights import LaneLights
    from sumo_runtime.network_file import load_network
    from sumo_runtime.scenarios import BUNDLED

    grid = load_network(BUNDLED["shanghai"].net_file)
    lights = LaneLights.of(grid, {"J11": ("J10_J11_0", "F10S_J10_1")})
    assert lights.light("J10_J11_0") == "J11"
    assert lights.light("F10S_J10_1") == "J11"  # upstream, in J11's zone
    assert lights.light(":J11_3_0") == "J11" and lights.light(":J10_12_1") == "J10"
    assert lights.light("J11_J10_0") is None  # an exit outside every zone
    assert lights.light(":nowhere_0_0") is None
    cluster = LaneLights(by_lane={}, by_node={"cluster_1840209209_268417350": "gneJ257"})
    assert cluster.light(":cluster_1840209209_268417350_7_0") == "gneJ257"


def test_a_cycling_signal_leaves_none(tmp_path: Path) -> None:
    prepared = prepare_run(RunSpec(horizon=500), tmp_path)
    metrics = run_to_horizon(prepared.simulation(), StaticProgram(prepared.network))
    assert metrics.stuck_vehicles == 0 and metrics.longest_stop == 0 and not metrics.deadlocked


def test_reading_live_metrics_often_leaves_the_final_figures_alone(
    tmp_path: Path, monkeypatch
) -> None:
    """The final stuck figures come from the run's own 10 s scans, however often get_metrics
    or the live view asked in between. With a 40 s threshold, the red phases of a cycling
    signal leave many vehicles that stood past it and then moved between two scans."""
    import sumo_runtime.standstills as standstills

    monkeypatch.setattr(standstills, "STUCK_AFTER", 40.0)

    def run(folder: str, read_every_second: bool):
        prepared = prepare_run(RunSpec(horizon=600), tmp_path / folder)
        program = StaticProgram(prepared.network)
        with prepared.simulation() as sim:
            while not sim.done:
                program.act(sim)
                sim.step(1)
                if read_every_second:
                    sim.live_metrics()
            return sim.close()

    quiet, watched = run("quiet", False), run("watched", True)
    assert quiet.stuck_vehicles > 10
    assert watched == quiet


def test_the_summary_lines_say_one_vehicle_and_no_emergency_figures_without_any() -> None:
    """ "1 vehicles" and "AETT 0.0 s" where no emergency vehicle ran (read as a perfect one)."""
    alone = Metrics(40.0, 3.0, 0.0, 0.0, 1, 0, 1, 0, 1, 0, 320.0, 0.5, (("J", 1),))
    text = RunSummary("four_way", "normal", "static", 1, 600.0, alone, 1, 0, 0.0, False).text()
    assert "1 vehicle (0 emergency)" in text and "1 vehicle stuck" in text
    assert "AETT" not in text and "AEWT" not in text
    with_emv = Metrics(40.0, 3.0, 30.0, 1.0, 20, 2, 20, 0)
    text = RunSummary("four_way", "emv", "static", 1, 600.0, with_emv, 1, 0, 0.0, False).text()
    assert "20 vehicles (2 emergency)" in text and "AETT 30.0 s   AEWT 1.0 s" in text


def test_stuck_vehicles_away_from_every_light_are_said_to_be() -> None:
    """ "2 vehicles stuck" with no place said nothing of where they were."""
    away = Metrics(40.0, 3.0, 0.0, 0.0, 10, 0, 8, 2, 2, 0, 320.0, 0.1)
    text = RunSummary("four_way", "normal", "static", 1, 600.0, away, 1, 0, 0.0, False).text()
    assert "2 vehicles stuck" in text
    assert "none of them on a light's approaches or inside a junction" in text
