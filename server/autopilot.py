"""The autopilot: junctions that got no set_phase before a step follow an advisor during it,
so a client can drive one junction of many, or only those in trouble."""

from __future__ import annotations

from advisors import Advisor, Decision, make_advisor
from advisors.base import decide_each
from advisors.registry import reads_emergencies
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.simulation import Simulation


class Autopilot:
    """One advisor per junction. A client's set_phase holds it off that junction until the
    end of the next step (however long), and a deferred client request is kept until the
    interlock has executed it."""

    def __init__(self, advisor: str, network: NetworkModel):
        self.advisors: dict[str, Advisor] = {
            jid: make_advisor(advisor, network) for jid in network.junctions
        }
        self.emergencies = reads_emergencies(advisor)
        self.manual: set[str] = set()  # junctions a client set a phase on before this step
        self.held: set[str] = set()  # junctions whose client request is still deferred

    def client_set(self, junction_id: str, status: str) -> None:
        """A client's set_phase on ``junction_id`` was answered with ``status``."""
        self.manual.add(junction_id)
        if status == "deferred":
            self.held.add(junction_id)
        else:
            self.held.discard(junction_id)

    def free(self, sim: Simulation) -> list[str]:
        """The junctions the autopilot drives now."""
        free = []
        for jid in self.advisors:
            if jid in self.manual:
                continue
            if jid in self.held:
                # a client's deferred request still waits for its minimum green: keep it
                if sim.interlocks[jid].pending is not None:
                    continue
                self.held.discard(jid)
            free.append(jid)
        return free

    def drive(self, sim: Simulation) -> tuple[list[str], list[tuple[str, Decision]]]:
        """Request every free junction's advisor choice: the junctions driven, and the
        decisions the interlock applied."""
        free = self.free(sim)
        observations = [sim.observe(j, self.emergencies) for j in free]
        decisions = decide_each([self.advisors[j] for j in free], observations)
        applied = []
        for jid, decision in zip(free, decisions, strict=True):
            if sim.request_phase(jid, decision.phase).status == "applied":
                applied.append((jid, decision))
        return free, applied

    def end_step(self) -> None:
        """The clients' set_phase calls before this step no longer hold the autopilot off."""
        self.manual.clear()
