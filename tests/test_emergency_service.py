"""The ``+emergency`` advisors and the ``auto`` advisor: hand-made observations, then SUMO."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from advisors import check_name, make_advisor
from advisors.base import Decision
from advisors.calibration import (
    CANDIDATES,
    FALLBACK,
    SHIPPED,
    Calibration,
    choose,
    find,
    metric_of,
    resolve,
)
from advisors.emergency_service import EmergencyAware
from lalight.cli import main
from sumo_runtime.network_file import load_network
from sumo_runtime.observation import EmergencyCall
from sumo_runtime.sources import file_sha256

from .conftest import REAL_NETWORKS, SHARED, bundled_model, shared_config
from .test_advisors_baselines import make_obs


class Always:
    """An inner advisor that always asks for one phase."""

    name = "always"

    def __init__(self, phase: int):
        self.phase = phase
        self.calls = 0

    def decide(self, obs) -> Decision:
        self.calls += 1
        return Decision(self.phase, "inner")

    def reset(self) -> None:
        self.calls = 0


def call(distance: float, speed: float = 13.9, movement: str = "E2-s", **kw) -> EmergencyCall:
    return EmergencyCall("emv1", movement, distance, speed, 13.9, 0, **kw)


def observed(*calls: EmergencyCall, current: int = 0, time: float = 100.0, **kw):
    return replace(
        make_obs(current_phase=current, phase_age=20.0, time=time, **kw), emergencies=calls
    )


def test_a_red_phase_is_asked_for_only_within_the_transition_and_start_up() -> None:
    advisor = EmergencyAware(Always(0))
    # yellow 3 s + start-up 2 s: 60 m at 13.9 m/s (4.3 s) is due, 80 m (5.8 s) is not yet
    assert advisor.decide(observed(call(80.0))).phase == 0
    due = advisor.decide(observed(call(60.0)))
    assert due.phase == 2 and "switching to P3" in due.rationale
    assert advisor.inner.calls == 2  # the inner advisor decides every time, kept in step


def test_one_standing_in_a_queue_is_served_wherever_it_stands() -> None:
    advisor = EmergencyAware(Always(0))
    # 200 m back at 13.9 m/s is 14 s away, but its queue moves only on its green
    assert advisor.decide(observed(call(200.0, speed=0.0))).phase == 2
    assert advisor.decide(observed(call(200.0, speed=5.0))).phase == 0  # moving: not yet due


def test_a_green_that_serves_it_is_kept_and_given_back_once_it_has_crossed() -> None:
    advisor = EmergencyAware(Always(0))
    kept = advisor.decide(observed(call(30.0), current=2))
    assert kept.phase == 2 and "keeping P3" in kept.rationale
    assert advisor.decide(observed(current=2)).phase == 0  # off the approach: inner again


def test_an_exit_backing_up_or_a_futile_green_leaves_it_to_the_inner_advisor() -> None:
    advisor = EmergencyAware(Always(0))
    assert advisor.decide(observed(call(20.0, exit_full=True))).phase == 0
    for t, expected in ((100.0, 2), (110.0, 2), (115.0, 0), (400.0, 0)):
        standing = call(20.0, speed=0.0)  # a green that does not move it
        assert advisor.decide(observed(standing, current=2, time=t)).phase == expected, t
    moved = call(4.0, speed=0.0)  # 16 m on: served again
    assert advisor.decide(observed(moved, current=2, time=405.0)).phase == 2


def test_deep_in_a_queue_the_queue_ahead_leaving_is_progress() -> None:
    advisor = EmergencyAware(Always(0))
    for t, ahead, expected in ((100.0, 22, 2), (115.0, 18, 2), (130.0, 12, 2), (145.0, 12, 0)):
        deep = EmergencyCall("emv1", "E2-s", 170.0, 0.0, 13.9, ahead)
        assert advisor.decide(observed(deep, current=2, time=t)).phase == expected, t


def test_one_standing_at_the_light_before_is_served_only_while_the_link_holds_a_queue() -> None:
    waiting = call(20.0, speed=0.0, via="L7")  # at the upstream light, 20 m through the link
    assert EmergencyAware(Always(0)).decide(observed(waiting)).phase == 0  # L7 frees it
    queued = observed(waiting, queue={"E2-s": 2})
    assert EmergencyAware(Always(0)).decide(queued).phase == 2  # this red holds the link


def test_a_permissive_turn_gets_the_phase_that_clears_its_shared_lane() -> None:
    obs = make_obs()
    shared = obs.movement("E2-s").lanes
    turn = replace(obs.movements[0], movement_id="E2-r", direction="r", lanes=shared)
    obs = replace(obs, movements=(*obs.movements, turn), emergencies=(call(20, movement="E2-r"),))
    assert EmergencyAware(Always(0)).decide(obs).phase == 2


def test_one_standing_on_a_give_way_green_gets_the_phase_giving_it_right_of_way() -> None:
    advisor = EmergencyAware(Always(0))
    # E1-l is in P1 too, but only giving way to E3-s; P2 gives it right of way
    phases = (("E1-s", "E3-s", "E1-l"), ("E1-l", "E3-l"), ("E2-s", "E4-s"), ("E2-l", "E4-l"))
    yielding = (("E1-l",), (), (), ())
    standing = replace(observed(call(10.0, speed=0.0, movement="E1-l")), phases=phases)
    assert advisor.decide(standing).phase == 0  # without the give-way fact P1 serves it
    switched = advisor.decide(replace(standing, yielding=yielding))
    assert switched.phase == 1 and "switching to P2" in switched.rationale
    # moving, it keeps P1: a turn-only phase would stop the rest of its approach
    moving = replace(observed(call(30.0, movement="E1-l")), phases=phases, yielding=yielding)
    assert advisor.decide(moving).phase == 0 and "keeping P1" in advisor.decide(moving).rationale


def test_names() -> None:
    network = bundled_model("four_way")
    assert make_advisor("max_pressure+emergency", network).name == "max_pressure+emergency"
    assert make_advisor("auto", network).name == resolve(network)[0] == "sotl"
    check_name("auto+emergency", "autopilot")
    with pytest.raises(ValueError, match="unknown advisor 'max_pressure\\+emergency'; valid:"):
        check_name("max_pressure+emergency", "advisor", emergency=False)
    with pytest.raises(ValueError, match="valid: .*unitsa\\+emergency"):
        check_name("maxpressure", "autopilot")


def test_calibration_chooses_the_lowest_att_and_records_this_network_file(
    tmp_path: Path, monkeypatch
) -> None:
    assert choose({"sotl": 41.5, "max_pressure": 42.5, "unitsa": 47.7}) == "sotl"
    assert choose({"unitsa": 90.0, "max_pressure": 90.0}) == "max_pressure"  # CANDIDATES order
    with pytest.raises(ValueError, match="no candidate"):
        choose({})
    network = bundled_model("four_way")
    monkeypatch.setenv("LALIGHT_CALIBRATION_DIR", str(tmp_path))
    mine = Calibration("four_way", file_sha256(network.path), "unitsa", {}, (7,), 600, "x")
    mine.write(tmp_path)
    assert find(network) == mine  # the user's record before the shipped one
    other = Calibration("four_way", "0" * 64, "unitsa", {}, (7,), 600, "x")
    other.write(tmp_path)
    assert find(network).chosen == "sotl"  # another file of that name: the shipped record
    renamed = replace(network, name="my_city")
    assert resolve(renamed) == (FALLBACK, f"auto: {FALLBACK}, no calibration for this "
                                "network (lalight calibrate)")  # fmt: skip


def test_a_calibration_under_a_regime_is_found_only_under_it(tmp_path: Path, monkeypatch) -> None:
    network = bundled_model("four_way")
    monkeypatch.setenv("LALIGHT_CALIBRATION_DIR", str(tmp_path))
    sha = file_sha256(network.path)
    resco = Calibration("four_way", sha, "max_wave", {}, (7,), 600, "x", "resco", {"a": 1.0})
    assert resco.write(tmp_path).name == "four_way.resco.json"
    assert find(replace(network, regime="resco")) == resco
    assert find(network).chosen == "sotl"  # the default timing keeps its own record
    assert resolve(replace(network, regime="resco+pairs"))[1].endswith(
        "no calibration for this network under resco+pairs (lalight calibrate)"
    )
    assert (metric_of("resco"), metric_of("resco+pairs"), metric_of("")) == ("delay",) * 2 + (
        "att",
    )


@pytest.mark.parametrize("name", ["three_way", "four_way", "shanghai", *REAL_NETWORKS])
def test_shipped_records_match_their_network_files(name: str) -> None:
    record = json.loads((SHIPPED / f"{name}.json").read_text())
    # every candidate ranked: records made before max_wave kept grid4x4 and shanghai on
    # unitsa, 13% and 2% slower there in the calibration hours
    assert set(record["att"]) == set(CANDIDATES)
    assert record["chosen"] == choose(record["att"])
    assert set(record["seeds"]).isdisjoint({1, 2, 3})  # never the reported seeds
    if name in REAL_NETWORKS:
        if not shared_config(name).is_file():
            pytest.skip(f"../shared/networks/{name} is not present")
        network = load_network(SHARED / name / f"{name}.net.xml", name)
    else:
        network = bundled_model(name)
    assert find(network) is not None and find(network).chosen == record["chosen"]


@pytest.mark.parametrize("name", REAL_NETWORKS)
def test_shipped_resco_records_are_ranked_by_delay(name: str) -> None:
    record = json.loads((SHIPPED / f"{name}.resco.json").read_text())
    assert record["regime"] == "resco" and record["chosen"] == choose(record["delay"])
    assert set(record["delay"]) == set(CANDIDATES) and "--timing resco" in record["command"]
    assert set(record["seeds"]).isdisjoint({1, 2, 3})
    if not shared_config(name).is_file():
        pytest.skip(f"../shared/networks/{name} is not present")
    network = load_network(SHARED / name / f"{name}.net.xml", name)
    assert find(replace(network, regime="resco")).chosen == record["chosen"]


@pytest.mark.slow
def test_emergency_service_in_sumo_cuts_emergency_waiting(tmp_path: Path) -> None:
    runs = {}
    for controller in ("max_pressure", "max_pressure+emergency"):
        out = tmp_path / controller
        args = ["--network", "four_way", "--scenario", "emv", "--seed", "1", "--horizon", "900"]
        assert main(["run", *args, "--controller", controller, "--out", str(out)]) == 0
        runs[controller] = json.loads((out / "summary.json").read_text())
    plain, served = runs["max_pressure"], runs["max_pressure+emergency"]
    assert served["emergency_vehicles"] == plain["emergency_vehicles"] >= 3
    assert served["aewt"] < 0.5 * plain["aewt"]
    assert served["att"] < 1.1 * plain["att"]


@pytest.mark.slow
def test_calibrate_command_writes_the_record_auto_reads(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv("LALIGHT_CALIBRATION_DIR", str(tmp_path / "records"))
    args = ["calibrate", "--network", "three_way", "--horizon", "300", "--seeds", "5"]
    assert main([*args, "--jobs", "1", "--out", str(tmp_path / "sweep")]) == 0
    record = Calibration.read(tmp_path / "records" / "three_way.json")
    assert set(record.att) == set(CANDIDATES) and record.seeds == (5,)
    assert record.chosen == choose(record.att)
    assert resolve(bundled_model("three_way"))[0] == record.chosen
