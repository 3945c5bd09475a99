"""The advisors clients consult (``get_auxiliary_decision``), kept in step with their lights."""

from __future__ import annotations

from advisors import Advisor, Decision, make_advisor
from advisors.base import decide_each
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.simulation import Simulation


class ConsultedAdvisors:
    """One advisor per light and name a client has asked for. Each decides at most once per
    simulated second (asked again then, it gives the same decision), and at every decision
    interval the stepper has each decide that has not yet: a stateful advisor (SOTL's
    vehicle-seconds at red, an RL advisor's history of observations) stays in step with its
    light though a client asks only now and then, as a supervisor of the whole network does."""

    def __init__(self, sim: Simulation, network: NetworkModel):
        self.sim, self.network = sim, network
        self.advisors: dict[tuple[str, str], Advisor] = {}
        self.last: dict[tuple[str, str], tuple[float, Decision]] = {}

    def decide(self, junction_id: str, name: str) -> Decision:
        """``name``'s decision for the light; ValueError when it cannot be made (no weights
        for this network)."""
        key = (junction_id, name)
        if key not in self.advisors:
            self.advisors[key] = make_advisor(name, self.network)
        seen = self.last.get(key)
        if seen is None or seen[0] != self.sim.time:
            seen = (self.sim.time, self.advisors[key].decide(self.sim.observe(junction_id)))
            self.last[key] = seen
        return seen[1]

    def keep_in_step(self) -> None:
        stale = [k for k in self.advisors if self.last.get(k, (None,))[0] != self.sim.time]
        by_name: dict[str, list[tuple[str, str]]] = {}
        for key in stale:
            by_name.setdefault(key[1], []).append(key)
        for keys in by_name.values():  # an RL advisor decides its lights in one pass
            observations = [self.sim.observe(jid) for jid, _ in keys]
            decisions = decide_each([self.advisors[k] for k in keys], observations)
            for key, decision in zip(keys, decisions, strict=True):
                self.last[key] = (self.sim.time, decision)
