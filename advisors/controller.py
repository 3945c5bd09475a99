"""Signal controllers for whole runs: the network's own program, or one advisor per junction.

Used by ``lalight run`` / ``bench`` and by RL training and evaluation, so it sits below all
of them.
"""

from __future__ import annotations

from sumo_runtime.errors import InputError
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.simulation import Simulation
from sumo_runtime.static_program import FileProgram, StaticProgram

from . import ADVISORS, Advisor, controller_advisor_names, make_advisor
from .base import decide_each
from .plugin import is_plugin
from .registry import reads_emergencies


class AdvisorController:
    """One advisor instance per junction, consulted every decision interval."""

    def __init__(
        self,
        name: str,
        network: NetworkModel,
        interval: float = 5.0,
        params: dict | None = None,
    ):
        self.name = name
        self.interval = interval
        self.advisors: dict[str, Advisor] = {
            jid: make_advisor(name, network, **(params or {})) for jid in network.junctions
        }
        self.rationale: dict[str, str] = {}  # each junction's latest reason (the live view)
        self.emergencies = reads_emergencies(name)

    def act(self, sim: Simulation) -> None:
        junctions = list(self.advisors)
        observations = [sim.observe(jid, self.emergencies) for jid in junctions]
        decisions = decide_each([self.advisors[j] for j in junctions], observations)
        for jid, decision in zip(junctions, decisions, strict=True):
            self.rationale[jid] = decision.rationale
            sim.request_phase(jid, decision.phase)


def signal_controller_names() -> list[str]:
    """``static`` (the network's own program through the interlock), the advisors, then
    ``file_program`` (the network's own program as SUMO runs it, untouched)."""
    return ["static", *ADVISORS, "file_program"]


def make_controller(name: str, network: NetworkModel, interval: float = 5.0):
    if name == "static":
        return StaticProgram(network)
    if name == "file_program":
        return FileProgram()
    if name in controller_advisor_names() or is_plugin(name):
        return AdvisorController(name, network, interval)
    valid = ", ".join(["static", *controller_advisor_names(), "file_program"])
    raise InputError(f"unknown controller {name!r}; valid: {valid}")
