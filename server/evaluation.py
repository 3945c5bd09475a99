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

from sumo_runtime.network_model import Phase
from sumo_runtime.situation import SituationFacts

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


def serving_phase(movement: str | None, phases: Sequence[Phase]) -> str | None:
    """The first phase that gives ``movement`` green; None for permissive or unknown ones."""
    return next((p.label for p in phases if movement in p.movements), None)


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


@dataclass
class Verdict:
    """Whether a decision can be executed as given (evaluate_action_feasibility)."""

    phase_id: str | None = None
    explanation: str | None = None
    problems: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)

    @property
    def feasible(self) -> bool:
        return not self.problems


def feasibility(
    decision: str, junction_id: str, options: Sequence[PhaseOption], now: float, clearance: float
) -> Verdict:
    """Check the raw ``decision`` text against the phases of ``options`` at time ``now``;
    ``clearance`` is the yellow plus all-red an immediate switch would take."""
    verdict = Verdict()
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
            option = options[phase_index(raw_phase, [o.phase_id for o in options], junction_id)]
            verdict.phase_id = option.phase_id
        except UserError as exc:
            verdict.problems.append(str(exc))
    if isinstance(explanation, str) and explanation.strip():
        verdict.explanation = explanation
    else:
        verdict.problems.append('missing or empty "explanation" (say why this phase)')
    if option is not None:
        _check_option(option, now + clearance, verdict)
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
        needs = serving_phase(e.movement, phases)
        if e.movement in phase.movements:
            supporting.append(
                f"serves emergency vehicle {e.vehicle} on {e.movement} (ETA {e.eta:.0f} s)"
            )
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
    best = max(phases, key=movable)
    if best.index == phase.index or movable(best) == mine:
        return True, f"{phase.label} has the largest known queue able to move ({mine:.0f} veh)"
    return False, (
        f"{best.label} has a larger known queue able to move "
        f"({movable(best):.0f} vs {mine:.0f} veh)"
    )
