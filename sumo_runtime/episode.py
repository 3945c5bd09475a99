"""Runs a simulation to its horizon under a controller."""

from __future__ import annotations

from typing import Protocol

from .metrics import Metrics
from .simulation import Simulation


class Controller(Protocol):
    name: str
    interval: float  # seconds between calls of act

    def act(self, sim: Simulation) -> None: ...


def run_episode(sim: Simulation, controller: Controller) -> Metrics:
    """Call the controller every ``interval`` seconds until the horizon, then close."""
    step = int(controller.interval)
    if step != controller.interval or step < 1:
        # SUMO steps 1 s: any other interval would silently become a different one
        raise ValueError(
            f"the decision interval must be a whole number of seconds, got {controller.interval}"
        )
    with sim:
        while not sim.done:
            controller.act(sim)
            sim.step(step)
        return sim.close()
