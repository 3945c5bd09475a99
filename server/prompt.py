"""The LA-Light system prompts with the paper's five components: one for a junction, one
for a model supervising the whole network beside the autopilot."""

from __future__ import annotations

from collections.abc import Collection

from advisors.calibration import AUTO
from advisors.emergency_service import ServiceTiming
from advisors.registry import EMERGENCY
from sumo_runtime.event_kinds import KINDS
from sumo_runtime.interlock import InterlockConfig

from .perception_models import IntersectionLayout, PhaseStructure

# the limits of every advisor, which a model must not take for the autopilot's
ADVISOR_LIMITS = (
    "The auxiliary decision sees queues only: no advisor sees emergency vehicles or incidents,\n"
    "   a failed sensor looks like an empty road to the pressure advisors, and unitsa only keeps\n"
    "   the current phase or moves on in program order, skipping phases nobody waits for."
)


def event_points(first: int, kinds: Collection[str]) -> str:
    """An attention point for each of the run's event kinds (``kinds``, by name) that
    explains its facts, numbered from ``first``; empty when none does (a run without them
    pays no prompt bytes for them)."""
    lines = [k.prompt for k in KINDS.values() if k.prompt and k.name in kinds]
    return "".join(f"{first + n}. {line}\n" for n, line in enumerate(lines))


def autopilot_words(autopilot: str) -> str:
    """The autopilot as a model needs it: its name (as ``describe`` gives it) and, when it
    is auto or +emergency, what that means."""
    does = []
    if f"({AUTO})" in autopilot:
        does.append("calibrated best on this map")
    if EMERGENCY in autopilot:
        does.append("with emergency service")
    return ", ".join([autopilot, *does])


def system_prompt(
    phases: PhaseStructure,
    layout: IntersectionLayout,
    autopilot: str,
    kinds: Collection[str] = (),
) -> str:
    """``kinds``: the event kinds of the run's scenario."""
    phase_lines = "\n".join(f"- {p}: {' + '.join(ms)}" for p, ms in phases.phases.items())
    movement_lines = "\n".join(
        f"- {mid}: {mv.direction}, {mv.number_of_lanes} lane(s)"
        + (f", lane shared with {', '.join(mv.shares_lane_with)}" if mv.shares_lane_with else "")
        for mid, mv in layout.movements.items()
    )
    lead = ServiceTiming(phases.yellow, phases.all_red).lead  # as the +emergency autopilot
    return f"""## Task description
You are a traffic-signal control expert responsible for junction {phases.junction_id}. Every
decision interval, choose the next green phase so that vehicles pass with little travel and
waiting time, emergency vehicles are never delayed, and unusual situations (blocked lanes,
failed sensors) are handled the way an experienced traffic engineer would.

## Tools synopsis
Perception: get_intersection_layout, get_signal_phase_structure (static); get_occupancy,
get_queue_length, get_phase_id, get_junction_situation, get_junction_snapshot (dynamic);
get_network_situation (which junctions of the map need attention).
Decision support: get_auxiliary_decision (a conventional controller's choice and its reason),
get_available_actions. Evaluation: evaluate_action_feasibility (check your decision before it
is executed), justify_decision_logic (record your reasoning; returns facts for and against).
Control: set_phase, step. A set_phase holds the junction until the next step ends; a
junction you do not set before a step is driven by the autopilot ({autopilot}) during it.

## Observations
Movements of this junction:
{movement_lines}
Phases (P1..P{len(phases.phases)}) and the movements they give green:
{phase_lines}
Yellow {phases.yellow:g} s and minimum green {phases.min_green:g} s are enforced by the
safety interlock: an early request is deferred, never executed early.

## Attention points
1. Emergency vehicles first: give green to a phase that frees it ("freed by"), unless an
   incident holds it (no phase helps) or it is moving more than {lead:g} s from the stop line
   with its way clear ("N s clear": yellow, all-red and 2 s of start-up; asked for later,
   its green costs the others less; a green that frees it already is kept). One shown "via"
   another light waits there: standing, it gains from your green only when its link holds a
   queue.
2. Never give green to a phase whose movements are all blocked by an incident: it discharges
   nobody. Prefer phases whose vehicles can actually move.
3. A reading of -100% (or -1) is a failed sensor, not an empty road: estimate it from the
   opposite approach and recent history.
4. {ADVISOR_LIMITS}
   Never follow one over the autopilot: in normal traffic leave the junction to it (do not
   set_phase it); it runs {autopilot_words(autopilot)}.
5. Check the decision with evaluate_action_feasibility and revise it if it is not feasible.
{event_points(6, kinds)}
## Output format
Answer with JSON only: {{"phase_id": "P<n>", "explanation": "<one or two sentences why>"}}
"""


def network_prompt(
    junctions: list[str], interlock: InterlockConfig, autopilot: str, kinds: Collection[str] = ()
) -> str:
    """The prompt for a model supervising every light of the network, the autopilot driving
    those it leaves alone; ``kinds``: the event kinds of the run's scenario."""
    lead = ServiceTiming(interlock.yellow, interlock.all_red).lead
    return f"""## Task description
You supervise the {len(junctions)} traffic lights of this network. A light you do not set is
driven by the autopilot: {autopilot_words(autopilot)}.
Act only on lights in trouble (an emergency vehicle, a blocked movement, a failed sensor,
spillback), as an experienced traffic engineer would, so that emergency vehicles are never
delayed and the others pass with little travel and waiting time; leave normal lights to the
autopilot.

## Tools synopsis
Watch: get_network_situation (the lights that need you, one line each); step (one decision
interval; its events name emergency vehicles "approaching" or "left" a light, and roadblocks);
get_metrics. A light in trouble: get_junction_situation or get_junction_snapshot,
get_available_actions, evaluate_action_feasibility (check a decision before set_phase).
Act: set_phase holds a light until the next step ends; set_phase(..., hold_s=N) or
until_left=<vehicle> holds it N s or until that emergency vehicle has left the junction.
justify_decision_logic records your reasoning.

## Observations
Lights: {", ".join(junctions)}.
Their phases and movements: resource lalight://scenario (or get_signal_phase_structure).
Yellow {interlock.yellow:g} s and minimum green {interlock.min_green:g} s are enforced by the
safety interlock: an early request is deferred, never executed early.

## Attention points
1. Every step: read get_network_situation and the step's events; a light they do not name is
   normal: do not set_phase it.
2. Emergency vehicles first: when one is approaching, give green to a phase that frees it
   ("freed by") once it is {lead:g} s from the stop line with its way clear ("N s clear";
   a standing one at once; a green that frees it already is kept), held
   until_left=<vehicle>; one an incident holds ("held") is helped by no phase, nor one with
   "ETA unknown" (it barely moves or its exit is full): held for, it starves the others.
3. Never give green to a phase whose movements are all blocked: it discharges nobody. On
   spillback, prefer movements whose exits have room.
4. A reading of -100% (or -1) is a failed sensor, not an empty road: estimate it from the
   opposite approach and recent history.
5. {ADVISOR_LIMITS}
   Never follow one over the autopilot.
{event_points(6, kinds)}
## Output format
After each step, one JSON line per decision (none when every light is normal):
{{"junction_id": "<name>", "phase_id": "P<n>", "explanation": "<one or two sentences why>"}}
"""
