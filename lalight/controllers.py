"""Controllers selectable with ``--controller``: the static program and the advisors."""

from __future__ import annotations

from advisors import ADVISORS, Advisor, make_advisor
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.simulation import Simulation
from sumo_runtime.static_program import StaticProgram

DECISION_INTERVAL = 5.0


class AdvisorController:
    """One advisor instance per junction, consulted every decision interval."""

    def __init__(
        self,
        name: str,
        network: NetworkModel,
        interval: float = DECISION_INTERVAL,
        params: dict | None = None,
    ):
        self.name = name
        self.interval = interval
        self.advisors: dict[str, Advisor] = {
            jid: make_advisor(name, **(params or {})) for jid in network.junctions
        }

    def act(self, sim: Simulation) -> None:
        for jid, advisor in self.advisors.items():
            decision = advisor.decide(sim.observe(jid))
            sim.request_phase(jid, decision.phase)


AGENT_CONTROLLERS = ("la-light", "vanilla-llm", "event-triggered")  # the bundled MCP agent


def controller_names() -> list[str]:
    return ["static", *ADVISORS, *AGENT_CONTROLLERS]  # classical, then RL, then agents


def make_controller(name: str, network: NetworkModel, interval: float = DECISION_INTERVAL):
    if name == "static":
        return StaticProgram(network)
    if name in ADVISORS:
        return AdvisorController(name, network, interval)
    raise ValueError(f"unknown controller {name!r}; valid: {', '.join(controller_names())}")
