"""A loaded scenario as the MCP tools see it: one method per tool, named as the tool.

Nothing here knows about MCP; methods gather what the simulation shows, leave the reasoning
to ``server.decision_checks``, return the pydantic models of the ``*_models`` modules and raise
``UserError`` for caller mistakes (the MCP layer turns those into tool errors).
All methods are synchronous and must be called from one thread at a time.
"""

from __future__ import annotations

import itertools
import json
from collections import deque
from collections.abc import Callable
from dataclasses import asdict

from advisors import check_name, describe
from advisors.base import phase_label
from sumo_runtime.metrics import Metrics
from sumo_runtime.network_model import Junction
from sumo_runtime.run_setup import PreparedRun
from sumo_runtime.simulation import Simulation
from sumo_runtime.situation import SituationFacts, junction_situation

from . import control_models as cm
from . import decision_models as dm
from . import perception_models as pm
from . import situation_models as sm
from .autopilot import VEHICLE_HOLD_S, Autopilot, Hold
from .consulted_advisors import ConsultedAdvisors
from .decision_checks import (
    DecisionContext,
    PhaseOption,
    feasibility,
    freeing_phases,
    justification,
    phase_index,
    phase_options,
)
from .decision_log import DecisionLog, LogEntry
from .errors import UserError
from .junction_names import JunctionNames
from .junction_picture import PictureParts, junction_drawing
from .settings import ServerSettings
from .stepping import Stepper

QUEUES_SHOWN = 3  # longest queues in get_network_situation
FED_WITHIN = 500.0  # m through unsignalised junctions within which a light feeds the next
BACK_SLACK_M = 10.0  # m short of a link's detected length a queue still counts as filling it
OVERRIDES_KEPT = 20  # notices kept for a client that does not step
VIEW_HISTORY = 300  # samples of the running metrics kept for the live view's charts


class LiveRun:
    _loaded = itertools.count(1)  # runs loaded in this process, for the view to tell apart

    def __init__(self, prepared: PreparedRun, settings: ServerSettings):
        self.serial = next(LiveRun._loaded)
        # per client: its requests another client replaced, told at its next step
        self.overridden: dict[str, deque[str]] = {}
        # the running metrics each time the live view read them (time, metrics): a page
        # opened later, or reloaded, charts them from there (nothing is read for it otherwise)
        self.view_history: deque[tuple[float, dict]] = deque(maxlen=VIEW_HISTORY)
        self.spec = prepared.spec
        self.settings = settings
        self.prepared = prepared
        self.network = prepared.network
        self.autopilot = Autopilot(settings.autopilot, self.network)  # before SUMO starts
        self.sim: Simulation = prepared.simulation(gui=settings.gui)
        self.sim.start()  # SimulationError when SUMO cannot load it
        self.log = DecisionLog()
        self.names = JunctionNames(list(self.network.junctions))
        self.autopilot_name = describe(settings.autopilot, self.network)
        self.consulted = ConsultedAdvisors(self.sim, self.network)
        self.stepper = Stepper(
            self.sim, self.autopilot, self.names, self.log, self.autopilot_name, self.consulted
        )
        # per light and movement, the lights its vehicles reach next
        self.fed = self.network.lights_fed(FED_WITHIN)
        # per light, its incoming edges that leave another light directly: edge -> that light
        self.links = self.network.links_from_lights(float("inf"))
        self.final: Metrics | None = None

    # helpers --------------------------------------------------------------------
    def close(self) -> Metrics:
        if self.final is None:
            self.final = self.sim.close()
        return self.final

    def junction(self, junction_id: str) -> Junction:
        sumo_id = self.names.resolve(junction_id)
        if sumo_id is None:
            valid = ", ".join(self.names.sumo_id)
            shown = junction_id if len(junction_id) <= 60 else junction_id[:60] + "..."
            raise UserError(f"unknown junction {shown!r}; valid junction ids: {valid}")
        return self.network.junctions[sumo_id]

    def name(self, j: Junction) -> str:
        return self.names.name[j.id]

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
        return phase_index(phase_id, [p.label for p in j.phases], self.name(j))

    def _options(self, j: Junction, facts: SituationFacts) -> list[PhaseOption]:
        il = self.sim.interlocks[j.id]
        greens = [il.earliest_green(p.index, self.sim.time) for p in j.phases]
        return phase_options(j.phases, facts, greens, il.phase)

    def _situation(self, j: Junction, facts: SituationFacts) -> sm.JunctionSituation:
        return sm.JunctionSituation.of(j, facts, self.names.name)

    def _actions(self, j: Junction, facts: SituationFacts) -> list[dm.ActionOption]:
        return [dm.ActionOption(**asdict(o)) for o in self._options(j, facts)]

    # session -------------------------------------------------------------------------
    def describe(self) -> cm.ScenarioLoaded:
        return cm.ScenarioLoaded.of(self.prepared, self.names, self.autopilot_name)

    def list_junctions(self) -> cm.JunctionList:
        holds = self.autopilot.live_holds(self.sim)
        return cm.JunctionList.of(
            self.prepared, self.sim.time, self.names, self.autopilot_name, holds, self.fed
        )

    # perception ----------------------------------------------------------------------
    def get_intersection_layout(self, junction_id: str) -> pm.IntersectionLayout:
        j = self.junction(junction_id)
        return pm.IntersectionLayout.of(j, self.name(j))

    def get_signal_phase_structure(self, junction_id: str) -> pm.PhaseStructure:
        j = self.junction(junction_id)
        return pm.PhaseStructure.of(j, self.spec.interlock, self.name(j))

    def get_occupancy(self, junction_id: str) -> pm.Occupancy:
        j = self._live(junction_id)
        obs = self.sim.observe(j.id)
        return pm.Occupancy(
            junction_id=self.name(j),
            time=obs.time,
            occupancy={mv.movement_id: mv.occupancy for mv in obs.movements},
        )

    def get_queue_length(self, junction_id: str) -> pm.QueueLength:
        j = self._live(junction_id)
        readings = self.sim.lane_readings(j.id)
        return pm.QueueLength.of(
            j, readings, self.sim.time, self.sim.config.detector_length, self.name(j)
        )

    def get_phase_id(self, junction_id: str) -> pm.PhaseState:
        j = self._live(junction_id)
        return pm.PhaseState.of(self.name(j), self.sim.interlocks[j.id], self.sim.time)

    def get_junction_situation(self, junction_id: str) -> sm.JunctionSituation:
        j = self._live(junction_id)
        return self._situation(j, junction_situation(self.sim, j.id))

    def get_network_situation(self) -> cm.NetworkSituation:
        self._running()
        unusual = {}
        for jid, j in self.network.junctions.items():
            line = self._situation(j, junction_situation(self.sim, jid)).summary()
            if line:
                unusual[self.name(j)] = line
        readings = self.sim.lane_readings_all()
        queues, back = [], []
        for j in self.network.junctions.values():
            for m in j.movements:
                halting = [readings[lane][1] for lane in m.lanes]
                if min(halting) >= 0 and sum(halting) >= 1:  # a failed sensor reads -1
                    queues.append((sum(halting), self.name(j), m.id))
            for edge, upstream in self.links[j.id].items():
                lanes = [x for x in j.incoming_lanes if self.network.lanes[x].edge == edge]
                jam = max(readings[lane][2] for lane in lanes)
                length = self.network.edge_length(edge)
                seen = min(length, self.spec.detector_length)  # its detectors end there
                if jam > 0 and jam >= seen - BACK_SLACK_M:
                    names = (self.name(j), self.names.name[upstream])
                    back.append(f"{names[0]} {edge}: {jam:.0f} of {length:.0f} m to {names[1]}")
        queues.sort(key=lambda q: (-q[0], q[1], q[2]))
        return cm.NetworkSituation(
            time=self.sim.time,
            autopilot=self.autopilot_name,
            junctions=len(self.network.junctions),
            unusual=unusual,
            longest_queues=[f"{name} {mid} {n:.0f} veh" for n, name, mid in queues[:QUEUES_SHOWN]],
            reaching_back=back,
        )

    def get_junction_snapshot(self, junction_id: str) -> pm.JunctionSnapshot:
        j = self._live(junction_id)
        facts = junction_situation(self.sim, j.id)
        return pm.JunctionSnapshot(
            junction_id=self.name(j),
            time=self.sim.time,
            phase=self.get_phase_id(j.id),
            occupancy=self.get_occupancy(j.id).occupancy,
            queues=self.get_queue_length(j.id).queues,
            situation=self._situation(j, facts),
            actions=self._actions(j, facts),
        )

    def picture_parts(self, junction_id: str) -> PictureParts:
        """What ``render_junction`` draws, read from the run; the drawing needs no SUMO."""
        j = self._live(junction_id)
        il = self.sim.interlocks[j.id]
        facts = junction_situation(self.sim, j.id)
        closed = self.sim.schedule.closed_lanes(self.sim.time)
        lanes, marks = junction_drawing(
            j, self.network.lanes, il.state, self.sim.lane_readings(j.id), closed, facts.emergency
        )
        situation = self._situation(j, facts).summary() or "normal"
        state = pm.PhaseState.of(self.name(j), il, self.sim.time).to_text().split(";")[0]
        caption = f"{self.name(j)} t={self.sim.time:g}: {state}; {situation}"
        return PictureParts(self.name(j), self.sim.time, lanes, marks, caption)

    def render_junction(self, junction_id: str) -> pm.JunctionPicture:
        return pm.JunctionPicture.of(self.picture_parts(junction_id))

    # decision support and evaluation ------------------------------------------------
    def get_auxiliary_decision(self, junction_id: str, advisor: str | None) -> dm.AuxiliaryDecision:
        j = self._live(junction_id)
        name = advisor or self.settings.default_advisor
        try:
            check_name(name, "advisor", emergency=False)
        except ValueError as exc:
            raise UserError(str(exc)) from None
        shown = describe(name, self.network)
        try:
            decision = self.consulted.decide(j.id, name)
        except ValueError as exc:  # no weights for this network
            raise UserError(str(exc)) from None
        return dm.AuxiliaryDecision(
            junction_id=self.name(j),
            time=self.sim.time,
            advisor=shown,
            phase_id=phase_label(decision.phase),
            rationale=decision.rationale,
        )

    def get_available_actions(self, junction_id: str) -> dm.AvailableActions:
        j = self._live(junction_id)
        actions = self._actions(j, junction_situation(self.sim, j.id))
        return dm.AvailableActions(junction_id=self.name(j), time=self.sim.time, actions=actions)

    def evaluate_action_feasibility(
        self, junction_id: str, decision: str | int | dict | list
    ) -> dm.Feasibility:
        j = self._live(junction_id)
        facts = junction_situation(self.sim, j.id)
        # a bare number is a phase number, as set_phase takes it
        text = str(decision) if isinstance(decision, str | int) else json.dumps(decision)
        context = DecisionContext(
            name=self.name(j),
            now=self.sim.time,
            clearance=self.sim.interlocks[j.id].clearance,
            queues={mv.movement_id: mv.queue for mv in self.sim.observe(j.id).movements},
            emergency=[(e.vehicle, freeing_phases(e, j)[0]) for e in facts.emergency],
        )
        v = feasibility(text, j, self._options(j, facts), context)
        return dm.Feasibility(junction_id=self.name(j), feasible=v.feasible, **asdict(v))

    def justify_decision_logic(
        self, junction_id: str, phase_id: str, explanation: str, client: str = ""
    ) -> dm.Justification:
        j = self._live(junction_id)
        phase = j.phases[self._phase(j, phase_id)]
        situation = junction_situation(self.sim, j.id)
        queues = {mv.movement_id: mv.queue for mv in self.sim.observe(j.id).movements}
        reasons = justification(phase, j.phases, situation, queues)
        self.log.record(
            LogEntry(
                self.sim.time, self.name(j), "justify", phase.label, "recorded", explanation, client
            )
        )
        return dm.Justification(
            junction_id=self.name(j),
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
        self,
        junction_id: str,
        phase_id: str,
        explanation: str = "",
        client: str = "",
        hold_s: int | None = None,
        until_left: str | None = None,
    ) -> cm.SetPhaseResult:
        j = self._live(junction_id)
        index = self._phase(j, phase_id)
        label = phase_label(index)
        name = self.name(j)
        hold = self._hold(j, index, hold_s, until_left, client)
        before = self.autopilot.owner(self.sim, j.id)
        result = self.sim.request_phase(j.id, index)
        self.autopilot.client_set(j.id, result.status, hold, (client, label))
        self.log.record(
            LogEntry(self.sim.time, name, "set_phase", label, result.status, explanation, client)
        )
        replaced = None
        if before is not None and before[0] != client:  # another client's request is undone
            replaced = f"{before[0]}'s {before[1]}"
            self.overridden.setdefault(before[0], deque(maxlen=OVERRIDES_KEPT)).append(
                f"{client} replaced your {before[1]} on {name} with {label} t={self.sim.time:g}"
            )
        yours = hold.ends() if hold else "until the next step ends"
        below = len(self.autopilot.holds.get(j.id, [])) - 1
        then = (
            f"then its {below} earlier hold(s)"
            if below > 0
            else f"then autopilot {self.autopilot_name} drives it unless you set it again"
        )
        return cm.SetPhaseResult(
            junction_id=name,
            time=self.sim.time,
            phase_id=label,
            status=result.status,
            green_at=result.green_at,
            reason=result.reason,
            holds=f"{name} is yours {yours}, {then}",
            replaced=replaced,
        )

    def _hold(
        self, j: Junction, phase: int, hold_s: int | None, vehicle: str | None, client: str
    ) -> Hold | None:
        if hold_s is None and vehicle is None:
            return None
        if vehicle is not None:
            tracker = self.sim.emergency_route
            if not tracker.on_road(vehicle) or tracker.has_left(vehicle, j.id):
                coming = [v for v in sorted(tracker.followed) if not tracker.has_left(v, j.id)]
                shown = vehicle if len(vehicle) <= 60 else vehicle[:60] + "..."
                raise UserError(
                    f"until_left: {shown!r} is no emergency vehicle with {self.name(j)} ahead "
                    f"on its route; those that have: {', '.join(coming) or 'none'}"
                )
        seconds = hold_s if hold_s is not None else VEHICLE_HOLD_S
        return Hold(phase, self.sim.time + seconds, vehicle, client)

    def step(
        self,
        seconds: int | None,
        progress: Callable[[float, float], None] | None = None,
        abandoned: Callable[[], bool] = lambda: False,
        client: str = "",
    ) -> cm.StepResult:
        """``client``'s step: its reply's events also say which of its requests another
        client has replaced since its last step."""
        self._running()
        result = self.stepper.step(seconds, progress, abandoned)
        result.new_events[:0] = self.overridden.pop(client, ())
        if self.sim.done:
            self.close()
        return result

    def get_metrics(self) -> cm.MetricsReport:
        final = self.final is not None
        metrics = self.final if final else self.sim.live_metrics()
        return cm.MetricsReport(time=self.sim.time, final=final, **metrics.as_dict())
