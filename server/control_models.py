"""Typed outputs of the control and session tools (pydantic, so clients get an outputSchema),
with a compact text rendering each (``to_text``)."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from typing import Any, get_type_hints

from pydantic import BaseModel, Field, create_model

from sumo_runtime.metrics import Metrics
from sumo_runtime.run_setup import PreparedRun

from .autopilot import Hold
from .junction_names import JunctionNames

EVENTS_SHOWN = 12  # events named in a step's text
BACK_SHOWN = 6  # queues reaching back named in get_network_situation's text


class JunctionSummary(BaseModel):
    junction_id: str = Field(description="its name in every reply; either name is accepted")
    sumo_id: str = Field(description="the traffic light's id in SUMO")
    approaches: int
    movements: int
    phases: list[str]
    feeds: list[str] = Field(description="the lights its vehicles reach next")
    held: str | None = Field(default=None, description="a client's hold on it, and its end")


class JunctionList(BaseModel):
    network: str
    scenario: str
    time: float
    autopilot: str = Field(description="advisor driving every junction not set before a step")
    junctions: list[JunctionSummary]

    @classmethod
    def of(
        cls,
        run: PreparedRun,
        time: float,
        names: JunctionNames,
        autopilot: str,
        holds: Mapping[str, Sequence[Hold]],
        fed: Mapping[str, Mapping[str, tuple[str, ...]]],
    ) -> JunctionList:
        return cls(
            network=run.source.label,
            scenario=run.spec.scenario,
            time=time,
            autopilot=autopilot,
            junctions=[
                JunctionSummary(
                    junction_id=names.name[j.id],
                    sumo_id=j.id,
                    approaches=len(j.incoming_edges),
                    movements=len(j.movements),
                    phases=[p.label for p in j.phases],
                    feeds=[
                        names.name[x]
                        for x in sorted({x for xs in fed[j.id].values() for x in xs} - {j.id})
                    ],
                    held=_held(holds.get(j.id, ())),
                )
                for j in run.network.junctions.values()
            ],
        )

    def to_text(self) -> str:
        rows = [
            f"{j.junction_id}: {j.approaches} approaches, phases {', '.join(j.phases)}"
            + (f" (SUMO id {j.sumo_id})" if j.sumo_id != j.junction_id else "")
            + (f"; feeds {', '.join(j.feeds)}" if j.feeds else "")
            + (f"; held {j.held}" if j.held else "")
            for j in self.junctions
        ]
        return (
            f"{self.network} / {self.scenario} at t={self.time:g} s; autopilot {self.autopilot} "
            "drives every junction not set before a step\n" + "\n".join(rows)
        )


def _held(holds: Sequence[Hold]) -> str | None:
    """The hold that decides, and how many wait below it."""
    if not holds:
        return None
    top = holds[-1]
    by = f" by {top.client}" if top.client else ""
    below = f", then {len(holds) - 1} earlier hold(s)" if len(holds) > 1 else ""
    return f"{top.label}{by} {top.ends()}{below}"


class ScenarioLoaded(BaseModel):
    network: str
    scenario: str
    seed: int
    horizon: float
    interval: float = Field(description="decision interval (s): a step's default length")
    junctions: list[str]
    autopilot: str = Field(description="advisor driving every junction not set before a step")
    synthetic_network: bool
    description: str
    events: dict[str, int] = Field(description="number of scheduled events of each kind")
    sensor_outage_share: float = Field(description="share of approach-time with failed sensors")

    @classmethod
    def of(cls, run: PreparedRun, names: JunctionNames, autopilot: str) -> ScenarioLoaded:
        src, sched, junctions = run.source, run.schedule, run.network.junctions
        approaches = sum(len(j.incoming_edges) for j in junctions.values())
        return cls(
            network=src.label,
            scenario=run.spec.scenario,
            seed=run.spec.seed,
            horizon=run.spec.horizon,
            interval=run.spec.interval,
            junctions=[names.name[jid] for jid in junctions],
            autopilot=autopilot,
            synthetic_network=bool(src.bundled and src.bundled.synthetic),
            description=src.bundled.description
            if src.bundled
            else f"user network {src.net_file.name}",
            events={
                "emergency_vehicles": len(sched.emergency_vehicles),
                "roadblocks": len(sched.incidents),
                "sensor_outages": len(sched.outages),
            },
            sensor_outage_share=round(sched.outage_share(approaches), 4),
        )

    def to_text(self) -> str:
        return (
            f"loaded {self.network} ({self.description}) scenario {self.scenario} seed {self.seed}"
            f" horizon {self.horizon:g} s, interval {self.interval:g} s; junctions: "
            f"{', '.join(self.junctions)}; autopilot {self.autopilot}; events "
            + ", ".join(f"{k} {v}" for k, v in self.events.items())
        )


class SetPhaseResult(BaseModel):
    junction_id: str
    time: float
    phase_id: str
    status: str = Field(description="applied | kept | deferred")
    green_at: float
    reason: str
    holds: str = Field(description="how long this request keeps the autopilot off")
    replaced: str | None = Field(None, description="another client's request this replaced")

    def to_text(self) -> str:
        said = f"{self.phase_id} {self.status} (green at t={self.green_at:g}): {self.reason}"
        parts = [said, self.holds] + ([f"replaces {self.replaced}"] if self.replaced else [])
        return "; ".join(parts)


class StepResult(BaseModel):
    time: float
    stepped: float
    arrived: int
    departed: int
    vehicles_running: int
    new_events: list[str] = Field(description="roadblocks, emergency vehicles at junctions")
    autopilot: str
    autopilot_drove: list[str] = Field(description="junctions the autopilot drove")
    autopilot_switches: list[str] = Field(description='phases it switched to, "J P2 t=310"')
    done: bool

    def to_text(self) -> str:
        events = self.new_events[:EVENTS_SHOWN]
        if len(self.new_events) > EVENTS_SHOWN:  # a long step: the rest with detail=true
            events.append(f"{len(self.new_events) - EVENTS_SHOWN} more")
        ev = f"; events: {', '.join(events)}" if events else ""
        end = " (horizon reached)" if self.done else ""
        if not self.autopilot_drove:
            auto = "autopilot drove no junction"
        else:
            drove = self.autopilot_drove
            shown = ", ".join(drove) if len(drove) <= 3 else f"{len(drove)} junctions"
            auto = (
                f"autopilot {self.autopilot} drove {shown}, {len(self.autopilot_switches)} switches"
            )
        return (
            f"t={self.time:g} s{end}: +{self.arrived} arrived, {self.vehicles_running} running"
            f"{ev}; {auto}"
        )


def _metric_fields() -> dict[str, Any]:
    """The fields of ``Metrics``, with their descriptions, for pydantic: every one given in
    a reply, but ``delay`` (None in old records) and ``stuck_at`` (as JSON lists)."""
    hints = get_type_hints(Metrics)
    out: dict[str, Any] = {}
    for f in dataclasses.fields(Metrics):
        about = f.metadata.get("about")
        if f.name == "stuck_at":
            out[f.name] = (list[tuple[str, int]], Field(default_factory=list, description=about))
        elif f.default is None:
            out[f.name] = (hints[f.name], Field(default=None, description=about))
        else:
            out[f.name] = (hints[f.name], Field(description=about))
    return out


class _MetricsText(BaseModel):
    """get_metrics' text; its fields are ``Metrics``' (``MetricsReport``)."""

    # the fields of MetricsReport, for the type checker
    time: float
    final: bool

    def to_text(self) -> str:
        if self.final:
            head, rest = "final (SUMO trip records)", "unfinished"
        else:  # until the horizon the vehicles not yet arrived are those still driving
            head, rest = "so far (final at the horizon)", "running"
        stuck = ""
        if self.stuck_vehicles:
            emergency = f"{self.stuck_emergency} emergency; " if self.stuck_emergency else ""
            stuck = (
                f"; {self.stuck_vehicles} stuck ({emergency}longest stop "
                f"{self.longest_stop:.0f} s, {self.stuck_share:.0%} of all waiting)"
            )
        delay = "" if self.delay is None else f"; delay {self.delay:.1f} s"
        if self.stuck_at:
            stuck += ", most at " + ", ".join(f"{light} ({n})" for light, n in self.stuck_at)
        return (
            f"t={self.time:g} {head}: ATT {self.att:.1f} s, AWT {self.awt:.1f} s over "
            f"{self.vehicles} vehicles ({self.finished} finished, {self.unfinished} {rest}); "
            f"AETT {self.aett:.1f} s, AEWT {self.aewt:.1f} s over {self.emergency_vehicles} "
            f"emergency vehicles{delay}{stuck}"
        )


MetricsReport = create_model(
    "MetricsReport",
    __base__=_MetricsText,
    time=(float, ...),
    final=(bool, Field(description="true once the horizon is reached (from tripinfo)")),
    **_metric_fields(),
)


class NetworkSituation(BaseModel):
    time: float
    autopilot: str
    junctions: int
    unusual: dict[str, str] = Field(description="junction -> what is unusual there, one line")
    longest_queues: list[str] = Field(description='"J E1-s 12 veh", longest first')
    reaching_back: list[str] = Field(
        description='"J E1: 150 of 160 m to K": queues filling the link from the light before, '
        "as far as J's detectors see (at most the detector length)"
    )

    def to_text(self) -> str:
        if self.unusual:
            head = (
                f"t={self.time:g}: {len(self.unusual)} of {self.junctions} junctions need attention"
            )
        else:
            head = (
                f"t={self.time:g}: all {self.junctions} junctions normal "
                f"(autopilot {self.autopilot} drives those you do not set)"
            )
        rows = [head, *(f"{j}: {line}" for j, line in self.unusual.items())]
        rows.append(f"longest queues: {', '.join(self.longest_queues) or 'none'}")
        if self.reaching_back:
            shown = ", ".join(self.reaching_back[:BACK_SHOWN])
            more = len(self.reaching_back) - BACK_SHOWN
            rows.append(
                f"queues back to the light before: {shown}"
                + (f" and {more} more" if more > 0 else "")
            )
        return "\n".join(rows)
