"""Each junction's own signal program from the network file: replayed through the interlock
(``static``), or run by SUMO exactly as the file has it (``file_program``)."""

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


class FileProgram:
    """The network file's programs exactly as SUMO runs them: their own yellows, all-reds,
    durations and offsets (and actuation, for actuated programs). No interlock and no request
    touches a light: what SUMO alone does with the file, for comparing against published
    figures of the file's own program."""

    name = "file_program"
    interval = 60.0  # it decides nothing: the loop only needs to reach the horizon
    drives_signals = False

    def __init__(self) -> None:
        self.rationale: dict[str, str] = {}

    def act(self, sim: Simulation) -> None:
        """Nothing: SUMO runs the programs."""
