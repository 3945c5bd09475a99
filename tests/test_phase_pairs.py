"""``--phases pairs``: conflict-free phases from the network's conflict matrix, and a monitor
that checks what SUMO really shows.

The monitor is independent of the code under test: it reads the conflicts from SUMO itself at
run time (``lane.getInternalFoes`` of each link's internal lanes), not from the network file
that ``sumo_runtime.conflicts`` parses, and it reads the signal states SUMO displays.
"""

from __future__ import annotations

import argparse
import random
from dataclasses import replace
from pathlib import Path

import pytest

from sumo_runtime.conflicts import ConflictMatrix, load_conflicts
from sumo_runtime.interlock import InterlockConfig, SignalInterlock, conflicting_greens
from sumo_runtime.network_file import load_network
from sumo_runtime.network_model import NetworkError
from sumo_runtime.phase_pairs import movement_groups, pair_states, with_pair_phases
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec, add_run_arguments, from_args
from sumo_runtime.sources import resolve_network

from .conftest import REAL_NETWORKS, needs_shared, shared_config

REQUESTS = 10_000
FAST = InterlockConfig(min_green=1)  # switches as often as the interlock lets it


def sumo_conflicts(sumo, lights) -> dict[str, dict[int, set[int]]]:
    """Per light, signal index -> the indices whose paths through the junction cross or merge
    with its own, as SUMO computed them: ``lane.getInternalFoes`` of each link's internal
    lanes. Left out: links from one incoming edge, and pairs into different lanes of one exit
    that SUMO lists one way only and whose right of way (``lane.getFoes``) does not relate
    them (paths that touch but do not cross, which SUMO's own programs green together)."""
    found: dict[str, dict[int, set[int]]] = {}
    for tl in lights:
        lanes_of: dict[int, set[str]] = {}  # signal index -> its internal lanes
        ends: dict[int, tuple[str, str]] = {}  # signal index -> (incoming lane, exit lane)
        for index, group in enumerate(sumo.trafficlight.getControlledLinks(tl)):
            for incoming, outgoing, via in group:
                ends[index] = (incoming, outgoing)
                lane, seen = via, lanes_of.setdefault(index, set())
                while lane.startswith(":") and lane not in seen:  # the link's internal chain
                    seen.add(lane)
                    nxt = [x[0] for x in sumo.lane.getLinks(lane) if x[0].startswith(":")]
                    lane = nxt[0] if nxt else ""
        owner = {lane: i for i, lanes in lanes_of.items() for lane in lanes}
        listed = {
            (i, owner[foe])
            for i, lanes in lanes_of.items()
            for lane in lanes
            for foe in sumo.lane.getInternalFoes(lane)
            if owner.get(foe, i) != i
        }
        edge = sumo.lane.getEdgeID
        table = found.setdefault(tl, {})
        for i, j in listed:
            (in_i, out_i), (in_j, out_j) = ends[i], ends[j]
            if edge(in_i) == edge(in_j):
                continue
            touching = out_i != out_j and edge(out_i) == edge(out_j) and (j, i) not in listed
            yields = in_j in sumo.lane.getFoes(in_i, out_i) or in_i in sumo.lane.getFoes(
                in_j, out_j
            )
            if touching and not yields:
                continue
            table.setdefault(i, set()).add(j)
            table.setdefault(j, set()).add(i)
    return found


def shown_conflicts(sumo, conflicts) -> list[tuple[str, str, int, int]]:
    """(light, state, i, j) for every pair of conflicting links SUMO shows priority green (G) at
    once; a give-way green (g) yields to the other by SUMO's right of way."""
    bad = []
    for tl, table in conflicts.items():
        state = sumo.trafficlight.getRedYellowGreenState(tl)
        for i, foes in table.items():
            for j in foes:
                if i < j and state[i] == "G" and state[j] == "G":
                    bad.append((tl, state, i, j))
    return bad


def random_requests(prepared, seed: int) -> tuple[int, list[tuple[str, str, int, int]]]:
    """Random phase requests at every light each second until REQUESTS were made; every
    conflicting green the monitor saw."""
    rng = random.Random(seed)
    seen: list[tuple[str, str, int, int]] = []
    made = 0
    with prepared.simulation() as sim:
        monitor = sumo_conflicts(sim.sumo, list(prepared.network.junctions))
        while made < REQUESTS and sim.time < prepared.spec.horizon - 1:
            for jid, j in prepared.network.junctions.items():
                sim.request_phase(jid, rng.randrange(len(j.phases)))
                made += 1
            sim.step(1)
            seen += shown_conflicts(sim.sumo, monitor)
    return made, seen


@pytest.mark.parametrize("name", REAL_NETWORKS)
def test_no_conflicting_green_in_random_requests(name, tmp_path) -> None:
    if not shared_config(name).is_file():
        pytest.skip(f"../shared/networks/{name} is not present")
    lights = len(resolve_network(str(shared_config(name))).model().junctions)
    horizon = REQUESTS // lights + 2  # a request at every light each second
    spec = RunSpec(str(shared_config(name)), phases="pairs", horizon=horizon, interlock=FAST)
    prepared = prepare_run(spec, tmp_path)
    made, seen = random_requests(prepared, seed=1)
    assert made >= REQUESTS
    assert seen == []


@needs_shared("grid4x4")
def test_monitor_finds_the_greens_of_a_wrong_conflict_matrix(tmp_path) -> None:
    spec = RunSpec(str(shared_config("grid4x4")), phases="pairs", horizon=600, interlock=FAST)
    prepared = prepare_run(spec, tmp_path)
    source = resolve_network(spec.network)
    program, true = source.model(), load_conflicts(source.net_file)
    # as if left turns crossed nothing: they join the opposing throughs
    lefts = {
        tl: {i for m in j.movements if m.direction == "l" for i in m.links}
        for tl, j in program.junctions.items()
    }
    wrong = ConflictMatrix(
        {
            tl: {
                i: frozenset() if i in lefts[tl] else frozenset(foes - lefts[tl])
                for i, foes in table.items()
            }
            for tl, table in true.foes.items()
        }
    )
    wrong = with_pair_phases(program, wrong)
    made, seen = random_requests(replace(prepared, network=wrong), seed=1)
    assert made > 0
    assert seen, "the monitor missed the greens a wrong matrix lets through"


def test_four_way_pairs_are_the_dual_ring_phases() -> None:
    network = resolve_network("four_way").model("pairs")
    j = network.junctions[next(iter(network.junctions))]
    phases = {frozenset(p.movements) for p in j.phases}
    approaches = sorted(j.incoming_edges)
    opposite = {}
    for edge in approaches:  # the opposing approach: whose through crosses none of this one
        for other in approaches:
            if other != edge and any(frozenset({f"{edge}-s", f"{other}-s"}) <= p for p in phases):
                opposite[edge] = other
    assert len(opposite) == 4 and j.permissive == ()
    for edge, other in opposite.items():
        assert any(frozenset({f"{edge}-l", f"{other}-l"}) <= p for p in phases)
        assert any(frozenset({f"{edge}-s", f"{edge}-l"}) <= p for p in phases)
    # the program's phases stay, with their right turns that give way ("g")
    program = resolve_network("four_way").model().junctions[j.id]
    for old in program.phases:
        assert old.state in {p.state for p in j.phases}
    # besides: a through with the left that enters another lane of its exit
    conflicts = network.conflicts[j.id]
    for p in j.phases:
        priority = {i for i, ch in enumerate(p.state) if ch == "G"}
        assert not any(conflicts.get(i, frozenset()) & priority for i in priority)
        if "g" in p.state:
            continue
        green = priority
        for group in movement_groups(j):  # maximal: a group it leaves red conflicts with it
            links = {i for mid in group for i in j.movement(mid).links}
            if not links <= green:
                assert any(conflicts.get(i, frozenset()) & green for i in links), (p, group)


def test_movements_sharing_a_lane_are_one_group() -> None:
    j = next(iter(resolve_network("four_way").model().junctions.values()))
    groups = movement_groups(j)
    shared = [g for g in groups if len(g) > 1]
    # four_way's third lane is through+right: each approach's s and r go together
    assert len(shared) == 4
    assert all({m.rsplit("-", 1)[1] for m in g} == {"s", "r"} for g in shared)
    assert sorted(m for g in groups for m in g) == sorted(m.id for m in j.movements)


def test_pair_states_cover_every_movement_and_no_more_without_conflicts() -> None:
    source = resolve_network("four_way")
    program = source.model()
    j = next(iter(program.junctions.values()))
    width = len(j.phases[0].state)
    states = pair_states(j, load_conflicts(source.net_file).of(j.id), width)
    for m in j.movements:
        assert any(all(s[i] == "G" for i in m.links) for s in states), m.id
    # with nothing conflicting, one phase greens everything
    assert pair_states(j, {}, width) == ["G" * width]


def test_interlock_refuses_a_green_of_conflicting_links() -> None:
    config = InterlockConfig()
    with pytest.raises(ValueError, match="P2 .* gives links 0 and 2, which conflict, priority"):
        SignalInterlock(["GrrG", "GrGr"], config, conflicts={0: frozenset({2}), 2: frozenset({0})})
    # a program with the same states but no matrix, or a matrix they respect, is accepted
    SignalInterlock(["GrrG", "GrGr"], config)
    SignalInterlock(["GrrG", "rrGr"], config, conflicts={0: frozenset({2}), 2: frozenset({0})})


def test_pairs_run_spec_round_trips_and_reports() -> None:
    parser = argparse.ArgumentParser()
    add_run_arguments(parser)
    spec = RunSpec("four_way", phases="pairs", timing="resco")
    assert from_args(parser.parse_args(spec.to_argv())) == spec
    assert "--phases" not in RunSpec("four_way").to_argv()


def sumo_samples() -> list[Path]:
    """The networks with traffic lights that SUMO's own distribution ships (tools/)."""
    import sumo

    tools = Path(sumo.SUMO_HOME) / "tools"
    return sorted(p for p in tools.rglob("*.net.xml") if b"<tlLogic" in p.read_bytes())


def test_every_sumo_sample_network_loads_with_pairs_and_stays_conflict_free() -> None:
    samples = sumo_samples()
    assert len(samples) >= 10
    for path in samples:
        try:
            network = load_network(path)
        except NetworkError:
            continue  # no light controls a car lane
        pairs = with_pair_phases(network, load_conflicts(path))
        for tl, j in pairs.junctions.items():
            for p in j.phases:
                assert not conflicting_greens(p.state, pairs.conflicts[tl]), (path, tl, p)


def test_the_matrix_is_sumos_on_a_network_with_pedestrian_crossings() -> None:
    import libsumo

    path = next(
        p
        for p in sumo_samples()
        if p.name == "rilsa1.net.xml" and b'function="crossing"' in p.read_bytes()
    )
    network = load_network(path)
    matrix = load_conflicts(path)
    pairs = with_pair_phases(network, matrix)
    libsumo.start(["sumo", "-n", str(path), "--no-step-log", "true", "--no-warnings", "true"])
    try:
        monitor = sumo_conflicts(libsumo, list(network.junctions))
        crossings = {
            tl: {
                i
                for i, group in enumerate(libsumo.trafficlight.getControlledLinks(tl))
                if group and group[0][0].startswith(":")  # from a walking area
            }
            for tl in network.junctions
        }
    finally:
        libsumo.close()
    assert all(crossings.values())
    for tl in network.junctions:
        listed = {(i, j) for i, foes in matrix.of(tl).items() for j in foes}
        seen = {(i, j) for i, foes in monitor[tl].items() for j in foes}
        assert listed and listed <= seen, tl  # the file's rows, numbered as SUMO numbers them
        program = {p.state for p in network.junctions[tl].phases}
        for p in pairs.junctions[tl].phases:
            if p.state in program:
                continue
            assert all(p.state[i] == "r" for i in crossings[tl]), p.state  # crossings stay red
            major = [i for i, ch in enumerate(p.state) if ch == "G"]
            assert not any(j in monitor[tl].get(i, ()) for i in major for j in major), p.state
