"""The autopilot: junctions that got no set_phase before a step follow an advisor during it,
so a client can drive one junction of many, or only those in trouble."""

from __future__ import annotations

from dataclasses import dataclass

from advisors import Advisor, Decision, make_advisor
from advisors.base import decide_each, phase_label
from advisors.registry import reads_emergencies
from sumo_runtime.interlock import RequestStatus
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.simulation import Simulation

MAX_HOLD_S = 3600  # s a hold may last
VEHICLE_HOLD_S = 600  # s a hold until an emergency vehicle has left lasts at the latest


@dataclass(frozen=True)
class Hold:
    """A client's set_phase that keeps the autopilot off a junction past the next step:
    until ``until`` (simulation time) or, with ``vehicle``, once that emergency vehicle has
    left the junction, whichever comes first."""

    phase: int
    until: float
    vehicle: str | None = None
    client: str = ""

    @property
    def label(self) -> str:
        return phase_label(self.phase)

    def over(self, sim: Simulation, junction_id: str) -> str | None:
        """Why the hold has ended, or None while it lasts."""
        if self.vehicle is not None and sim.emergency_route.has_left(self.vehicle, junction_id):
            return f"{self.vehicle} left"
        if sim.time >= self.until:
            return f"t={self.until:g} reached"
        return None

    def ends(self) -> str:
        """Until when it lasts, in words."""
        if self.vehicle is None:
            return f"until t={self.until:g}"
        return f"until {self.vehicle} has left (t={self.until:g} at the latest)"


class Autopilot:
    """One advisor per junction. A client's set_phase holds it off that junction until the
    end of the next step (however long), or as long as its ``Hold``, and a deferred client
    request is kept until the interlock has executed it. Holds on one junction stack: the
    newest that lasts decides its phase, and when it ends the one before takes over (a hold
    for each emergency vehicle at a light, none lost to the next)."""

    def __init__(self, advisor: str, network: NetworkModel):
        self.advisors: dict[str, Advisor] = {
            jid: make_advisor(advisor, network) for jid in network.junctions
        }
        self.emergencies = reads_emergencies(advisor)
        self.manual: set[str] = set()  # junctions a client set a phase on before this step
        self.held: set[str] = set()  # junctions whose client request is still deferred
        self.holds: dict[str, list[Hold]] = {}  # per junction, oldest first
        self.ended: list[tuple[str, str]] = []  # holds ended since the last drain: (jid, why)
        self.last_set: dict[str, tuple[str, str]] = {}  # per junction: (client, phase label)

    def owner(self, sim: Simulation, junction_id: str) -> tuple[str, str] | None:
        """(client, phase label) of the set_phase that keeps the autopilot off
        ``junction_id`` now: one made before this step or still deferred, or the newest
        hold that lasts."""
        if junction_id in self.manual or junction_id in self.held:  # held: still deferred
            return self.last_set.get(junction_id)
        live = [h for h in self.holds.get(junction_id, []) if h.over(sim, junction_id) is None]
        return (live[-1].client, live[-1].label) if live else None

    def client_set(
        self,
        junction_id: str,
        status: RequestStatus,
        hold: Hold | None = None,
        by: tuple[str, str] = ("", ""),
    ) -> None:
        """A client's set_phase on ``junction_id`` was answered with ``status``: without a
        hold it ends the junction's holds, with one it goes on top of them (replacing one
        for the same vehicle). ``by``: the client and the phase it asked for."""
        self.manual.add(junction_id)
        self.last_set[junction_id] = by
        if hold is None:
            self.holds.pop(junction_id, None)
        else:
            kept = [h for h in self.holds.get(junction_id, []) if h.vehicle != hold.vehicle]
            self.holds[junction_id] = [*kept, hold]
        if status == RequestStatus.DEFERRED:
            self.held.add(junction_id)
        else:
            self.held.discard(junction_id)

    def live_holds(self, sim: Simulation) -> dict[str, list[Hold]]:
        """Per junction, its holds that still last (none is removed: ``holding`` does that
        at the next decision interval)."""
        return {
            jid: live
            for jid, stack in self.holds.items()
            if (live := [h for h in stack if h.over(sim, jid) is None])
        }

    def holding(self, sim: Simulation, junction_id: str) -> Hold | None:
        """The hold that decides ``junction_id``'s phase now, once the ended ones are gone."""
        holds = self.holds.get(junction_id)
        if not holds:
            return None
        top = holds[-1]
        for h in list(holds):
            why = h.over(sim, junction_id)
            if why is not None:
                holds.remove(h)
                self.ended.append((junction_id, why))
        if not holds:
            del self.holds[junction_id]
            return None
        if holds[-1] is not top:  # the one below takes over
            sim.request_phase(junction_id, holds[-1].phase)
        return holds[-1]

    def free(self, sim: Simulation) -> list[str]:
        """The junctions the autopilot drives now."""
        free = []
        for jid in self.advisors:
            if jid in self.manual or self.holding(sim, jid) is not None:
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
        decisions the interlock applied. Every junction's advisor decides, a held one's
        choice unused: a stateful advisor (SOTL's vehicle-seconds at red, an RL advisor's
        history) takes over from a hold in step with its junction."""
        free = set(self.free(sim))
        every = list(self.advisors)
        observations = [sim.observe(j, self.emergencies) for j in every]
        decisions = decide_each([self.advisors[j] for j in every], observations)
        applied = []
        for jid, decision in zip(every, decisions, strict=True):
            if (
                jid in free
                and sim.request_phase(jid, decision.phase).status == RequestStatus.APPLIED
            ):
                applied.append((jid, decision))
        return [j for j in every if j in free], applied

    def end_step(self) -> None:
        """The clients' set_phase calls before this step no longer hold the autopilot off."""
        self.manual.clear()
