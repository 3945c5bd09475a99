"""Runs a simulation to its horizon under a controller."""

from __future__ import annotations

import time
from typing import Protocol

from .errors import InputError
from .metrics import Metrics
from .simulation import Simulation


class Controller(Protocol):
    name: str
    interval: float  # seconds between calls of act

    def act(self, sim: Simulation) -> None: ...


def check_interval(interval: float) -> int:
    """``interval`` as the whole number of seconds it must be."""
    step = int(interval)
    if step != interval or step < 1:
        # SUMO steps 1 s: any other interval would silently become a different one
        raise InputError(f"the decision interval must be a whole number of seconds, got {interval}")
    return step


class Pace:
    """Holds a run to at most ``rate`` simulated seconds per wall second (None: no limit),
    for a person watching it."""

    def __init__(self, rate: float | None):
        self.rate = rate
        self.started = time.perf_counter()

    def wait(self, sim_seconds: float) -> None:
        if self.rate:
            time.sleep(max(0.0, self.started + sim_seconds / self.rate - time.perf_counter()))


def run_to_horizon(sim: Simulation, controller: Controller, pace: float | None = None) -> Metrics:
    """Call the controller every ``interval`` seconds until the horizon, then close."""
    step = check_interval(controller.interval)
    pacer = Pace(pace)
    sim.signals_driven = getattr(controller, "drives_signals", True)
    with sim:
        while not sim.done:
            controller.act(sim)
            sim.step(step)
            pacer.wait(sim.time)
        return sim.close()
