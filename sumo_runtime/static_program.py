"""Replays each junction's own signal program from the network file, through the interlock."""

from __future__ import annotations

from .network_model import NetworkModel
from .simulation import Simulation


class StaticProgram:
    """Green phases in program order, each for its programmed duration.

    Yellow and all-red come from the interlock configuration, not the file.
    """

    name = "static"
    interval = 1.0  # programmed durations need not be multiples of the decision interval

    def __init__(self, network: NetworkModel):
        self.durations = {
            jid: [max(p.duration, 1.0) for p in j.phases] for jid, j in network.junctions.items()
        }
        self.rationale: dict[str, str] = {}  # each junction's latest reason (the live view)

    def act(self, sim: Simulation) -> None:
        for jid, il in sim.interlocks.items():
            if il.pending is not None or il.phase_age(sim.time) < self.durations[jid][il.phase]:
                continue
            if il.stage.value == "green":
                duration = self.durations[jid][il.phase]
                self.rationale[jid] = f"P{il.phase + 1} ran its programmed {duration:g} s"
                sim.request_phase(jid, (il.phase + 1) % il.num_phases)
