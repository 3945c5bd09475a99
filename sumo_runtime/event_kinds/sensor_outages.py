"""so: sensor outages, a working/failed process per approach; a failed approach's detectors
read -1. The sensors ask ``EventSchedule.sensor_failed``; the situation's own
``failed_sensors`` field tells them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..network_model import NetworkModel
from .kind import EventKind, PlanInputs

SO_PROBABILITY = 0.10  # stationary probability that an approach's detectors are down
SO_OUTAGE = (15.0, 90.0)  # outage durations, uniform (s)
SO_UP_SHAPE = 4.0  # gamma shape of the working spells: less bursty than exponential


@dataclass(frozen=True)
class SensorOutage:
    junction: str
    edge: str  # the approach whose detectors fail
    start: float
    end: float


class SensorOutages(EventKind):
    def plan(self, inputs: PlanInputs) -> list[SensorOutage]:
        """A two-state (working / failed) process per approach with stationary P(failed) =
        0.1."""
        rng = np.random.default_rng([inputs.seed, 3])
        mean_down = sum(SO_OUTAGE) / 2
        mean_up = mean_down * (1 - SO_PROBABILITY) / SO_PROBABILITY
        outages = []
        for jid in sorted(inputs.network.junctions):
            for edge in inputs.approaches(jid):
                failed = rng.random() < SO_PROBABILITY
                # start inside a spell: a uniform fraction of a spell is the stationary residual
                t = (
                    rng.uniform(*SO_OUTAGE)
                    if failed
                    else rng.gamma(SO_UP_SHAPE, mean_up / SO_UP_SHAPE)
                )
                t *= rng.random()
                if failed:
                    outages.append(SensorOutage(jid, edge, 0.0, float(round(t))))
                while t < inputs.horizon:
                    if failed:
                        t += rng.gamma(SO_UP_SHAPE, mean_up / SO_UP_SHAPE)
                    else:
                        d = rng.uniform(*SO_OUTAGE)
                        outages.append(
                            SensorOutage(jid, edge, float(round(t)), float(round(t + d)))
                        )
                        t += d
                    failed = not failed
        return [o for o in outages if o.end > o.start and o.start < inputs.horizon]


KIND = SensorOutages("so", "sensor outages", "sensor_outages", order=3, needs_driven=True)


def sensor_outages(
    network: NetworkModel, seed: int, horizon: float, driven: set[str] | None = None
) -> list[SensorOutage]:
    return KIND.plan(PlanInputs(network, seed, horizon, (), driven))
