"""Perception tools: the junction's static layout and phases, and what its sensors and the
situation show now."""

from __future__ import annotations

from typing import Annotated

from mcp.server.mcpserver import Context
from mcp.types import CallToolResult

from . import perception_models as pm
from .live_run import LiveRun
from .toolkit import READ, J, JunctionId, Toolset, call_run, doc

TOOLS = Toolset()


@TOOLS.tool(
    READ,
    doc(
        "Static layout of a junction: every movement (incoming edge + direction), its lanes "
        "and the edges it feeds. Directions: s through, l left, r right, t u-turn.",
        J,
        "movement id -> direction, number_of_lanes, lanes, feeds, permissive.",
        '{"E1-s": {"direction": "s", "number_of_lanes": 2}, "E1-l": {"direction": "l", '
        '"number_of_lanes": 1}, ...}',
    ),
)
async def get_intersection_layout(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, pm.IntersectionLayout]:
    return await call_run(ctx, LiveRun.get_intersection_layout, junction_id)


@TOOLS.tool(
    READ,
    doc(
        "The junction's green phases P1..Pn and the movements each one gives green; "
        "movements always permitted (e.g. right turns); yellow and minimum green times.",
        J,
        "phase id -> list of movements, plus timing constraints.",
        '{"P1": ["E1-s", "E3-s"], "P2": ["E1-l", "E3-l"], "P3": ["E2-s", "E4-s"], '
        '"P4": ["E2-l", "E4-l"]}',
    ),
)
async def get_signal_phase_structure(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, pm.PhaseStructure]:
    return await call_run(ctx, LiveRun.get_signal_phase_structure, junction_id)


@TOOLS.tool(
    READ,
    doc(
        "Occupancy of each movement's detectors (last 150 m of its lanes) in percent. "
        "A failed sensor reads -1, shown as -100%: treat it as unknown, not as empty.",
        J,
        "movement id -> occupancy % (-1 when the sensor failed).",
        "E1-s: 34%, E1-l: 5%, E2-s: -100%, ...",
    ),
)
async def get_occupancy(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, pm.Occupancy]:
    return await call_run(ctx, LiveRun.get_occupancy, junction_id)


@TOOLS.tool(
    READ,
    doc(
        "Queue per movement within the detection range: halting vehicles and metres of queue. "
        "-1 means the sensor failed.",
        J,
        "movement id -> vehicles, metres.",
        "E1-s: 7 veh (52 m), E2-l: 2 veh (12 m), ...",
    ),
)
async def get_queue_length(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, pm.QueueLength]:
    return await call_run(ctx, LiveRun.get_queue_length, junction_id)


@TOOLS.tool(
    READ,
    doc(
        "The current signal phase, how long it has been green, whether a yellow/all-red "
        "transition is running, a queued (deferred) request, and the earliest switch time.",
        J,
        "phase_id, phase_age, in_yellow, pending_phase, earliest_switch.",
        "P2 green for 12 s; earliest switch t=305",
    ),
)
async def get_phase_id(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, pm.PhaseState]:
    return await call_run(ctx, LiveRun.get_phase_id, junction_id)


@TOOLS.tool(
    READ,
    doc(
        "Unusual conditions at the junction: approaching emergency vehicles (movement, phase "
        "that serves it, distance, speed, ETA), movements blocked by incidents and since when, "
        "sensor status per movement, spillback at the exits, and vehicles standing still for "
        "300 s or more (a deadlock no phase choice may clear).",
        J,
        "emergency_vehicles, blocked_movements, sensor_status, spillback, stuck_vehicles, "
        "anomaly flag.",
        "EMERGENCY emv3 on E4-s (P3) 120 m away, ETA 10 s; E1-l BLOCKED by rbi0 since t=672",
    ),
)
async def get_junction_situation(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, pm.JunctionSituation]:
    return await call_run(ctx, LiveRun.get_junction_situation, junction_id)


@TOOLS.tool(
    READ,
    doc(
        "Every dynamic fact of the junction in one call (phase state, occupancy, queues, "
        "situation, available actions), to save round trips.",
        J,
        "phase, occupancy, queues, situation, actions.",
        "P1 green for 10 s; occupancy: E1-s: 30%, ...; situation: normal",
    ),
)
async def get_junction_snapshot(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, pm.JunctionSnapshot]:
    return await call_run(ctx, LiveRun.get_junction_snapshot, junction_id)
