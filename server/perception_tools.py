"""Perception tools: the junction's static layout and phases, and what its sensors and the
situation show now."""

from __future__ import annotations

from . import control_models as cm
from . import perception_models as pm
from . import situation_models as sm
from .live_run import LiveRun
from .toolkit import READ, Toolset, doc

TOOLS = Toolset()


TOOLS.junction_tool(
    READ,
    pm.IntersectionLayout,
    doc(
        "Static layout: each movement (incoming edge + direction s/l/r/t), its lanes, "
        "the edges it feeds, whether it is permissive, which movements share its lanes.",
        "junction_id.",
        "movement -> direction, lanes, feeds, permissive, sharing.",
        "E1-r: r, 1 lane(s) (permissive), lane shared with E1-s",
    ),
    LiveRun.get_intersection_layout,
)


TOOLS.junction_tool(
    READ,
    pm.PhaseStructure,
    doc(
        "Green phases P1..Pn with the movements each serves, always-permitted movements, "
        "yellow and minimum green.",
        "junction_id.",
        "phase -> movements, timings.",
        "P1: E1-s + E3-s; P2: E1-l + E3-l",
    ),
    LiveRun.get_signal_phase_structure,
)


TOOLS.junction_tool(
    READ,
    pm.Occupancy,
    doc(
        "Detector occupancy per movement in percent. -100% is a failed sensor: unknown, not empty.",
        "junction_id.",
        "movement -> %.",
        "E1-s: 34%, E2-s: -100%",
    ),
    LiveRun.get_occupancy,
)


TOOLS.junction_tool(
    READ,
    pm.QueueLength,
    doc(
        "Halting vehicles and queue metres per movement in the detection zone (-1: "
        "sensor failed). Movements sharing a lane count the same vehicles and say so.",
        "junction_id.",
        "movement -> vehicles, metres, shared_with.",
        "E1-r: 7 veh (52 m; lane shared with E1-s)",
    ),
    LiveRun.get_queue_length,
)


TOOLS.junction_tool(
    READ,
    pm.PhaseState,
    doc(
        "Current phase, its green age, whether yellow/all-red runs, a queued request, "
        "the earliest switch time.",
        "junction_id.",
        "phase_id, phase_age, in_yellow, pending_phase, earliest_switch.",
        "P2 green for 12 s; earliest switch t=305",
    ),
    LiveRun.get_phase_id,
)


TOOLS.junction_tool(
    READ,
    sm.JunctionSituation,
    doc(
        "Unusual conditions: emergency vehicles (distance, stopped or not, vehicles "
        "ahead, incident holding it, phases freeing it, ETA), blocked movements, failed"
        " sensors, spillback, vehicles standing >= 300 s.",
        "junction_id.",
        "emergency vehicles, blocks, sensors, spillback, stuck, anomaly.",
        "EMERGENCY emv3 on E4-s 120 m, 12 m/s, ETA 10 s; freed by P3",
    ),
    LiveRun.get_junction_situation,
)


TOOLS.run_tool(
    READ,
    cm.NetworkSituation,
    doc(
        "Every junction that needs attention (emergency vehicle, blocked movement, "
        "failed sensor, spillback, stuck vehicles), one line each.",
        "none.",
        "junction -> line.",
        "L4: EMERGENCY emv2 on E7-s 80 m (P2)",
    ),
    LiveRun.get_network_situation,
)


TOOLS.junction_tool(
    READ,
    pm.JunctionSnapshot,
    doc(
        "Phase state, occupancy, queues, situation and actions in one call.",
        "junction_id.",
        "phase, occupancy, queues, situation, actions.",
        "P1 green for 10 s; occupancy: E1-s: 30%, ...",
    ),
    LiveRun.get_junction_snapshot,
)


TOOLS.junction_tool(
    READ,
    pm.JunctionPicture,
    doc(
        "A picture of the junction now, for vision models: lanes to scale, signal "
        "colour per stop line, queues, emergency vehicles (stars), blocked lanes (x), "
        "failed sensors (grey).",
        "junction_id.",
        "a PNG and a caption.",
        "J t=310: P3 green for 5 s; normal",
    ),
    LiveRun.render_junction,
)
