"""The agent's pure parts on hand-made inputs: rule reasoner, memory, format conversion."""

from __future__ import annotations

import anyio

from client_examples.llm_backends import AnthropicBackend, Message, OpenAIBackend, ToolCall
from client_examples.memory import CycleNote, DialogueMemory
from client_examples.rule_reasoner import RuleDecision, RuleReasoner

PHASES = {
    "P1": ["E1-s", "E3-s"],
    "P2": ["E1-l", "E3-l"],
    "P3": ["E2-s", "E4-s"],
    "P4": ["E2-l", "E4-l"],
}
MOVES = [f"E{k}-{d}" for k in range(1, 5) for d in "sl"] + ["E1-r"]
LANES = {m: [f"{m}_0"] for m in MOVES} | {"E1-r": ["E1-s_0"]}  # E1-r shares E1-s's lane


def snapshot(
    queues: dict[str, float],
    *,
    age: float = 30.0,
    phase: str = "P1",
    emergency: list | None = None,
    blocked: list | None = None,
    failed: tuple[str, ...] = (),
    spillback: tuple[str, ...] = (),
    time: float = 100.0,
) -> dict:
    return {
        "phase": {"phase_id": phase, "phase_age": age, "in_yellow": False, "time": time},
        "queues": {
            m: {"vehicles": -1 if m in failed else queues.get(m, 0), "metres": 0} for m in MOVES
        },
        "situation": {
            "emergency_vehicles": emergency or [],
            "blocked_movements": blocked or [],
            "sensor_status": {m: "failed" if m in failed else "ok" for m in MOVES},
            "spillback": list(spillback),
        },
        "actions": [
            {
                "phase_id": p,
                "fully_blocked": bool(blocked)
                and all(
                    any(b["movement"] == m and b["fully_blocked"] for b in blocked) for m in ms
                ),
            }
            for p, ms in PHASES.items()
        ],
    }


def closed(movement: str, lanes_blocked: int, lanes: int) -> dict:
    """A blocked movement as the situation reports it (roadblock rbi0 since t=0)."""
    return {
        "movement": movement,
        "fully_blocked": lanes_blocked == lanes,
        "lanes_blocked": lanes_blocked,
        "lanes": lanes,
        "incident": "rbi0",
        "since": 0,
    }


def decide(snap: dict, aux_phase: str = "P1", reasoner: RuleReasoner | None = None):
    reasoner = reasoner or RuleReasoner()
    calls: list[str] = []

    async def call(name: str, args: dict) -> dict:
        calls.append(name)
        if name == "get_signal_phase_structure":
            return {"phases": PHASES, "yellow": 3.0, "all_red": 0.0}
        if name == "get_intersection_layout":
            return {"movements": {m: {"direction": m[-1], "lanes": LANES[m]} for m in MOVES}}
        if name == "get_junction_snapshot":
            return snap
        if name == "get_auxiliary_decision":
            return {"phase_id": aux_phase, "advisor": "max_pressure", "rationale": "r"}
        raise AssertionError(name)

    decision = anyio.run(reasoner.decide, "J", call)
    return decision, calls


def decide_expecting(reasoner: RuleReasoner, snap: dict, expected: str) -> RuleDecision:
    """``reasoner``'s decision on ``snap``, the advisor asking for P1; it must be ``expected``
    (a failure names the snapshot's time)."""
    decision, _ = decide(snap, aux_phase="P1", reasoner=reasoner)
    assert decision.phase_id == expected, (snap["phase"]["time"], decision.explanation)
    return decision


def test_normal_traffic_follows_the_advisor() -> None:
    decision, calls = decide(snapshot({"E2-s": 9}), aux_phase="P3")
    assert decision.phase_id == "P3" and "get_auxiliary_decision" in calls


def emv(
    vid: str, movement: str, phase: str | None, distance: float, speed: float, ahead: int = 0
) -> dict:
    # the server's time with its way clear, at the speed limit (13.9 m/s), which the reasoner
    # times its green by
    clear = min(distance / max(speed, 13.9), 999.0)
    return {
        "vehicle": vid,
        "movement": movement,
        "phase_id": phase,
        "freed_by": [phase] if phase else [],
        "distance_m": distance,
        "speed": speed,
        "queued_ahead": ahead,
        "clear_s": clear,
    }


def test_emergency_vehicle_first() -> None:
    vehicles = [emv("emv1", "E2-l", "P4", 60, 10), emv("emv2", "E1-s", "P1", 400, 10)]
    decision, calls = decide(snapshot({"E2-s": 30}, emergency=vehicles), aux_phase="P3")
    assert decision.phase_id == "P4" and "emv1" in decision.explanation
    # consulted all the same, so that a stateful advisor keeps in step with the junction
    assert "get_auxiliary_decision" in calls
    assert "emv2" in decision.explanation and "29 s away" in decision.explanation  # why not


def test_a_moving_emergency_vehicle_is_served_late() -> None:
    # 4.3 s away it is within yellow (3 s) plus the start-up loss (2 s); 5.8 s away it is not
    for distance, expected in ((80, "P3"), (60, "P4")):
        vehicles = [emv("emv1", "E2-l", "P4", distance, 10)]
        decision, _ = decide(snapshot({"E2-s": 30}, emergency=vehicles), aux_phase="P3")
        assert decision.phase_id == expected, decision.explanation
    assert "emv1" in decision.explanation


def test_emergency_vehicle_on_a_permissive_turn_gets_the_phase_that_clears_its_lane() -> None:
    turning = [emv("emv1", "E1-r", None, 40, 0.0)]  # no phase lists E1-r
    decision, _ = decide(snapshot({"E2-s": 9}, emergency=turning, phase="P3"), aux_phase="P3")
    assert decision.phase_id == "P1" and "emv1" in decision.explanation


def test_emergency_vehicle_far_away_is_left_to_the_advisor() -> None:
    decision, calls = decide(
        snapshot({"E2-s": 12}, emergency=[emv("emv1", "E1-s", "P1", 400, 10)], phase="P3"),
        aux_phase="P3",
    )
    assert decision.phase_id == "P3" and "get_auxiliary_decision" in calls
    assert "emv1" in decision.explanation and "not served" in decision.explanation


def test_standing_emergency_vehicle_is_served_with_its_queue() -> None:
    standing = [emv("emv1", "E2-l", "P4", 120, 0.0)]
    decision, _ = decide(snapshot({"E2-l": 16}, emergency=standing), aux_phase="P1")
    assert decision.phase_id == "P4" and "standing" in decision.explanation


def test_an_emergency_vehicle_not_yet_on_the_detectors_is_only_coming() -> None:
    # told 20 s ahead, 250 m back in a queue the detectors do not reach: not served yet
    far = [{**emv("emv1", "E2-l", "P4", 250, 0.0), "detected": False}]
    decision, _ = decide(snapshot({"E2-l": 16}, emergency=far), aux_phase="P1")
    assert decision.phase_id == "P1"


def test_the_nearest_in_time_goes_first_and_a_green_that_serves_it_is_kept() -> None:
    vehicles = [emv("emv1", "E1-s", "P1", 60, 10), emv("emv2", "E2-s", "P3", 60, 10)]
    decision, _ = decide(snapshot({}, emergency=vehicles, phase="P1"), aux_phase="P3")
    assert decision.phase_id == "P1" and "keeps its green" in decision.explanation
    # nearer, emv2 goes first, although P1's green serves emv1
    vehicles[1] = emv("emv2", "E2-s", "P3", 40, 10)
    decision, _ = decide(snapshot({}, emergency=vehicles, phase="P1"), aux_phase="P1")
    assert decision.phase_id == "P3" and "emv2" in decision.explanation.split(";")[0]


def test_emergency_vehicle_behind_a_backed_up_exit_is_not_chased() -> None:
    vehicles = [emv("emv1", "E2-s", "P3", 30, 0.0)]
    decision, _ = decide(
        snapshot({"E1-s": 9}, emergency=vehicles, spillback=("E2-s",)), aux_phase="P1"
    )
    assert decision.phase_id == "P1" and "backing up" in decision.explanation


def test_emergency_vehicle_at_the_light_before_is_served_only_to_clear_the_link() -> None:
    # standing at the upstream light, 20 m from here over a short link
    waiting = [emv("emv1", "E2-s", "P3", 20, 0.0) | {"via": "L7"}]
    decision, _ = decide(snapshot({"E1-s": 4, "E2-s": 0}, emergency=waiting), aux_phase="P1")
    assert decision.phase_id == "P1" and "stands at L7" in decision.explanation
    decision, _ = decide(snapshot({"E1-s": 4, "E2-s": 2}, emergency=waiting), aux_phase="P1")
    assert decision.phase_id == "P3" and "emv1 at L7, next on E2-s" in decision.explanation


def test_switch_that_strands_a_long_queue_waits_until_the_vehicle_is_imminent() -> None:
    queues = {"E1-s": 30, "E3-s": 20}
    early = [emv("emv1", "E2-s", "P3", 120, 0.0)]  # standing: served at once, but for that
    decision, _ = decide(snapshot(queues, emergency=early), aux_phase="P1")
    assert decision.phase_id == "P1" and "strand 50 vehicles" in decision.explanation
    close = [emv("emv1", "E2-s", "P3", 50, 10)]
    decision, _ = decide(snapshot(queues, emergency=close), aux_phase="P1")
    assert decision.phase_id == "P3"


def test_a_green_that_does_not_move_the_vehicle_stops_being_held() -> None:
    reasoner = RuleReasoner()
    standing = [emv("emv1", "E2-s", "P3", 20, 0.0)]
    for t, expected in ((100.0, "P3"), (110.0, "P3"), (115.0, "P1"), (300.0, "P1")):
        snap = snapshot({"E1-s": 5}, emergency=standing, phase="P3", time=t)
        decision = decide_expecting(reasoner, snap, expected)
    assert "left to the advisor until it has moved" in decision.explanation
    moved = [emv("emv1", "E2-s", "P3", 4, 0.0)]  # 16 m on: it is served again
    decision, _ = decide(
        snapshot({"E1-s": 5}, emergency=moved, phase="P3", time=305.0),
        aux_phase="P1",
        reasoner=reasoner,
    )
    assert decision.phase_id == "P3", decision.explanation


def test_a_crawl_under_green_is_not_held_for_and_is_reconsidered_later() -> None:
    reasoner = RuleReasoner()
    # it crawls 10 m in 30 s of green (a queue held further on, not by this signal)
    timeline = [(100.0, 120.0, "P3"), (130.0, 110.0, "P1"), (180.0, 100.0, "P1")]
    timeline += [(200.0, 60.0, "P3")]  # once it has moved on, it is reconsidered and served
    for t, distance, expected in timeline:
        vehicles = [emv("emv1", "E2-s", "P3", distance, 0.3)]
        snap = snapshot({"E1-s": 5}, emergency=vehicles, phase="P3", time=t)
        decide_expecting(reasoner, snap, expected)
    first = RuleReasoner()
    moving = [(100.0, 120.0), (130.0, 100.0), (160.0, 80.0), (190.0, 60.0)]
    for t, distance in moving:  # 20 m in each window: it keeps its green
        vehicles = [emv("emv1", "E2-s", "P3", distance, 0.3)]
        snap = snapshot({"E1-s": 5}, emergency=vehicles, phase="P3", time=t)
        decide_expecting(first, snap, "P3")


def test_fully_blocked_phase_is_never_chosen() -> None:
    blocked = [closed(m, 1, 1) for m in ("E1-l", "E3-l")]
    decision, _ = decide(
        snapshot({"E1-l": 25, "E3-l": 5, "E2-s": 3}, blocked=blocked, phase="P2", age=40),
        aux_phase="P2",
    )
    assert decision.phase_id == "P3"  # P2's 30 vehicles cannot move


def test_partly_blocked_movement_counts_its_open_lanes() -> None:
    blocked = [closed("E1-s", 1, 2), closed("E1-l", 1, 1), closed("E3-l", 1, 1)]
    # the advisor asks for the blocked P2; of the rest P3 has 8 movable, P1 6 (half of 12)
    decision, _ = decide(
        snapshot({"E1-s": 12, "E2-s": 8}, blocked=blocked, phase="P4"), aux_phase="P2"
    )
    assert decision.phase_id == "P3" and "P1 6" in decision.explanation


def test_under_an_incident_or_outage_the_advisor_is_followed_otherwise() -> None:
    partly = [closed("E1-s", 1, 2)]
    decision, _ = decide(snapshot({"E2-s": 20}, blocked=partly), aux_phase="P4")
    assert decision.phase_id == "P4" and "blocked: E1-s (1/2 lanes)" in decision.explanation
    decision, _ = decide(snapshot({"E2-s": 20}, failed=("E1-l",)), aux_phase="P4")
    assert decision.phase_id == "P4" and "estimated: E1-l" in decision.explanation


def test_a_movement_behind_a_failed_sensor_is_served_after_90_s_of_red() -> None:
    reasoner = RuleReasoner()
    decide(snapshot({"E2-s": 10, "E4-s": 10}, phase="P3"), aux_phase="P3", reasoner=reasoner)
    # E2 and E4 fail at t=110: an advisor reading 0 there keeps P1 green for good
    failed = ("E2-s", "E4-s", "E2-l", "E4-l")
    for t, expected in ((110.0, "P1"), (185.0, "P1"), (195.0, "P3")):
        snap = snapshot({"E1-s": 4}, failed=failed, phase="P1", time=t)
        decision = decide_expecting(reasoner, snap, expected)
    assert "has been red for 95 s" in decision.explanation


def test_memory_keeps_the_last_explanation_and_folds_old_cycles() -> None:
    memory = DialogueMemory(budget_tokens=30)
    assert "first decision" in memory.context("J")
    for t in range(40):
        memory.remember("J", CycleNote(5.0 * t, f"P{t % 4 + 1}", f"reason {t}"))
    text = memory.context("J")
    assert "Previous decision (t=195 s): P4 because reason 39" in text
    assert "older decisions" in text and len(text) < 400


def test_backend_formats() -> None:
    call = ToolCall("c1", "get_occupancy", {"junction_id": "J"})
    history = [
        Message("user", "decide"),
        Message("assistant", "", [call, ToolCall("c2", "get_phase_id", {"junction_id": "J"})]),
        Message("tool", "E1-s: 30%", tool_call_id="c1"),
        Message("tool", "P1 green", tool_call_id="c2"),
    ]
    anthropic = AnthropicBackend.convert(history)
    assert [m["role"] for m in anthropic] == ["user", "assistant", "user"]
    assert [b["tool_use_id"] for b in anthropic[2]["content"]] == ["c1", "c2"]
    assert anthropic[1]["content"][0] == {
        "type": "tool_use",
        "id": "c1",
        "name": "get_occupancy",
        "input": {"junction_id": "J"},
    }
    openai = OpenAIBackend.convert("sys", history)
    assert openai[0] == {"role": "system", "content": "sys"}
    assert openai[2]["tool_calls"][0]["function"]["arguments"] == '{"junction_id": "J"}'
    assert openai[3] == {"role": "tool", "tool_call_id": "c1", "content": "E1-s: 30%"}


def test_only_green_time_counts_towards_the_progress_window() -> None:
    reasoner = RuleReasoner()
    # held at t=100, then P1 is shown (its green ended), then P3 again from t=140
    timeline = [(100.0, "P3", 120.0), (110.0, "P1", 118.0), (140.0, "P3", 110.0)]
    for t, shown, distance in timeline:
        vehicles = [emv("emv1", "E2-s", "P3", distance, 0.3)]
        snap = snapshot({"E1-s": 5}, emergency=vehicles, phase=shown, time=t)
        decide_expecting(reasoner, snap, "P3")


def test_deep_in_a_queue_the_queue_ahead_leaving_is_progress() -> None:
    reasoner = RuleReasoner()
    # 170 m back it stands while the start of P3's green works back to it
    for t, ahead in ((100.0, 22), (115.0, 18), (130.0, 12)):
        vehicles = [emv("emv1", "E2-s", "P3", 170.0, 0.0, ahead=ahead)]
        snap = snapshot({"E1-s": 5}, emergency=vehicles, phase="P3", time=t)
        decide_expecting(reasoner, snap, "P3")
    # a window in which nothing ahead of it left: given up
    vehicles = [emv("emv1", "E2-s", "P3", 170.0, 0.0, ahead=12)]
    decision, _ = decide(
        snapshot({"E1-s": 5}, emergency=vehicles, phase="P3", time=145.0),
        aux_phase="P1",
        reasoner=reasoner,
    )
    assert decision.phase_id == "P1" and "emv1 moved 0 m in 15 s" in decision.explanation


def test_when_one_vehicle_is_given_up_the_next_is_still_served() -> None:
    reasoner = RuleReasoner()
    for t, distance in ((100.0, 12.0), (130.0, 10.0)):
        vehicles = [
            emv("emv1", "E2-s", "P3", distance, 0.3),  # crawls under P3's green
            emv("emv2", "E2-l", "P4", 40.0, 10.0),  # arrives in 3 s, after emv1's ETA
        ]
        decision, _ = decide(
            snapshot({"E1-s": 5}, emergency=vehicles, phase="P3", time=t),
            aux_phase="P1",
            reasoner=reasoner,
        )
    assert decision.phase_id == "P4" and "emv2" in decision.explanation
    assert "emv1 moved 2 m in 30 s of green" in decision.explanation


def test_the_most_interesting_decisions_are_kept_one_per_junction_and_moment(tmp_path) -> None:
    import base64
    import json

    from client_examples.decision_pictures import PictureKeeper, interest
    from client_examples.decision_trace import DecisionRecord

    def record(t: float, jid: str, **extra) -> DecisionRecord:
        return DecisionRecord(time=t, junction_id=jid, mode="la-light", llm="rule", **extra)

    routine = record(5.0, "J", status="applied", explanation="normal traffic")
    emergency = record(10.0, "J", status="applied", emergency=["emv1"])
    assert interest(routine) == 0 and interest(emergency) == 3.5
    assert interest(record(0.0, "J", fallback=True)) == 2.0
    assert interest(record(0.0, "J", explanation="blocked: E1-l (1/2 lanes)")) == 1.5
    keeper = PictureKeeper(keep=2)
    png = base64.b64encode(b"\x89PNG-fake").decode()
    candidates = [
        emergency,
        record(20.0, "J", emergency=["emv1"]),  # the same moment at J: not taken again
        record(20.0, "K", fallback=True),
        record(60.0, "J", emergency=["emv1", "emv2"]),  # pushes K's fallback out
        routine,
    ]
    for r in candidates:
        if keeper.wants(r, interest(r)):
            keeper.add(r, interest(r), f"{r.junction_id} t={r.time:g}", png)
    index = keeper.write(tmp_path)
    assert [(p["junction_id"], p["time"]) for p in index] == [("J", 60.0), ("J", 10.0)]
    assert json.loads((tmp_path / "pictures.json").read_text()) == index
    assert (tmp_path / index[0]["file"]).read_bytes() == b"\x89PNG-fake"


def test_a_light_not_watched_for_a_while_is_watched_afresh() -> None:
    """The network supervisor's rule reasoner sees a light only while it needs attention:
    a movement it last saw green before a gap has not been red since (the autopilot drove
    it meanwhile). Deciding every interval, 95 s of red behind a failed sensor get served."""
    failed_red = {"E4-s": 6}  # E2-s's sensor failed; its partner E4-s holds vehicles
    outcomes = {}
    for gap in (None, 5.0):
        reasoner = RuleReasoner(watch_gap=gap)
        for t in (0.0, 95.0):
            decision, _ = decide(
                snapshot(failed_red, failed=("E2-s",), phase="P1", time=t),
                aux_phase="P1",
                reasoner=reasoner,
            )
        outcomes[gap] = decision
    assert outcomes[None].phase_id == "P3" and "has been red for 95 s" in outcomes[None].explanation
    assert outcomes[5.0].phase_id == "P1", outcomes[5.0].explanation
