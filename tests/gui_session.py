"""Run by tests/test_sumo_gui.py under xvfb-run: what a sumo-gui user meets in one process
(a server's life): a closed window, a next run, a scenario SUMO cannot load."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.simulation import Simulation, SimulationError


def main(out: Path) -> None:
    prepared = prepare_run(RunSpec(horizon=300), out / "closed")
    sim = prepared.simulation(gui=True)
    sim.start()
    sim.step(5)
    subprocess.run(["pkill", "-f", str(out / "closed")], check=True)  # the window closes
    try:
        sim.step(295)
    except SimulationError as exc:
        print("step:", exc)
    try:
        sim.close()
    except SimulationError as exc:
        print("close:", exc)
    with prepare_run(RunSpec(horizon=60), out / "next").simulation(gui=True) as again:
        again.step(60)
        print("next run vehicles:", again.close().vehicles)
    bad = out / "bad.add.xml"
    bad.write_text("<additional><nonsense</additional>")
    p = prepare_run(RunSpec(horizon=60), out / "bad")
    broken = Simulation(p.network, p.schedule, p.spec, p.route_files, p.out_dir, [bad], gui=True)
    try:
        broken.start()
    except SimulationError as exc:
        print("load:", exc)


if __name__ == "__main__":
    main(Path(sys.argv[1]))
