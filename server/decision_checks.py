"""The paper's decision support and evaluation reasoning, as pure functions over plain data.

Reading a decision (JSON anywhere in the text), the phases that can be chosen, whether a
decision can be executed (problems and warnings), and the facts for and against it. Callers
pass the junction's phases, its situation, queues and times; nothing here reads SUMO.
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from sumo_runtime.network_model import Junction, Phase, serving_phases
from sumo_runtime.situation import ApproachingEmergency, SituationFacts

from .errors import UserError

PHASE_RE = re.compile(r"^\s*[Pp]?\s*(\d{1,3})\s*$")
DECISION_FORMAT = 'expected JSON like {"phase_id": "P2", "explanation": "why"}'


def phase_index(phase_id: object, labels: Sequence[str], junction_id: str) -> int:
    """The index of ``phase_id`` ("P<n>" or n) among ``labels``; UserError naming the valid ids."""
    valid = ", ".join(labels)
    match = PHASE_RE.match(str(phase_id))
    if not match:
        raise UserError(f"phase id {phase_id!r} is not of the form P<n>; valid: {valid}")
    index = int(match.group(1)) - 1
    if not 0 <= index < len(labels):
        raise UserError(f"junction {junction_id} has no phase {phase_id!r}; valid: {valid}")
    return index


def parse_decision(text: str) -> dict:
    """The decision as a dict, from JSON anywhere in the text; UserError says what is wrong."""
    start, end = text.find("{"), text.rfind("}")
    if start == -1 or end <= start:
        raise UserError(f"no JSON object found; {DECISION_FORMAT}")
    try:
        # text from "{" to "}" is a JSON object or no JSON: no other value can come of it
        return json.loads(text[start : end + 1])
    except json.JSONDecodeError as exc:
        raise UserError(
            f"malformed JSON ({exc.msg} at char {exc.pos}); {DECISION_FORMAT}"
        ) from None
    except RecursionError:
        raise UserError(f"JSON nested too deeply; {DECISION_FORMAT}") from None


def serving_phase(
    movement: str | None, phases: Sequence[Phase], standing: bool = False
) -> str | None:
    """The first phase that serves ``movement`` (``serving_phases``); None for permissive or
    unknown ones."""
    return next((p.label for p in serving_phases(movement, phases, standing)), None)


def lane_sharers(movement: str | None, lanes: Sequence[str], junction: Junction) -> list[str]:
    """The other movements that use any of ``lanes`` (a shared lane: the vehicle at its head
    decides when the ones behind it move)."""
    own = set(lanes)
    return [m.id for m in junction.movements if m.id != movement and own & set(m.lanes)]


def freeing_phases(e: ApproachingEmergency, junction: Junction) -> tuple[list[str], list[str]]:
    """The phases whose green lets emergency vehicle ``e`` move now, and the movements whose
    shared lane they clear. Those giving its movement green (``serving_phases``); for a
    movement no phase lists (a permissive turn) those serving a movement it shares its lane
    with, which has to move first. None while an incident holds it."""
    if e.held_by is not None:
        return [], []
    own = [p.label for p in serving_phases(e.movement, junction.phases, e.stopped)]
    if own:
        return own, []
    mine = next((m.lanes for m in junction.movements if m.id == e.movement), ())
    lanes = [e.lane] if e.lane in mine else list(mine)
    sharers = lane_sharers(e.movement, lanes, junction)
    phases = [p.label for p in junction.phases if set(sharers) & set(p.movements)]
    return phases, sharers if phases else []


def fully_blocked(situation: SituationFacts) -> set[str]:
    return {b.movement for b in situation.blocked if b.fully_blocked}


def all_blocked(movements: Sequence[str], blocked: set[str]) -> bool:
    """Every movement is in ``blocked``: a green that discharges nobody."""
    return bool(movements) and set(movements) <= blocked


@dataclass(frozen=True)
class PhaseOption:
    """One phase that can be chosen now (an action of get_available_actions)."""

    phase_id: str
    movements: list[str]
    blocked_movements: list[str]
    fully_blocked: bool
    earliest_green: float
    current: bool


def phase_options(
    phases: Sequence[Phase],
    situation: SituationFacts,
    earliest_green: Sequence[float],
    current: int,
) -> list[PhaseOption]:
    """Every phase with what blocks it; ``earliest_green[i]`` is when phase i could go green
    and ``current`` is the index of the phase shown (or being switched to)."""
    blocked = {b.movement for b in situation.blocked}
    full = fully_blocked(situation)
    return [
        PhaseOption(
            phase_id=p.label,
            movements=list(p.movements),
            blocked_movements=[mv for mv in p.movements if mv in blocked],
            fully_blocked=all_blocked(p.movements, full),
            earliest_green=earliest_green[p.index],
            current=p.index == current,
        )
        for p in phases
    ]


@dataclass(frozen=True)
class DecisionContext:
    """What a decision is checked against besides the phases: the junction's name in
    replies, the time, the yellow plus all-red an immediate switch takes, halting vehicles
    per movement (-1 where the sensor failed) and each emergency vehicle with the phases
    that free it."""

    name: str
    now: float
    clearance: float
    queues: Mapping[str, float]
    emergency: Sequence[tuple[str, Sequence[str]]]


@dataclass
class Verdict:
    """Whether a decision can be executed as given, and what it would do
    (evaluate_action_feasibility)."""

    phase_id: str | None = None
    explanation: str | None = None
    problems: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    green_at: float | None = None  # when its green would start
    strands: float | None = None  # vehicles queued on movements it leaves red (known sensors)
    emergency_waits: list[str] = field(default_factory=list)  # emergency vehicles it leaves

    @property
    def feasible(self) -> bool:
        return not self.problems


def feasibility(
    decision: str, junction: Junction, options: Sequence[PhaseOption], context: DecisionContext
) -> Verdict:
    """Check the raw ``decision`` (JSON text, or a bare phase id as set_phase takes it)
    against the phases of ``options``, and say what it would do."""
    verdict = Verdict()
    if PHASE_RE.match(decision):
        raw_phase, explanation = decision, None
    else:
        try:
            data = parse_decision(decision)
        except UserError as exc:
            verdict.problems.append(str(exc))
            return verdict
        raw_phase, explanation = data.get("phase_id"), data.get("explanation")
    option = None
    if raw_phase is None:
        verdict.problems.append('missing "phase_id"')
    else:
        try:
            labels = [o.phase_id for o in options]
            option = options[phase_index(raw_phase, labels, context.name)]
            verdict.phase_id = option.phase_id
        except UserError as exc:
            verdict.problems.append(str(exc))
    if isinstance(explanation, str) and explanation.strip():
        verdict.explanation = explanation
    else:
        verdict.warnings.append("no explanation: the decision log will not say why")
    if option is not None:
        _check_option(option, context.now + context.clearance, verdict)
        _consequences(option, junction, context, verdict)
    return verdict


def _check_option(option: PhaseOption, immediate: float, verdict: Verdict) -> None:
    name = option.phase_id
    if option.fully_blocked:
        verdict.problems.append(
            f"{name} only serves blocked movements ({', '.join(option.movements)}):"
            " its green cannot discharge any vehicle; choose another phase"
        )
    elif option.blocked_movements:
        verdict.warnings.append(f"{name} serves blocked {', '.join(option.blocked_movements)}")
    if not option.current and option.earliest_green > immediate:
        verdict.warnings.append(f"minimum green: {name} would start at t={option.earliest_green:g}")


def _consequences(
    option: PhaseOption, junction: Junction, context: DecisionContext, verdict: Verdict
) -> None:
    # the current phase may still be in its yellow and all-red: its green starts later
    verdict.green_at = (
        max(context.now, option.earliest_green) if option.current else (option.earliest_green)
    )
    served = set(option.movements) | set(junction.permissive)
    verdict.strands = sum(max(q, 0.0) for mv, q in context.queues.items() if mv not in served)
    verdict.emergency_waits = [
        f"{vid} waits (needs {'/'.join(phases)})"
        for vid, phases in context.emergency
        if phases and option.phase_id not in phases
    ]


@dataclass(frozen=True)
class Reasons:
    """The facts for and against choosing a phase (justify_decision_logic)."""

    supporting: list[str]
    contradicting: list[str]
    fully_blocked: bool  # every movement the phase serves is blocked
    queue_total: float  # halting vehicles at the junction, known sensors only


def justification(
    phase: Phase,
    phases: Sequence[Phase],
    situation: SituationFacts,
    queues: Mapping[str, float],
) -> Reasons:
    """What speaks for and against giving ``phase`` green; ``queues`` holds the halting
    vehicles of every movement (-1 where the sensor failed)."""
    supporting: list[str] = []
    contradicting: list[str] = []
    for e in situation.emergency:
        needs = serving_phase(e.movement, phases, e.stopped)
        if phase in serving_phases(e.movement, phases, e.stopped):
            eta = "ETA unknown" if e.eta is None else f"ETA {e.eta:.0f} s"
            supporting.append(f"serves emergency vehicle {e.vehicle} on {e.movement} ({eta})")
        elif needs:  # an emergency vehicle on a permissive movement needs no phase
            contradicting.append(
                f"emergency vehicle {e.vehicle} on {e.movement} needs {needs}, "
                f"{e.distance:.0f} m away"
            )
    for b in situation.blocked:
        if b.movement in phase.movements:
            kind = "fully blocked" if b.fully_blocked else "partly blocked"
            contradicting.append(f"{b.movement} is {kind} by {b.incident}")
    failed = [mv for mv in phase.movements if mv in situation.failed_sensors]
    if failed:
        contradicting.append(f"sensors failed on {', '.join(failed)}: their queues are unknown")
    full = fully_blocked(situation)
    largest, line = _queue_reason(phase, phases, full, queues)
    (supporting if largest else contradicting).append(line)
    return Reasons(
        supporting,
        contradicting,
        fully_blocked=all_blocked(phase.movements, full),
        queue_total=sum(max(v, 0.0) for v in queues.values()),
    )


def _queue_reason(
    phase: Phase, phases: Sequence[Phase], full: set[str], queues: Mapping[str, float]
) -> tuple[bool, str]:
    """Whether ``phase`` has the largest queue that can move, and the line saying so."""

    def movable(p: Phase) -> float:
        # vehicles that can move on green: fully blocked movements discharge nobody and
        # failed sensors are unknown, so neither is counted
        return sum(max(queues[mv], 0.0) for mv in p.movements if mv not in full)

    mine = movable(phase)
    best = max(movable(p) for p in phases)
    if best == 0:
        return True, "no vehicle is queued where a green could move it: any phase is equivalent"
    if mine < best:
        leader = next(p for p in phases if movable(p) == best)
        return False, (
            f"{leader.label} has a larger known queue able to move ({best:.0f} vs {mine:.0f} veh)"
        )
    ties = [p.label for p in phases if movable(p) == best and p.index != phase.index]
    tie = f", as large as {'/'.join(ties)}'s" if ties else ""
    return True, f"{phase.label} has the largest known queue able to move ({mine:.0f} veh{tie})"
