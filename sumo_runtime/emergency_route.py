"""An emergency vehicle's way through the lights of its route, as plain values: which lights
it crosses, in order, when it is approaching one and when it has left it, and an estimate of
when it reaches the next stop line. No SUMO calls: ``Simulation`` feeds it what it reads.

A light is crossed between its incoming edge (the stop line) and the edge after it. A light
controlling several nodes joined by short inner edges is crossed once: from the stop line of
its first node to the exit of its last.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

WARNING_S = 20.0  # s of travel at its free speed before a stop line: "approaching"
STARTUP_S = 2.0  # s a standing queue takes to start moving once its green shows
HEADWAY_S = 2.0  # s between queued vehicles crossing the stop line (1,800 veh/h per lane)
JAM_M = 7.5  # metres of queue per standing vehicle
# share of its free speed a vehicle keeps on average up to a stop line (it slows for turns,
# for the junctions in between, for a light still red): fitted on ingolstadt21 emv seed 1
# (0.75, 0.85, 1.0: |ETA error| p90 8.9, 8.9, 10.0 s), checked on seeds 2 and 3
CRUISE_SHARE = 0.85
LIGHTS_AHEAD = 3  # lights of its route shown ahead of an emergency vehicle


@dataclass(frozen=True)
class RouteLight:
    """One light on a route: the vehicle reaches its stop line at the end of route edge
    ``arrive`` and has left it once it is on route edge ``leave``."""

    light: str
    movement: str  # the movement it takes there
    arrive: int
    leave: int


def lights_on_route(
    route: Sequence[str], movements: Mapping[tuple[str, str], tuple[str, str]]
) -> list[RouteLight]:
    """The lights of ``route`` in order; ``movements``: (incoming edge, edge after it) ->
    (light, movement)."""
    out: list[RouteLight] = []
    for k in range(len(route) - 1):
        found = movements.get((route[k], route[k + 1]))
        if found is None:
            continue
        light, movement = found
        if out and out[-1].light == light and out[-1].leave == k:
            # the same light's next node over an inner edge: one crossing
            out[-1] = RouteLight(light, out[-1].movement, out[-1].arrive, k + 1)
        else:
            out.append(RouteLight(light, movement, k, k + 1))
    return out


def distance_to(
    light: RouteLight, index: int, left_on_road: float, edge_lengths: Sequence[float]
) -> float:
    """Metres from a vehicle on route edge ``index`` (or on the junction after it), with
    ``left_on_road`` metres left of its lane, to ``light``'s stop line."""
    return left_on_road + sum(edge_lengths[index + 1 : light.arrive + 1])


def travel_time(distance: float, speed: float, top: float, accel: float) -> float:
    """Seconds to cover ``distance`` from ``speed``, accelerating at ``accel`` up to ``top``."""
    top = max(top, speed, 0.1)
    accel = max(accel, 0.1)
    ramp = (top - speed) / accel  # s to reach top speed
    ramp_distance = (speed + top) / 2 * ramp
    if distance <= ramp_distance:  # reaches the line still accelerating
        return (-speed + math.sqrt(speed * speed + 2 * accel * distance)) / accel
    return ramp + (distance - ramp_distance) / top


def arrival_eta(
    distance: float, speed: float, top: float, accel: float, queued: float, red_s: float
) -> float:
    """Seconds until the vehicle reaches the stop line if its green comes as soon as the
    interlock allows (in ``red_s``, 0 while it shows): its own travel, accelerating to
    CRUISE_SHARE of its free speed ``top``; with ``queued`` vehicles standing between it
    and the line (each JAM_M long), no earlier than they take to cross (STARTUP_S, then
    HEADWAY_S each) after that green, or once it has reached the back of their queue."""
    top *= CRUISE_SHARE
    travel = travel_time(distance, speed, top, accel)
    if queued <= 0:
        return max(travel, red_s)
    tail = travel_time(max(0.0, distance - queued * JAM_M), speed, top, accel)
    return max(travel, max(tail, red_s) + STARTUP_S + queued * HEADWAY_S)
