"""Vehicle counts per movement and per phase, the vehicles of a shared lane counted once."""

from __future__ import annotations

from collections.abc import Callable

from advisors.base import lane_shares
from sumo_runtime.observation import JunctionObservation, MovementObservation


def movement_counts(
    obs: JunctionObservation, reading: Callable[[MovementObservation], float]
) -> dict[str, float]:
    """Per movement, its ``reading`` times its share of its lanes (``lane_shares``): a lane
    used by k movements gives 1/k of its vehicles to each."""
    share = lane_shares(obs)
    return {m.movement_id: share[m.movement_id] * reading(m) for m in obs.movements}


def phase_totals(obs: JunctionObservation, per_movement: dict[str, float]) -> list[float]:
    """Per phase, the sum of ``per_movement`` over the movements it serves."""
    return [sum(per_movement[mid] for mid in phase) for phase in obs.phases]
