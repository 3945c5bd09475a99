"""The run's detectors as the controllers see them: the detector file, readings per lane
and per movement, arrival flows over a rolling window, failed sensors masked as -1.

Each reading is taken from SUMO at most once per simulated second (one cache, dropped when
the time moves on). Runs inside the simulation's lock."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .detection import DetectionLayout, Reading, detection_layout
from .events import EventSchedule
from .network_model import Movement, NetworkModel
from .observation import FAILED, MovementObservation

SPILLBACK_OCCUPANCY = 70.0  # % on a downstream detector: the exit is backing up
FLOW_SAMPLE = 60.0  # s between snapshots of the cumulative arrival counters
FLOW_WINDOW = 300.0  # s of arrivals behind a measured flow


def det_id(kind: str, lane: str) -> str:
    return f"{kind}_{lane}"


def _detector(root: ET.Element, kind: str, lane: str, **attrs: str) -> None:
    tag = "laneAreaDetector" if kind == "e2" else "inductionLoop"
    ET.SubElement(root, tag, id=det_id(kind, lane), lane=lane, file="NUL", **attrs)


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


class Sensors:
    def __init__(self, network: NetworkModel, schedule: EventSchedule, detector_length: float):
        self.network = network
        self.schedule = schedule
        self.layout = detection_layout(network, detector_length)
        self.detected = set(self.layout.zones)  # signalised lanes
        self.lane_edge = {lane: network.lanes[lane].edge for lane in self.layout.detectors}
        # per junction, every lane its detection zones cover: stop-line lanes and upstream ones
        self.zone_lanes = {
            jid: tuple(
                dict.fromkeys(part for lane in j.incoming_lanes for part in self.layout.zones[lane])
            )
            for jid, j in network.junctions.items()
        }
        self.sumo: Any = None  # set when SUMO has started
        self.time = 0.0
        self._cache: dict[str, Any] = {}
        self._cache_time = -1.0
        self._flow_snapshots: list[tuple[float, dict[str, int]]] = []

    def start(self, sumo: Any) -> None:
        self.sumo = sumo
        self.snapshot_flows()

    def tick(self, time: float) -> None:
        """The run has reached ``time``: take a flow snapshot when one is due."""
        self.time = time
        if time - self._flow_snapshots[-1][0] >= FLOW_SAMPLE:
            self.snapshot_flows()

    def snapshot_flows(self) -> None:
        counts = {
            lane: self.sumo.inductionloop.getIntervalVehicleNumber(det_id("e1", lane))
            for lane in self.detected
        }
        self._flow_snapshots.append((self.time, counts))
        horizon = self.time - FLOW_WINDOW - FLOW_SAMPLE
        while len(self._flow_snapshots) > 2 and self._flow_snapshots[1][0] <= horizon:
            self._flow_snapshots.pop(0)

    def _cached(self, key: str, make: Callable[[], Any]) -> Any:
        if self._cache_time != self.time:
            self._cache = {}
            self._cache_time = self.time
        if key not in self._cache:
            self._cache[key] = make()
        return self._cache[key]

    def detector_readings(self) -> dict[str, Reading]:
        """(occupancy %, halting vehicles, jam metres, vehicles) per detected lane."""
        return self._cached("raw", self._read_detectors)

    def _read_detectors(self) -> dict[str, Reading]:
        area = self.sumo.lanearea
        return {
            lane: (
                area.getLastStepOccupancy(det_id("e2", lane)),
                float(area.getLastStepHaltingNumber(det_id("e2", lane))),
                area.getJamLengthMeters(det_id("e2", lane)),
                float(area.getLastStepVehicleNumber(det_id("e2", lane))),
            )
            for lane in self.layout.detectors
        }

    def zone_readings(self) -> dict[str, Reading]:
        """Readings of every signalised lane over its whole detection zone."""

        def combine() -> dict[str, Reading]:
            raw = self.detector_readings()
            return {lane: self.layout.combine(lane, raw) for lane in self.detected}

        return self._cached("zone", combine)

    def lane_flows(self) -> dict[str, float]:
        """Arrival flow (veh/h over the rolling window) per detected lane."""
        return self._cached("flow", self._flows)

    def _flows(self) -> dict[str, float]:
        target = self.time - FLOW_WINDOW
        base_time, base = self._flow_snapshots[0]
        for t, counts in self._flow_snapshots:
            if t <= target:
                base_time, base = t, counts
        elapsed = self.time - base_time
        flows = {}
        for lane in self.detected:
            now = self.sumo.inductionloop.getIntervalVehicleNumber(det_id("e1", lane))
            flows[lane] = (now - base[lane]) * 3600.0 / elapsed if elapsed > 0 else 0.0
        return flows

    def failed(self, edge: str) -> bool:
        return self.schedule.sensor_failed(edge, self.time)

    def masked_zone_readings(self) -> dict[str, Reading]:
        """Every detected lane's zone readings, failed ones as -1 (the sensors' view)."""
        return {
            lane: (FAILED,) * 4 if self.failed(self.lane_edge[lane]) else r
            for lane, r in self.zone_readings().items()
        }

    def backing_up(self, movement: Movement) -> bool:
        """Whether one of the lanes ``movement`` feeds is backing up (spillback)."""
        detected = self.layout.detectors
        occupancy = [self._exit_occupancy(lane) for lane in movement.out_lanes if lane in detected]
        return bool(occupancy) and max(occupancy) >= SPILLBACK_OCCUPANCY

    def _exit_occupancy(self, lane: str) -> float:
        """A detected lane's own occupancy now, -1 when its sensor has failed: read alone when
        the second has no readings yet, cheaper than every detector's for the few lanes an
        emergency vehicle's situation needs each second."""
        if self.failed(self.lane_edge[lane]):
            return FAILED
        if self._cache_time == self.time and "raw" in self._cache:
            return self._cache["raw"][lane][0]
        return self.sumo.lanearea.getLastStepOccupancy(det_id("e2", lane))

    def movement(self, m: Movement) -> MovementObservation:
        """One movement as its detectors read it."""
        readings, exits = self.zone_readings(), self.detector_readings()
        if self.failed(m.edge):
            occ = queue = flow = vehicles = FAILED
            ok = False
        else:
            flows = self.lane_flows()
            occ = sum(readings[lane][0] for lane in m.lanes) / len(m.lanes)
            queue = sum(readings[lane][1] for lane in m.lanes)
            vehicles = sum(readings[lane][3] for lane in m.lanes)
            flow = sum(flows[lane] for lane in m.lanes)
            ok = True
        downstream = 0.0
        for lane in m.out_lanes:
            if lane in exits:
                if self.failed(self.lane_edge[lane]):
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
