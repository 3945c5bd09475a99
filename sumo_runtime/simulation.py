"""The one owner of SUMO in a process: libsumo, or sumo-gui over TraCI (``gui=True``).

libsumo is a process-global singleton and not thread-safe: every call into it goes
through ``SUMO_LOCK`` and only one ``Simulation`` may be open at a time. Signal states
are written only by the interlocks held here. TraCI has the same API as libsumo, so a
sumo-gui run goes through the same code, interlocks and tools, only slower per call.

SUMO's results can depend on where its objects land in memory (the order of pointers in
its internal-junction code); a later simulation of a process repeats a fresh process's only
on a thread of its own (``simulation_thread``).
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import threading
import xml.etree.ElementTree as ET
from collections import Counter
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass, replace
from pathlib import Path

import libsumo
import sumo
import traci
from sumolib.miscutils import getFreeSocketPort

from .demand import EMERGENCY_TYPE, INCIDENT_TYPE
from .detection import DetectionLayout, Reading, detection_layout
from .emergency_tracking import EmergencyTracker
from .events import EventSchedule, Incident
from .interlock import RequestResult, SignalInterlock, Stage
from .lane_lights import LaneLights
from .metrics import STUCK_AFTER, Metrics, average, compute_metrics, read_tripinfo
from .network_model import Junction, Movement, NetworkModel
from .observation import FAILED, EmergencyCall, JunctionObservation, MovementObservation
from .run_spec import RunSpec

SUMO_LOCK = threading.RLock()
SPILLBACK_OCCUPANCY = 70.0  # % on a downstream detector: the exit is backing up
_open: list[Simulation] = []
FLOW_SAMPLE = 60.0  # s between snapshots of the cumulative arrival counters
STUCK_CHECK = 10.0  # s between scans for vehicles standing still
FLOW_WINDOW = 300.0  # s of arrivals behind a measured flow
TELEPORT_AFTER = -1.0  # teleporting disabled: a gridlock must stay visible in the metrics


class SimulationError(RuntimeError):
    """SUMO refused to start or failed while running."""


@contextlib.contextmanager
def _stderr_into(path: Path) -> Iterator[None]:
    """SUMO's C++ code writes its load errors to file descriptor 2, not to its log: catch
    them in ``path`` while it loads."""
    sys.stderr.flush()
    saved = os.dup(2)
    with path.open("wb") as f:
        os.dup2(f.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def _sumo_errors(path: Path) -> str:
    """SUMO's ``Error:`` lines from ``path``, joined into one."""
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError:
        return ""
    errors = [
        x.removeprefix("Error:").strip()
        for x in lines
        if x.startswith("Error:") or "unable to open display" in x  # sumo-gui without X
    ]
    return "; ".join(dict.fromkeys(errors))[:1000]


def _gui_command() -> list[str]:
    """sumo-gui from the installed SUMO, started running and closed at the end; a clear
    error where there is no display for it."""
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise SimulationError(
            "--gui needs a display and none is set (DISPLAY is empty): run on a desktop, "
            "under a virtual one (xvfb-run -a lalight ...), or without --gui"
        )
    binary = Path(sumo.SUMO_HOME) / "bin" / "sumo-gui"
    if not binary.is_file():
        raise SimulationError(f"--gui needs sumo-gui, which is not in {binary.parent}")
    return [str(binary), "--start", "--quit-on-end"]


class _GuiCalls:
    """TraCI for sumo-gui, with a connection that sumo-gui closed (its window was closed, or
    it crashed) raised as SimulationError, like any other failure of the run."""

    def __init__(self, target: object):
        self._target = target

    def __getattr__(self, name: str) -> object:
        value = getattr(self._target, name)
        if isinstance(value, type):  # exception classes, for callers' except clauses
            return value
        if callable(value):

            def call(*args: object, **kwargs: object) -> object:
                try:
                    return value(*args, **kwargs)
                except traci.FatalTraCIError:
                    raise SimulationError(
                        "sumo-gui closed its connection (was its window closed?); "
                        "the run cannot go on"
                    ) from None

            return call
        return _GuiCalls(value)  # a TraCI domain: vehicle, lane, ...


def _det_id(kind: str, lane: str) -> str:
    return f"{kind}_{lane}"


def _detector(root: ET.Element, kind: str, lane: str, **attrs: str) -> None:
    tag = "laneAreaDetector" if kind == "e2" else "inductionLoop"
    ET.SubElement(root, tag, id=_det_id(kind, lane), lane=lane, file="NUL", **attrs)


def write_detectors(network: NetworkModel, layout: DetectionLayout, path: Path) -> None:
    """Lane-area detectors over every lane of the detection zones (see ``detection``), plus
    a loop at the upstream end of each signalised lane's own detector to count arrivals."""
    root = ET.Element("additional")
    for lane, (start, end) in sorted(layout.detectors.items()):
        _detector(root, "e2", lane, pos=f"{start:.2f}", endPos=f"{end:.2f}", period="86400")
    for lane in layout.zones:
        start = min(layout.detectors[lane][0] + 0.5, network.lanes[lane].length - 0.1)
        _detector(root, "e1", lane, pos=f"{start:.2f}", period="1000000")
    ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)


@dataclass(frozen=True)
class EmergencyPosition:
    """An emergency vehicle on a junction's approach (``Simulation.emergency_approaching``)."""

    vehicle: str
    edge: str  # the junction's incoming edge it will arrive on
    next_edge: str | None  # the edge after it: which movement it takes
    lane: str  # the lane it is on now
    distance: float  # metres to the stop line
    speed: float
    speed_limit: float  # of the lane it is on
    ahead_on_lane: int  # vehicles ahead of it on its lane
    via: str | None  # the light it passes first, over a short link to this one


@dataclass
class StepReport:
    time: float
    arrived: int
    departed: int
    started_incidents: list[str]
    ended_incidents: list[str]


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
        self.sumo = _GuiCalls(traci) if gui else libsumo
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
        self.interlocks = {
            jid: SignalInterlock(
                [p.state for p in j.phases],
                config.interlock,
                conflicts=None if network.conflicts is None else network.conflicts[jid],
            )
            for jid, j in network.junctions.items()
        }
        self.time = 0.0  # seconds since begin
        self.arrived = 0
        self.departed = 0
        self.emergency_active: set[str] = set()
        self._emv_ids = {t.id for t in schedule.emergency_vehicles}
        self._emergency_types: set[str] = set()
        self._emv_start: dict[str, float] = {}
        self._emv_delay: dict[str, float] = {}
        self._emv_wait: dict[str, float] = {}
        self._emv_done: list[tuple[float, float]] = []
        # the emergency vehicles' ways through the lights of their routes
        self.emergency_route = EmergencyTracker(network, self.sumo, config.detector_length)
        self._incidents = sorted(schedule.incidents, key=lambda i: i.start)
        self._next_incident = 0
        self._running_incidents: list[Incident] = []
        self._lane_cache_time = -1.0
        self._lane_cache: dict[str, tuple[float, float, float]] = {}
        self._flow_cache_time = -1.0
        self._flow_cache: dict[str, float] = {}
        self.detection = detection_layout(network, config.detector_length)
        self._detected = set(self.detection.zones)  # signalised lanes
        self._lane_edge = {lane: network.lanes[lane].edge for lane in self.detection.detectors}
        # per junction, every lane its detection zones cover: stop-line lanes and upstream ones
        self.zone_lanes = {
            jid: tuple(
                dict.fromkeys(
                    part for lane in j.incoming_lanes for part in self.detection.zones[lane]
                )
            )
            for jid, j in network.junctions.items()
        }
        self._lane_lights = LaneLights.of(network, self.zone_lanes)
        self._zone_edges = {
            jid: {self._lane_edge[lane] for lane in lanes} for jid, lanes in self.zone_lanes.items()
        }
        self._short_links = network.links_from_lights(config.detector_length)
        self._by_exit = {  # (incoming edge, edge after it) -> the movement that takes it
            jid: {(m.edge, out): m for m in j.movements for out in m.out_edges}
            for jid, j in network.junctions.items()
        }
        self._raw_cache_time = -1.0
        self._exit_cache_time = -1.0
        self._exit_cache: dict[str, Reading] = {}
        self._raw_cache: dict[str, Reading] = {}
        self._flow_snapshots: list[tuple[float, dict[str, int]]] = []
        self._started = False
        self._closed = False
        self._longest_stop: dict[str, float] = {}  # vehicle -> longest standstill seen
        self._stop_lane: dict[str, str] = {}  # vehicle -> the lane of that standstill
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
            cmd = [
                *(_gui_command() if self.gui else ["sumo"]),
                "-n",
                str(self.network.path),
                "-r",
                ",".join(str(p) for p in self.route_files),
                "-a",
                ",".join(str(p) for p in additional),
                "--begin",
                f"{self.begin:g}",
                "--seed",
                str(self.config.seed),
                "--tripinfo-output",
                str(self.tripinfo),
                "--tripinfo-output.write-unfinished",
                "true",
                "--tripinfo-output.write-undeparted",
                "true",
                "--time-to-teleport",
                f"{TELEPORT_AFTER:g}",
                # remember all waiting so live metrics can read each vehicle's total
                "--waiting-time-memory",
                f"{self.config.horizon + 1:g}",
                "--ignore-route-errors",
                "true",
                "--no-step-log",
                "true",
                "--no-warnings",
                "true",
                "--duration-log.disable",
                "true",
                "--log",
                str(self.out_dir / "sumo.log"),
            ]
            if self.config.ignore_junction_blocker is not None:
                cmd += ["--ignore-junction-blocker", f"{self.config.ignore_junction_blocker:g}"]
            errors = self.out_dir / "sumo.err"
            try:
                with _stderr_into(errors):
                    if self.gui:  # TraCI prints its connection retries: keep stdout clean
                        with contextlib.redirect_stdout(sys.stderr):
                            # a port of its own: a sumo-gui that exits is reported at once
                            port = getFreeSocketPort()
                            # a label of its own: the connection of a sumo-gui that died
                            # stays registered under its old label, and must not block this one
                            label = f"lalight-{port}"
                            traci.start(cmd, port=port, label=label, stdout=subprocess.DEVNULL)
                    else:
                        libsumo.start(cmd)
            except Exception as exc:  # libsumo and TraCI raise their own exception types
                # sumo-gui writes its load errors to its log, libsumo to file descriptor 2
                log = self.out_dir / "sumo.log"
                why = _sumo_errors(errors) or _sumo_errors(log) or f"{exc}; see {log}"
                raise SimulationError(f"SUMO could not load the scenario: {why}") from None
            _open.append(self)
            self._started = True
            for jid, il in self.interlocks.items() if self.signals_driven else ():
                self.sumo.trafficlight.setRedYellowGreenState(jid, il.state)
            self._snapshot_flows()

    def stop(self) -> None:
        """Stop SUMO, which writes its outputs, without computing metrics (after a failure);
        the simulation is closed even if stopping fails."""
        with SUMO_LOCK:
            if not self._started or self._closed:
                return
            try:
                self._scan_standstills()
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
            metrics = compute_metrics(trips, self._emv_ids)
            return replace(metrics, **self._stuck_fields(metrics.awt * metrics.vehicles))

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
        report = StepReport(self.time, 0, 0, [], [])
        with SUMO_LOCK:
            self._require_running()
            for _ in range(int(seconds)):
                if self.done:
                    break
                self._one_second(report)
            report.time = self.time
        return report

    def _one_second(self, report: StepReport) -> None:
        self._apply_incidents(report)
        for jid, il in self.interlocks.items() if self.signals_driven else ():
            new_state = il.advance(self.time)
            if new_state is not None:
                self.sumo.trafficlight.setRedYellowGreenState(jid, new_state)
        self.sumo.simulationStep()
        self.time += 1.0
        arrived = self.sumo.simulation.getArrivedNumber()
        departed = self.sumo.simulation.getDepartedNumber()
        self.arrived += arrived
        self.departed += departed
        report.arrived += arrived
        report.departed += departed
        if self.schedule.emergency_vehicles:
            self._track_emergency()
        if self.time - self._flow_snapshots[-1][0] >= FLOW_SAMPLE:
            self._snapshot_flows()
        if self.time % STUCK_CHECK == 0:
            self._scan_standstills()
        for hook in self.on_second:
            hook(self)
        # incidents due at the new time start or end now (the next second's call finds
        # nothing left to do): what a step reports matches what the situation shows
        self._apply_incidents(report)

    def _track_emergency(self) -> None:
        for v in self.sumo.simulation.getDepartedIDList():
            if v in self._emv_ids:
                own = self.sumo.vehicle.getTypeID(v)
                if not own.startswith(EMERGENCY_TYPE):
                    self.sumo.vehicle.setType(v, self._emergency_copy(own))
                self.emergency_active.add(v)
                delay = self.sumo.vehicle.getDepartDelay(v)
                self._emv_start[v] = self.sumo.vehicle.getDeparture(v) - delay  # wanted depart
                self._emv_delay[v] = delay
        for v in self.sumo.simulation.getArrivedIDList():
            if v in self.emergency_active:
                self.emergency_active.discard(v)
                travel = self.begin + self.time - self._emv_start.pop(v)
                self._emv_done.append((travel, self._emv_waited(v, pop=True)))
        for v in self.emergency_active:
            self._emv_wait[v] = self.sumo.vehicle.getAccumulatedWaitingTime(v)
        if self.emergency_active or self.emergency_route.followed:
            self.emergency_route.update(self.time, self.emergency_active)

    def _emergency_copy(self, own: str) -> str:
        """The emergency vType for a network's own vehicle of type ``own``: a copy of it with
        vClass emergency. Set once the vehicle has departed, so that its insertion, and with
        it SUMO's random streams, is exactly what it is in `normal`; the copy keeps its length,
        speeds and driver model, so the run differs from `normal` by the signal control only."""
        target = f"{EMERGENCY_TYPE}@{own}"
        if target not in self._emergency_types:
            self.sumo.vehicletype.copy(own, target)
            self.sumo.vehicletype.setVehicleClass(target, "emergency")
            self.sumo.vehicletype.setShapeClass(target, "emergency")
            self.sumo.vehicletype.setColor(target, (255, 0, 0, 255))
            self._emergency_types.add(target)
        return target

    def _emv_waited(self, v: str, pop: bool = False) -> float:
        """Waiting like the final metrics count it: time halted plus insertion delay."""
        if pop:
            return self._emv_wait.pop(v, 0.0) + self._emv_delay.pop(v, 0.0)
        return self._emv_wait.get(v, 0.0) + self._emv_delay.get(v, 0.0)

    def _scan_standstills(
        self,
        vehicles: Iterable[str] | None = None,
        into: dict[str, float] | None = None,
        lanes: dict[str, str] | None = None,
    ) -> None:
        """Long standstills, and the lane of each, into ``into`` and ``lanes`` (the run's
        record unless given)."""
        stops = self._longest_stop if into is None else into
        places = self._stop_lane if lanes is None else lanes
        # a vehicle's waiting time is its current standstill; only long ones are kept
        for v in self.sumo.vehicle.getIDList() if vehicles is None else vehicles:
            waited = self.sumo.vehicle.getWaitingTime(v)
            if waited >= STUCK_AFTER and self.sumo.vehicle.getTypeID(v) != INCIDENT_TYPE:
                if waited >= stops.get(v, 0.0):
                    places[v] = self.sumo.vehicle.getLaneID(v)
                stops[v] = max(stops.get(v, 0.0), waited)

    def _stuck_fields(
        self,
        total_waiting: float,
        stops: dict[str, float] | None = None,
        lanes: dict[str, str] | None = None,
    ) -> dict[str, object]:
        stops = self._longest_stop if stops is None else stops
        places = self._stop_lane if lanes is None else lanes
        lights = Counter(self._lane_lights.light(places.get(v, "")) for v in stops)
        lights.pop(None, None)
        return {
            "stuck_vehicles": len(stops),
            "stuck_emergency": sum(v in self._emv_ids for v in stops),
            "longest_stop": max(stops.values(), default=0.0),
            "stuck_share": round(min(sum(stops.values()) / total_waiting, 1.0), 3)
            if total_waiting > 0
            else 0.0,
            # most first, ties by name: the same run gives the same summary
            "stuck_at": tuple(sorted(lights.items(), key=lambda kv: (-kv[1], kv[0]))[:3]),
        }

    def standing_on(self, lanes: Iterable[str]) -> list[tuple[str, str, float]]:
        """Vehicles on ``lanes`` that have stood still STUCK_AFTER s or more:
        (vehicle, lane, seconds standing)."""
        out = []
        with SUMO_LOCK:
            self._require_running()
            for lane in lanes:
                for v in self.sumo.lane.getLastStepVehicleIDs(lane):
                    waited = self.sumo.vehicle.getWaitingTime(v)
                    if waited >= STUCK_AFTER and self.sumo.vehicle.getTypeID(v) != INCIDENT_TYPE:
                        out.append((v, lane, waited))
        return out

    def emergency_approaching(self, junction_id: str) -> list[EmergencyPosition]:
        """Emergency vehicles on a junction's approaches, upstream detection zones included
        (on real maps the stop-line edge is often a few metres long), and those on the
        approach of a light that a link no longer than the detectors leads from to this one:
        the queue on that link, which holds them, is this junction's to clear."""
        watched = self._zone_edges[junction_id]
        links = self._short_links[junction_id]
        out = []
        with SUMO_LOCK:
            self._require_running()
            for vid in sorted(self.emergency_active):
                road = self.sumo.vehicle.getRoadID(vid)
                found = self._position_at(vid, junction_id) if road in watched else None
                for link, light in links.items():
                    if found is None and road in self._zone_edges[light]:
                        found = self._position_at(vid, light, then=link)
                if found is not None:
                    out.append(found)
        return out

    def _position_at(
        self, vid: str, light: str, then: str | None = None
    ) -> EmergencyPosition | None:
        """A vehicle on ``light``'s detection zone as it approaches that light, or, with
        ``then``, the light the link ``then`` leads to (via ``light``, within the detector
        length); None when its route turns off before."""
        vehicle = self.sumo.vehicle
        route = vehicle.getRoute(vid)
        k = vehicle.getRouteIndex(vid)
        lane = vehicle.getLaneID(vid)
        position = vehicle.getLanePosition(vid)
        distance = max(0.0, self.sumo.lane.getLength(lane) - position)
        incoming = set(self.network.junctions[light].incoming_edges)
        watched = self._zone_edges[light]
        # walk the route down to the junction (each edge in between adds its length)
        while route[k] not in incoming and k + 1 < len(route) and route[k + 1] in watched:
            k += 1
            distance += self.network.edge_length(route[k])
        if route[k] not in incoming:
            return None
        if then is not None:
            if k + 1 >= len(route) or route[k + 1] != then:
                return None
            k += 1
            distance += self.network.edge_length(then)
            if distance > self.config.detector_length:
                return None
        ahead = sum(
            vehicle.getLanePosition(other) > position
            for other in self.sumo.lane.getLastStepVehicleIDs(lane)
        )
        return EmergencyPosition(
            vehicle=vid,
            edge=route[k],
            next_edge=route[k + 1] if k + 1 < len(route) else None,
            lane=lane,
            distance=distance,
            speed=vehicle.getSpeed(vid),
            speed_limit=self.network.lanes[lane].speed
            if lane in self.network.lanes
            else vehicle.getAllowedSpeed(vid),
            ahead_on_lane=ahead,
            via=None if then is None else light,
        )

    def emergency_positions(self) -> list[tuple[str, float, float]]:
        """Every emergency vehicle on the road: (id, x, y) in network coordinates."""
        with SUMO_LOCK:
            self._require_running()
            return [(v, *self.sumo.vehicle.getPosition(v)) for v in sorted(self.emergency_active)]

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
            running = [
                v
                for v in self.sumo.vehicle.getIDList()
                if self.sumo.vehicle.getTypeID(v) != INCIDENT_TYPE
            ]
            for v in running:
                v_delay = self.sumo.vehicle.getDepartDelay(v)
                travel += now - self.sumo.vehicle.getDeparture(v) + v_delay
                waiting += self.sumo.vehicle.getAccumulatedWaitingTime(v) + v_delay
            emv = list(self._emv_done)
            emv += [(now - self._emv_start[v], self._emv_waited(v)) for v in self.emergency_active]
            total = count + len(running)
            # on a copy: a reader asking often (get_metrics, the live view) must not add scans
            # to the run's own record, whose 10 s rhythm the final figures come from
            stops, places = dict(self._longest_stop), dict(self._stop_lane)
            self._scan_standstills(running, stops, places)
            return Metrics(
                att=average(travel, total),
                awt=average(waiting, total),
                aett=average(sum(t for t, _ in emv), len(emv)),
                aewt=average(sum(w for _, w in emv), len(emv)),
                vehicles=total,
                emergency_vehicles=len(emv),
                finished=count,
                unfinished=len(running),
                **self._stuck_fields(waiting, stops, places),
                delay=average(lost, count),
            )

    def _apply_incidents(self, report: StepReport) -> None:
        while (
            self._next_incident < len(self._incidents)
            and self._incidents[self._next_incident].start <= self.time
        ):
            inc = self._incidents[self._next_incident]
            self._next_incident += 1
            self._start_incident(inc)
            self._running_incidents.append(inc)
            report.started_incidents.append(inc.id)
        for inc in [i for i in self._running_incidents if i.end <= self.time]:
            self._running_incidents.remove(inc)
            for vid in self._incident_vehicles(inc):
                # a blocker still waiting for insertion is gone already or removed from the queue
                with contextlib.suppress(self.sumo.TraCIException):
                    self.sumo.vehicle.remove(vid)
            report.ended_incidents.append(inc.id)

    @staticmethod
    def _incident_vehicles(inc: Incident) -> list[str]:
        return [f"{inc.id}_{lane.rsplit('_', 1)[1]}" for lane in inc.lanes]

    def _start_incident(self, inc: Incident) -> None:
        route = f"route_{inc.id}"
        self.sumo.route.add(route, [inc.edge])
        for vid, lane in zip(self._incident_vehicles(inc), inc.lanes, strict=True):
            index = int(lane.rsplit("_", 1)[1])
            self.sumo.vehicle.add(
                vid,
                route,
                typeID=INCIDENT_TYPE,
                depart="now",
                departLane=str(index),
                departPos=f"{inc.position:.2f}",
                departSpeed="0",
            )
            self.sumo.vehicle.setLaneChangeMode(vid, 0)
            self.sumo.vehicle.setStop(
                vid, inc.edge, pos=inc.position, laneIndex=index, duration=inc.end - inc.start + 5
            )

    def _require_running(self) -> None:
        if not self._started or self._closed:
            raise SimulationError("the simulation is not running")

    # sensing -------------------------------------------------------------------
    def _snapshot_flows(self) -> None:
        counts = {
            lane: self.sumo.inductionloop.getIntervalVehicleNumber(_det_id("e1", lane))
            for lane in self._detected
        }
        self._flow_snapshots.append((self.time, counts))
        horizon = self.time - FLOW_WINDOW - FLOW_SAMPLE
        while len(self._flow_snapshots) > 2 and self._flow_snapshots[1][0] <= horizon:
            self._flow_snapshots.pop(0)

    def _detector_readings(self) -> dict[str, Reading]:
        """(occupancy %, halting vehicles, jam metres, vehicles) per detected lane, read once
        per step."""
        if self._raw_cache_time != self.time:
            area = self.sumo.lanearea
            self._raw_cache = {
                lane: (
                    area.getLastStepOccupancy(_det_id("e2", lane)),
                    float(area.getLastStepHaltingNumber(_det_id("e2", lane))),
                    area.getJamLengthMeters(_det_id("e2", lane)),
                    float(area.getLastStepVehicleNumber(_det_id("e2", lane))),
                )
                for lane in self.detection.detectors
            }
            self._raw_cache_time = self.time
        return self._raw_cache

    def _zone_readings(self) -> dict[str, Reading]:
        """Readings of every signalised lane over its whole detection zone."""
        if self._lane_cache_time != self.time:
            raw = self._detector_readings()
            self._lane_cache = {lane: self.detection.combine(lane, raw) for lane in self._detected}
            self._lane_cache_time = self.time
        return self._lane_cache

    def _lane_flows(self) -> dict[str, float]:
        """Arrival flow (veh/h over the rolling window) per detected lane, read once per step."""
        if self._flow_cache_time != self.time:
            target = self.time - FLOW_WINDOW
            base_time, base = self._flow_snapshots[0]
            for t, counts in self._flow_snapshots:
                if t <= target:
                    base_time, base = t, counts
            elapsed = self.time - base_time
            self._flow_cache = {}
            for lane in self._detected:
                now = self.sumo.inductionloop.getIntervalVehicleNumber(_det_id("e1", lane))
                self._flow_cache[lane] = (
                    (now - base[lane]) * 3600.0 / elapsed if elapsed > 0 else 0.0
                )
            self._flow_cache_time = self.time
        return self._flow_cache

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
            readings = self._zone_readings()
            return {
                lane: (FAILED,) * 4 if self.sensor_failed(self._lane_edge[lane]) else r
                for lane, r in readings.items()
            }

    def exit_readings(self) -> dict[str, Reading]:
        """Readings of each detected lane on its own, failed ones as -1: what a movement
        discharges into, for downstream queues and spillback."""
        with SUMO_LOCK:
            self._require_running()
            if self._exit_cache_time != self.time:  # every junction's situation reads it
                self._exit_cache = {
                    lane: (FAILED,) * 4 if self.sensor_failed(self._lane_edge[lane]) else r
                    for lane, r in self._detector_readings().items()
                }
                self._exit_cache_time = self.time
            return self._exit_cache

    def observe(self, junction_id: str, emergencies: bool = False) -> JunctionObservation:
        """The junction now; ``emergencies``: with the emergency vehicles on its approaches
        (read from SUMO only for the advisors that use them)."""
        with SUMO_LOCK:
            self._require_running()
            junction = self.network.junctions[junction_id]
            readings = self._zone_readings()
            exits = self._detector_readings()
            flows = self._lane_flows()
            movements = tuple(self._movement(m, readings, exits, flows) for m in junction.movements)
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
                emergencies=self._emergency_calls(junction)
                if emergencies and self.emergency_active
                else (),
            )

    def movement_of(self, junction_id: str, p: EmergencyPosition) -> Movement | None:
        """The movement of ``junction_id`` an approaching vehicle takes (None when its next
        edge is none of the junction's exits)."""
        return self._by_exit[junction_id].get((p.edge, p.next_edge))

    def backing_up(self, movement: Movement) -> bool:
        """Whether one of the lanes ``movement`` feeds is backing up (spillback)."""
        detected = self.detection.detectors
        occupancy = [self._exit_occupancy(lane) for lane in movement.out_lanes if lane in detected]
        return bool(occupancy) and max(occupancy) >= SPILLBACK_OCCUPANCY

    def _exit_occupancy(self, lane: str) -> float:
        """A detected lane's own occupancy now (``exit_readings``), -1 when its sensor has
        failed: read alone when the step has no readings yet, cheaper than every detector's
        for the few lanes an emergency vehicle's situation needs each second."""
        with SUMO_LOCK:
            self._require_running()
            if self.sensor_failed(self._lane_edge[lane]):
                return FAILED
            if self._raw_cache_time == self.time:
                return self._raw_cache[lane][0]
            return self.sumo.lanearea.getLastStepOccupancy(_det_id("e2", lane))

    def _emergency_calls(self, junction: Junction) -> tuple[EmergencyCall, ...]:
        """The emergency vehicles on ``junction``'s approaches, and those via the light
        before a short link to it (``emergency_approaching``), that take one of its
        movements."""
        calls = []
        for p in self.emergency_approaching(junction.id):
            movement = self.movement_of(junction.id, p)
            if movement is None:
                continue
            calls.append(
                EmergencyCall(
                    p.vehicle,
                    movement.id,
                    p.distance,
                    p.speed,
                    p.speed_limit,
                    p.ahead_on_lane,
                    self.backing_up(movement),
                    p.via,
                )
            )
        return tuple(calls)

    def _movement(self, m: Movement, readings, exits, flows) -> MovementObservation:
        if self.sensor_failed(m.edge):
            occ = queue = flow = vehicles = FAILED
            ok = False
        else:
            occ = sum(readings[lane][0] for lane in m.lanes) / len(m.lanes)
            queue = sum(readings[lane][1] for lane in m.lanes)
            vehicles = sum(readings[lane][3] for lane in m.lanes)
            flow = sum(flows[lane] for lane in m.lanes)
            ok = True
        downstream = 0.0
        for lane in m.out_lanes:
            if lane in exits:
                if self.sensor_failed(self._lane_edge[lane]):
                    downstream = FAILED
                    break
                downstream += exits[lane][1]
        return MovementObservation(
            movement_id=m.id,
            direction=m.direction,
            lanes=m.lanes,
            occupancy=round(occ, 2),
            queue=queue,
            flow=round(flow, 1),
            downstream_queue=downstream,
            sensor_ok=ok,
            vehicles=vehicles,
        )

    # control -------------------------------------------------------------------
    def request_phase(self, junction_id: str, phase: int) -> RequestResult:
        with SUMO_LOCK:
            self._require_running()
            il = self.interlocks[junction_id]
            result = il.request(phase, self.time)
            # an applied request changes the display now, before the next step
            self.sumo.trafficlight.setRedYellowGreenState(junction_id, il.state)
            return result
