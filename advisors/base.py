"""Interface of the advisors: the baselines of "LLM-Assisted Light" (Wang et al.).

One advisor instance serves one junction. Every decision interval (5 s by default) the runtime
hands it a ``JunctionObservation`` and it answers with the green phase it wants next, a 0-based
index into ``obs.phases`` (shown to LLMs and in rationales as P1..Pn). Advisors see nothing of
SUMO: the classical ones are plain Python, the RL ones run their network with PyTorch.
Minimum green is also enforced by the runtime's interlock, which defers requests that come
too early, so advisors only honour it where their own rule does.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from sumo_runtime.observation import JunctionObservation


@dataclass(frozen=True)
class Decision:
    """Phase requested (0-based index into ``obs.phases``) and a one-line reason for it."""

    phase: int
    rationale: str


@runtime_checkable
class Advisor(Protocol):
    """Picks the green phase of one junction; may keep state between ``decide`` calls."""

    name: str

    def decide(self, obs: JunctionObservation) -> Decision:
        """Phase wanted at ``obs.time``; ``obs.current_phase`` keeps the present one."""
        ...

    def reset(self) -> None:
        """Forget all state, e.g. before a new episode."""
        ...


def phase_label(phase: int) -> str:
    """1-based label of a phase index, as LLMs and rationales show it (0 -> "P1")."""
    return f"P{phase + 1}"


def fmt(value: float) -> str:
    """Number for a rationale: one decimal, none when whole (7.0 -> "7", 20.44 -> "20.4")."""
    return f"{value:.1f}".removesuffix(".0")


def reading_or_zero(value: float) -> float:
    """A count reading, with a failed sensor (negative, ``FAILED`` = -1) read as 0."""
    return max(value, 0.0)


def hold_during_transition(obs: JunctionObservation) -> Decision:
    """No-op answer while the yellow/all-red towards ``obs.current_phase`` is running."""
    label = phase_label(obs.current_phase)
    return Decision(obs.current_phase, f"transition to {label} running; keeping {label}")


def lane_shares(obs: JunctionObservation) -> dict[str, float]:
    """Per movement, the share of its readings that is its own: a lane used by k movements
    (a through+right lane) gives 1/k of its vehicles to each, so that a phase serving all of
    them counts those vehicles once. 1.0 for a movement with lanes of its own."""
    users = Counter(lane for m in obs.movements for lane in m.lanes)
    return {
        m.movement_id: sum(1.0 / users[lane] for lane in m.lanes) / len(m.lanes) if m.lanes else 1.0
        for m in obs.movements
    }


def decide_each(
    advisors: Sequence[Advisor], observations: Sequence[JunctionObservation]
) -> list[Decision]:
    """Each advisor's decision on its observation; advisors of one class that decides many
    junctions at once (``decide_all``: the RL advisors' one forward pass) do so."""
    kind = type(advisors[0]) if advisors else None
    together = getattr(kind, "decide_all", None)
    if together is not None and all(type(a) is kind for a in advisors):
        return together(advisors, observations)
    return [a.decide(o) for a, o in zip(advisors, observations, strict=True)]
