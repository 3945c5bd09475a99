"""Wall-clock pacing: a run held to at most ``pace`` simulated seconds per wall second."""

from __future__ import annotations

import time
from collections.abc import Callable

import anyio

from .errors import ClientInputError


class Pacer:
    def __init__(self, pace: float, start_time: float, clock: Callable[[], float] = time.monotonic):
        if not pace > 0:
            raise ClientInputError(f"pace must be a positive number, got {pace:g}")
        self.pace = pace
        self.start_time = start_time  # simulation time when the run started
        self.clock = clock
        self.started = clock()

    def due(self, sim_time: float) -> float:
        """The wall clock reading at which ``sim_time`` is due."""
        return self.started + (sim_time - self.start_time) / self.pace

    def lag(self, sim_time: float) -> float:
        """Wall seconds the run is behind ``sim_time``'s due time (negative: ahead)."""
        return self.clock() - self.due(sim_time)

    async def wait_for(self, sim_time: float) -> None:
        """Sleep until ``sim_time`` is due (at once when the run is behind)."""
        await anyio.sleep(max(0.0, -self.lag(sim_time)))

    def wall_seconds(self) -> float:
        return self.clock() - self.started
