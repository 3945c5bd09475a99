"""How much green goes to movements that a roadblock has fully closed (not a test).

``python -m benchmarks.blocked_green [--networks three_way,four_way] [--seeds 1,2,3]``

Every simulated second, for each movement whose lanes are all closed by an active roadblock,
a second of green shown to it (read from SUMO's displayed signal state) is wasted: nobody
can discharge. Counted for MaxPressure (in-process) and the rule-based LA-Light agent (over
an in-process MCP server). A phase whose movements are *all* closed getting green is the
acceptance's "green to a fully blocked phase".
"""

from __future__ import annotations

import argparse
import json
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import anyio

from advisors.controller import AdvisorController
from client_examples.agent_loop import AgentConfig
from client_examples.agent_run import run_agent
from client_examples.decision_trace import TraceWriter
from server.app import build_server
from server.live_run import LiveRun
from server.session import Session
from server.settings import ServerSettings
from sumo_runtime.controller_loop import run_to_horizon
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.simulation import Simulation

from .result_file import stamped


@dataclass
class WastedGreen:
    movement_seconds: int = 0  # green seconds shown to fully closed movements
    phase_seconds: int = 0  # green seconds of phases whose every movement is closed
    closed_seconds: int = 0  # seconds in which some movement was fully closed
    notes: list[str] = field(default_factory=list)

    def __call__(self, sim: Simulation) -> None:
        for inc in sim.schedule.active_incidents(sim.time):
            if not inc.blocked_movements:
                continue
            self.closed_seconds += 1
            junction = sim.network.junctions[inc.junction]
            state = sim.sumo.trafficlight.getRedYellowGreenState(inc.junction)
            closed = set(inc.blocked_movements)
            for mid in closed:
                links = junction.movement(mid).links
                if any(state[i] in "Gg" for i in links) and mid not in junction.permissive:
                    self.movement_seconds += 1
            il = sim.interlocks[inc.junction]
            phase = junction.phases[il.phase]
            if il.stage.value == "green" and phase.movements and set(phase.movements) <= closed:
                self.phase_seconds += 1


def max_pressure(network: str, seed: int, tmp: Path) -> WastedGreen:
    prepared = prepare_run(RunSpec(network=network, scenario="rbi", seed=seed), tmp)
    sim = prepared.simulation()
    counter = WastedGreen()
    sim.on_second.append(counter)
    run_to_horizon(sim, AdvisorController("max_pressure", prepared.network))
    return counter


def la_light(network: str, seed: int, tmp: Path) -> WastedGreen:
    counter = WastedGreen()
    spec = RunSpec(network=network, scenario="rbi", seed=seed)
    session = Session(spec, ServerSettings(out_dir=tmp))

    def attach(run: LiveRun) -> None:
        run.sim.on_second.append(counter)

    session.on_load.append(attach)
    server = build_server(spec, session=session, log_level="WARNING")
    anyio.run(run_agent, server, AgentConfig(), None, TraceWriter(None))
    return counter


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.blocked_green")
    parser.add_argument("--networks", default="three_way,four_way")
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    rows = []
    for network in args.networks.split(","):
        for seed in (int(s) for s in args.seeds.split(",")):
            for name, run in (("max_pressure", max_pressure), ("la-light", la_light)):
                c = run(network, seed, Path(tempfile.mkdtemp(prefix="lalight-rbi-")))
                rows.append(
                    {
                        "network": network,
                        "seed": seed,
                        "controller": name,
                        "closed_seconds": c.closed_seconds,
                        "green_to_closed_movements_s": c.movement_seconds,
                        "green_to_fully_blocked_phase_s": c.phase_seconds,
                    }
                )
                print(json.dumps(rows[-1]))
    if args.out:
        Path(args.out).write_text(json.dumps(stamped({"runs": rows}), indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
