"""One run of a sweep, and running it in a fresh process of its own (libsumo: one
simulation per process). Shared by the local executor (``harness``) and Ray's
(``ray_executor``)."""

from __future__ import annotations

import json
import multiprocessing
import os
import sys
import traceback
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from pathlib import Path

from sumo_runtime.child_process import ctrl_c_held_from_children, die_with_parent, end_workers
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.run_summary import RunSummary
from sumo_runtime.sources import network_name

TIMING_FILE = "bench_timing.json"  # run() does not store its wall time in summary.json
LOG_FILE = "worker.log"  # the worker's stdout/stderr, so SUMO chatter stays off the bar


Runner = Callable[[RunSpec, str, Path], RunSummary]  # (spec, controller, folder)


@dataclass(frozen=True)
class BenchRun:
    """One run of a sweep: a controller on a spec."""

    spec: RunSpec
    controller: str

    @property
    def label(self) -> str:
        return network_name(self.spec.network)

    def folder(self, out_dir: Path) -> Path:
        return (
            Path(out_dir)
            / "runs"
            / self.label
            / self.spec.scenario
            # one's own controller, module:Name: SUMO reads a ":" in a file path as a port
            / self.controller.replace(":", "--")
            / f"seed{self.spec.seed}"
        )


def execute_run(runner: Runner, run: BenchRun, folder: str) -> dict:
    """Run one simulation; never raises, returns the summary or {'error': message}."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    _redirect_output(out / LOG_FILE)
    try:
        summary = runner(run.spec, run.controller, out)
    except Exception as exc:
        traceback.print_exc()  # into worker.log
        return {"error": f"{type(exc).__name__}: {exc}"}
    (out / TIMING_FILE).write_text(json.dumps({"wall_seconds": summary.wall_seconds}))
    return {**summary.as_dict(), "wall_seconds": summary.wall_seconds}


def _redirect_output(path: Path) -> None:
    # At file-descriptor level, so SUMO's C++ output is caught too; the worker is ours alone.
    sys.stdout.flush()
    sys.stderr.flush()
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)


class RunProcessDied(RuntimeError):
    """The process running a simulation died abruptly (a crash in SUMO, a kill)."""


def run_pool() -> ProcessPoolExecutor:
    """A pool of one fresh spawned process, which ends with this one."""
    return ProcessPoolExecutor(
        max_workers=1,
        mp_context=multiprocessing.get_context("spawn"),
        initializer=die_with_parent,
        initargs=(os.getpid(),),
    )


def run_in_child(runner: Runner, run: BenchRun, folder: str) -> dict:
    """``execute_run`` in a fresh process of its own (libsumo: one simulation per process);
    RunProcessDied when that process dies."""
    pool = run_pool()
    try:
        with ctrl_c_held_from_children():
            future = pool.submit(execute_run, runner, run, folder)
        result = future.result()
    except BrokenProcessPool:
        raise RunProcessDied(f"the process running {run.controller} died") from None
    except BaseException:  # an interrupt: the run is not waited for
        end_workers(pool)
        raise
    pool.shutdown(wait=True)
    return result
