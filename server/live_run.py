"""A loaded scenario as the MCP tools see it: every tool's logic as a plain method.

Nothing here knows about MCP; methods return the pydantic models of ``server.models`` and
raise ``UserError`` for caller mistakes (the MCP layer turns those into tool errors).
All methods are synchronous and must be called from one thread at a time.
"""

from __future__ import annotations

import json
import math
import re
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from advisors import ADVISORS, Advisor, make_advisor
from advisors.base import phase_label
from sumo_runtime.interlock import Stage
from sumo_runtime.metrics import Metrics
from sumo_runtime.network_model import Junction, NetworkError, load_network
from sumo_runtime.run_setup import PreparedRun, prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.simulation import Simulation, SimulationError
from sumo_runtime.situation import junction_situation
from sumo_runtime.sources import resolve_network

from . import models as m
from .settings import ServerSettings

MAX_STEP = 3600
PHASE_RE = re.compile(r"^\s*[Pp]?\s*(\d{1,3})\s*$")


class UserError(ValueError):
    """A caller mistake; the message names what was wrong and what is valid."""


@dataclass
class LogEntry:
    """One line of the server's decision log (the lalight://decision-log resource)."""

    time: float
    junction_id: str
    source: str  # set_phase | justify | autopilot
    phase_id: str
    status: str
    explanation: str = ""


def check_network(spec: RunSpec) -> None:
    """Load the network of ``spec`` without touching the running simulation."""
    try:
        load_network(resolve_network(spec.network, list(spec.routes)).net_file)
    except (NetworkError, ValueError) as exc:
        raise UserError(str(exc)) from None


def prepare(spec: RunSpec, settings: ServerSettings) -> PreparedRun:
    """Everything a run needs before SUMO starts; any mistake surfaces here, while the
    current run is still untouched."""
    check_network(spec)
    out = settings.out_dir or Path(tempfile.mkdtemp(prefix="lalight-serve-"))
    try:
        return prepare_run(spec, out)
    except (NetworkError, ValueError, OSError, ET.ParseError) as exc:
        raise UserError(f"cannot prepare {spec.network}/{spec.scenario}: {exc}") from None


class LiveRun:
    def __init__(
        self, spec: RunSpec, settings: ServerSettings, prepared: PreparedRun | None = None
    ):
        self.spec = spec
        self.settings = settings
        self.prepared = prepared or prepare(spec, settings)
        self.network = self.prepared.network
        self.sim: Simulation = self.prepared.simulation()
        try:
            self.sim.start()
        except SimulationError as exc:
            raise UserError(f"{exc}; no scenario is loaded now") from None
        self.autopilot: dict[str, Advisor] = {
            jid: make_advisor(settings.autopilot) for jid in self.network.junctions
        }
        self.consulted: dict[tuple[str, str], Advisor] = {}
        self.manual: set[str] = set()  # junctions a client set a phase on this interval
        self.held: set[str] = set()  # junctions whose client request is still deferred
        self.log: list[LogEntry] = []
        self.final: Metrics | None = None

    # helpers --------------------------------------------------------------------
    def close(self) -> Metrics:
        if self.final is None:
            self.final = self.sim.close()
        return self.final

    def junction(self, junction_id: str) -> Junction:
        j = self.network.junctions.get(junction_id)
        if j is None:
            valid = ", ".join(self.network.junctions)
            raise UserError(f"unknown junction {junction_id!r}; valid junction ids: {valid}")
        return j

    def _running(self) -> None:
        if self.final is not None:
            raise UserError(
                f"the simulation reached its horizon (t={self.spec.horizon:g} s); "
                "read get_metrics or call load_scenario to start a new run"
            )

    def _live(self, junction_id: str) -> Junction:
        j = self.junction(junction_id)
        self._running()
        return j

    def phase_index(self, junction: Junction, phase_id: str | int) -> int:
        valid = ", ".join(p.label for p in junction.phases)
        match = PHASE_RE.match(str(phase_id))
        if not match:
            raise UserError(f"phase id {phase_id!r} is not of the form P<n>; valid: {valid}")
        index = int(match.group(1)) - 1
        if not 0 <= index < len(junction.phases):
            raise UserError(f"junction {junction.id} has no phase {phase_id!r}; valid: {valid}")
        return index

    # session tools -------------------------------------------------------------------
    def describe(self) -> m.ScenarioLoaded:
        src = self.prepared.source
        sched = self.prepared.schedule
        desc = src.bundled.description if src.bundled else f"user network {src.net_file.name}"
        return m.ScenarioLoaded(
            network=src.label,
            scenario=self.spec.scenario,
            seed=self.spec.seed,
            horizon=self.spec.horizon,
            junctions=list(self.network.junctions),
            synthetic_network=bool(src.bundled and src.bundled.synthetic),
            description=desc,
            events={
                "emergency_vehicles": len(sched.emergency_vehicles),
                "roadblocks": len(sched.incidents),
                "sensor_outages": len(sched.outages),
            },
            sensor_outage_share=round(sched.outage_share(self._approaches()), 4),
        )

    def _approaches(self) -> int:
        return sum(len(j.incoming_edges) for j in self.network.junctions.values())

    def list_junctions(self) -> m.JunctionList:
        return m.JunctionList(
            network=self.prepared.source.label,
            scenario=self.spec.scenario,
            time=self.sim.time,
            junctions=[
                m.JunctionSummary(
                    junction_id=j.id,
                    approaches=len(j.incoming_edges),
                    movements=len(j.movements),
                    phases=[p.label for p in j.phases],
                )
                for j in self.network.junctions.values()
            ],
        )

    # static perception --------------------------------------------------------------
    def layout(self, junction_id: str) -> m.IntersectionLayout:
        j = self.junction(junction_id)
        return m.IntersectionLayout(
            junction_id=j.id,
            movements={
                mv.id: m.MovementLayout(
                    direction=mv.direction,
                    number_of_lanes=len(mv.lanes),
                    lanes=list(mv.lanes),
                    feeds=list(mv.out_edges),
                    permissive=mv.id in j.permissive,
                )
                for mv in j.movements
            },
        )

    def phase_structure(self, junction_id: str) -> m.PhaseStructure:
        j = self.junction(junction_id)
        cfg = self.spec.interlock
        return m.PhaseStructure(
            junction_id=j.id,
            phases={p.label: list(p.movements) for p in j.phases},
            permissive_movements=list(j.permissive),
            yellow=cfg.yellow,
            all_red=cfg.all_red,
            min_green=cfg.min_green,
            max_green=cfg.max_green,
        )

    # dynamic perception ------------------------------------------------------------
    def occupancy(self, junction_id: str) -> m.Occupancy:
        self._live(junction_id)
        obs = self.sim.observe(junction_id)
        return m.Occupancy(
            junction_id=junction_id,
            time=obs.time,
            occupancy={mv.movement_id: mv.occupancy for mv in obs.movements},
        )

    def queues(self, junction_id: str) -> m.QueueLength:
        j = self._live(junction_id)
        readings = self.sim.lane_readings(junction_id)
        queues = {}
        for mv in j.movements:
            lanes = [readings[lane] for lane in mv.lanes]
            if any(r[1] < 0 for r in lanes):
                queues[mv.id] = m.MovementQueue(vehicles=-1, metres=-1)
            else:
                queues[mv.id] = m.MovementQueue(
                    vehicles=sum(r[1] for r in lanes), metres=round(max(r[2] for r in lanes), 1)
                )
        return m.QueueLength(
            junction_id=junction_id,
            time=self.sim.time,
            detection_range_m=self.sim.config.detector_length,
            queues=queues,
        )

    def phase_state(self, junction_id: str) -> m.PhaseState:
        self._live(junction_id)
        il = self.sim.interlocks[junction_id]
        now = self.sim.time
        return m.PhaseState(
            junction_id=junction_id,
            time=now,
            phase_id=phase_label(il.phase),
            phase_age=il.phase_age(now),
            in_yellow=il.stage is not Stage.GREEN,
            pending_phase=None if il.pending is None else phase_label(il.pending),
            earliest_switch=il.earliest_switch(now),
        )

    def situation(self, junction_id: str) -> m.JunctionSituation:
        j = self._live(junction_id)
        s = junction_situation(self.sim, junction_id)
        serving = {mid: p.label for p in reversed(j.phases) for mid in p.movements}
        return m.JunctionSituation(
            junction_id=junction_id,
            time=s.time,
            emergency_vehicles=[
                m.EmergencyInfo(
                    vehicle=e.vehicle,
                    movement=e.movement,
                    phase_id=serving.get(e.movement) if e.movement else None,
                    distance_m=e.distance,
                    speed=e.speed,
                    eta_s=e.eta,
                )
                for e in s.emergency
            ],
            blocked_movements=[
                m.BlockedInfo(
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
                m.StuckInfo(vehicle=v.vehicle, movement=v.movement, standing_s=v.seconds)
                for v in s.stuck
            ],
            anomaly=s.anomalous,
        )

    # decision support -----------------------------------------------------------------
    def auxiliary(self, junction_id: str, advisor: str | None) -> m.AuxiliaryDecision:
        self._live(junction_id)
        name = advisor or self.settings.default_advisor
        if name not in ADVISORS:
            raise UserError(f"unknown advisor {name!r}; valid: {_advisor_names()}")
        key = (junction_id, name)
        if key not in self.consulted:
            self.consulted[key] = make_advisor(name)
        decision = self.consulted[key].decide(self.sim.observe(junction_id))
        return m.AuxiliaryDecision(
            junction_id=junction_id,
            time=self.sim.time,
            advisor=name,
            phase_id=phase_label(decision.phase),
            rationale=decision.rationale,
        )

    def actions(
        self, junction_id: str, situation: m.JunctionSituation | None = None
    ) -> m.AvailableActions:
        j = self._live(junction_id)
        situation = situation or self.situation(junction_id)
        blocked = {b.movement: b.fully_blocked for b in situation.blocked_movements}
        il = self.sim.interlocks[junction_id]
        now = self.sim.time
        cfg = self.spec.interlock
        options = []
        for p in j.phases:
            current = p.index == il.phase
            if current and il.stage is Stage.GREEN:
                start = il.green_since
            elif current:
                start = il.earliest_switch(now) - cfg.min_green
            else:
                start = il.earliest_switch(now) + cfg.yellow + cfg.all_red
            served_blocked = [mv for mv in p.movements if mv in blocked]
            options.append(
                m.ActionOption(
                    phase_id=p.label,
                    movements=list(p.movements),
                    blocked_movements=served_blocked,
                    fully_blocked=bool(p.movements)
                    and all(blocked.get(mv, False) for mv in p.movements),
                    earliest_green=start,
                    current=current,
                )
            )
        return m.AvailableActions(junction_id=junction_id, time=now, actions=options)

    def feasibility(self, junction_id: str, decision: str) -> m.Feasibility:
        j = self._live(junction_id)
        problems: list[str] = []
        warnings: list[str] = []
        data = _parse_decision(decision, problems)
        phase_id = explanation = None
        if data is not None:
            raw_phase = data.get("phase_id")
            explanation = data.get("explanation")
            if raw_phase is None:
                problems.append('missing "phase_id"')
            else:
                try:
                    index = self.phase_index(j, raw_phase)
                    phase_id = phase_label(index)
                except UserError as exc:
                    problems.append(str(exc))
            if not isinstance(explanation, str) or not explanation.strip():
                problems.append('missing or empty "explanation" (say why this phase)')
                explanation = None
        if phase_id is not None:
            option = next(a for a in self.actions(junction_id).actions if a.phase_id == phase_id)
            if option.fully_blocked:
                problems.append(
                    f"{phase_id} only serves blocked movements ({', '.join(option.movements)}):"
                    " its green cannot discharge any vehicle; choose another phase"
                )
            elif option.blocked_movements:
                warnings.append(f"{phase_id} serves blocked {', '.join(option.blocked_movements)}")
            if not option.current and option.earliest_green > self.sim.time + self._clearance():
                warnings.append(
                    f"minimum green: {phase_id} would start at t={option.earliest_green:g}"
                )
        return m.Feasibility(
            junction_id=junction_id,
            feasible=not problems,
            phase_id=phase_id,
            explanation=explanation,
            problems=problems,
            warnings=warnings,
        )

    def _clearance(self) -> float:
        cfg = self.spec.interlock
        return cfg.yellow + cfg.all_red

    def justify(self, junction_id: str, phase_id: str, explanation: str) -> m.Justification:
        j = self._live(junction_id)
        index = self.phase_index(j, phase_id)
        phase = j.phases[index]
        situation = self.situation(junction_id)
        obs = self.sim.observe(junction_id)
        queue = {mv.movement_id: mv.queue for mv in obs.movements}
        supporting: list[str] = []
        contradicting: list[str] = []
        for e in situation.emergency_vehicles:
            if e.movement in phase.movements:
                supporting.append(
                    f"serves emergency vehicle {e.vehicle} on {e.movement} (ETA {e.eta_s:.0f} s)"
                )
            elif e.phase_id:  # an emergency vehicle on a permissive movement needs no phase
                contradicting.append(
                    f"emergency vehicle {e.vehicle} on {e.movement} needs {e.phase_id}, "
                    f"{e.distance_m:.0f} m away"
                )
        for b in situation.blocked_movements:
            if b.movement in phase.movements:
                kind = "fully blocked" if b.fully_blocked else "partly blocked"
                contradicting.append(f"{b.movement} is {kind} by {b.incident}")
        failed = [mv for mv in phase.movements if situation.sensor_status.get(mv) == "failed"]
        if failed:
            contradicting.append(f"sensors failed on {', '.join(failed)}: their queues are unknown")

        fully = {b.movement for b in situation.blocked_movements if b.fully_blocked}

        def phase_queue(p) -> float:
            # vehicles that can move on green: fully blocked movements discharge nobody and
            # failed sensors are unknown, so neither is counted
            return sum(max(queue[mv], 0.0) for mv in p.movements if mv not in fully)

        mine = phase_queue(phase)
        best = max(j.phases, key=phase_queue)
        if best.index == index or phase_queue(best) == mine:
            supporting.append(
                f"{phase.label} has the largest known queue able to move ({mine:.0f} veh)"
            )
        else:
            contradicting.append(
                f"{best.label} has a larger known queue able to move "
                f"({phase_queue(best):.0f} vs {mine:.0f} veh)"
            )
        self.log.append(
            LogEntry(self.sim.time, junction_id, "justify", phase.label, "recorded", explanation)
        )
        return m.Justification(
            junction_id=junction_id,
            phase_id=phase.label,
            serves=list(phase.movements),
            supporting=supporting,
            contradicting=contradicting,
            fully_blocked=bool(phase.movements) and set(phase.movements) <= fully,
            queue_total=sum(max(v, 0.0) for v in queue.values()),
            emergency_vehicles=[e.vehicle for e in situation.emergency_vehicles],
            recorded=True,
        )

    # control ---------------------------------------------------------------------------
    def set_phase(self, junction_id: str, phase_id: str, explanation: str = "") -> m.SetPhaseResult:
        j = self._live(junction_id)
        index = self.phase_index(j, phase_id)
        result = self.sim.request_phase(junction_id, index)
        self.manual.add(junction_id)
        if result.status == "deferred":
            self.held.add(junction_id)
        else:
            self.held.discard(junction_id)
        self.log.append(
            LogEntry(
                self.sim.time,
                junction_id,
                "set_phase",
                phase_label(index),
                result.status,
                explanation,
            )
        )
        return m.SetPhaseResult(
            junction_id=junction_id,
            time=self.sim.time,
            phase_id=phase_label(index),
            status=result.status,
            green_at=result.green_at,
            reason=result.reason,
        )

    def step(
        self, seconds: int | None, progress: Callable[[float, float], None] | None = None
    ) -> m.StepResult:
        self._running()
        interval = int(self.spec.interval)
        remaining = math.ceil(self.spec.horizon - self.sim.time)
        # the default step never overshoots: the last one may be shorter than an interval
        seconds = min(interval, remaining) if seconds is None else int(seconds)
        if not 1 <= seconds <= MAX_STEP:
            raise UserError(f"seconds must be between 1 and {MAX_STEP}, got {seconds}")
        if seconds > remaining:
            raise UserError(
                f"cannot step {seconds} s: only {remaining} s remain until the horizon "
                f"(t={self.spec.horizon:g} s)"
            )
        arrived = departed = 0
        events: list[str] = []
        done = 0
        while done < seconds:
            if self.sim.time % interval == 0:
                self._autopilot()
            chunk = min(seconds - done, interval - int(self.sim.time) % interval)
            report = self.sim.step(chunk)
            done += chunk
            arrived += report.arrived
            departed += report.departed
            events += [f"roadblock {i} started" for i in report.started_incidents]
            events += [f"roadblock {i} cleared" for i in report.ended_incidents]
            if progress is not None:
                progress(done, seconds)
        self.manual.clear()
        running = self.sim.departed - self.sim.arrived
        result = m.StepResult(
            time=self.sim.time,
            stepped=done,
            arrived=arrived,
            departed=departed,
            vehicles_running=running,
            new_events=events,
            done=self.sim.done,
        )
        if self.sim.done:
            self.close()
        return result

    def _autopilot(self) -> None:
        for jid, advisor in self.autopilot.items():
            if jid in self.manual:
                continue
            if jid in self.held:
                # a client's deferred request still waits for its minimum green: keep it
                if self.sim.interlocks[jid].pending is not None:
                    continue
                self.held.discard(jid)
            decision = advisor.decide(self.sim.observe(jid))
            result = self.sim.request_phase(jid, decision.phase)
            if result.status == "applied":
                self.log.append(
                    LogEntry(
                        self.sim.time,
                        jid,
                        "autopilot",
                        phase_label(decision.phase),
                        result.status,
                        decision.rationale,
                    )
                )
        self.manual.clear()

    def metrics(self) -> m.MetricsReport:
        final = self.final is not None
        metrics = self.final if final else self.sim.live_metrics()
        return m.MetricsReport(time=self.sim.time, final=final, **metrics.as_dict())

    def snapshot(self, junction_id: str) -> m.JunctionSnapshot:
        self._live(junction_id)
        situation = self.situation(junction_id)
        return m.JunctionSnapshot(
            junction_id=junction_id,
            time=self.sim.time,
            phase=self.phase_state(junction_id),
            occupancy=self.occupancy(junction_id).occupancy,
            queues=self.queues(junction_id).queues,
            situation=situation,
            actions=self.actions(junction_id, situation).actions,
        )

    def decision_log_text(self) -> str:
        return "\n".join(json.dumps(r.__dict__) for r in self.log)


def _advisor_names() -> str:
    return ", ".join(sorted(ADVISORS))


def _parse_decision(text: str, problems: list[str]) -> dict | None:
    """The decision as a dict, from JSON anywhere in the text; problems say what is wrong."""
    fmt = 'expected JSON like {"phase_id": "P2", "explanation": "why"}'
    start, end = text.find("{"), text.rfind("}")
    if start == -1 or end <= start:
        problems.append(f"no JSON object found; {fmt}")
        return None
    try:
        data = json.loads(text[start : end + 1])
    except json.JSONDecodeError as exc:
        problems.append(f"malformed JSON ({exc.msg} at char {exc.pos}); {fmt}")
        return None
    except RecursionError:
        problems.append(f"JSON nested too deeply; {fmt}")
        return None
    if not isinstance(data, dict):
        problems.append(f"the decision must be a JSON object; {fmt}")
        return None
    return data
