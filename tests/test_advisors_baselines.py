"""Rule-based advisors on hand-made observations of a four-way, four-phase junction."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap

import pytest

from advisors import ADVISORS, Advisor, Decision, make_advisor
from advisors.fixed_time import FixedTime
from advisors.max_pressure import MaxPressure
from advisors.max_wave import MaxWave
from advisors.sotl import SOTL
from advisors.webster import (
    CycleBounds,
    Webster,
    lost_time_per_cycle,
    webster_cycle,
    webster_plan,
)
from sumo_runtime.observation import FAILED, JunctionObservation, MovementObservation

from .conftest import bundled_model

MOVEMENT_IDS = ("E1-s", "E1-l", "E2-s", "E2-l", "E3-s", "E3-l", "E4-s", "E4-l")
PHASES = (("E1-s", "E3-s"), ("E1-l", "E3-l"), ("E2-s", "E4-s"), ("E2-l", "E4-l"))


def make_obs(
    *,
    queue: dict[str, float] | None = None,
    flow: dict[str, float] | None = None,
    downstream: dict[str, float] | None = None,
    lanes: dict[str, int] | None = None,
    current_phase: int = 0,
    phase_age: float = 0.0,
    time: float = 0.0,
    in_transition: bool = False,
    min_green: float = 5.0,
    yellow: float = 3.0,
    all_red: float = 0.0,
    vehicles: dict[str, float] | None = None,
    interval: float = 5.0,
) -> JunctionObservation:
    """Observation of the test junction; readings not given are 0, lanes default to 1."""
    queue, flow, downstream, lanes = queue or {}, flow or {}, downstream or {}, lanes or {}
    movements = []
    for mid in MOVEMENT_IDS:
        edge, direction = mid.split("-")
        readings = (queue.get(mid, 0.0), flow.get(mid, 0.0), downstream.get(mid, 0.0))
        movements.append(
            MovementObservation(
                movement_id=mid,
                direction=direction,
                lanes=tuple(f"{edge}_{direction}{k}" for k in range(lanes.get(mid, 1))),
                occupancy=0.0,
                queue=readings[0],
                flow=readings[1],
                downstream_queue=readings[2],
                sensor_ok=all(r != FAILED for r in readings),
                vehicles=(vehicles or {}).get(mid, 0.0),
            )
        )
    return JunctionObservation(
        junction_id="J1",
        time=time,
        movements=tuple(movements),
        phases=PHASES,
        current_phase=current_phase,
        phase_age=phase_age,
        in_transition=in_transition,
        min_green=min_green,
        yellow=yellow,
        all_red=all_red,
        interval=interval,
    )


# --- interface and registry -------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(ADVISORS))
def test_registry_builds_advisor_with_matching_name(name: str) -> None:
    advisor = make_advisor(name, bundled_model("four_way"))
    assert isinstance(advisor, Advisor)
    assert advisor.name == name
    assert isinstance(advisor.decide(make_obs()), Decision)


def test_make_advisor_passes_params() -> None:
    advisor = make_advisor("fixed_time", green=12.0)
    assert isinstance(advisor, FixedTime)
    assert advisor.green == 12.0


def test_make_advisor_unknown_name_lists_valid_names() -> None:
    with pytest.raises(ValueError) as excinfo:
        make_advisor("random_walk")
    message = str(excinfo.value)
    assert "random_walk" in message
    for name in ("fixed_time", "webster", "sotl", "max_pressure"):
        assert name in message


@pytest.mark.parametrize("name", sorted(ADVISORS))
def test_in_transition_returns_current_phase(name: str) -> None:
    advisor = make_advisor(name, bundled_model("four_way"))
    # Heavy demand elsewhere and a long-expired green would make every rule switch otherwise.
    obs = make_obs(
        queue={"E1-s": 20, "E3-s": 20, "E2-l": 20},
        flow={"E1-s": 900},
        current_phase=1,
        phase_age=500.0,
        time=100.0,
        in_transition=True,
    )
    assert advisor.decide(obs).phase == 1


# --- max pressure -----------------------------------------------------------------------------


def test_max_pressure_picks_highest_pressure_phase() -> None:
    obs = make_obs(queue={"E1-s": 3, "E2-s": 4, "E4-s": 3, "E1-l": 1})
    decision = MaxPressure(slot=0.0).decide(obs)
    assert decision == Decision(2, "P3 has the highest pressure 7 (P1 3, P2 1, P3 7, P4 0)")


def test_max_pressure_subtracts_downstream_queue() -> None:
    # By queue alone P1 (6) would win; its exits are blocked, so P4 (3) has the higher pressure.
    obs = make_obs(queue={"E1-s": 6, "E2-l": 3}, downstream={"E1-s": 5})
    decision = MaxPressure(slot=0.0).decide(obs)
    assert decision.phase == 3
    assert "(P1 1, P2 0, P3 0, P4 3)" in decision.rationale


def test_max_pressure_tie_keeps_current_phase_else_lowest_index() -> None:
    queue = {"E1-s": 4, "E2-s": 4}
    assert MaxPressure(slot=0.0).decide(make_obs(queue=queue, current_phase=2)).phase == 2
    assert MaxPressure(slot=0.0).decide(make_obs(queue=queue, current_phase=3)).phase == 0


def test_max_pressure_reads_failed_sensors_as_zero() -> None:
    # Raw -1 would give P1 2 and P3 4; read as 0 they give P1 3 and P3 5.
    obs = make_obs(
        queue={"E1-s": FAILED, "E3-s": 3, "E2-s": 5},
        downstream={"E2-s": FAILED},
    )
    decision = MaxPressure(slot=0.0).decide(obs)
    assert decision.phase == 2
    assert "(P1 3, P2 0, P3 5, P4 0)" in decision.rationale


def test_max_pressure_holds_a_phase_for_its_slot() -> None:
    queue = {"E2-s": 9}
    advisor = MaxPressure(slot=10.0)
    held = advisor.decide(make_obs(queue=queue, current_phase=0, phase_age=9.0))
    assert held.phase == 0 and "slot" in held.rationale
    assert advisor.decide(make_obs(queue=queue, current_phase=0, phase_age=10.0)).phase == 2


def test_max_pressure_has_no_slot_where_decisions_are_a_slot_apart() -> None:
    obs = make_obs(queue={"E2-s": 9}, current_phase=0, phase_age=7.0, interval=10.0)
    assert MaxPressure(slot=10.0).decide(obs).phase == 2


# --- max wave (RESCO's greedy) ----------------------------------------------------------------


def test_max_wave_serves_the_phase_with_the_most_vehicles() -> None:
    # moving vehicles count as well as halting ones; downstream queues do not
    obs = make_obs(
        vehicles={"E1-s": 2, "E3-s": 2, "E2-s": 5}, queue={"E1-s": 9}, downstream={"E2-s": 9}
    )
    decision = MaxWave().decide(obs)
    assert decision == Decision(2, "P3 serves the most vehicles, 5 (P1 4, P2 0, P3 5, P4 0)")


def test_max_wave_serves_a_movement_halting_without_green_for_max_red() -> None:
    advisor = MaxWave(max_red=120.0)
    busy = {"E2-s": 9.0, "E4-s": 9.0, "E1-l": 1.0}
    first = advisor.decide(make_obs(vehicles=busy, queue={"E1-l": 1}, current_phase=2, time=0))
    assert first.phase == 2  # greed: P3 has the most vehicles
    later = make_obs(vehicles=busy, queue={"E1-l": 1}, current_phase=2, time=119.0)
    assert advisor.decide(later).phase == 2
    starved = advisor.decide(make_obs(vehicles=busy, queue={"E1-l": 1}, current_phase=2, time=120))
    assert starved.phase == 1 and "E1-l has had vehicles halting and no green for 120 s" in (
        starved.rationale
    )
    pure = MaxWave(max_red=None)
    pure.decide(make_obs(vehicles=busy, queue={"E1-l": 1}, current_phase=2, time=0))
    assert (
        pure.decide(make_obs(vehicles=busy, queue={"E1-l": 1}, current_phase=2, time=500)).phase
        == 2
    )


def test_max_wave_keeps_the_current_phase_on_a_tie_and_reads_failed_as_zero() -> None:
    vehicles = {"E1-s": FAILED, "E3-s": 4, "E2-s": 4}
    assert MaxWave().decide(make_obs(vehicles=vehicles, current_phase=2)).phase == 2
    assert MaxWave().decide(make_obs(vehicles=vehicles, current_phase=1)).phase == 0


# --- fixed time -------------------------------------------------------------------------------


def test_fixed_time_switches_exactly_at_green_time() -> None:
    advisor = FixedTime(green=30.0)
    assert advisor.decide(make_obs(current_phase=0, phase_age=29.9)).phase == 0
    assert advisor.decide(make_obs(current_phase=0, phase_age=30.0)).phase == 1


def test_fixed_time_per_phase_greens_and_wrap_around() -> None:
    advisor = FixedTime(green=[20, 10, 15, 8])
    assert advisor.decide(make_obs(current_phase=1, phase_age=9.9)).phase == 1
    assert advisor.decide(make_obs(current_phase=1, phase_age=10.0)).phase == 2
    assert advisor.decide(make_obs(current_phase=3, phase_age=7.9)).phase == 3
    assert advisor.decide(make_obs(current_phase=3, phase_age=8.0)).phase == 0


def test_fixed_time_rejects_bad_greens() -> None:
    with pytest.raises(ValueError):
        FixedTime(green=0.0)
    with pytest.raises(ValueError, match="4 phases"):
        FixedTime(green=(20.0, 10.0)).decide(make_obs())


# --- webster: pure formulas -------------------------------------------------------------------


def test_webster_cycle_matches_hand_calculation() -> None:
    # (1.5 * 12 + 5) / (1 - 0.5) = 46 s
    assert webster_cycle(12.0, [0.3, 0.2]) == pytest.approx(46.0)


def test_webster_plan_splits_effective_green_by_flow_ratio() -> None:
    plan = webster_plan(12.0, [0.3, 0.2])
    assert plan.cycle == pytest.approx(46.0)
    # G = 46 - 12 = 34 s, split 0.3 : 0.2
    assert plan.greens == pytest.approx((20.4, 13.6))
    assert plan.flow_ratio_sum == pytest.approx(0.5)


def test_webster_cycle_clamps_to_bounds() -> None:
    # 23 / 0.9 = 25.6 s -> min_cycle; 23 / 0.1 = 230 s -> max_cycle
    assert webster_cycle(12.0, [0.05, 0.05]) == 40.0
    assert webster_cycle(12.0, [0.5, 0.4]) == 120.0
    assert webster_cycle(12.0, [0.05, 0.05], CycleBounds(min_cycle=20.0)) == pytest.approx(
        23.0 / 0.9
    )


def test_webster_oversaturated_uses_max_cycle() -> None:
    # The formula alone would give 23 / 0.04 = 575 s, inside this max_cycle.
    assert webster_cycle(12.0, [0.5, 0.46], CycleBounds(max_cycle=1000.0)) == 1000.0
    assert webster_cycle(12.0, [0.7, 0.6]) == 120.0  # Y > 1: no division by a negative


def test_webster_plan_raises_short_greens_to_min_green() -> None:
    plan = webster_plan(12.0, [0.5, 0.01], min_green=5.0)
    cycle = 23.0 / 0.49
    assert plan.cycle == pytest.approx(cycle)
    assert plan.greens[1] == pytest.approx(5.0)
    assert plan.greens[0] == pytest.approx(cycle - 12.0 - 5.0)


def test_webster_plan_grows_cycle_when_min_greens_do_not_fit() -> None:
    plan = webster_plan(
        12.0, [0.1, 0.1], min_green=20.0, bounds=CycleBounds(min_cycle=30.0, max_cycle=30.0)
    )
    assert plan.greens == pytest.approx((20.0, 20.0))
    assert plan.cycle == pytest.approx(52.0)


def test_lost_time_per_cycle() -> None:
    assert lost_time_per_cycle(4, yellow=3.0, all_red=1.0, startup_lost=2.0) == 24.0


# --- webster: advisor -------------------------------------------------------------------------

# y = 0.2, 0.1, 0.15, 0.05 -> Y = 0.5; L = 4 * (3 + 0 + 2) = 20 s; C = 35 / 0.5 = 70 s;
# effective greens 50 * (0.4, 0.2, 0.3, 0.1) = (20, 10, 15, 5), shown greens 2 s longer.
WEBSTER_FLOWS = {"E1-s": 360, "E3-s": 200, "E1-l": 180, "E2-s": 270, "E2-l": 90}


def test_webster_advisor_plan_matches_hand_calculation() -> None:
    advisor = Webster()
    assert advisor.decide(make_obs(flow=WEBSTER_FLOWS, phase_age=0.0)).phase == 0
    assert advisor.plan is not None
    assert advisor.plan.cycle == pytest.approx(70.0)
    assert advisor.plan.greens == pytest.approx((20.0, 10.0, 15.0, 5.0))


def test_webster_advisor_switches_after_shown_green() -> None:
    advisor = Webster()
    assert advisor.decide(make_obs(flow=WEBSTER_FLOWS, phase_age=21.9)).phase == 0
    decision = advisor.decide(make_obs(flow=WEBSTER_FLOWS, phase_age=22.0))
    assert decision.phase == 1
    assert "Webster cycle 70 s" in decision.rationale


def test_webster_flow_ratio_uses_lane_count() -> None:
    # 720 veh/h over 2 lanes: y = 0.2, not 0.4
    advisor = Webster()
    advisor.decide(make_obs(flow={"E1-s": 720}, lanes={"E1-s": 2}))
    assert advisor.plan is not None
    assert advisor.plan.flow_ratio_sum == pytest.approx(0.2)


def test_webster_recomputes_plan_only_at_cycle_start() -> None:
    advisor = Webster()
    advisor.decide(make_obs(flow=WEBSTER_FLOWS, current_phase=0, time=0.0))
    first = advisor.plan
    heavy = {**WEBSTER_FLOWS, "E1-l": 900}
    # Mid-cycle the flows change, but P2 still ends after its planned 10 + 2 s.
    assert advisor.decide(make_obs(flow=heavy, current_phase=1, phase_age=12.0)).phase == 2
    assert advisor.plan is first
    advisor.decide(make_obs(flow=heavy, current_phase=3, phase_age=1.0))
    assert advisor.plan is first
    # Transition back to P1 does not start the cycle yet; the first P1 green does.
    advisor.decide(make_obs(flow=heavy, current_phase=0, in_transition=True))
    assert advisor.plan is first
    advisor.decide(make_obs(flow=heavy, current_phase=0, phase_age=0.0))
    assert advisor.plan is not first
    assert advisor.plan is not None
    assert advisor.plan.flow_ratio_sum == pytest.approx((360 + 900 + 270 + 90) / 1800)


def test_webster_failed_flow_without_history_uses_mean_of_known_flows() -> None:
    flows = {"E1-s": FAILED, "E3-s": 70, "E1-l": 140, "E3-l": 140, "E2-s": 210, "E4-s": 210}
    flows |= {"E2-l": 280, "E4-l": 280}
    advisor = Webster()
    advisor.decide(make_obs(flow=flows))
    # Mean of the seven known flows is 1330 / 7 = 190, which beats E3-s (70) in P1.
    assert advisor.plan is not None
    assert advisor.plan.flow_ratio_sum == pytest.approx((190 + 140 + 210 + 280) / 1800)


def test_webster_failed_flow_uses_last_good_value() -> None:
    advisor = Webster()
    advisor.decide(make_obs(flow={"E1-s": 900, "E2-s": 180}, current_phase=0))
    advisor.decide(make_obs(flow={"E1-s": FAILED, "E2-s": 180}, current_phase=2))
    advisor.decide(make_obs(flow={"E1-s": FAILED, "E2-s": 180}, current_phase=0))
    assert advisor.plan is not None
    assert advisor.plan.flow_ratio_sum == pytest.approx((900 + 180) / 1800)


def test_webster_reset_forgets_plan_and_flows() -> None:
    advisor = Webster()
    advisor.decide(make_obs(flow={"E1-s": 900}))
    advisor.reset()
    assert advisor.plan is None
    advisor.decide(make_obs(flow={"E1-s": FAILED}))
    assert advisor.plan is not None
    assert advisor.plan.flow_ratio_sum == 0.0


# --- SOTL -------------------------------------------------------------------------------------


def test_sotl_keeps_green_before_min_green() -> None:
    advisor = SOTL(theta=40.0, phi_min=10.0)
    red = {"E2-s": 20}
    advisor.decide(make_obs(queue=red, phase_age=0.0, time=0.0))
    decision = advisor.decide(make_obs(queue=red, phase_age=5.0, time=5.0))
    assert advisor.kappa == pytest.approx(100.0)  # far past theta, yet too early
    assert decision.phase == 0
    assert advisor.decide(make_obs(queue=red, phase_age=10.0, time=10.0)).phase == 2


def test_sotl_switches_when_kappa_passes_theta() -> None:
    advisor = SOTL(theta=40.0, phi_min=10.0)
    red = {"E2-s": 5}
    assert advisor.decide(make_obs(queue=red, phase_age=10.0, time=0.0)).phase == 0
    assert advisor.decide(make_obs(queue=red, phase_age=15.0, time=5.0)).phase == 0
    assert advisor.kappa == pytest.approx(25.0)
    decision = advisor.decide(make_obs(queue=red, phase_age=20.0, time=10.0))
    assert advisor.kappa == pytest.approx(50.0)
    assert decision.phase == 2


def test_sotl_keeps_green_while_small_platoon_is_served() -> None:
    advisor = SOTL(theta=40.0, phi_min=10.0, mu=3.0, max_green=60.0)
    platoon = {"E2-s": 10, "E1-s": 2}
    advisor.decide(make_obs(queue=platoon, phase_age=10.0, time=0.0))
    decision = advisor.decide(make_obs(queue=platoon, phase_age=15.0, time=5.0))
    assert advisor.kappa >= 40.0
    assert decision.phase == 0
    assert "platoon" in decision.rationale
    # A queue longer than mu on green is no small platoon: the green is cut.
    long_queue = {"E2-s": 10, "E1-s": 4}
    assert advisor.decide(make_obs(queue=long_queue, phase_age=20.0, time=10.0)).phase == 2


# three movements on one lane (1/3 each), readings 1, 2, 4: their sum is 2.333333333333333
# or 2.3333333333333335 by the order it is taken in, and mu is the smaller
SHARED_LANE_PLATOON = """
from advisors.sotl import SOTL
from sumo_runtime.observation import JunctionObservation, MovementObservation

def obs(age, time):
    movements = tuple(
        MovementObservation(mid, "s", (lane,), 0.0, queue, 0.0, 0.0, True)
        for mid, lane, queue in (("a", "L", 1), ("b", "L", 2), ("c", "L", 4), ("d", "M", 50))
    )
    return JunctionObservation("J1", time, movements, (("a", "b", "c"), ("d",)), 0, age, False, 5.0)

sotl = SOTL(theta=40.0, phi_min=0.0, mu=2.333333333333333, max_green=60.0)
sotl.decide(obs(10.0, 0.0))
print(sotl.decide(obs(15.0, 5.0)).phase)
"""


def test_sotl_decides_alike_whatever_the_string_hashing() -> None:
    """The same seed once gave two ATTs on ingolstadt21 (234.6 or 234.8 s, SOTL, seed 1) by the
    process's string hashing: the queue on green was summed over a set of movement ids."""
    decisions = {
        subprocess.run(
            [sys.executable, "-c", textwrap.dedent(SHARED_LANE_PLATOON)],
            env={**os.environ, "PYTHONHASHSEED": str(seed)},
            capture_output=True,
            text=True,
            check=True,
        ).stdout
        for seed in range(8)
    }
    assert len(decisions) == 1


def test_sotl_max_green_overrides_platoon_rule() -> None:
    advisor = SOTL(theta=40.0, phi_min=10.0, mu=3.0, max_green=60.0)
    platoon = {"E2-s": 10, "E1-s": 2}
    advisor.decide(make_obs(queue=platoon, phase_age=50.0, time=0.0))
    assert advisor.decide(make_obs(queue=platoon, phase_age=55.0, time=5.0)).phase == 0
    assert advisor.decide(make_obs(queue=platoon, phase_age=60.0, time=10.0)).phase == 2


def test_sotl_picks_most_demanded_phase_ties_in_cyclic_order() -> None:
    advisor = SOTL(theta=10.0, phi_min=0.0)
    advisor.decide(make_obs(queue={"E1-l": 2, "E2-l": 6}, current_phase=0, time=0.0))
    assert advisor.decide(make_obs(queue={"E1-l": 2, "E2-l": 6}, time=5.0)).phase == 3
    tied = SOTL(theta=10.0, phi_min=0.0)
    queue = {"E1-l": 3, "E2-l": 3}
    tied.decide(make_obs(queue=queue, current_phase=2, time=0.0))
    # From P3 the cyclic order is P4, P1, P2: P4 is first among the tied P2 and P4.
    assert tied.decide(make_obs(queue=queue, current_phase=2, time=5.0)).phase == 3


def test_sotl_resets_kappa_on_phase_change_and_skips_transition() -> None:
    advisor = SOTL(theta=40.0, phi_min=10.0)
    red = {"E2-s": 10}
    advisor.decide(make_obs(queue=red, phase_age=10.0, time=0.0))
    assert advisor.decide(make_obs(queue=red, phase_age=15.0, time=5.0)).phase == 2
    advisor.decide(make_obs(queue=red, current_phase=2, in_transition=True, time=8.0))
    assert advisor.kappa == 0.0
    # After the transition only the 2 s since its last call count: E1-s 1 veh * 2 s.
    advisor.decide(make_obs(queue={"E1-s": 1}, current_phase=2, phase_age=0.0, time=10.0))
    assert advisor.kappa == pytest.approx(2.0)


def test_sotl_counts_failed_readings_as_zero() -> None:
    advisor = SOTL(theta=40.0, phi_min=0.0)
    # Raw -1 would give 8 veh at red, i.e. 36 veh*s over 4.5 s; read as 0 it is 9 veh, 40.5 veh*s.
    queue = {"E2-s": 9, "E4-s": FAILED}
    advisor.decide(make_obs(queue=queue, time=0.0))
    decision = advisor.decide(make_obs(queue=queue, phase_age=4.5, time=4.5))
    assert advisor.kappa == pytest.approx(40.5)
    assert decision.phase == 2


def test_sotl_reset_clears_kappa() -> None:
    advisor = SOTL()
    advisor.decide(make_obs(queue={"E2-s": 10}, time=0.0))
    advisor.decide(make_obs(queue={"E2-s": 10}, time=5.0))
    assert advisor.kappa > 0
    advisor.reset()
    assert advisor.kappa == 0.0
    advisor.decide(make_obs(queue={"E2-s": 10}, time=100.0))
    assert advisor.kappa == 0.0  # no elapsed time counted across a reset
