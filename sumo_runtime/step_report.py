"""What one ``Simulation.step`` did, for the step tool's reply."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class StepReport:
    time: float
    arrived: int = 0
    departed: int = 0
    started_incidents: list[str] = field(default_factory=list)
    ended_incidents: list[str] = field(default_factory=list)
    # what other event kinds began or ended: (light, what happened there), e.g.
    # ("J1", "surge s0 began") is told as "surge s0 began at J1"
    notes: list[tuple[str, str]] = field(default_factory=list)
