"""A controller of one's own, as a researcher writes it, for the plug-in tests: the phase
whose movements hold the most halting vehicles, kept at least 10 s."""

from __future__ import annotations

from advisors.base import Decision
from sumo_runtime.observation import JunctionObservation


class LongestQueue:
    name = "longest_queue"

    def decide(self, obs: JunctionObservation) -> Decision:
        if obs.in_transition or obs.phase_age < 10:
            return Decision(obs.current_phase, "keeps its phase")
        halting = {m.movement_id: max(m.queue, 0.0) for m in obs.movements}
        best = max(range(len(obs.phases)), key=lambda p: sum(halting[m] for m in obs.phases[p]))
        return Decision(best, f"P{best + 1} has the longest queue")

    def reset(self) -> None:
        """Nothing kept between decisions."""


def not_an_advisor() -> object:
    return object()
