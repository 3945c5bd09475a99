"""A richer phase set for ``--phases pairs``: besides a light's own program, every useful
conflict-free combination of its movements, derived from the network's own conflict matrix, as
dual-ring controllers combine them (opposing throughs, opposing lefts, an approach's through with
its own left, with the right turns that cross none of them).

Pure: a junction derived from its program and its conflict matrix in, green states out.
- Movements that share a lane are one group (a through+right lane cannot let the through go
  and hold the right), so a group is green whole or not at all.
- A phase is a maximal set of through and left groups none of whose links conflicts with
  another's: adding any further one would cross or merge with one already green (on a cross:
  the opposing throughs, the opposing lefts, each approach's through with its left). Then every
  right turn (and U-turn) that conflicts with none of them is green too. Right turns do not
  define phases: on their own they would add odd sets (every approach's right at once).
- Every green is a full green (G): nothing in a generated phase yields to anything, so a left
  turn goes with its opposing through only where the matrix says they do not conflict.
- Links no movement covers (a pedestrian crossing, a bicycle lane) stay red in generated
  phases, whose conflicts with them are not read; the program's phases, which stay, serve them.
- A light with one green phase in its program, with no conflict rows in the file, or whose
  program gives two conflicting links priority green at once (the file's matrix and program
  disagree) keeps its program, unchecked as under ``--phases program``: there is nothing to
  combine, or nothing to combine safely.
- The program's own phases stay (a permitted left, giving way to the oncoming through, moves
  traffic that no conflict-free phase can: without them ingolstadt21's gneJ257 and 243641585,
  joined by 12 m links, gridlocked under MaxPressure). A phase is left out when another serves
  each of its movements with at least its right of way (a program phase a pair extends by the
  right turns that cross nothing, a generated phase a program phase extends by a permitted
  turn).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace

from .conflicts import ConflictMatrix
from .interlock import conflicting_greens
from .junction_phases import derive_junction
from .network_model import Junction, NetworkModel, Phase

MAX_PHASES = 16  # more maximal sets than this (a cluster of several nodes): the largest ones


def with_pair_phases(network: NetworkModel, conflicts: ConflictMatrix) -> NetworkModel:
    """``network`` with each light's phase set made richer: its program's green phases and its
    conflict-free pairs, less every phase another one dominates (each with the mean green time
    of its own program as its duration, what ``static`` and ``fixed_time`` hold it for), and
    the conflict matrix the interlock checks them against."""
    junctions, checked = {}, {}
    for tl, j in network.junctions.items():
        foes = conflicts.of(tl)
        if (
            len(j.phases) < 2
            or not foes
            or any(conflicting_greens(p.state, foes) for p in j.phases)
        ):
            junctions[tl], checked[tl] = j, {}  # as under --phases program
            continue
        links = network.signal_links[tl]
        green = sum(p.duration for p in j.phases) / len(j.phases)
        states = [p.state for p in j.phases]
        states += [s for s in pair_states(j, conflicts.of(tl), len(states[0])) if s not in states]
        both = derive_junction(tl, tuple((s, green) for s in states), links, network.lanes)
        kept = tuple(
            (p.state, green)
            for p in both.phases
            if not any(q is not p and _dominates(q, p) for q in both.phases)
        )
        junctions[tl], checked[tl] = derive_junction(tl, kept, links, network.lanes), foes
    return replace(network, junctions=junctions, conflicts=checked)


def _dominates(a: Phase, b: Phase) -> bool:
    """``a`` serves every movement of ``b`` with at least its right of way, and more (or the
    same and comes first): ``b`` adds nothing to choose."""
    if not set(b.movements) <= set(a.movements):
        return False
    if any(m in a.yielding and m not in b.yielding for m in b.movements):
        return False
    return set(a.movements) != set(b.movements) or a.index < b.index


def movement_groups(junction: Junction) -> list[tuple[str, ...]]:
    """Movements (permissive ones included) joined where they share a lane, in program order."""
    groups: list[list[str]] = []
    lanes_of: list[set[str]] = []
    for m in junction.movements:
        touching = [k for k, lanes in enumerate(lanes_of) if lanes & set(m.lanes)]
        merged, lanes = [m.id], set(m.lanes)
        for k in reversed(touching):
            merged = groups.pop(k) + merged
            lanes |= lanes_of.pop(k)
        groups.insert(touching[0] if touching else len(groups), merged)
        lanes_of.insert(touching[0] if touching else len(lanes_of), lanes)
    return [tuple(g) for g in groups]


def pair_states(
    junction: Junction, foes: Mapping[int, frozenset[int]], num_links: int
) -> list[str]:
    """The green states of the light's conflict-free phases, in program order of their first
    movement (``num_links``: the length of its program's states)."""
    groups = movement_groups(junction)
    links = [sorted({i for mid in g for i in junction.movement(mid).links}) for g in groups]
    turns = [all(junction.movement(mid).direction in "rt" for mid in g) for g in groups]
    core = [g for g in range(len(groups)) if not turns[g]] or list(range(len(groups)))
    compatible = {
        a: {b for b in core if b != a and not _conflict(links[a], links[b], foes)} for a in core
    }
    sets = _maximal_sets(compatible)
    if len(sets) > MAX_PHASES:  # keep the sets serving the most links, each group in one
        size = {c: sum(len(links[g]) for g in c) for c in sets}
        kept = sorted(sets, key=lambda c: (-size[c], sorted(c)))[:MAX_PHASES]
        for g in core:
            if not any(g in c for c in kept):
                kept.append(max((c for c in sets if g in c), key=lambda c: size[c]))
        sets = kept
    states = []
    for chosen in sorted(sets, key=lambda c: sorted(c)):
        green = {i for g in chosen for i in links[g]}
        for g in range(len(groups)):  # the right turns (and U-turns) that conflict with none
            if g not in chosen and turns[g] and not _conflict(links[g], sorted(green), foes):
                green |= set(links[g])
        state = "".join("G" if i in green else "r" for i in range(num_links))
        if state not in states:
            states.append(state)
    return states


def _conflict(a: Sequence[int], b: Sequence[int], foes: Mapping[int, frozenset[int]]) -> bool:
    return any(foes.get(i, frozenset()) & set(b) for i in a)


def _maximal_sets(compatible: Mapping[int, set[int]]) -> list[frozenset[int]]:
    """Every maximal set of pairwise compatible groups (Bron-Kerbosch with a pivot)."""
    found: list[frozenset[int]] = []

    def extend(chosen: set[int], candidates: set[int], excluded: set[int]) -> None:
        if not candidates and not excluded:
            found.append(frozenset(chosen))
            return
        pivot = max(candidates | excluded, key=lambda v: len(compatible[v] & candidates))
        for v in sorted(candidates - compatible[pivot]):
            extend(chosen | {v}, candidates & compatible[v], excluded & compatible[v])
            candidates = candidates - {v}
            excluded = excluded | {v}

    extend(set(), set(compatible), set())
    return found
