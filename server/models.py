"""Typed outputs of the MCP tools (pydantic, so clients get an outputSchema).

Each model also renders a compact text for the model's context window (``to_text``).
Phases are named P1..Pn at this boundary, as in the paper's prompts.
"""

from __future__ import annotations

from pydantic import BaseModel, Field


def pct(value: float) -> str:
    # a failed sensor reads -1, which the paper shows to the LLM as -100%
    return "-100%" if value < 0 else f"{value:.0f}%"


class JunctionSummary(BaseModel):
    junction_id: str
    approaches: int
    movements: int
    phases: list[str]


class JunctionList(BaseModel):
    network: str
    scenario: str
    time: float
    junctions: list[JunctionSummary]

    def to_text(self) -> str:
        rows = [
            f"{j.junction_id}: {j.approaches} approaches, phases {', '.join(j.phases)}"
            for j in self.junctions
        ]
        return f"{self.network} / {self.scenario} at t={self.time:g} s\n" + "\n".join(rows)


class ScenarioLoaded(BaseModel):
    network: str
    scenario: str
    seed: int
    horizon: float
    junctions: list[str]
    synthetic_network: bool
    description: str
    events: dict[str, int] = Field(description="number of scheduled events of each kind")
    sensor_outage_share: float = Field(description="share of approach-time with failed sensors")

    def to_text(self) -> str:
        return (
            f"loaded {self.network} ({self.description}) scenario {self.scenario} seed {self.seed}"
            f" horizon {self.horizon:g} s; junctions: {', '.join(self.junctions)}; events "
            + ", ".join(f"{k} {v}" for k, v in self.events.items())
        )


class MovementLayout(BaseModel):
    direction: str = Field(description="s through, l left, r right, t u-turn")
    number_of_lanes: int
    lanes: list[str]
    feeds: list[str] = Field(description="outgoing edges this movement leads to")
    permissive: bool = Field(description="green in every phase (yields to conflicting traffic)")


class IntersectionLayout(BaseModel):
    junction_id: str
    movements: dict[str, MovementLayout]

    def to_text(self) -> str:
        return "\n".join(
            f"{mid}: {m.direction}, {m.number_of_lanes} lane(s)"
            + (" (permissive)" if m.permissive else "")
            for mid, m in self.movements.items()
        )


class PhaseStructure(BaseModel):
    junction_id: str
    phases: dict[str, list[str]] = Field(description="phase id -> movements it gives green")
    permissive_movements: list[str]
    yellow: float
    all_red: float
    min_green: float
    max_green: float | None

    def to_text(self) -> str:
        lines = [f"{p}: {' + '.join(ms)}" for p, ms in self.phases.items()]
        if self.permissive_movements:
            lines.append(f"always permitted: {', '.join(self.permissive_movements)}")
        lines.append(f"yellow {self.yellow:g} s, min green {self.min_green:g} s")
        return "\n".join(lines)


class Occupancy(BaseModel):
    junction_id: str
    time: float
    occupancy: dict[str, float] = Field(description="% of detected length occupied; -1 = failed")

    def to_text(self) -> str:
        return ", ".join(f"{m}: {pct(v)}" for m, v in self.occupancy.items())


class MovementQueue(BaseModel):
    vehicles: float = Field(description="halting vehicles in the detection zone; -1 = failed")
    metres: float = Field(description="queue length in metres; -1 = failed")


class QueueLength(BaseModel):
    junction_id: str
    time: float
    detection_range_m: float
    queues: dict[str, MovementQueue]

    def to_text(self) -> str:
        return ", ".join(
            f"{m}: failed" if q.vehicles < 0 else f"{m}: {q.vehicles:.0f} veh ({q.metres:.0f} m)"
            for m, q in self.queues.items()
        )


class PhaseState(BaseModel):
    junction_id: str
    time: float
    phase_id: str = Field(description="current green, or the target while in yellow/all-red")
    phase_age: float = Field(description="seconds the current green has been shown")
    in_yellow: bool
    pending_phase: str | None = Field(description="a deferred request waiting for min green")
    earliest_switch: float = Field(description="simulation time a new switch may start")

    def to_text(self) -> str:
        if self.in_yellow:
            head = f"changing to {self.phase_id} (yellow/all-red)"
        else:
            head = f"{self.phase_id} green for {self.phase_age:g} s"
        pending = f", {self.pending_phase} queued" if self.pending_phase else ""
        return f"{head}{pending}; earliest switch t={self.earliest_switch:g}"


class EmergencyInfo(BaseModel):
    vehicle: str
    movement: str | None
    phase_id: str | None = Field(description="a phase that gives its movement green")
    distance_m: float
    speed: float
    eta_s: float


class BlockedInfo(BaseModel):
    movement: str
    incident: str
    since: float
    fully_blocked: bool = Field(description="every lane of the movement is closed")
    lanes_blocked: int
    lanes: int


class StuckInfo(BaseModel):
    vehicle: str
    movement: str | None = Field(description="its movement; null upstream or on a shared lane")
    standing_s: float = Field(description="seconds standing still, at least 300")


class JunctionSituation(BaseModel):
    junction_id: str
    time: float
    emergency_vehicles: list[EmergencyInfo]
    blocked_movements: list[BlockedInfo]
    sensor_status: dict[str, str] = Field(description="movement -> ok | failed")
    spillback: list[str] = Field(description="movements whose exit lanes are backing up")
    stuck_vehicles: list[StuckInfo] = Field(
        default_factory=list, description="vehicles standing still >= 300 s on its approaches"
    )
    anomaly: bool = Field(description="an emergency vehicle, a blocked movement or a failed sensor")

    def to_text(self) -> str:
        parts = []
        for e in self.emergency_vehicles:
            parts.append(
                f"EMERGENCY {e.vehicle} on {e.movement or '?'} ({e.phase_id or 'no phase'}) "
                f"{e.distance_m:.0f} m away, ETA {e.eta_s:.0f} s"
            )
        for b in self.blocked_movements:
            kind = "BLOCKED" if b.fully_blocked else "partly blocked"
            parts.append(f"{b.movement} {kind} by {b.incident} since t={b.since:g}")
        failed = [m for m, s in self.sensor_status.items() if s != "ok"]
        if failed:
            parts.append(f"sensors failed (read -100%): {', '.join(failed)}")
        if self.spillback:
            parts.append(f"spillback at exits of: {', '.join(self.spillback)}")
        if self.stuck_vehicles:
            longest = self.stuck_vehicles[0]
            parts.append(
                f"STUCK: {len(self.stuck_vehicles)} vehicle(s) standing >= 300 s "
                f"(longest {longest.vehicle} on {longest.movement or 'an approach'}, "
                f"{longest.standing_s:.0f} s): a deadlock, not a queue"
            )
        return "; ".join(parts) if parts else "normal: no emergency vehicle, block or failure"


class AuxiliaryDecision(BaseModel):
    junction_id: str
    time: float
    advisor: str
    phase_id: str
    rationale: str

    def to_text(self) -> str:
        return f"{self.advisor} suggests {self.phase_id}: {self.rationale}"


class ActionOption(BaseModel):
    phase_id: str
    movements: list[str]
    blocked_movements: list[str]
    fully_blocked: bool = Field(description="every movement the phase serves is blocked")
    earliest_green: float = Field(description="simulation time its green could start")
    current: bool


class AvailableActions(BaseModel):
    junction_id: str
    time: float
    actions: list[ActionOption]

    def to_text(self) -> str:
        rows = []
        for a in self.actions:
            flags = " CURRENT" if a.current else ""
            flags += " ALL BLOCKED" if a.fully_blocked else ""
            rows.append(
                f"{a.phase_id} ({' + '.join(a.movements)}) from t={a.earliest_green:g}{flags}"
            )
        return "\n".join(rows)


class Feasibility(BaseModel):
    junction_id: str
    feasible: bool
    phase_id: str | None
    explanation: str | None
    problems: list[str] = Field(description="why the decision cannot be executed as given")
    warnings: list[str] = Field(default_factory=list, description="executable, but note this")

    def to_text(self) -> str:
        notes = f" (note: {'; '.join(self.warnings)})" if self.warnings else ""
        if self.feasible:
            return f"feasible: {self.phase_id}{notes}"
        return "not feasible: " + "; ".join(self.problems) + notes


class Justification(BaseModel):
    junction_id: str
    phase_id: str
    serves: list[str]
    supporting: list[str]
    contradicting: list[str]
    fully_blocked: bool = Field(description="every movement the phase serves is blocked")
    queue_total: float = Field(description="halting vehicles at the junction (known sensors)")
    emergency_vehicles: list[str] = Field(description="emergency vehicles approaching")
    recorded: bool

    def to_text(self) -> str:
        s = "; ".join(self.supporting) or "none"
        c = "; ".join(self.contradicting) or "none"
        return f"{self.phase_id} serves {', '.join(self.serves)}. For: {s}. Against: {c}."


class SetPhaseResult(BaseModel):
    junction_id: str
    time: float
    phase_id: str
    status: str = Field(description="applied | kept | deferred")
    green_at: float
    reason: str

    def to_text(self) -> str:
        return f"{self.phase_id} {self.status} (green at t={self.green_at:g}): {self.reason}"


class StepResult(BaseModel):
    time: float
    stepped: float
    arrived: int
    departed: int
    vehicles_running: int
    new_events: list[str]
    done: bool

    def to_text(self) -> str:
        ev = f"; events: {', '.join(self.new_events)}" if self.new_events else ""
        end = " (horizon reached)" if self.done else ""
        return (
            f"t={self.time:g} s{end}: +{self.arrived} arrived, {self.vehicles_running} running{ev}"
        )


class MetricsReport(BaseModel):
    time: float
    final: bool = Field(description="true once the horizon is reached (from tripinfo)")
    att: float
    awt: float
    aett: float
    aewt: float
    vehicles: int
    emergency_vehicles: int
    finished: int
    unfinished: int
    stuck_vehicles: int = Field(description="vehicles that stood still >= 300 s at once")
    stuck_emergency: int
    longest_stop: float
    stuck_share: float = Field(description="share of all waiting spent in those stops")

    def to_text(self) -> str:
        stuck = (
            f"; {self.stuck_vehicles} stuck (longest stop {self.longest_stop:.0f} s)"
            if self.stuck_vehicles
            else ""
        )
        return (
            f"t={self.time:g}: ATT {self.att:.1f} s, AWT {self.awt:.1f} s, AETT "
            f"{self.aett:.1f} s, AEWT {self.aewt:.1f} s over {self.vehicles} vehicles{stuck}"
        )


class JunctionSnapshot(BaseModel):
    junction_id: str
    time: float
    phase: PhaseState
    occupancy: dict[str, float]
    queues: dict[str, MovementQueue]
    situation: JunctionSituation
    actions: list[ActionOption]

    def to_text(self) -> str:
        occ = ", ".join(f"{m}: {pct(v)}" for m, v in self.occupancy.items())
        q = ", ".join(
            f"{m}: {'failed' if v.vehicles < 0 else f'{v.vehicles:.0f}'}"
            for m, v in self.queues.items()
        )
        actions = AvailableActions(
            junction_id=self.junction_id, time=self.time, actions=self.actions
        ).to_text()
        return (
            f"{self.phase.to_text()}\noccupancy: {occ}\nqueues (veh): {q}\n"
            f"situation: {self.situation.to_text()}\nactions:\n{actions}"
        )
