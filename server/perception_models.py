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

from .decision_checks import lane_sharers
from .decision_models import ActionOption, AvailableActions
from .junction_picture import PictureParts
from .situation_models import JunctionSituation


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
            + (f" to {', '.join(m.feeds)}" if m.feeds else "")
            + (" (permissive)" if m.permissive else "")
            + (f", lane shared with {', '.join(m.shares_lane_with)}" if m.shares_lane_with else "")
            for mid, m in self.movements.items()
        )


class PhaseStructure(BaseModel):
    junction_id: str
    phases: dict[str, list[str]] = Field(description="phase id -> movements it gives green")
    partly_green: dict[str, list[str]] = Field(
        default_factory=dict,
        description="phase id -> movements it greens only some lanes of (not served by it)",
    )
    gives_way: dict[str, list[str]] = Field(
        default_factory=dict,
        description="phase id -> movements it greens with give-way (they yield)",
    )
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
            partly_green={p.label: list(p.partly) for p in j.phases if p.partly},
            gives_way={p.label: list(p.yielding) for p in j.phases if p.yielding},
            permissive_movements=list(j.permissive),
            yellow=cfg.yellow,
            all_red=cfg.all_red,
            min_green=cfg.min_green,
            max_green=cfg.max_green,
        )

    def to_text(self) -> str:
        lines = []
        for p, ms in self.phases.items():
            also, yields = self.partly_green.get(p), self.gives_way.get(p)
            lines.append(
                f"{p}: {' + '.join(ms)}"
                + (f" ({', '.join(yields)} giving way)" if yields else "")
                + (f" (some lanes of {', '.join(also)} too)" if also else "")
            )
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
        readings: dict[str, tuple[float, float, float, float]],
        time: float,
        detection_range_m: float,
        name: str,
    ) -> QueueLength:
        """``readings``: lane -> (occupancy, halting vehicles, queue metres, vehicles), -1 if
        failed."""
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
    green_at: float = Field(
        description="simulation time the green of phase_id started, or starts after the "
        "yellow/all-red: set_phase's green_at for it"
    )
    earliest_switch: float = Field(
        description="simulation time the yellow towards another phase may start at the "
        "earliest (minimum green over)"
    )
    next_green_at: float | None = Field(
        description="the soonest another phase asked for now shows green (earliest_switch "
        "plus yellow and all-red): set_phase's green_at for it; null with one phase"
    )

    @classmethod
    def of(cls, junction_id: str, il: SignalInterlock, now: float) -> PhaseState:
        # the interlock's own answers, so these are the times set_phase reports; every
        # phase but the current one has the same earliest green
        other = (il.phase + 1) % il.num_phases
        return cls(
            junction_id=junction_id,
            time=now,
            phase_id=phase_label(il.phase),
            phase_age=il.phase_age(now),
            in_yellow=il.stage is not Stage.GREEN,
            pending_phase=None if il.pending is None else phase_label(il.pending),
            green_at=il.earliest_green(il.phase, now),
            earliest_switch=il.earliest_switch(now),
            next_green_at=None if other == il.phase else il.earliest_green(other, now),
        )

    def to_text(self) -> str:
        if self.in_yellow:
            head = f"changing to {self.phase_id} (yellow/all-red), green at t={self.green_at:g}"
        else:
            head = f"{self.phase_id} green for {self.phase_age:g} s"
        pending = f", {self.pending_phase} queued" if self.pending_phase else ""
        text = f"{head}{pending}; earliest switch t={self.earliest_switch:g}"
        if self.next_green_at is not None:
            text += f" (another phase green at t={self.next_green_at:g})"
        return text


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


class JunctionPicture(BaseModel):
    junction_id: str
    time: float
    caption: str
    png_bytes: int = Field(description="size of the PNG sent as image content")
    png: bytes = Field(exclude=True, repr=False)

    @classmethod
    def of(cls, parts: PictureParts) -> JunctionPicture:
        png = parts.draw()
        return cls(
            junction_id=parts.junction_id,
            time=parts.time,
            caption=parts.caption,
            png_bytes=len(png),
            png=png,
        )

    def to_text(self) -> str:
        return self.caption
