"""What the server tells of emergency vehicles, against what SUMO shows second by second.

A served run is stepped one second at a time. Independently of the server's tracking, each
emergency vehicle's road is read from SUMO every second, and from it each crossing of a light:
when it leaves the light's incoming edge (it is at the stop line) and when it is next on an
edge outside the light (past its last internal lane, and past its inner edges where a light
controls several nodes). Against those: the step events ("approaching", "left") and the ETA
that get_junction_situation gives each second of an approach.

    python -m benchmarks.emergency_tracking [--network PATH] [--seeds 1,2,3] [--horizon 1800]
"""

from __future__ import annotations

import argparse
import re
import statistics
import tempfile
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

from server.live_run import LiveRun
from server.session import prepare
from server.settings import ServerSettings
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.situation import emergency_facts

INGOLSTADT = Path(__file__).resolve().parents[2] / "shared/networks/ingolstadt21"
WARNING_WANTED = 10.0  # s of warning a vehicle must get before a stop line
EVENT = re.compile(r"^(?P<vehicle>\S+) (?P<kind>approaching|left) (?P<light>\S+)$")


@dataclass(frozen=True)
class Crossing:
    vehicle: str
    light: str
    at_line: float  # first second off the light's incoming edge
    cleared: float  # first second on an edge outside the light
    free_since: float  # since when nothing stood between it and this light: entry or last light


@dataclass
class Followed:
    crossings: list[Crossing] = field(default_factory=list)
    events: list[tuple[float, str, str, str]] = field(default_factory=list)  # t, kind, v, light
    etas: list[tuple[float, str, str, float]] = field(default_factory=list)  # t, v, light, eta


def _places(network: NetworkModel) -> tuple[dict[str, str], dict[str, str]]:
    """Roads by light: its incoming edges (edge -> light), and where a vehicle is inside it
    (the internal edges of its nodes, and the inner edges between nodes it controls)."""
    incoming = {e: jid for jid, j in network.junctions.items() for e in j.incoming_edges}
    nodes = {network.edge_to[e]: jid for e, jid in incoming.items()}
    inside = {f":{node}": jid for node, jid in nodes.items()}  # prefix of its internal edges
    for jid, j in network.junctions.items():
        for m in j.movements:
            inside.update({out: jid for out in m.out_edges if incoming.get(out) == jid})
    return incoming, inside


def _inside(road: str, inside: dict[str, str]) -> str | None:
    if road.startswith(":"):  # SUMO names a junction's internal edge :<node>_<index>
        return inside.get(road.rsplit("_", 1)[0])
    return inside.get(road)


def crossings(
    roads: list[tuple[float, str]], incoming: dict[str, str], inside: dict[str, str]
) -> list[tuple[str, float, float]]:
    """(light, at the stop line, cleared) from one vehicle's road each second: a crossing
    starts on the first second inside a light, or off its incoming edge when a second's
    travel skipped the inside, and ends on the first second outside it."""
    out = []
    current: str | None = None  # the light it is inside
    at_line = 0.0
    previous = None
    for t, road in roads:
        here = _inside(road, inside)
        if current is not None and here != current:
            out.append((current, at_line, t))
            current = None
        if current is None:
            if here is not None:
                current, at_line = here, t
            elif previous in incoming and road != previous:
                out.append((incoming[previous], t, t))  # crossed within the second
        previous = road
    return out


def follow(
    network: str, seed: int, horizon: float, serve: bool = False, scenario: str = "emv"
) -> Followed:
    """``serve``: as each vehicle is said to approach a light, hold there the phase that
    frees it until it has left (set_phase with until_left), as a client would."""
    with tempfile.TemporaryDirectory(prefix="lalight-follow-") as out:
        settings = ServerSettings(out_dir=Path(out))
        spec = RunSpec(network=network, scenario=scenario, seed=seed, horizon=horizon)
        run = LiveRun(prepare(spec, settings), settings)
        try:
            return _follow(run, serve)
        finally:
            run.close()


def _serve(run: LiveRun, vehicle: str, light: str) -> None:
    for e in run.get_junction_situation(light).emergency_vehicles:
        if e.vehicle == vehicle and e.freed_by:
            run.set_phase(light, e.freed_by[0], "emergency", "follow", until_left=vehicle)


def _follow(run: LiveRun, serve: bool) -> Followed:
    sim, result = run.sim, Followed()
    incoming, inside = _places(run.network)
    roads: dict[str, list[tuple[float, str]]] = defaultdict(list)
    entered: dict[str, float] = {}
    sumo_id = run.names.sumo_id
    while not sim.done:
        step = run.stepper.step(1, None, lambda: False)
        for text in step.new_events:
            m = EVENT.match(text)
            if m:
                light = sumo_id[m["light"]]
                result.events.append((sim.time, m["kind"], m["vehicle"], light))
                if serve and m["kind"] == "approaching":
                    _serve(run, m["vehicle"], light)
        for v in sorted(sim.emergency_active):
            entered.setdefault(v, sim.time)
            roads[v].append((sim.time, sim.sumo.vehicle.getRoadID(v)))
        lights = {jid for jid in run.network.junctions if sim.emergency_route.approaching(jid)}
        for jid in sorted(lights):
            for e in emergency_facts(sim, run.network.junctions[jid]):
                if e.via is None and e.eta is not None:
                    result.etas.append((sim.time, e.vehicle, jid, e.eta))
    for v, seen in roads.items():
        free = entered[v]
        for light, at_line, cleared in crossings(seen, incoming, inside):
            result.crossings.append(Crossing(v, light, at_line, cleared, free))
            free = cleared
    return result


def check(f: Followed) -> list[str]:
    """What breaks the promises: a "left" before the vehicle cleared the light, two "left"
    for one crossing, an approach told less than WARNING_WANTED s before the stop line
    where the vehicle was free that long before."""
    problems = []
    lefts: dict[tuple[str, str], list[float]] = defaultdict(list)
    approaches: dict[tuple[str, str], list[float]] = defaultdict(list)
    for t, kind, v, light in f.events:
        (lefts if kind == "left" else approaches)[(v, light)].append(t)
    by_pair: dict[tuple[str, str], list[Crossing]] = defaultdict(list)
    for c in f.crossings:
        by_pair[(c.vehicle, c.light)].append(c)
    for pair, cs in by_pair.items():
        told = sorted(lefts.get(pair, []))
        if len(told) > len(cs):
            problems.append(f"{pair}: {len(told)} left events for {len(cs)} crossing(s)")
        for c, t in zip(cs, told, strict=False):
            if t < c.cleared:
                problems.append(f"{pair}: left at t={t:g}, cleared at t={c.cleared:g}")
        said = sorted(approaches.get(pair, []))
        for k, c in enumerate(cs):
            if c.at_line - c.free_since < WARNING_WANTED:
                continue
            if k >= len(said) or said[k] > c.at_line - WARNING_WANTED:
                when = f"t={said[k]:g}" if k < len(said) else "never"
                problems.append(f"{pair}: approaching told {when}, at the line t={c.at_line:g}")
    for pair, told in lefts.items():
        if pair not in by_pair:
            problems.append(f"{pair}: left at t={told[0]:g} without crossing it")
    return problems


def eta_errors(f: Followed) -> list[float]:
    """Reported arrival (time + ETA) minus the real one, for every ETA told on an approach."""
    arrival: dict[tuple[str, str], list[float]] = defaultdict(list)
    for c in f.crossings:
        arrival[(c.vehicle, c.light)].append(c.at_line)
    errors = []
    for t, v, light, eta in f.etas:
        real = next((a for a in arrival.get((v, light), []) if a >= t), None)
        if real is not None:
            errors.append(t + eta - real)
    return errors


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--network", default=str(INGOLSTADT / "ingolstadt21.sumocfg"))
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--horizon", type=float, default=1800.0)
    parser.add_argument(
        "--serve", action="store_true", help="hold each light for each vehicle approaching it"
    )
    args = parser.parse_args()
    errors: list[float] = []
    for seed in [int(s) for s in args.seeds.split(",")]:
        f = follow(args.network, seed, args.horizon, args.serve)
        seed_errors = [abs(e) for e in eta_errors(f)]
        errors += seed_errors
        print(
            f"seed {seed}: {len({c.vehicle for c in f.crossings})} vehicles, "
            f"{len(f.crossings)} crossings, {len(f.events)} events, "
            f"problems: {check(f) or 'none'}; "
            f"|ETA error| median {statistics.median(seed_errors):.1f} s, "
            f"p90 {percentile(seed_errors, 0.9):.1f} s over {len(seed_errors)} ETAs"
        )
    print(
        f"all: |ETA error| median {statistics.median(errors):.1f} s, "
        f"p90 {percentile(errors, 0.9):.1f} s over {len(errors)} ETAs"
    )


if __name__ == "__main__":
    main()
