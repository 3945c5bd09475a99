"""Typed outputs of the perception tools (pydantic, so clients get an outputSchema), each
built from the runtime's plain values by ``of``.

Each model also renders a compact text for the model's context window (``to_text``).
Phases are named P1..Pn at this boundary, as in the paper's prompts.
"""

from __future__ import annotations

from pydantic import BaseModel, Field

from advisors.base import phase_label
from sumo_runtime.interlock import InterlockConfig, SignalInterlock, Stage
from sumo_runtime.network_model import Junction
from sumo_runtime.situation import ApproachingEmergency, SituationFacts

from .decision_models import ActionOption, AvailableActions
from .evaluation import freeing_phases, lane_sharers, serving_phase


def pct(value: float) -> str:
    # a failed sensor reads -1, which the paper shows to the LLM as -100%
    return "-100%" if value < 0 else f"{value:.0f}%"


def shared_note(q: MovementQueue) -> str:
    return f"; lane shared with {', '.join(q.shared_with)}" if q.shared_with else ""


class MovementLayout(BaseModel):
    direction: str = Field(description="s through, l left, r right, t u-turn")
    number_of_lanes: int
    lanes: list[str]
    feeds: list[str] = Field(description="outgoing edges this movement leads to")
    permissive: bool = Field(description="green in every phase (yields to conflicting traffic)")
    shares_lane_with: list[str] = Field(description="movements that use one of its lanes too")


class IntersectionLayout(BaseModel):
    junction_id: str
    movements: dict[str, MovementLayout]

    @classmethod
    def of(cls, j: Junction, name: str) -> IntersectionLayout:
        return cls(
            junction_id=name,
            movements={
                mv.id: MovementLayout(
                    direction=mv.direction,
                    number_of_lanes=len(mv.lanes),
                    lanes=list(mv.lanes),
                    feeds=list(mv.out_edges),
                    permissive=mv.id in j.permissive,
                    shares_lane_with=lane_sharers(mv.id, mv.lanes, j),
                )
                for mv in j.movements
            },
        )

    def to_text(self) -> str:
        return "\n".join(
            f"{mid}: {m.direction}, {m.number_of_lanes} lane(s)"
            + (" (permissive)" if m.permissive else "")
            + (f", lane shared with {', '.join(m.shares_lane_with)}" if m.shares_lane_with else "")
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

    @classmethod
    def of(cls, j: Junction, cfg: InterlockConfig, name: str) -> PhaseStructure:
        return cls(
            junction_id=name,
            phases={p.label: list(p.movements) for p in j.phases},
            permissive_movements=list(j.permissive),
            yellow=cfg.yellow,
            all_red=cfg.all_red,
            min_green=cfg.min_green,
            max_green=cfg.max_green,
        )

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
    shared_with: list[str] = Field(
        default_factory=list, description="movements sharing a lane: the same vehicles count"
    )


class QueueLength(BaseModel):
    junction_id: str
    time: float
    detection_range_m: float
    queues: dict[str, MovementQueue]

    @classmethod
    def of(
        cls,
        j: Junction,
        readings: dict[str, tuple[float, float, float]],
        time: float,
        detection_range_m: float,
        name: str,
    ) -> QueueLength:
        """``readings``: lane -> (occupancy, halting vehicles, queue metres), -1 if failed."""
        queues = {}
        for mv in j.movements:
            lanes = [readings[lane] for lane in mv.lanes]
            shared = lane_sharers(mv.id, mv.lanes, j)
            if any(r[1] < 0 for r in lanes):
                queues[mv.id] = MovementQueue(vehicles=-1, metres=-1, shared_with=shared)
            else:
                queues[mv.id] = MovementQueue(
                    vehicles=sum(r[1] for r in lanes),
                    metres=round(max(r[2] for r in lanes), 1),
                    shared_with=shared,
                )
        return cls(junction_id=name, time=time, detection_range_m=detection_range_m, queues=queues)

    def to_text(self) -> str:
        return ", ".join(
            f"{m}: failed"
            if q.vehicles < 0
            else f"{m}: {q.vehicles:.0f} veh ({q.metres:.0f} m{shared_note(q)})"
            for m, q in self.queues.items()
        )


class PhaseState(BaseModel):
    junction_id: str
    time: float
    phase_id: str = Field(description="current green, or the target while in yellow/all-red")
    phase_age: float = Field(description="seconds the current green has been shown")
    in_yellow: bool = Field(description="a transition is running: true in yellow and all-red")
    pending_phase: str | None = Field(description="a deferred request waiting for min green")
    earliest_switch: float = Field(description="simulation time a new switch may start")

    @classmethod
    def of(cls, junction_id: str, il: SignalInterlock, now: float) -> PhaseState:
        return cls(
            junction_id=junction_id,
            time=now,
            phase_id=phase_label(il.phase),
            phase_age=il.phase_age(now),
            in_yellow=il.stage is not Stage.GREEN,
            pending_phase=None if il.pending is None else phase_label(il.pending),
            earliest_switch=il.earliest_switch(now),
        )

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
    freed_by: list[str] = Field(description="phases whose green lets it move now")
    clears_lane_of: list[str] = Field(
        description="movements sharing its lane that those phases serve (they go first)"
    )
    distance_m: float = Field(description="metres to the stop line")
    speed: float
    stopped: bool
    queued_ahead: int = Field(description="vehicles ahead of it on its lane")
    held_by: str | None = Field(description="incident closing its lane: no phase frees it")
    eta_s: float = Field(description="s to the stop line at the speed limit (not its speed)")

    def to_text(self) -> str:
        state = (
            f"stopped behind {self.queued_ahead} veh"
            if self.stopped
            else (f"{self.speed:.0f} m/s, {self.queued_ahead} veh ahead")
        )
        if self.held_by:
            frees = f"held by {self.held_by}: no phase frees it"
        elif self.freed_by:
            frees = f"freed by {'/'.join(self.freed_by)}"
            if self.clears_lane_of:
                frees += f" (clears its lane shared with {', '.join(self.clears_lane_of)})"
        else:
            frees = "no phase needed"
        return (
            f"EMERGENCY {self.vehicle} on {self.movement or '?'} {self.distance_m:.0f} m, "
            f"{state}, ETA {self.eta_s:.0f} s; {frees}"
        )

    @classmethod
    def of(cls, e: ApproachingEmergency, j: Junction) -> EmergencyInfo:
        freed_by, sharers = freeing_phases(e, j)
        return cls(
            vehicle=e.vehicle,
            movement=e.movement,
            phase_id=serving_phase(e.movement, j.phases),
            freed_by=freed_by,
            clears_lane_of=sharers,
            distance_m=e.distance,
            speed=e.speed,
            stopped=e.stopped,
            queued_ahead=e.queued_ahead,
            held_by=e.held_by,
            eta_s=e.eta,
        )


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

    @classmethod
    def of(cls, j: Junction, s: SituationFacts, name: str) -> JunctionSituation:
        return cls(
            junction_id=name,
            time=s.time,
            emergency_vehicles=[EmergencyInfo.of(e, j) for e in s.emergency],
            blocked_movements=[
                BlockedInfo(
                    movement=b.movement,
                    incident=b.incident,
                    since=b.since,
                    fully_blocked=b.fully_blocked,
                    lanes_blocked=b.lanes_blocked,
                    lanes=b.lanes,
                )
                for b in s.blocked
            ],
            sensor_status={
                mv.id: "failed" if mv.id in s.failed_sensors else "ok" for mv in j.movements
            },
            spillback=s.spillback,
            stuck_vehicles=[
                StuckInfo(vehicle=v.vehicle, movement=v.movement, standing_s=v.seconds)
                for v in s.stuck
            ],
            anomaly=s.anomalous,
        )

    def to_text(self) -> str:
        parts = [e.to_text() for e in self.emergency_vehicles]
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
            + (f" (={'+'.join(v.shared_with)} lane)" if v.shared_with else "")
            for m, v in self.queues.items()
        )
        actions = AvailableActions(
            junction_id=self.junction_id, time=self.time, actions=self.actions
        ).to_text()
        return (
            f"{self.phase.to_text()}\noccupancy: {occ}\nqueues (veh): {q}\n"
            f"situation: {self.situation.to_text()}\nactions:\n{actions}"
        )
