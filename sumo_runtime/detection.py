"""Where the detectors of each signalised lane lie: the last ``length`` metres of its approach.

On real maps an approach is often a chain of short edges joined by nodes without a signal
(ingolstadt21: 149 of its 156 signalised lanes are shorter than 150 m), so a detector on the
stop-line lane alone sees only the head of a long queue, and a controller that weighs queues
starves the approaches it cannot see. A detection zone therefore continues upstream through
such nodes, lane by lane, until it covers ``length`` metres or reaches a signal or the edge of
the network. An upstream lane that feeds k signalised lanes (a lane fanning out into turn lanes)
is shared: its halting vehicles count 1/k towards each of them. Pure: no SUMO calls.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass

from .network_model import NetworkModel

Reading = tuple[float, float, float, float]  # occupancy %, halting vehicles, jam metres, vehicles


@dataclass(frozen=True)
class DetectionLayout:
    detectors: dict[str, tuple[float, float]]  # physical lane -> (start, end) metres detected
    zones: dict[str, tuple[str, ...]]  # signalised lane -> lanes detected for it, itself first
    shares: dict[str, float]  # physical lane -> share of its vehicles counted in each zone

    def combine(self, lane: str, raw: Mapping[str, Reading]) -> Reading:
        """One signalised lane's reading from the raw readings of its zone's detectors.

        Occupancy is the length-weighted mean over the zone; halting vehicles, jam metres and
        vehicles add up, a shared upstream lane counting with its share.
        """
        detected = occupied = halting = jam = vehicles = 0.0
        for part in self.zones[lane]:
            occ, halt, jam_m, count = raw[part]
            start, end = self.detectors[part]
            share = self.shares[part]
            detected += end - start
            occupied += occ * (end - start)
            halting += halt * share
            jam += jam_m * share
            vehicles += count * share
        return (occupied / detected if detected else 0.0, halting, jam, vehicles)


def detection_layout(network: NetworkModel, length: float) -> DetectionLayout:
    signalised = sorted({lane for j in network.junctions.values() for lane in j.incoming_lanes})
    own = set(signalised)
    covered: dict[str, float] = {}  # metres from the lane's end that some zone needs
    zones: dict[str, tuple[str, ...]] = {}
    for lane in signalised:
        covered[lane] = min(network.lanes[lane].length, length)
        parts = [lane]
        seen = {lane}
        stack = [(lane, length - network.lanes[lane].length)]
        while stack:
            current, rest = stack.pop()
            if rest <= 0:
                continue
            for up in network.lane_predecessors.get(current, ()):
                if up in seen or up in own:
                    continue
                seen.add(up)
                parts.append(up)
                up_length = network.lanes[up].length
                covered[up] = max(covered.get(up, 0.0), min(up_length, rest))
                stack.append((up, rest - up_length))
        zones[lane] = tuple(parts)
    feeds = Counter(part for parts in zones.values() for part in parts[1:])
    shares = {lane: 1.0 / feeds[lane] if lane in feeds else 1.0 for lane in covered}
    detectors = {
        lane: (round(network.lanes[lane].length - cover, 2), round(network.lanes[lane].length, 2))
        for lane, cover in covered.items()
    }
    return DetectionLayout(detectors, zones, shares)
