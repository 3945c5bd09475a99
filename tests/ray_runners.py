"""Runners for the Ray tests, imported by Ray's worker processes by name."""

from __future__ import annotations

import os
import signal
import threading
from pathlib import Path

from lalight.run_command import run_controller
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.run_summary import RunSummary

MARKERS = "LALIGHT_TEST_KILL_MARKERS"  # a folder shared by the test and its local workers
KILL = "LALIGHT_TEST_KILL"  # "worker" (the default) or "simulation"


def killed_once(spec: RunSpec, controller: str, folder: Path) -> RunSummary:
    """Like ``lalight run``, except that in the first attempt at seed 1 of ``static`` a
    quarter of a second into the simulation, the Ray worker running the task (the parent of
    this simulation process, which dies with it) is killed (SIGKILL); or, with
    $LALIGHT_TEST_KILL=simulation, this process alone."""
    marker = Path(os.environ[MARKERS]) / f"{controller}-seed{spec.seed}"
    if controller == "static" and spec.seed == 1 and not marker.exists():
        victim = os.getpid() if os.environ.get(KILL) == "simulation" else os.getppid()
        marker.write_text(str(victim))
        threading.Timer(0.25, os.kill, (victim, signal.SIGKILL)).start()
    return run_controller(spec, controller, folder)


def where_it_wrote(spec: RunSpec, controller: str, folder: Path) -> RunSummary:
    """Like ``lalight run``, and leaves the folder it was given in a file of the run."""
    summary = run_controller(spec, controller, folder)
    (Path(folder) / "folder.txt").write_text(str(folder))
    return summary
