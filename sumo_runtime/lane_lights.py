"""Which traffic light a lane belongs to, so that a stuck vehicle's place can be named by the
light it stands at."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from .network_model import NetworkModel


@dataclass(frozen=True)
class LaneLights:
    by_lane: Mapping[str, str]  # a lane of a light's detection zone -> the light
    by_node: Mapping[str, str]  # a node a light controls -> the light (a cluster has several)

    @classmethod
    def of(cls, network: NetworkModel, zone_lanes: Mapping[str, Sequence[str]]) -> LaneLights:
        by_lane: dict[str, str] = {}
        for jid, lanes in zone_lanes.items():
            for lane in lanes:
                by_lane.setdefault(lane, jid)
        by_node: dict[str, str] = {}
        for jid, junction in network.junctions.items():
            for edge in junction.incoming_edges:
                by_node.setdefault(network.edge_to[edge], jid)
        return cls(by_lane, by_node)

    def light(self, lane: str) -> str | None:
        """The light of an approach lane or of a lane inside a signalised junction; None
        elsewhere."""
        if lane in self.by_lane:
            return self.by_lane[lane]
        if lane.startswith(":"):  # SUMO names a lane inside a junction :<node>_<link>_<lane>
            return self.by_node.get(lane[1:].rsplit("_", 2)[0])
        return None
