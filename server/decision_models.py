"""Typed outputs of the decision-support and evaluation tools (pydantic, so clients get an
outputSchema), with a compact text rendering each (``to_text``)."""

from __future__ import annotations

from pydantic import BaseModel, Field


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

    def to_text(self) -> str:
        # ALL BLOCKED already names every movement as blocked: the list is for a partial block
        partly = self.blocked_movements and not self.fully_blocked
        blocked = f"; blocked: {', '.join(self.blocked_movements)}" if partly else ""
        flags = " CURRENT" if self.current else ""
        flags += " ALL BLOCKED" if self.fully_blocked else ""
        return (
            f"{self.phase_id} ({' + '.join(self.movements)}{blocked}) "
            f"from t={self.earliest_green:g}{flags}"
        )


class AvailableActions(BaseModel):
    junction_id: str
    time: float
    actions: list[ActionOption]

    def to_text(self) -> str:
        return "\n".join(a.to_text() for a in self.actions)


class Feasibility(BaseModel):
    junction_id: str
    feasible: bool
    phase_id: str | None
    explanation: str | None
    problems: list[str] = Field(description="why the decision cannot be executed as given")
    warnings: list[str] = Field(default_factory=list, description="executable, but note this")
    green_at: float | None = Field(description="simulation time its green would start")
    strands: float | None = Field(description="vehicles queued on movements it leaves red")
    emergency_waits: list[str] = Field(description="emergency vehicles it leaves waiting")

    def to_text(self) -> str:
        notes = f" (note: {'; '.join(self.warnings)})" if self.warnings else ""
        if not self.feasible:
            return "not feasible: " + "; ".join(self.problems) + notes
        waits = f"; {', '.join(self.emergency_waits)}" if self.emergency_waits else ""
        return (
            f"feasible: {self.phase_id} green at t={self.green_at:g}, leaves "
            f"{self.strands:.0f} veh queued on red{waits}{notes}"
        )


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
