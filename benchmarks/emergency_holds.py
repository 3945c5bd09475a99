"""Holds against re-holds: the set_phase calls a scripted MCP client needs to serve every
emergency vehicle, and the AEWT it gets.

Both clients serve the same vehicles the same way: between the step events "<vehicle>
approaching <light>" and "<vehicle> left <light>", once the vehicle is SERVE_WITHIN s from
the stop line at the speed limit (``clear_s``: held from further, a green waits for a
vehicle that may be stuck upstream), that light shows the phase that frees the vehicle
(``freed_by`` in get_junction_situation), with right of way where one has it. ``hold`` asks
once per vehicle and light, with ``until_left``; ``rehold`` asks again before every step,
since a plain set_phase lapses when the step ends. The autopilot drives the rest in both.

Each run goes in a process of its own (``run_alone``).

    python -m benchmarks.emergency_holds [--network PATH] [--seeds 1,2,3] [--horizon 1800]
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import sys
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import anyio
from mcp import Client

from benchmarks.emergency_tracking import INGOLSTADT
from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

MODES = ("hold", "rehold")
SERVE_WITHIN = 10.0  # s of clear_s from which a vehicle's light is held for it
EVENT = re.compile(r"^(?P<vehicle>\S+) (?P<kind>approaching|left) (?P<light>\S+)$")


@dataclass(frozen=True)
class Served:
    mode: str
    set_phase_calls: int
    aewt: float
    att: float
    emergency_vehicles: int


async def _freeing_phase(
    c: Client, light: str, vehicle: str, give_way: dict[str, dict[str, list[str]]]
) -> str | None:
    """The phase that frees ``vehicle`` at ``light`` now that it is SERVE_WITHIN s away: the
    first with right of way for it, else the first (a give-way green can leave a vehicle
    standing for the oncoming stream); None while it is further or no phase frees it."""
    reply = await c.call_tool("get_junction_situation", {"junction_id": light, "detail": True})
    for e in reply.structured_content["emergency_vehicles"]:
        if e["vehicle"] != vehicle or not e["freed_by"] or e["clear_s"] > SERVE_WITHIN:
            continue
        if light not in give_way:
            args = {"junction_id": light, "detail": True}
            structure = await c.call_tool("get_signal_phase_structure", args)
            give_way[light] = structure.structured_content["gives_way"]
        own = [p for p in e["freed_by"] if e["movement"] not in give_way[light].get(p, [])]
        return (own or e["freed_by"])[0]
    return None


async def serve(network: str, seed: int, horizon: float, mode: str, out: Path) -> Served:
    spec = RunSpec(network=network, scenario="emv", seed=seed, horizon=horizon)
    server = build_server(spec, ServerSettings(out_dir=out))
    calls = 0
    give_way: dict[str, dict[str, list[str]]] = {}  # light -> phase -> movements giving way
    waiting: set[tuple[str, str]] = set()  # (vehicle, light): approaching, not yet served
    # (vehicle, light): served, not yet left; in the order served, so that at a light with
    # two the newest asks last and wins, as the newest of two holds does
    held: dict[tuple[str, str], None] = {}
    async with Client(server) as c:
        done = False
        while not done:
            again = list(held) if mode == "rehold" else []
            for vehicle, light in again + sorted(waiting):
                phase = await _freeing_phase(c, light, vehicle, give_way)
                if phase is None:
                    continue
                args = {"junction_id": light, "phase_id": phase}
                if mode == "hold":
                    args["until_left"] = vehicle
                await c.call_tool("set_phase", args)
                calls += 1
                waiting.discard((vehicle, light))
                held[(vehicle, light)] = None
            step = (await c.call_tool("step", {"detail": True})).structured_content
            done = step["done"]
            for text in step["new_events"]:
                m = EVENT.match(text)
                if m is None:
                    continue
                pair = (m["vehicle"], m["light"])
                if m["kind"] == "left":
                    waiting.discard(pair)
                    held.pop(pair, None)
                else:
                    waiting.add(pair)
        metrics = (await c.call_tool("get_metrics", {"detail": True})).structured_content
    return Served(mode, calls, metrics["aewt"], metrics["att"], metrics["emergency_vehicles"])


def run_alone(network: str, seed: int, horizon: float, mode: str) -> Served:
    """One run in a process of its own: a later SUMO run of one process can differ from a
    fresh one (where its objects land in memory), and the two clients must be compared on
    equal terms."""
    argv = [sys.executable, "-m", "benchmarks.emergency_holds", "--network", network]
    argv += ["--seeds", str(seed), "--horizon", repr(horizon), "--one", mode]
    done = subprocess.run(argv, capture_output=True, text=True, check=True)
    return Served(**json.loads(done.stdout.strip().splitlines()[-1]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--network", default=str(INGOLSTADT / "ingolstadt21.sumocfg"))
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--horizon", type=float, default=1800.0)
    parser.add_argument("--one", choices=("hold", "rehold"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    if args.one:  # a run of run_alone
        with tempfile.TemporaryDirectory(prefix="lalight-holds-") as out:
            served = anyio.run(serve, args.network, seeds[0], args.horizon, args.one, Path(out))
        print(json.dumps(asdict(served)))
        return
    rows = []
    for seed in seeds:
        hold, rehold = (run_alone(args.network, seed, args.horizon, m) for m in MODES)
        rows.append((hold, rehold))
        ratio = hold.set_phase_calls / max(rehold.set_phase_calls, 1)
        print(
            json.dumps(
                {
                    "seed": seed,
                    "hold": asdict(hold),
                    "rehold": asdict(rehold),
                    "call_ratio": round(ratio, 3),
                }
            )
        )
    calls = [sum(r[k].set_phase_calls for r in rows) for k in (0, 1)]
    print(
        f"set_phase calls hold/rehold {calls[0] / max(calls[1], 1):.3f}; AEWT hold "
        f"{statistics.mean(h.aewt for h, _ in rows):.2f} s, rehold "
        f"{statistics.mean(r.aewt for _, r in rows):.2f} s; ATT hold "
        f"{statistics.mean(h.att for h, _ in rows):.1f} s, rehold "
        f"{statistics.mean(r.att for _, r in rows):.1f} s"
    )


if __name__ == "__main__":
    main()
