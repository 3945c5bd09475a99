"""The paper's evaluation reasoning on hand-made junctions and situations (no SUMO), and the
interlock's answer to "when could phase p be green"."""

from __future__ import annotations

import pytest

from server.decision_checks import (
    DecisionContext,
    PhaseOption,
    feasibility,
    freeing_phases,
    justification,
    parse_decision,
    phase_index,
    phase_options,
    serving_phase,
)
from server.errors import UserError
from server.situation_models import JunctionSituation
from sumo_runtime.interlock import InterlockConfig, SignalInterlock, Stage
from sumo_runtime.network_model import Junction, Movement, Phase
from sumo_runtime.situation import ApproachingEmergency, BlockedMovement, SituationFacts, eta

# the bundled four_way's phases; E1-r turns right on every phase (permissive)
PHASES = (
    Phase(0, "GGrr", 30, ("E1-s", "E3-s")),
    Phase(1, "rGGr", 30, ("E1-l", "E3-l")),
    Phase(2, "rrGG", 30, ("E2-s", "E4-s")),
    Phase(3, "GrrG", 30, ("E2-l", "E4-l")),
)
P1, P2, P3, P4 = PHASES
MOVEMENTS = [mv for p in PHASES for mv in p.movements]
LABELS = ["P1", "P2", "P3", "P4"]


def movement(mid: str, *lanes: str) -> Movement:
    edge, direction = mid.split("-")
    return Movement(mid, edge, direction, lanes, (), (), ())


# one lane per movement, except E1-r, the permissive right turn, which shares E1-s's lane
JUNCTION = Junction(
    "J",
    tuple(movement(m, f"{m}_0") for m in MOVEMENTS) + (movement("E1-r", "E1-s_0"),),
    PHASES,
    ("E1-r",),
)


def facts(
    emergency: tuple[ApproachingEmergency, ...] = (),
    blocked: tuple[BlockedMovement, ...] = (),
    failed: tuple[str, ...] = (),
) -> SituationFacts:
    return SituationFacts(100.0, list(emergency), list(blocked), list(failed), [], [])


def emv(movement: str | None) -> ApproachingEmergency:
    return ApproachingEmergency("emv1", movement, distance=120.0, speed=12.0, eta=10.0)


def block(movement: str, full: bool) -> BlockedMovement:
    return BlockedMovement(
        movement, "rbi0", since=50.0, fully_blocked=full, lanes_blocked=1, lanes=2
    )


def queues(**given: float) -> dict[str, float]:
    """Every movement queues 1 vehicle unless given (keyword E1_s means movement E1-s)."""
    out = dict.fromkeys(MOVEMENTS, 1.0)
    out.update({k.replace("_", "-"): v for k, v in given.items()})
    return out


# justification -------------------------------------------------------------------------------
def test_a_phase_serving_the_emergency_vehicle_is_supported() -> None:
    r = justification(P3, PHASES, facts(emergency=(emv("E2-s"),)), queues())
    assert "serves emergency vehicle emv1 on E2-s (ETA 10 s)" in r.supporting
    assert not any("emergency" in c for c in r.contradicting)


def test_an_emergency_vehicle_on_another_phase_contradicts_naming_its_phase() -> None:
    r = justification(P1, PHASES, facts(emergency=(emv("E2-s"),)), queues())
    assert "emergency vehicle emv1 on E2-s needs P3, 120 m away" in r.contradicting
    assert not any("emergency" in s for s in r.supporting)


def test_an_emergency_vehicle_needing_no_phase_says_nothing() -> None:
    # a permissive right turn, and a vehicle whose movement is unknown
    r = justification(P1, PHASES, facts(emergency=(emv("E1-r"), emv(None))), queues())
    assert not any("emergency" in line for line in r.supporting + r.contradicting)


def test_blocked_movements_contradict_and_only_all_blocked_is_fully_blocked() -> None:
    one = justification(P2, PHASES, facts(blocked=(block("E1-l", True),)), queues())
    assert "E1-l is fully blocked by rbi0" in one.contradicting and not one.fully_blocked
    partly = justification(P2, PHASES, facts(blocked=(block("E1-l", False),)), queues())
    assert "E1-l is partly blocked by rbi0" in partly.contradicting
    both = facts(blocked=(block("E1-l", True), block("E3-l", True)))
    assert justification(P2, PHASES, both, queues()).fully_blocked
    elsewhere = justification(P1, PHASES, both, queues())
    assert not any("blocked" in c for c in elsewhere.contradicting)


def test_failed_sensors_on_the_phase_contradict() -> None:
    r = justification(P1, PHASES, facts(failed=("E1-s", "E2-s")), queues(E1_s=-1, E2_s=-1))
    assert "sensors failed on E1-s: their queues are unknown" in r.contradicting
    other = justification(P4, PHASES, facts(failed=("E1-s",)), queues(E1_s=-1))
    assert not any("sensors" in c for c in other.contradicting)


def test_the_largest_queue_supports_its_phase_and_contradicts_the_others() -> None:
    q = queues(E2_s=7, E4_s=5)
    assert "P3 has the largest known queue able to move (12 veh)" in (
        justification(P3, PHASES, facts(), q).supporting
    )
    r = justification(P1, PHASES, facts(), q)
    assert "P3 has a larger known queue able to move (12 vs 2 veh)" in r.contradicting
    assert not any("largest" in s for s in r.supporting)


def test_an_equal_queue_counts_as_the_largest() -> None:
    # P1 comes first among the largest, yet P3's equal queue is no reason against P3
    r = justification(P3, PHASES, facts(), queues(E1_s=3, E2_s=3))
    assert "P3 has the largest known queue able to move (4 veh, as large as P1's)" in r.supporting
    assert r.contradicting == []


def test_fully_blocked_and_failed_movements_leave_the_queue_count() -> None:
    # E2-s's 20 vehicles cannot move, and E1-s's failed sensor counts as 0, not -1
    q = queues(E1_s=-1, E3_s=6, E2_s=20, E4_s=2)
    situation = facts(blocked=(block("E2-s", True),), failed=("E1-s",))
    r = justification(P1, PHASES, situation, q)
    assert "P1 has the largest known queue able to move (6 veh)" in r.supporting
    r3 = justification(P3, PHASES, situation, q)
    assert "P1 has a larger known queue able to move (6 vs 2 veh)" in r3.contradicting
    assert r.queue_total == sum(v for v in q.values() if v > 0)


# phases, decisions and options ---------------------------------------------------------------
def test_phase_ids_and_the_phase_serving_a_movement() -> None:
    assert phase_index("P3", LABELS, "J") == 2 == phase_index(" p 3 ", LABELS, "J")
    assert phase_index(3, LABELS, "J") == 2
    with pytest.raises(UserError, match=r"junction J has no phase 'P0'; valid: P1, P2, P3, P4"):
        phase_index("P0", LABELS, "J")
    with pytest.raises(UserError, match="not of the form P<n>"):
        phase_index("left", LABELS, "J")
    assert serving_phase("E4-l", PHASES) == "P4"
    assert serving_phase("E1-r", PHASES) is None and serving_phase(None, PHASES) is None


def test_the_decision_is_read_from_json_anywhere_in_the_text() -> None:
    text = 'I pick P2.\nDecision: {"phase_id": "P2", "explanation": "left queue"} done'
    assert parse_decision(text) == {"phase_id": "P2", "explanation": "left queue"}


def test_phase_options_carry_blocks_times_and_the_current_phase() -> None:
    situation = facts(blocked=(block("E1-l", True), block("E3-l", True), block("E2-s", False)))
    options = phase_options(PHASES, situation, [100.0, 108.0, 109.0, 110.0], current=0)
    assert [o.phase_id for o in options] == LABELS
    assert [o.current for o in options] == [True, False, False, False]
    assert [o.earliest_green for o in options] == [100.0, 108.0, 109.0, 110.0]
    assert options[1].fully_blocked and options[1].blocked_movements == ["E1-l", "E3-l"]
    assert not options[2].fully_blocked and options[2].blocked_movements == ["E2-s"]
    assert not options[3].fully_blocked and options[3].blocked_movements == []


# feasibility --------------------------------------------------------------------------------
NOW, CLEARANCE = 100.0, 3.0


def options(situation: SituationFacts | None = None, p3_green: float = NOW + CLEARANCE):
    greens = [NOW, NOW + CLEARANCE, p3_green, NOW + CLEARANCE]
    return phase_options(PHASES, situation or facts(), greens, current=0)


def check(
    decision: str,
    opts: list[PhaseOption] | None = None,
    emergency: tuple[tuple[str, list[str]], ...] = (),
    **given: float,
):
    context = DecisionContext("J", NOW, CLEARANCE, queues(**given), emergency)
    return feasibility(decision, JUNCTION, opts or options(), context)


def test_a_well_formed_decision_is_feasible() -> None:
    v = check('Decision: {"phase_id": "P3", "explanation": "through queue"}')
    assert v.feasible and v.phase_id == "P3" and v.explanation == "through queue"
    assert v.problems == [] and v.warnings == []
    assert check('{"phase_id": 4, "explanation": "x"}').phase_id == "P4"


@pytest.mark.parametrize("bare", ["P3", "3", " p3 "])
def test_a_bare_phase_id_is_checked_as_set_phase_takes_it(bare: str) -> None:
    v = check(bare)
    assert v.feasible and v.phase_id == "P3" and v.explanation is None
    assert v.warnings == ["no explanation: the decision log will not say why"]


def test_a_feasible_decision_says_when_its_green_starts_what_it_strands_and_who_waits() -> None:
    # every movement queues 1 vehicle, E2-s 6: P1 leaves the six others (E1-r is permissive)
    v = check('{"phase_id": "P1", "explanation": "x"}', E2_s=6, emergency=(("emv1", ["P3"]),))
    assert v.green_at == NOW and v.strands == 6 + 5
    assert v.emergency_waits == ["emv1 waits (needs P3)"]
    w = check('{"phase_id": "P3", "explanation": "x"}', E2_s=6, emergency=(("emv1", ["P3"]),))
    assert w.green_at == NOW + CLEARANCE and w.strands == 6 and w.emergency_waits == []
    # an emergency vehicle no phase can free (held by an incident) waits for none of them
    assert check("P1", emergency=(("emv2", []),)).emergency_waits == []


@pytest.mark.parametrize(
    "decision, problem",
    [
        ('{"explanation": "why"}', 'missing "phase_id"'),
        ('{"phase_id": "P7", "explanation": "x"}', "junction J has no phase 'P7'; valid: P1, P2"),
        ('{"phase_id": "P2", "explanation": "x",}', "malformed JSON"),
        ('{"phase_id": ' + "[" * 3000 + "]" * 3000 + "}", "JSON nested too deeply"),
        ('["P2", "because"]', "no JSON object found"),
        ("P2 because the queue is long", "no JSON object found"),
    ],
)
def test_a_bad_decision_names_its_problem(decision: str, problem: str) -> None:
    v = check(decision)
    assert not v.feasible
    assert any(problem in p for p in v.problems), v.problems


@pytest.mark.parametrize("explanation", ['"  "', "5"])
def test_an_empty_explanation_is_a_warning_not_a_problem(explanation: str) -> None:
    v = check('{"phase_id": "P2", "explanation": ' + explanation + "}")
    assert v.feasible and v.explanation is None
    assert v.warnings == ["no explanation: the decision log will not say why"]


def test_a_fully_blocked_phase_is_a_problem_a_partly_blocked_one_a_warning() -> None:
    full = options(facts(blocked=(block("E1-l", True), block("E3-l", True))))
    v = check('{"phase_id": "P2", "explanation": "x"}', full)
    assert not v.feasible
    assert v.problems == [
        "P2 only serves blocked movements (E1-l, E3-l): its green cannot discharge any "
        "vehicle; choose another phase"
    ]
    partly = options(facts(blocked=(block("E1-l", True),)))
    w = check('{"phase_id": "P2", "explanation": "x"}', partly)
    assert w.feasible and w.warnings == ["P2 serves blocked E1-l"]


# which phase frees an emergency vehicle ------------------------------------------------------
def at(movement: str | None, lane: str | None, speed: float = 0.0, **extra) -> ApproachingEmergency:
    return ApproachingEmergency("emv1", movement, 8.0, speed, 1.6, lane=lane, **extra)


def test_an_emergency_vehicle_stopped_at_the_line_is_freed_by_its_phase() -> None:
    e = at("E2-s", "E2-s_0", queued_ahead=0)
    assert e.stopped
    assert freeing_phases(e, JUNCTION) == (["P3"], [])


def test_an_emergency_vehicle_behind_a_roadblock_is_freed_by_no_phase() -> None:
    assert freeing_phases(at("E2-s", "E2-s_0", held_by="rbi0"), JUNCTION) == ([], [])


def test_a_permissive_turn_on_a_shared_lane_is_freed_by_the_phase_clearing_that_lane() -> None:
    # E1-r needs no phase itself, but the through traffic ahead of it on E1-s's lane does
    assert freeing_phases(at("E1-r", "E1-s_0"), JUNCTION) == (["P1"], ["E1-s"])


def test_several_emergency_vehicles_each_get_their_own_phases() -> None:
    vehicles = [at("E2-s", "E2-s_0"), at("E1-r", "E1-s_0"), at("E4-l", "E4-l_0", speed=9.0)]
    assert [freeing_phases(e, JUNCTION)[0] for e in vehicles] == [["P3"], ["P1"], ["P4"]]
    # a vehicle whose movement is unknown (it leaves the junction's movements) needs none
    assert freeing_phases(at(None, None), JUNCTION) == ([], [])


def test_a_give_way_green_does_not_free_one_standing_where_a_phase_gives_right_of_way() -> None:
    # P1 also lets E1-l turn, giving way to E3-s; P2 gives E1-l the junction
    p1 = Phase(0, "GGrr", 30, ("E1-s", "E3-s", "E1-l"), yielding=("E1-l",))
    junction = Junction("J", JUNCTION.movements, (p1, P2, P3, P4), ("E1-r",))
    assert freeing_phases(at("E1-l", "E1-l_0"), junction) == (["P2"], [])  # standing
    assert serving_phase("E1-l", junction.phases, standing=True) == "P2"
    # moving, the give-way green serves it too
    assert freeing_phases(at("E1-l", "E1-l_0", speed=9.0), junction) == (["P1", "P2"], [])
    # E3-s has right of way on P1: nothing changes for it
    assert freeing_phases(at("E3-s", "E3-s_0"), junction) == (["P1"], [])
    standing = facts((at("E1-l", "E1-l_0"),))
    reasons = justification(p1, junction.phases, standing, dict.fromkeys(MOVEMENTS, 0.0))
    assert reasons.contradicting[0].startswith("emergency vehicle emv1 on E1-l needs P2")


def test_minimum_green_warns_when_the_green_comes_later_than_the_clearance() -> None:
    late = check('{"phase_id": "P3", "explanation": "x"}', options(p3_green=NOW + CLEARANCE + 2))
    assert late.feasible and late.warnings == ["minimum green: P3 would start at t=105"]
    on_time = check('{"phase_id": "P3", "explanation": "x"}', options(p3_green=NOW + CLEARANCE))
    assert on_time.warnings == []
    # the current phase is green already: its green start lies in the past, never a warning
    assert check('{"phase_id": "P1", "explanation": "x"}').warnings == []


# the interlock's earliest green --------------------------------------------------------------
GREENS = ["GGrr", "rrGG", "rGrG"]
CFG = InterlockConfig(yellow=3, all_red=2, min_green=5)


def test_the_current_green_phase_is_green_since_its_start() -> None:
    il = SignalInterlock(GREENS, CFG, now=0)
    assert il.earliest_green(0, now=2) == 0
    il.request(1, now=6)
    for t in range(7, 12):
        il.advance(t)
    assert il.stage is Stage.GREEN and il.green_since == 11
    assert il.earliest_green(1, now=14) == 11


def test_another_phase_during_green_waits_for_min_green_and_clearance() -> None:
    il = SignalInterlock(GREENS, CFG, now=0)
    assert il.clearance == 5
    assert il.earliest_green(1, now=2) == 5 + 5  # min green ends at 5, then yellow and all-red
    assert il.earliest_green(2, now=9) == 9 + 5  # past min green: right now, then clearance
    deferred = il.request(1, now=2)
    assert deferred.status == "deferred" and deferred.green_at == il.earliest_green(1, now=2)


def test_during_a_transition_the_target_and_the_others() -> None:
    il = SignalInterlock(GREENS, CFG, now=0)
    assert il.request(1, now=6).status == "applied"  # yellow 6..9, all-red 9..11, green 11
    for now, stage in ((7, Stage.YELLOW), (10, Stage.ALL_RED)):
        il.advance(now)
        assert il.stage is stage
        assert il.earliest_green(1, now) == 11  # the target: when its green starts
        # any other: the target's minimum green (11..16), then the clearance
        assert il.earliest_green(0, now) == il.earliest_green(2, now) == 16 + 5


def test_earliest_green_of_an_unknown_phase_is_refused() -> None:
    with pytest.raises(ValueError, match="valid phases are 0..2"):
        SignalInterlock(GREENS, CFG).earliest_green(3, now=0)


def test_the_eta_of_an_emergency_vehicle_does_not_grow_when_it_stops() -> None:
    moving, slowing, stopped = (eta(80.0, v, speed_limit=10.0) for v in (10.0, 4.0, 0.0))
    assert moving == slowing == stopped == 8.0
    assert eta(40.0, 0.0, 10.0) < stopped  # closer, sooner
    assert eta(80.0, 20.0, 10.0) == 4.0  # faster than the limit: its own speed


def test_the_situation_text_names_the_phase_that_frees_each_emergency_vehicle() -> None:
    vehicles = [
        ApproachingEmergency("emv1", "E2-s", 8.0, 0.0, 0.6, lane="E2-s_0", queued_ahead=0),
        ApproachingEmergency("emv2", "E1-r", 30.0, 0.0, 2.1, lane="E1-s_0", queued_ahead=3),
        ApproachingEmergency("emv3", "E4-s", 46.0, 0.0, 3.3, lane="E4-s_0", held_by="rbi0"),
        ApproachingEmergency("emv4", "E2-s", 52.0, 0.0, 3.7, lane="up_0", via="cluster_12_34"),
    ]
    names = {JUNCTION.id: "J", "cluster_12_34": "L2"}
    text = JunctionSituation.of(JUNCTION, facts(emergency=tuple(vehicles)), names).to_text()
    lines = text.split("; EMERGENCY ")
    assert "emv1 for E2-s 8 m, stopped behind 0 veh, ETA 1 s (0 s clear); freed by P3" in lines[0]
    assert "emv2 for E1-r 30 m, stopped behind 3 veh" in lines[1]
    assert "freed by P1 (clears its lane shared with E1-s)" in lines[1]
    assert "emv3 for E4-s 46 m" in lines[2] and "held by rbi0: no phase frees it" in lines[2]
    # one waiting at the light before, named as replies name it
    assert "emv4 for E2-s 52 m via L2" in lines[3] and "stopped behind 0 veh" in lines[3]
    assert "freed by P3" in lines[3]
    overview = JunctionSituation.of(JUNCTION, facts(emergency=tuple(vehicles)), names).summary()
    assert "EMERGENCY emv4 for E2-s 52 m via L2 (P3), ETA 4 s" in overview


def test_with_no_queue_anywhere_justification_says_any_phase_is_equivalent() -> None:
    r = justification(P2, PHASES, facts(), dict.fromkeys(MOVEMENTS, 0.0))
    assert r.supporting == [
        "no vehicle is queued where a green could move it: any phase is equivalent"
    ]
    assert r.contradicting == []


def test_the_current_phase_in_its_yellow_says_when_its_green_really_starts() -> None:
    # P1 is being switched to: its green comes after the yellow, at t=103
    switching = phase_options(PHASES, facts(), [NOW + CLEARANCE, NOW, NOW, NOW], current=0)
    v = check('{"phase_id": "P1", "explanation": "x"}', switching)
    assert v.feasible and v.green_at == NOW + CLEARANCE
