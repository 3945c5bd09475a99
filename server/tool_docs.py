"""Tool descriptions in the paper's tool-prompt format: Description, Input, Output, Example."""

from __future__ import annotations


def doc(description: str, inputs: str, output: str, example: str) -> str:
    return f"Description: {description}\nInput: {inputs}\nOutput: {output}\nExample: {example}"


J = 'junction_id (str): a traffic-light id from list_junctions, e.g. "J"'

DOCS = {
    "list_junctions": doc(
        "List the signalised junctions of the loaded network with their approaches and phases.",
        "none.",
        "network, scenario, simulation time and, per junction, its id, approaches and phase ids.",
        '{"junctions": [{"junction_id": "J", "approaches": 4, "phases": ["P1","P2","P3","P4"]}]}',
    ),
    "load_scenario": doc(
        "Start a new simulation, discarding the current one. Networks: three_way, four_way, "
        "shanghai (synthetic 18-junction grid), or the network the server was started with.",
        "network (str), scenario (str: normal, emv, rbi, so or a combination like emv+so), "
        "seed (int), horizon (seconds).",
        "what was loaded and how many events are scheduled.",
        '{"network": "four_way", "scenario": "emv", "seed": 1, "horizon": 3600}',
    ),
    "get_intersection_layout": doc(
        "Static layout of a junction: every movement (incoming edge + direction), its lanes "
        "and the edges it feeds. Directions: s through, l left, r right, t u-turn.",
        J,
        "movement id -> direction, number_of_lanes, lanes, feeds, permissive.",
        '{"E1-s": {"direction": "s", "number_of_lanes": 2}, "E1-l": {"direction": "l", '
        '"number_of_lanes": 1}, ...}',
    ),
    "get_signal_phase_structure": doc(
        "The junction's green phases P1..Pn and the movements each one gives green; "
        "movements always permitted (e.g. right turns); yellow and minimum green times.",
        J,
        "phase id -> list of movements, plus timing constraints.",
        '{"P1": ["E1-s", "E3-s"], "P2": ["E1-l", "E3-l"], "P3": ["E2-s", "E4-s"], '
        '"P4": ["E2-l", "E4-l"]}',
    ),
    "get_occupancy": doc(
        "Occupancy of each movement's detectors (last 150 m of its lanes) in percent. "
        "A failed sensor reads -1, shown as -100%: treat it as unknown, not as empty.",
        J,
        "movement id -> occupancy % (-1 when the sensor failed).",
        "E1-s: 34%, E1-l: 5%, E2-s: -100%, ...",
    ),
    "get_queue_length": doc(
        "Queue per movement within the detection range: halting vehicles and metres of queue. "
        "-1 means the sensor failed.",
        J,
        "movement id -> vehicles, metres.",
        "E1-s: 7 veh (52 m), E2-l: 2 veh (12 m), ...",
    ),
    "get_phase_id": doc(
        "The current signal phase, how long it has been green, whether a yellow/all-red "
        "transition is running, a queued (deferred) request, and the earliest switch time.",
        J,
        "phase_id, phase_age, in_yellow, pending_phase, earliest_switch.",
        "P2 green for 12 s; earliest switch t=305",
    ),
    "get_junction_situation": doc(
        "Unusual conditions at the junction: approaching emergency vehicles (movement, phase "
        "that serves it, distance, speed, ETA), movements blocked by incidents and since when, "
        "sensor status per movement, spillback at the exits, and vehicles standing still for "
        "300 s or more (a deadlock no phase choice may clear).",
        J,
        "emergency_vehicles, blocked_movements, sensor_status, spillback, stuck_vehicles, "
        "anomaly flag.",
        "EMERGENCY emv3 on E4-s (P3) 120 m away, ETA 10 s; E1-l BLOCKED by rbi0 since t=672",
    ),
    "get_junction_snapshot": doc(
        "Every dynamic fact of the junction in one call (phase state, occupancy, queues, "
        "situation, available actions), to save round trips.",
        J,
        "phase, occupancy, queues, situation, actions.",
        "P1 green for 10 s; occupancy: E1-s: 30%, ...; situation: normal",
    ),
    "get_auxiliary_decision": doc(
        "Ask a conventional controller which phase it would choose now, with its rationale. "
        "Advisors: unitsa (default; the universal RL controller, keep or next phase), "
        "max_pressure, webster, sotl, fixed_time, intellilight, presslight, attendlight. Use it "
        "as a second opinion in normal traffic; check it against the situation in unusual "
        "events.",
        f"{J}; advisor (optional).",
        "phase_id and rationale.",
        'unitsa suggests P2: "UniTSA moves on to P2 (p=0.83)"',
    ),
    "get_available_actions": doc(
        "The phases that can be chosen now: movements served, which of them are blocked, "
        "whether every served movement is blocked, and the earliest time its green can start "
        "(minimum green and yellow included).",
        J,
        "list of phase_id, movements, blocked_movements, fully_blocked, earliest_green, current.",
        "P1 (E1-s + E3-s) from t=120 CURRENT; P2 (E1-l + E3-l) from t=123 ALL BLOCKED",
    ),
    "evaluate_action_feasibility": doc(
        "Check a decision before executing it: it must be JSON of the form "
        '{"phase_id": "P<n>", "explanation": "..."}, name an existing phase of this junction, '
        "and not give green only to blocked movements. Returns the exact problems to fix.",
        f"{J}; decision (str): your raw decision text or JSON.",
        "feasible (bool), phase_id, problems, warnings.",
        'decision \'{"phase_id": "P5", "explanation": "..."}\' -> not feasible: junction J has '
        "no phase 'P5'; valid: P1, P2, P3, P4",
    ),
    "justify_decision_logic": doc(
        "Record the reasoning behind a decision in the decision log and get back the facts "
        "that support or contradict it (what the phase serves, emergency vehicles, blocked "
        "movements, failed sensors, queues versus the alternatives).",
        f'{J}; phase_id (str, e.g. "P2"); explanation (str).',
        "serves, supporting facts, contradicting facts.",
        "P3 serves E2-s, E4-s. For: serves emergency vehicle emv3 on E4-s. Against: none.",
    ),
    "set_phase": doc(
        "Request the next green phase. The safety interlock runs the yellow (and all-red) "
        "and enforces minimum green: an early request is deferred, never executed early, and "
        "the reply says when the green starts. Requesting the current phase keeps it.",
        f'{J}; phase_id (str, e.g. "P2"); explanation (str, optional, logged).',
        "status applied | kept | deferred, green_at, reason.",
        "P2 applied (green at t=308): transition started (yellow first)",
    ),
    "step": doc(
        "Advance the simulation. Junctions that got no set_phase in the interval follow the "
        "autopilot advisor. Default: one decision interval (5 s).",
        "seconds (int, 1..3600, optional).",
        "new time, arrivals, running vehicles, events that started or ended, done flag.",
        "t=310 s: +4 arrived, 61 running; events: roadblock rbi0 started",
    ),
    "get_metrics": doc(
        "Average travel time (ATT), waiting time (AWT) and the same for emergency vehicles "
        "(AETT, AEWT) so far; final values from SUMO's trip records once the horizon is reached.",
        "none.",
        "att, awt, aett, aewt, vehicles, finished, unfinished, final.",
        "t=600: ATT 85.2 s, AWT 14.1 s, AETT 80.0 s, AEWT 9.0 s over 498 vehicles",
    ),
}
