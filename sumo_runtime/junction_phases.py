"""A light's movements and green phases, derived from its signal program. Pure.

A movement is an incoming edge plus the direction of its connections (``E1-s``); a phase
is a green state of the program. Links that are green in every state of the program
(typically permissive right turns) are kept as permissive movements and define no phase.
"""

from __future__ import annotations

from .network_model import (
    Junction,
    LaneInfo,
    Link,
    Movement,
    NetworkError,
    NoGreenPhase,
    Phase,
)

GREEN = "Gg"


def _movements(links: dict[int, list[Link]], lanes: dict[str, LaneInfo]) -> list[Movement]:
    grouped: dict[tuple[str, str], list[Link]] = {}
    for link in sorted((x for group in links.values() for x in group), key=lambda x: x.index):
        edge = lanes[link.from_lane].edge
        grouped.setdefault((edge, link.direction), []).append(link)
    return [
        Movement(
            id=f"{edge}-{direction}",
            edge=edge,
            direction=direction,
            lanes=tuple(sorted({x.from_lane for x in group}, key=lambda s: lanes[s].index)),
            out_lanes=tuple(dict.fromkeys(x.to_lane for x in group)),
            out_edges=tuple(dict.fromkeys(lanes[x.to_lane].edge for x in group)),
            links=tuple(dict.fromkeys(x.index for x in group)),
        )
        for (edge, direction), group in grouped.items()
    ]


def _phases(
    greens: list[tuple[str, float]],
    movements: list[Movement],
    green_links,
    always: set[int],
    permissive: tuple[str, ...],
) -> list[Phase]:
    """One phase per distinct green state. A phase serves a movement when it greens all of
    the movement's links; one that greens only some of its lanes would be credited with the
    whole queue and starve the others (ingolstadt21: lane 3 of 104012170 stood red for the
    whole hour under MaxPressure). A movement that no phase greens whole is served wherever
    any of its links is green."""
    whole = {
        m.id for m in movements if any(set(m.links) - always <= green_links(s) for s, _ in greens)
    }
    phases: list[Phase] = []
    seen: set[str] = set()
    for state, duration in greens:
        if state in seen:
            continue
        seen.add(state)
        served = green_links(state) - always
        lit = [m for m in movements if m.id not in permissive and set(m.links) & served]
        given = [m for m in lit if m.id not in whole or set(m.links) - always <= served]
        partly = [m for m in lit if m not in given]
        yielding = [m for m in given if all(state[i] == "g" for i in set(m.links) - always)]
        phases.append(
            Phase(
                index=len(phases),
                state=state,
                duration=duration,
                movements=tuple(m.id for m in given),
                partly=tuple(m.id for m in partly),
                yielding=tuple(m.id for m in yielding),
            )
        )
    return phases


def derive_junction(
    tl_id: str,
    program: tuple[tuple[str, float], ...],
    links: dict[int, list[Link]],
    lanes: dict[str, LaneInfo],
) -> Junction:
    """The junction of light ``tl_id`` under ``program``: its (state, duration) phases."""
    num_links = max(len(s) for s, _ in program) if program else 0
    if not program or num_links <= max(links):
        raise NetworkError(f"traffic light {tl_id}: program states are shorter than its links")
    movements = _movements(links, lanes)

    def green_links(state: str) -> set[int]:
        return {i for i in links if state[i] in GREEN}

    always = set.intersection(*(green_links(s) for s, _ in program))
    permissive = tuple(m.id for m in movements if set(m.links) <= always)
    greens = [
        (state, duration)
        for state, duration in program
        if not any(ch in "yYu" for ch in state) and green_links(state) - always
    ]
    phases = _phases(greens, movements, green_links, always, permissive)
    if not phases:
        raise NoGreenPhase(f"traffic light {tl_id}: its program has no green phase")
    return Junction(tl_id, tuple(movements), tuple(phases), permissive)
