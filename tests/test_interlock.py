from __future__ import annotations

import random
from pathlib import Path

import pytest

from sumo_runtime.interlock import InterlockConfig, SignalInterlock, Stage, transition_states
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from testkit.safety_monitor import SafetyMonitor

GREENS = ["GGrrg", "rrGGg", "rGrGg"]


def test_transition_states_keep_common_greens() -> None:
    yellow, red = transition_states("GGrrg", "rGrGg")
    assert yellow == "yGrrg"
    assert red == "rGrrg"


def test_early_request_is_deferred_and_executed_later() -> None:
    il = SignalInterlock(GREENS, InterlockConfig(min_green=5, yellow=3))
    result = il.request(1, now=2)
    assert result.status == "deferred" and "minimum green" in result.reason
    assert il.state == "GGrrg"  # nothing shown early
    for t in range(3, 5):
        il.advance(t)
        assert il.stage is Stage.GREEN and il.phase == 0
    il.advance(5)
    assert il.stage is Stage.YELLOW and il.state == "yyrrg"
    il.advance(7)
    assert il.stage is Stage.YELLOW
    il.advance(8)
    assert il.stage is Stage.GREEN and il.state == "rrGGg" and il.green_since == 8
    assert result.green_at == 8


def test_all_red_and_max_green() -> None:
    il = SignalInterlock(GREENS, InterlockConfig(min_green=5, yellow=3, all_red=2, max_green=20))
    for t in range(0, 20):
        il.advance(t)
    assert il.stage is Stage.GREEN
    il.advance(20)  # max green forces the next phase
    assert il.stage is Stage.YELLOW and il.phase == 1 and il.forced_switches == 1
    il.advance(23)
    assert il.stage is Stage.ALL_RED and il.state == "rrrrg"
    il.advance(25)
    assert il.stage is Stage.GREEN and il.state == "rrGGg"


def test_request_validation() -> None:
    il = SignalInterlock(GREENS, InterlockConfig())
    with pytest.raises(ValueError, match="valid phases are 0..2"):
        il.request(3, 0)
    assert il.request(0, 0).status == "kept"
    with pytest.raises(ValueError):
        InterlockConfig(max_green=3, min_green=5)


def test_monitor_catches_violations() -> None:
    """The checker must be able to fail, or its zero counts below mean nothing."""
    mon = SafetyMonitor(GREENS, yellow=3, min_green=5)
    for t, state in enumerate(["GGrrg"] * 6 + ["yyrrg"] + ["rrGGg"] * 2 + ["rrrrg", "GGGGg"]):
        mon.observe(t, state)
    kinds = {v.kind for v in mon.violations}
    assert kinds == {"skipped_yellow", "short_green", "conflict"}


@pytest.mark.slow
@pytest.mark.parametrize("network", ["four_way", "shanghai"])
def test_random_requests_never_violate_safety_in_sumo(network: str, tmp_path: Path) -> None:
    """An independent checker reads SUMO's displayed state every second while random
    phase requests are fired at every junction's interlock."""
    cfg = InterlockConfig(yellow=3, min_green=5, all_red=1)
    horizon = 3000 if network == "four_way" else 600
    prepared = prepare_run(
        RunSpec(network=network, seed=7, horizon=horizon, interlock=cfg), tmp_path
    )
    sim = prepared.simulation()
    monitors = {
        jid: SafetyMonitor([p.state for p in j.phases], cfg.yellow, cfg.min_green, cfg.all_red)
        for jid, j in prepared.network.junctions.items()
    }
    rng = random.Random(3)
    requests = 0
    outcomes: set[str] = set()
    with sim:
        while not sim.done:
            for jid, il in sim.interlocks.items():
                for _ in range(rng.randint(0, 7)):
                    outcomes.add(sim.request_phase(jid, rng.randrange(il.num_phases)).status)
                    requests += 1
            sim.step(1)
            for jid, mon in monitors.items():
                mon.observe(sim.time, sim.sumo.trafficlight.getRedYellowGreenState(jid))
    assert requests >= 10_000
    assert outcomes == {"applied", "kept", "deferred"}
    assert all(m.observations >= horizon for m in monitors.values())
    assert [v for m in monitors.values() for v in m.violations] == []
