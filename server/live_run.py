"""A loaded scenario as the MCP tools see it: one method per tool, named as the tool.

Nothing here knows about MCP; methods gather what the simulation shows, leave the reasoning
to ``server.evaluation``, return the pydantic models of the ``*_models`` modules and raise
``UserError`` for caller mistakes (the MCP layer turns those into tool errors).
All methods are synchronous and must be called from one thread at a time.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict

from advisors import ADVISORS, Advisor, make_advisor
from advisors.base import phase_label
from sumo_runtime.metrics import Metrics
from sumo_runtime.network_model import Junction
from sumo_runtime.run_setup import PreparedRun
from sumo_runtime.simulation import Simulation, SimulationError
from sumo_runtime.situation import SituationFacts, junction_situation

from . import control_models as cm
from . import decision_models as dm
from . import perception_models as pm
from .autopilot import Autopilot
from .decision_log import DecisionLog, LogEntry
from .errors import UserError
from .evaluation import PhaseOption, feasibility, justification, phase_index, phase_options
from .settings import ServerSettings

MAX_STEP = 3600


class LiveRun:
    def __init__(self, prepared: PreparedRun, settings: ServerSettings):
        self.spec = prepared.spec
        self.settings = settings
        self.prepared = prepared
        self.network = prepared.network
        self.sim: Simulation = prepared.simulation()
        try:
            self.sim.start()
        except SimulationError as exc:
            raise UserError(f"{exc}; no scenario is loaded now") from None
        self.autopilot = Autopilot(settings.autopilot, self.network.junctions)
        self.consulted: dict[tuple[str, str], Advisor] = {}
        self.log = DecisionLog()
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
            shown = junction_id if len(junction_id) <= 60 else junction_id[:60] + "..."
            raise UserError(f"unknown junction {shown!r}; valid junction ids: {valid}")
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

    def _phase(self, j: Junction, phase_id: str) -> int:
        return phase_index(phase_id, [p.label for p in j.phases], j.id)

    def _options(self, j: Junction, facts: SituationFacts) -> list[PhaseOption]:
        il = self.sim.interlocks[j.id]
        greens = [il.earliest_green(p.index, self.sim.time) for p in j.phases]
        return phase_options(j.phases, facts, greens, il.phase)

    def _actions(self, j: Junction, facts: SituationFacts) -> list[dm.ActionOption]:
        return [dm.ActionOption(**asdict(o)) for o in self._options(j, facts)]

    # session -------------------------------------------------------------------------
    def describe(self) -> cm.ScenarioLoaded:
        return cm.ScenarioLoaded.of(self.prepared)

    def list_junctions(self) -> cm.JunctionList:
        return cm.JunctionList.of(self.prepared, self.sim.time)

    # perception ----------------------------------------------------------------------
    def get_intersection_layout(self, junction_id: str) -> pm.IntersectionLayout:
        return pm.IntersectionLayout.of(self.junction(junction_id))

    def get_signal_phase_structure(self, junction_id: str) -> pm.PhaseStructure:
        return pm.PhaseStructure.of(self.junction(junction_id), self.spec.interlock)

    def get_occupancy(self, junction_id: str) -> pm.Occupancy:
        self._live(junction_id)
        obs = self.sim.observe(junction_id)
        return pm.Occupancy(
            junction_id=junction_id,
            time=obs.time,
            occupancy={mv.movement_id: mv.occupancy for mv in obs.movements},
        )

    def get_queue_length(self, junction_id: str) -> pm.QueueLength:
        j = self._live(junction_id)
        readings = self.sim.lane_readings(junction_id)
        return pm.QueueLength.of(j, readings, self.sim.time, self.sim.config.detector_length)

    def get_phase_id(self, junction_id: str) -> pm.PhaseState:
        self._live(junction_id)
        return pm.PhaseState.of(junction_id, self.sim.interlocks[junction_id], self.sim.time)

    def get_junction_situation(self, junction_id: str) -> pm.JunctionSituation:
        j = self._live(junction_id)
        return pm.JunctionSituation.of(j, junction_situation(self.sim, junction_id))

    def get_junction_snapshot(self, junction_id: str) -> pm.JunctionSnapshot:
        j = self._live(junction_id)
        facts = junction_situation(self.sim, junction_id)
        return pm.JunctionSnapshot(
            junction_id=junction_id,
            time=self.sim.time,
            phase=self.get_phase_id(junction_id),
            occupancy=self.get_occupancy(junction_id).occupancy,
            queues=self.get_queue_length(junction_id).queues,
            situation=pm.JunctionSituation.of(j, facts),
            actions=self._actions(j, facts),
        )

    # decision support and evaluation ------------------------------------------------
    def get_auxiliary_decision(self, junction_id: str, advisor: str | None) -> dm.AuxiliaryDecision:
        self._live(junction_id)
        name = advisor or self.settings.default_advisor
        if name not in ADVISORS:
            raise UserError(f"unknown advisor {name!r}; valid: {', '.join(sorted(ADVISORS))}")
        key = (junction_id, name)
        if key not in self.consulted:
            self.consulted[key] = make_advisor(name)
        decision = self.consulted[key].decide(self.sim.observe(junction_id))
        return dm.AuxiliaryDecision(
            junction_id=junction_id,
            time=self.sim.time,
            advisor=name,
            phase_id=phase_label(decision.phase),
            rationale=decision.rationale,
        )

    def get_available_actions(self, junction_id: str) -> dm.AvailableActions:
        j = self._live(junction_id)
        actions = self._actions(j, junction_situation(self.sim, junction_id))
        return dm.AvailableActions(junction_id=junction_id, time=self.sim.time, actions=actions)

    def evaluate_action_feasibility(self, junction_id: str, decision: str) -> dm.Feasibility:
        j = self._live(junction_id)
        options = self._options(j, junction_situation(self.sim, junction_id))
        clearance = self.sim.interlocks[junction_id].clearance
        v = feasibility(decision, junction_id, options, self.sim.time, clearance)
        return dm.Feasibility(junction_id=junction_id, feasible=v.feasible, **asdict(v))

    def justify_decision_logic(
        self, junction_id: str, phase_id: str, explanation: str
    ) -> dm.Justification:
        j = self._live(junction_id)
        phase = j.phases[self._phase(j, phase_id)]
        situation = junction_situation(self.sim, junction_id)
        queues = {mv.movement_id: mv.queue for mv in self.sim.observe(junction_id).movements}
        reasons = justification(phase, j.phases, situation, queues)
        self.log.record(
            LogEntry(self.sim.time, junction_id, "justify", phase.label, "recorded", explanation)
        )
        return dm.Justification(
            junction_id=junction_id,
            phase_id=phase.label,
            serves=list(phase.movements),
            supporting=reasons.supporting,
            contradicting=reasons.contradicting,
            fully_blocked=reasons.fully_blocked,
            queue_total=reasons.queue_total,
            emergency_vehicles=[e.vehicle for e in situation.emergency],
            recorded=True,
        )

    # control ---------------------------------------------------------------------------
    def set_phase(
        self, junction_id: str, phase_id: str, explanation: str = ""
    ) -> cm.SetPhaseResult:
        j = self._live(junction_id)
        index = self._phase(j, phase_id)
        label = phase_label(index)
        result = self.sim.request_phase(junction_id, index)
        self.autopilot.client_set(junction_id, result.status)
        self.log.record(
            LogEntry(self.sim.time, junction_id, "set_phase", label, result.status, explanation)
        )
        return cm.SetPhaseResult(
            junction_id=junction_id,
            time=self.sim.time,
            phase_id=label,
            status=result.status,
            green_at=result.green_at,
            reason=result.reason,
        )

    def step(
        self,
        seconds: int | None,
        progress: Callable[[float, float], None] | None = None,
        abandoned: Callable[[], bool] = lambda: False,
    ) -> cm.StepResult:
        """``abandoned``: asked at each decision interval; True (the caller has gone) ends
        the step there, a whole number of intervals in."""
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
                self._drive_free_junctions()
            chunk = min(seconds - done, interval - int(self.sim.time) % interval)
            report = self.sim.step(chunk)
            done += chunk
            arrived += report.arrived
            departed += report.departed
            events += [f"roadblock {i} started" for i in report.started_incidents]
            events += [f"roadblock {i} cleared" for i in report.ended_incidents]
            if progress is not None:
                progress(done, seconds)
            if abandoned() and done < seconds:
                break
        self.autopilot.end_interval()
        result = cm.StepResult(
            time=self.sim.time,
            stepped=done,
            arrived=arrived,
            departed=departed,
            vehicles_running=self.sim.departed - self.sim.arrived,
            new_events=events,
            done=self.sim.done,
        )
        if self.sim.done:
            self.close()
        return result

    def _drive_free_junctions(self) -> None:
        for jid, decision in self.autopilot.drive(self.sim):
            label = phase_label(decision.phase)
            self.log.record(
                LogEntry(self.sim.time, jid, "autopilot", label, "applied", decision.rationale)
            )

    def get_metrics(self) -> cm.MetricsReport:
        final = self.final is not None
        metrics = self.final if final else self.sim.live_metrics()
        return cm.MetricsReport(time=self.sim.time, final=final, **metrics.as_dict())
