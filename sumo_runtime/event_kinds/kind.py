"""The interface of an event kind: what every kind of unusual event offers the run.

A kind plans its events before the run (from the network, the seed and the horizon only, so
every controller meets the same ones), may act on SUMO every simulated second, may tell the
situation tools what it means at a junction, and writes its events to ``events.json``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

from ..demand import Trip
from ..network_model import Junction, NetworkModel
from ..step_report import StepReport


@dataclass(frozen=True)
class PlanInputs:
    """What a schedule is computed from."""

    network: NetworkModel
    seed: int
    horizon: float
    emergency: Sequence[Trip]  # the demand's candidates for emergency vehicles
    driven: set[str] | None  # edges the demand uses (None: all)

    def approaches(self, junction_id: str) -> list[str]:
        """The junction's incoming edges that traffic drives in the run."""
        edges = self.network.junctions[junction_id].incoming_edges
        return [e for e in edges if self.driven is None or e in self.driven]


@dataclass(frozen=True)
class RunContext:
    """What a kind's runtime may use in a running simulation."""

    sumo: Any  # libsumo, or TraCI for sumo-gui
    begin: float  # the network's own begin: times here count from it
    emergency: EventRuntime  # the simulation's emergency record: the emv kind's runtime
    emergency_ids: frozenset[str]  # the run's emergency vehicles


@dataclass(frozen=True)
class EventFact:
    """What an event means at one junction now, for kinds without a field of their own in
    the situation: told as ``text``; ``movements`` are the movements it concerns, whose
    demand is ``weight`` times what their queues show (1: no change in demand)."""

    kind: str
    text: str
    movements: tuple[str, ...]
    weight: float = 1.0


class EventRuntime:
    """A kind's part in a running simulation; both hooks run inside the SUMO lock."""

    def due(self, time: float, report: StepReport) -> None:
        """Start or end what is due at ``time`` (seconds since begin): called before the
        first step and at the end of every second, so a step's report matches the
        situation at its end."""

    def after_step(self, time: float, departed: Sequence[str]) -> None:
        """Read or act on SUMO right after the simulation step that reached ``time``, in
        which the vehicles ``departed`` departed."""


class EventKind(ABC):
    """One kind of unusual event; a module of ``event_kinds`` defining ``KIND`` (an instance)
    adds it."""

    def __init__(
        self,
        name: str,
        title: str,
        json_key: str,
        order: int,
        needs_driven: bool = False,
        prompt: str = "",
    ):
        self.name = name  # its part of a scenario name: "rbi" in "emv+rbi"
        self.title = title  # what it is, in a few words, for help texts and tables
        self.json_key = json_key  # its list's key in events.json
        self.order = order  # its place in listings and in each second's hooks
        self.needs_driven = needs_driven  # placed on approaches the demand drives
        self.prompt = prompt  # how the agent's prompt explains its facts (empty: no line)

    @abstractmethod
    def plan(self, inputs: PlanInputs) -> list[Any]:
        """The run's events of this kind (pure: no SUMO calls)."""

    def to_json(self, events: Sequence[Any], horizon: float) -> list[dict]:
        return [asdict(e) for e in events]

    def runtime(self, events: Sequence[Any], context: RunContext) -> EventRuntime | None:
        return None

    def facts(self, events: Sequence[Any], junction: Junction, time: float) -> list[EventFact]:
        return []
