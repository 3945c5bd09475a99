"""The benchmark sweep: every network × scenario × controller × seed.

libsumo holds one simulation per process, and a crash inside SUMO takes its process
down, so every run gets a fresh spawned worker process of its own (a single-worker
ProcessPoolExecutor per run; at most ``jobs`` at a time). A worker that dies only fails
its own run. ``max_tasks_per_child`` is avoided on purpose: on Python 3.11 it can
deadlock a pool with queued work (CPython gh-115634).

Layout under ``out_dir``::

    runs/<network>/<scenario>/<controller>/seed<k>/   one run (summary.json, tripinfo, ...)
    results.csv  tables.md  <scenario>_<metric>.png  sweep.json
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import sys
import time
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, replace
from datetime import UTC, datetime
from pathlib import Path

from tqdm import tqdm

from sumo_runtime.child_process import ctrl_c_held_from_children, end_workers
from sumo_runtime.errors import InputError
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.run_summary import SUMMARY_FILE, RunSummary
from sumo_runtime.sources import network_name

from .bench_run import (
    TIMING_FILE,
    BenchRun,
    Runner,
    execute_run,
    run_pool,
)
from .sweep_csv import COLUMNS, TIMING_COLUMNS, write_csv
from .tables import render_tables

EXECUTORS = ("local", "ray")
STATUSES = ("ran", "resumed", "failed")
OUTPUT_FILES = ("results.csv", "timings.csv", "tables.md", "sweep.json")  # of the sweep whole
LOCK_FILE = "sweep.lock"  # held (flock) by the one process running a sweep in this folder


def check_networks(networks: Sequence[str]) -> None:
    """Raise ValueError naming the valid choices for a network that cannot be run."""
    from sumo_runtime.scenarios import bundled_names

    if not networks:
        raise InputError("no network given")
    bundled = bundled_names()
    for n in networks:
        if n in bundled:
            continue
        if not n.endswith(".sumocfg"):
            raise InputError(
                f"unknown network {n!r}; valid: {', '.join(bundled)} or a .sumocfg file"
            )
        if not Path(n).is_file():
            raise InputError(f"network configuration not found: {n}")
    labels = [network_name(n) for n in networks]
    if len(set(labels)) != len(labels):
        raise InputError(f"two networks share a name, their run folders would clash: {labels}")


def plan(
    networks: Sequence[str],
    scenarios: Sequence[str],
    controllers: Sequence[str],
    seeds: Sequence[int],
    base: RunSpec,
) -> list[BenchRun]:
    """Every combination, on ``base``'s horizon and timings; RunSpecError for a bad scenario
    or seed."""
    for label, values in (("scenario", scenarios), ("controller", controllers), ("seed", seeds)):
        if not values:
            raise InputError(f"no {label} given")
    return [
        BenchRun(replace(base, network=n, routes=(), scenario=s, seed=int(k)), c)
        for n in networks
        for s in scenarios
        for c in controllers
        for k in seeds
    ]


# --- resume -------------------------------------------------------------------------------


def load_done(run: BenchRun, out_dir: Path) -> dict | None:
    """The stored summary of a finished run of exactly ``run`` (its whole spec), or None."""
    folder = run.folder(out_dir)
    try:
        summary = RunSummary.read(folder / SUMMARY_FILE)
    except (OSError, ValueError):
        return None
    if summary.spec != run.spec or summary.controller != run.controller:
        return None
    try:
        wall = json.loads((folder / TIMING_FILE).read_text())["wall_seconds"]
    except (OSError, ValueError, KeyError, TypeError):
        wall = ""
    return {**summary.as_dict(), "wall_seconds": wall}


# --- scheduling ---------------------------------------------------------------------------


def _outcome(future: Future) -> dict:
    try:
        return future.result()
    except BrokenProcessPool:
        return {"error": "worker process died abruptly (crash or kill); see worker.log if any"}
    except Exception as exc:  # e.g. the result could not be sent back
        return {"error": f"{type(exc).__name__}: {exc}"}


def execute_all(
    runs: Iterable[BenchRun],
    out_dir: Path,
    jobs: int,
    runner: Runner,
    on_done: Callable[[BenchRun, dict], None],
) -> None:
    """Run ``runs``, at most ``jobs`` at a time, each in a fresh spawned process."""
    queue = deque(runs)
    in_flight: dict[Future, tuple[BenchRun, ProcessPoolExecutor]] = {}
    try:
        while queue or in_flight:
            while queue and len(in_flight) < jobs:
                spec = queue.popleft()
                pool = run_pool()
                with ctrl_c_held_from_children():  # the process starts at the submit
                    future = pool.submit(execute_run, runner, spec, str(spec.folder(out_dir)))
                in_flight[future] = (spec, pool)
            done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
            for future in done:
                spec, pool = in_flight.pop(future)
                pool.shutdown(wait=True)
                on_done(spec, _outcome(future))
    finally:
        for _, pool in in_flight.values():  # only left over on an interrupt
            end_workers(pool)


# --- rows and outputs ---------------------------------------------------------------------


def make_row(run: BenchRun, status: str, data: dict) -> dict:
    row = {c: data.get(c, "") for c in (*COLUMNS, "wall_seconds")}
    row.update(
        network=run.label,
        scenario=run.spec.scenario,
        controller=run.controller,
        seed=run.spec.seed,
        horizon=run.spec.horizon,
        timing=run.spec.timing,
        phases=run.spec.phases,
        status=status,
        error=data.get("error", ""),
    )
    return row


def sort_key(row: dict) -> tuple:
    return (row["network"], row["scenario"], row["controller"], int(row["seed"]))


def failed_rows(rows: Iterable[dict]) -> list[dict]:
    return [r for r in rows if r["status"] == "failed"]


def write_outputs(
    rows: list[dict], sweep: dict, wall: float, command: Sequence[str] | None
) -> None:
    from .charts import write_charts  # matplotlib is slow to import; workers never need it

    out = Path(sweep["out_dir"])
    labels = [network_name(n) for n in sweep["networks"]]
    scenarios, controllers = sweep["scenarios"], sweep["controllers"]
    write_csv(rows, out / "results.csv")
    write_csv(rows, out / "timings.csv", TIMING_COLUMNS)
    text = render_tables(rows, sweep["seeds"], sweep["horizon"], labels, scenarios, controllers)
    (out / "tables.md").write_text(text)
    write_charts(rows, out, labels, scenarios, controllers)
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    record = {
        "wall_seconds": round(wall, 2),
        "finished_at": datetime.now(UTC).isoformat(timespec="seconds"),
        "arguments": sweep,
        "command": list(command) if command is not None else None,
        "runs": len(rows),
        **counts,
        "failures": [
            {k: r[k] for k in ("network", "scenario", "controller", "seed", "error")}
            for r in failed_rows(rows)
        ],
    }
    (out / "sweep.json").write_text(json.dumps(record, indent=1))


def run_sweep(
    networks: Sequence[str],
    scenarios: Sequence[str],
    controllers: Sequence[str],
    seeds: Sequence[int],
    base: RunSpec,
    jobs: int,
    out_dir: Path | str,
    runner: Runner,
    progress: bool = True,
    command: Sequence[str] | None = None,
    executor: str = "local",
    ray_address: str | None = None,
) -> list[dict]:
    """Run (or resume) the whole sweep and write its outputs; returns the sorted rows.

    ``executor``: "local" (a spawned process per run on this machine, at most ``jobs`` at
    once) or "ray" (a Ray task per run; see ``benchmarks.ray_executor``), with the same
    folder layout and the same results.

    ``runner`` runs one controller on one spec into a folder (``lalight bench`` passes
    ``lalight.run_command.run_controller``); it must be importable by name, as each run is
    a spawned process. Each row has a ``status``: 'ran' (executed now), 'resumed' (summary
    reused) or 'failed' (``error`` says why). Failures do not stop the sweep; callers
    decide the exit status from them (see ``failed_rows``).
    """
    if jobs < 1:
        raise InputError(f"jobs must be >= 1, got {jobs}")
    if executor not in EXECUTORS:
        raise InputError(f"unknown executor {executor!r}; valid: {', '.join(EXECUTORS)}")
    check_networks(networks)
    runs = plan(networks, scenarios, controllers, seeds, base)
    sweep = {
        "networks": list(networks),
        "scenarios": list(scenarios),
        "controllers": list(controllers),
        "seeds": [int(s) for s in seeds],
        **{
            k: v
            for k, v in asdict(base).items()
            if k not in ("network", "routes", "scenario", "seed")
        },
        "jobs": int(jobs),
        "executor": executor,
        "out_dir": str(out_dir),
    }
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if executor == "ray":
        from .ray_executor import execute_all_ray, ray_module

        ray_module()  # a missing extra stops the sweep before anything runs

        def execute(pending, out_dir, jobs, runner, on_done) -> None:
            execute_all_ray(pending, out_dir, jobs, runner, on_done, ray_address)
    else:
        execute = execute_all
    with sweep_lock(out):
        return _run_locked(runs, sweep, out, jobs, runner, progress, command, execute)


@contextlib.contextmanager
def sweep_lock(out: Path) -> Iterator[None]:
    """One writer per sweep folder. The lock is the kernel's (flock), so a sweep that was
    killed leaves a stale lock file that the next sweep simply takes over; a sweep that ends
    removes it."""
    path = out / LOCK_FILE
    while True:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            owner = os.pread(fd, 32, 0).decode(errors="replace").strip() or "another process"
            os.close(fd)
            raise InputError(
                f"the sweep folder {out} is in use by process {owner}; wait for it to finish "
                "or choose another --out"
            ) from None
        if path.exists() and os.fstat(fd).st_ino == path.stat().st_ino:
            break
        os.close(fd)  # locked a file its sweep removed as it ended: the folder's own is new
    try:
        os.ftruncate(fd, 0)
        os.pwrite(fd, f"{os.getpid()}\n".encode(), 0)
        yield
    finally:
        path.unlink(missing_ok=True)  # while still held: the next sweep makes its own
        os.close(fd)  # releases the lock


def _run_locked(
    runs: list[BenchRun],
    sweep: dict,
    out: Path,
    jobs: int,
    runner: Runner,
    progress: bool,
    command: Sequence[str] | None,
    execute: Callable[..., None],
) -> list[dict]:
    started = time.perf_counter()
    results: dict[BenchRun, dict] = {}
    bar = tqdm(total=len(runs), file=sys.stderr, disable=not progress, unit="run", desc="bench")
    pending = []
    for run in runs:
        summary = load_done(run, out)
        if summary is not None:
            results[run] = make_row(run, "resumed", summary)
            bar.update()
            continue
        # a stale or mismatched summary must not survive a rerun that then fails
        (run.folder(out) / SUMMARY_FILE).unlink(missing_ok=True)
        pending.append(run)

    if pending:  # the tables of the sweep before no longer describe the folders
        for name in OUTPUT_FILES:
            (out / name).unlink(missing_ok=True)

    def finished(run: BenchRun, outcome: dict) -> None:
        results[run] = make_row(run, "failed" if "error" in outcome else "ran", outcome)
        bar.update()
        failed = len(failed_rows(results.values()))
        if failed:
            bar.set_postfix(failed=failed)

    try:
        execute(pending, out, jobs, runner, finished)
    finally:  # after an interrupt too: the runs that are done, as their folders hold them
        bar.close()
        rows = sorted(results.values(), key=sort_key)
        write_outputs(rows, sweep, time.perf_counter() - started, command)
    return rows
