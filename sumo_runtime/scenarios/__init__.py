"""The bundled scenario networks and their demand."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..demand import DemandSpec
from ..network_model import NetworkModel

HERE = Path(__file__).resolve().parent
TURN_RATIOS = {"l": 0.20, "s": 0.65, "r": 0.15}


@dataclass(frozen=True)
class BundledNetwork:
    name: str
    description: str
    synthetic: bool
    major_rate: float  # veh/h per origin on the major approaches (hour mean)
    minor_rate: float
    training: bool = False  # a training shape of UniTSA's, no results are reported on it

    @property
    def net_file(self) -> Path:
        folder = HERE / "training" if self.training else HERE
        return folder / self.name / f"{self.name}.net.xml"


BUNDLED: dict[str, BundledNetwork] = {
    "three_way": BundledNetwork(
        "three_way",
        "One signalised T-junction: 3 approaches of 300 m, 3 lanes each, 3 phases.",
        synthetic=False,
        major_rate=850.0,
        minor_rate=550.0,
    ),
    "four_way": BundledNetwork(
        "four_way",
        "One signalised cross: 4 approaches of 300 m, 3 lanes each (through+right, through, "
        "left), 4 phases P1 = E1-s+E3-s, P2 = E1-l+E3-l, P3 = E2-s+E4-s, P4 = E2-l+E4-l.",
        synthetic=False,
        major_rate=800.0,
        minor_rate=650.0,
    ),
    "shanghai": BundledNetwork(
        "shanghai",
        "SYNTHETIC reconstruction of the paper's 18-junction Chenta Road network in Shanghai "
        "(12 four-way and 6 three-way signalised junctions, unequal blocks, a 3-lane arterial "
        "and 2-lane cross streets). The paper's survey data was never published, so this "
        "grid and its demand are made up to match the published description, not the real roads.",
        synthetic=True,
        major_rate=500.0,
        minor_rate=170.0,
    ),
}


# UniTSA's training junctions besides four_way (``lalight train --advisor unitsa --network
# four_way,cross_2lane,t_2lane,cross_3x2,grid2x2``); runnable like the bundled networks
TRAINING: dict[str, BundledNetwork] = {
    "cross_2lane": BundledNetwork(
        "cross_2lane",
        "Training shape: one signalised cross, 4 approaches of 250 m, 2 lanes each "
        "(through+right, left), 4 phases as four_way's.",
        synthetic=False,
        major_rate=480.0,
        minor_rate=380.0,
        training=True,
    ),
    "t_2lane": BundledNetwork(
        "t_2lane",
        "Training shape: one signalised T-junction, 3 approaches of 250 m, 2 lanes each, "
        "3 phases as three_way's.",
        synthetic=False,
        major_rate=700.0,
        minor_rate=480.0,
        training=True,
    ),
    "cross_3x2": BundledNetwork(
        "cross_3x2",
        "Training shape: one signalised cross, a 3-lane major road (N-S) and a 2-lane minor "
        "road (E-W), approaches of 250 m, 4 phases as four_way's.",
        synthetic=False,
        major_rate=760.0,
        minor_rate=400.0,
        training=True,
    ),
    "grid2x2": BundledNetwork(
        "grid2x2",
        "Training shape: 2 x 2 signalised crosses 200 m apart, 2-lane streets, 4 phases each "
        "as four_way's: queues reach the next junction.",
        synthetic=False,
        major_rate=330.0,
        minor_rate=330.0,
        training=True,
    ),
}


def bundled_names() -> list[str]:
    return list(BUNDLED)


def _is_major(network: NetworkModel, name: str, origin: str) -> bool:
    if name == "shanghai":
        return len(network.edge_lanes[origin]) >= 3  # the arterial
    if name == "four_way":
        return origin in ("E1", "E3")
    # three_way and the isolated training shapes: E1 and E3 face each other on the main road
    # (a grid training shape has no E* origins and one rate for all)
    return origin in ("E1", "E3")


def bundled_demand(network: NetworkModel, spec: BundledNetwork) -> DemandSpec:
    rates: dict[str, float] = {}
    destinations: dict[str, tuple[tuple[str, float], ...]] = {}
    dests = network.fringe_destinations()
    junction_movements = [m for j in network.junctions.values() for m in j.movements]
    for origin in network.fringe_origins():
        rates[origin] = (
            spec.major_rate if _is_major(network, spec.name, origin) else spec.minor_rate
        )
        if len(network.junctions) == 1:
            # isolated junction: destinations follow the turning ratios of the movements
            out = [
                (m.out_edges[0], TURN_RATIOS[m.direction])
                for m in junction_movements
                if m.edge == origin and m.direction in TURN_RATIOS
            ]
            destinations[origin] = tuple(out)
        else:
            destinations[origin] = _not_back(network, origin, dests)
    return DemandSpec(rates=rates, destinations=destinations)


def _not_back(
    network: NetworkModel, origin: str, dests: list[str]
) -> tuple[tuple[str, float], ...]:
    """Every fringe destination except the way back to where the trip came from."""
    home = network.edge_from[origin]
    return tuple((d, 1.0) for d in dests if network.edge_to[d] != home)
