"""The one owner of SUMO in a process: libsumo, or sumo-gui over TraCI (``gui=True``).

A façade over parts with one job each: the SUMO process (``sumo_process``), the sensors
(``sensors``), the emergency vehicles' record and positions (``emergency_record``,
``emergency_positions``), the standstill record (``standstills``) and the runtimes of the
scenario's event kinds (``event_kinds``).

libsumo is a process-global singleton and not thread-safe: every call into it goes
through ``SUMO_LOCK`` and only one ``Simulation`` may be open at a time. Signal states
are written only by the interlocks held here. TraCI has the same API as libsumo, so a
sumo-gui run goes through the same code, interlocks and tools, only slower per call.

SUMO's results can depend on where its objects land in memory (the order of pointers in
its internal-junction code); a later simulation of a process repeats a fresh process's only
on a thread of its own (``simulation_thread``).
"""

from __future__ import annotations

import threading
import xml.etree.ElementTree as ET
from collections.abc import Callable, Iterable
from dataclasses import replace
from pathlib import Path

from .demand import INCIDENT_TYPE
from .emergency_positions import EmergencyPosition, EmergencyWatch
from .emergency_record import EmergencyRecord
from .emergency_tracking import EmergencyTracker
from .errors import SimulationError, SumoStartError
from .event_kinds import EventRuntime, RunContext
from .events import EventSchedule
from .interlock import RequestResult, SignalInterlock, Stage
from .lane_lights import LaneLights
from .metrics import Metrics, average, compute_metrics, read_tripinfo
from .network_model import Movement, NetworkModel
from .observation import JunctionObservation
from .run_spec import RunSpec
from .sensors import Sensors, write_detectors
from .standstills import StandstillRecord
from .step_report import StepReport
from .sumo_process import start_sumo, sumo_api, sumo_options

__all__ = [
    "SUMO_LOCK",
    "EmergencyPosition",
    "SumoStartError",
    "Simulation",
    "SimulationError",
    "StepReport",
]

SUMO_LOCK = threading.RLock()
_open: list[Simulation] = []


def interlocks(network: NetworkModel, config: RunSpec) -> dict[str, SignalInterlock]:
    """The safety interlock of every light: the only writer of its signal states."""
    return {
        jid: SignalInterlock(
            [p.state for p in j.phases],
            config.interlock,
            conflicts=None if network.conflicts is None else network.conflicts[jid],
        )
        for jid, j in network.junctions.items()
    }


class Simulation:
    """One SUMO run with its interlocks, detectors and event schedule."""

    def __init__(
        self,
        network: NetworkModel,
        schedule: EventSchedule,
        config: RunSpec,
        route_files: Iterable[Path],
        out_dir: Path,
        additional_files: Iterable[Path] = (),
        begin: float = 0.0,
        gui: bool = False,
    ):
        self.network = network
        self.gui = gui
        # the SUMO API (callers that read SUMO directly use this handle)
        self.sumo = sumo_api(gui)
        self.schedule = schedule
        self.config = config
        self.out_dir = Path(out_dir)
        self.begin = begin
        self.route_files = [Path(p) for p in route_files]
        self.additional_files = [Path(p) for p in additional_files]
        self.tripinfo = self.out_dir / "tripinfo.xml"
        # False: SUMO runs every light's own program from the file, untouched by the
        # interlocks (``static_program.FileProgram``); set before the start
        self.signals_driven = True
        self.interlocks = interlocks(network, config)
        self.time = 0.0  # seconds since begin
        self.arrived = 0
        self.departed = 0
        self.sensors = Sensors(network, schedule, config.detector_length)
        self.detection = self.sensors.layout
        self.zone_lanes = self.sensors.zone_lanes
        # the emergency vehicles' ways through the lights of their routes
        self.emergency_route = EmergencyTracker(network, self.sumo, config.detector_length)
        self.emergency = EmergencyRecord(
            (t.id for t in schedule.emergency_vehicles), self.sumo, begin, self.emergency_route
        )
        self.emergency_active = self.emergency.active
        self._watch = EmergencyWatch(
            network, self.sensors, self.emergency, self.zone_lanes, config.detector_length
        )
        self.standstills = StandstillRecord(
            LaneLights.of(network, self.zone_lanes), self.emergency.ids
        )
        context = RunContext(self.sumo, begin, self.emergency, frozenset(self.emergency.ids))
        runtimes = (kind.runtime(events, context) for kind, events in schedule.kinds())
        self._runtimes: list[EventRuntime] = [r for r in runtimes if r is not None]
        self._started = False
        self._closed = False
        # called after every simulated second, inside the lock (e.g. an independent safety check)
        self.on_second: list[Callable[[Simulation], None]] = []

    # lifecycle -----------------------------------------------------------------
    def start(self) -> None:
        with SUMO_LOCK:
            if _open:
                raise SimulationError("a simulation is already running in this process")
            self.out_dir.mkdir(parents=True, exist_ok=True)
            detectors = self.out_dir / "detectors.add.xml"
            write_detectors(self.network, self.detection, detectors)
            additional = [*self.additional_files, detectors]
            options = sumo_options(
                self.config,
                self.network.path,
                self.route_files,
                additional,
                self.begin,
                self.out_dir,
            )
            start_sumo(options, self.gui, self.out_dir)
            _open.append(self)
            self._started = True
            for part in (self.sensors, self._watch, self.standstills):
                part.sumo = self.sumo
            for jid, il in self.interlocks.items() if self.signals_driven else ():
                self.sumo.trafficlight.setRedYellowGreenState(jid, il.state)
            self.sensors.start(self.sumo)

    def stop(self) -> None:
        """Stop SUMO, which writes its outputs, without computing metrics (after a failure);
        the simulation is closed even if stopping fails."""
        with SUMO_LOCK:
            if not self._started or self._closed:
                return
            try:
                self.standstills.scan()
                self.sumo.close()
            except SimulationError:
                pass  # only sumo-gui's calls raise it: a window already gone has nothing to stop
            finally:
                self._closed = True
                _open.remove(self)

    def close(self) -> Metrics:
        self.stop()
        with SUMO_LOCK:
            try:
                trips = read_tripinfo(self.tripinfo)
            except (OSError, ET.ParseError):
                raise SimulationError(
                    f"SUMO stopped before finishing {self.tripinfo}: the run has no final metrics"
                ) from None
            metrics = compute_metrics(trips, self.emergency.ids)
            return replace(metrics, **self.standstills.fields(metrics.awt * metrics.vehicles))

    def __enter__(self) -> Simulation:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()  # after a failure: stop SUMO, compute nothing

    @property
    def done(self) -> bool:
        return self.time >= self.config.horizon

    # stepping ------------------------------------------------------------------
    def step(self, seconds: int = 1) -> StepReport:
        """Advance ``seconds`` simulated seconds (1 s steps), never past the horizon."""
        report = StepReport(self.time)
        with SUMO_LOCK:
            self._require_running()
            for _ in range(int(seconds)):
                if self.done:
                    break
                self._one_second(report)
            report.time = self.time
        return report

    def _one_second(self, report: StepReport) -> None:
        for runtime in self._runtimes:
            runtime.due(self.time, report)
        for jid, il in self.interlocks.items() if self.signals_driven else ():
            new_state = il.advance(self.time)
            if new_state is not None:
                self.sumo.trafficlight.setRedYellowGreenState(jid, new_state)
        self.sumo.simulationStep()
        self.time += 1.0
        arrived = self.sumo.simulation.getArrivedNumber()
        departed = self.sumo.simulation.getDepartedIDList()  # read once for every runtime
        self.arrived += arrived
        self.departed += len(departed)
        report.arrived += arrived
        report.departed += len(departed)
        for runtime in self._runtimes:
            runtime.after_step(self.time, departed)
        self.sensors.tick(self.time)
        self.standstills.tick(self.time)
        for hook in self.on_second:
            hook(self)
        # events due at the new time start or end now (the next second's call finds
        # nothing left to do): what a step reports matches what the situation shows
        for runtime in self._runtimes:
            runtime.due(self.time, report)

    def _require_running(self) -> None:
        if not self._started or self._closed:
            raise SimulationError("the simulation is not running")

    def live_metrics(self) -> Metrics:
        """Metrics so far: finished trips plus running ones with the time spent until now.

        Vehicles still waiting for insertion are not included until they enter; ``delay``
        (RESCO's) counts the finished trips only until the horizon.
        """
        with SUMO_LOCK:
            self._require_running()
            param = self.sumo.simulation.getParameter
            count = int(float(param("", "device.tripinfo.count")))
            delay = count * float(param("", "device.tripinfo.departDelay"))
            travel = count * float(param("", "device.tripinfo.duration")) + delay
            waiting = count * float(param("", "device.tripinfo.waitingTime")) + delay
            lost = count * float(param("", "device.tripinfo.timeLoss")) + delay
            now = self.begin + self.time
            vehicle = self.sumo.vehicle
            running = [v for v in vehicle.getIDList() if vehicle.getTypeID(v) != INCIDENT_TYPE]
            for v in running:
                v_delay = vehicle.getDepartDelay(v)
                travel += now - vehicle.getDeparture(v) + v_delay
                waiting += vehicle.getAccumulatedWaitingTime(v) + v_delay
            emv = self.emergency.so_far(now)
            total = count + len(running)
            stops, places = self.standstills.with_running(running)
            return Metrics(
                att=average(travel, total),
                awt=average(waiting, total),
                aett=average(sum(t for t, _ in emv), len(emv)),
                aewt=average(sum(w for _, w in emv), len(emv)),
                vehicles=total,
                emergency_vehicles=len(emv),
                finished=count,
                unfinished=len(running),
                **self.standstills.fields(waiting, stops, places),
                delay=average(lost, count),
            )

    # sensing -------------------------------------------------------------------
    def sensor_failed(self, edge: str) -> bool:
        return self.schedule.sensor_failed(edge, self.time)

    def lane_readings(self, junction_id: str) -> dict[str, tuple[float, float, float]]:
        """Readings of a junction's incoming lanes; failed lanes read -1."""
        readings = self.lane_readings_all()
        return {lane: readings[lane] for lane in self.network.junctions[junction_id].incoming_lanes}

    def lane_readings_all(self) -> dict[str, tuple[float, float, float]]:
        """Readings of every detected lane, failed ones as -1 (the sensors' view)."""
        with SUMO_LOCK:
            self._require_running()
            return self.sensors.masked_zone_readings()

    def backing_up(self, movement: Movement) -> bool:
        """Whether one of the lanes ``movement`` feeds is backing up (spillback)."""
        with SUMO_LOCK:
            self._require_running()
            return self.sensors.backing_up(movement)

    def observe(self, junction_id: str, emergencies: bool = False) -> JunctionObservation:
        """The junction now; ``emergencies``: with the emergency vehicles on its approaches
        (read from SUMO only for the advisors that use them)."""
        with SUMO_LOCK:
            self._require_running()
            junction = self.network.junctions[junction_id]
            movements = tuple(self.sensors.movement(m) for m in junction.movements)
            il = self.interlocks[junction_id]
            cfg = self.config.interlock
            return JunctionObservation(
                junction_id=junction_id,
                time=self.time,
                movements=movements,
                phases=tuple(p.movements for p in junction.phases),
                yielding=tuple(p.yielding for p in junction.phases),
                current_phase=il.phase,
                phase_age=il.phase_age(self.time),
                in_transition=il.stage is not Stage.GREEN,
                min_green=cfg.min_green,
                yellow=cfg.yellow,
                all_red=cfg.all_red,
                interval=self.config.interval,
                emergencies=self._watch.calls(junction)
                if emergencies and self.emergency_active
                else (),
            )

    # emergency vehicles and standstills -------------------------------------------
    def emergency_approaching(self, junction_id: str) -> list[EmergencyPosition]:
        """``EmergencyWatch.approaching``."""
        with SUMO_LOCK:
            self._require_running()
            return self._watch.approaching(junction_id)

    def emergency_positions(self) -> list[tuple[str, float, float]]:
        """Every emergency vehicle on the road: (id, x, y) in network coordinates."""
        with SUMO_LOCK:
            self._require_running()
            return self._watch.positions()

    def movement_of(self, junction_id: str, p: EmergencyPosition) -> Movement | None:
        return self._watch.movement_of(junction_id, p)

    def standing_on(self, lanes: Iterable[str]) -> list[tuple[str, str, float]]:
        """``StandstillRecord.standing_on``."""
        with SUMO_LOCK:
            self._require_running()
            return self.standstills.standing_on(lanes)

    # control -------------------------------------------------------------------
    def request_phase(self, junction_id: str, phase: int) -> RequestResult:
        with SUMO_LOCK:
            self._require_running()
            il = self.interlocks[junction_id]
            result = il.request(phase, self.time)
            # an applied request changes the display now, before the next step
            self.sumo.trafficlight.setRedYellowGreenState(junction_id, il.state)
            return result
