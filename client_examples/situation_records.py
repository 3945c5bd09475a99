"""What the reasoner reads from ``get_junction_situation`` (or a snapshot's ``situation``),
as typed records: the client reaches the server only through MCP, so it parses the JSON
itself rather than importing the server's models. Keys a reply leaves out take the
server's defaults."""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any


@dataclass(frozen=True)
class EmergencyFact:
    vehicle: str
    movement: str | None
    phase_id: str | None  # a phase serving its movement
    freed_by: tuple[str, ...]  # phases whose green lets it move now
    distance_m: float
    speed: float
    clear_s: float  # s to the stop line at the speed limit, its way clear
    queued_ahead: int
    via: str | None  # the light it waits at, before a short link to this one
    detected: bool  # on this light's detectors

    @classmethod
    def of(cls, d: dict[str, Any]) -> EmergencyFact:
        return cls(
            vehicle=d["vehicle"],
            movement=d.get("movement"),
            phase_id=d.get("phase_id"),
            freed_by=tuple(d.get("freed_by") or ()),
            distance_m=float(d["distance_m"]),
            speed=float(d["speed"]),
            clear_s=float(d["clear_s"]),
            queued_ahead=int(d.get("queued_ahead", 0)),
            via=d.get("via"),
            detected=bool(d.get("detected", True)),
        )

    def served_by(self, phase: str | None) -> EmergencyFact:
        return replace(self, phase_id=phase)


@dataclass(frozen=True)
class BlockedFact:
    movement: str
    fully_blocked: bool
    lanes_blocked: int
    lanes: int

    @classmethod
    def of(cls, d: dict[str, Any]) -> BlockedFact:
        return cls(d["movement"], bool(d["fully_blocked"]), d["lanes_blocked"], d["lanes"])

    @property
    def open_share(self) -> float:
        return 0.0 if self.fully_blocked else 1 - self.lanes_blocked / self.lanes


@dataclass(frozen=True)
class EventNote:
    """An event of a kind without a field of its own, as the reasoner names it (its
    movements and weight are for a model; the reasoner leaves them to the advisor)."""

    kind: str
    text: str

    @classmethod
    def of(cls, d: dict[str, Any]) -> EventNote:
        return cls(d["kind"], d["text"])


@dataclass(frozen=True)
class SituationRecord:
    emergency: tuple[EmergencyFact, ...]
    blocked: tuple[BlockedFact, ...]
    failed: tuple[str, ...]  # movements whose sensors have failed
    spillback: frozenset[str]
    events: tuple[EventNote, ...]

    @classmethod
    def of(cls, d: dict[str, Any]) -> SituationRecord:
        return cls(
            emergency=tuple(EmergencyFact.of(e) for e in d["emergency_vehicles"]),
            blocked=tuple(BlockedFact.of(b) for b in d["blocked_movements"]),
            failed=tuple(m for m, s in d["sensor_status"].items() if s != "ok"),
            spillback=frozenset(d.get("spillback", ())),
            events=tuple(EventNote.of(e) for e in d.get("events", ())),
        )
