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

import csv
import json
import multiprocessing
import os
import sys
import time
import traceback
from collections import deque
from collections.abc import Callable, Iterable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import asdict, dataclass
from datetime import UTC, datetime
from pathlib import Path

from tqdm import tqdm

from .tables import render_tables

COLUMNS: tuple[str, ...] = (
    "network",
    "scenario",
    "controller",
    "seed",
    "horizon",
    "status",
    "att",
    "awt",
    "aett",
    "aewt",
    "vehicles",
    "emergency_vehicles",
    "finished",
    "unfinished",
    "stuck_vehicles",
    "stuck_emergency",
    "longest_stop",
    "stuck_share",
    "junctions",
    "incidents",
    "sensor_outage_share",
    "synthetic_network",
    "wall_seconds",
    "error",
)
STATUSES = ("ran", "resumed", "failed")
SUMMARY_FILE = "summary.json"
TIMING_FILE = "bench_timing.json"  # run() does not store its wall time in summary.json
LOG_FILE = "worker.log"  # the worker's stdout/stderr, so SUMO chatter stays off the bar


@dataclass(frozen=True)
class RunSpec:
    network: str  # as ``lalight run --network`` takes it: a bundled name or a .sumocfg
    scenario: str
    controller: str
    seed: int
    horizon: float

    @property
    def label(self) -> str:
        return network_label(self.network)

    def folder(self, out_dir: Path) -> Path:
        return (
            Path(out_dir)
            / "runs"
            / self.label
            / self.scenario
            / self.controller
            / f"seed{self.seed}"
        )


def network_label(network: str) -> str:
    """The name a run reports for its network (the file stem for a .sumocfg path)."""
    name = Path(network).name
    for suffix in (".sumocfg", ".net.xml"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return network


def validate_names(
    networks: Sequence[str], scenarios: Sequence[str], controllers: Sequence[str]
) -> None:
    """Raise ValueError naming the valid choices for any unknown name."""
    from lalight.controllers import controller_names
    from sumo_runtime.events import SCENARIOS_HELP, parse_scenario
    from sumo_runtime.scenarios import bundled_names

    for label, values in (
        ("network", networks),
        ("scenario", scenarios),
        ("controller", controllers),
    ):
        if not values:
            raise ValueError(f"no {label} given")
    bundled = bundled_names()
    for n in networks:
        if n in bundled:
            continue
        if not n.endswith(".sumocfg"):
            raise ValueError(
                f"unknown network {n!r}; valid: {', '.join(bundled)} or a .sumocfg file"
            )
        if not Path(n).is_file():
            raise ValueError(f"network configuration not found: {n}")
    labels = [network_label(n) for n in networks]
    if len(set(labels)) != len(labels):
        raise ValueError(f"two networks share a name, their run folders would clash: {labels}")
    for s in scenarios:
        try:
            parse_scenario(s)
        except ValueError:
            raise ValueError(f"unknown scenario {s!r}; valid: {SCENARIOS_HELP}") from None
    valid = controller_names()
    for c in controllers:
        if c not in valid:
            raise ValueError(f"unknown controller {c!r}; valid: {', '.join(valid)}")


def plan(
    networks: Sequence[str],
    scenarios: Sequence[str],
    controllers: Sequence[str],
    seeds: Sequence[int],
    horizon: float,
) -> list[RunSpec]:
    return [
        RunSpec(n, s, c, int(k), float(horizon))
        for n in networks
        for s in scenarios
        for c in controllers
        for k in seeds
    ]


# --- one run, inside the worker process -------------------------------------------------


def execute_run(spec: RunSpec, folder: str) -> dict:
    """Run one simulation; never raises, returns the summary or {'error': message}."""
    out = Path(folder)
    out.mkdir(parents=True, exist_ok=True)
    _redirect_output(out / LOG_FILE)
    try:
        from lalight.run_command import RunRequest, run

        req = RunRequest(
            network=spec.network,
            scenario=spec.scenario,
            controller=spec.controller,
            seed=spec.seed,
            horizon=spec.horizon,
            out=out,
        )
        summary = run(req)
    except Exception as exc:
        traceback.print_exc()  # into worker.log
        return {"error": f"{type(exc).__name__}: {exc}"}
    (out / TIMING_FILE).write_text(json.dumps({"wall_seconds": summary.get("wall_seconds")}))
    return summary


def _redirect_output(path: Path) -> None:
    # At file-descriptor level, so SUMO's C++ output is caught too; the worker is ours alone.
    sys.stdout.flush()
    sys.stderr.flush()
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
    os.dup2(fd, 1)
    os.dup2(fd, 2)
    os.close(fd)


# --- resume -------------------------------------------------------------------------------


def load_done(spec: RunSpec, out_dir: Path) -> dict | None:
    """The stored summary of a finished run matching ``spec`` (horizon included), or None."""
    folder = spec.folder(out_dir)
    try:
        summary = json.loads((folder / SUMMARY_FILE).read_text())
    except (OSError, ValueError):
        return None
    if not _matches(summary, spec):
        return None
    try:
        summary["wall_seconds"] = json.loads((folder / TIMING_FILE).read_text())["wall_seconds"]
    except (OSError, ValueError, KeyError, TypeError):
        summary["wall_seconds"] = ""
    return summary


def _matches(summary: dict, spec: RunSpec) -> bool:
    try:
        return (
            summary["network"] == spec.label
            and summary["scenario"] == spec.scenario
            and summary["controller"] == spec.controller
            and int(summary["seed"]) == spec.seed
            and float(summary["horizon"]) == spec.horizon
        )
    except (KeyError, TypeError, ValueError):
        return False


# --- scheduling ---------------------------------------------------------------------------


def _outcome(future: Future) -> dict:
    try:
        return future.result()
    except BrokenProcessPool:
        return {"error": "worker process died abruptly (crash or kill); see worker.log if any"}
    except Exception as exc:  # e.g. the result could not be sent back
        return {"error": f"{type(exc).__name__}: {exc}"}


def execute_all(
    specs: Iterable[RunSpec], out_dir: Path, jobs: int, on_done: Callable[[RunSpec, dict], None]
) -> None:
    """Run ``specs``, at most ``jobs`` at a time, each in a fresh spawned process."""
    context = multiprocessing.get_context("spawn")
    queue = deque(specs)
    in_flight: dict[Future, tuple[RunSpec, ProcessPoolExecutor]] = {}
    try:
        while queue or in_flight:
            while queue and len(in_flight) < jobs:
                spec = queue.popleft()
                pool = ProcessPoolExecutor(max_workers=1, mp_context=context)
                future = pool.submit(execute_run, spec, str(spec.folder(out_dir)))
                in_flight[future] = (spec, pool)
            done, _ = wait(in_flight, return_when=FIRST_COMPLETED)
            for future in done:
                spec, pool = in_flight.pop(future)
                pool.shutdown(wait=True)
                on_done(spec, _outcome(future))
    finally:
        for _, pool in in_flight.values():  # only left over on an interrupt
            pool.shutdown(wait=False, cancel_futures=True)


# --- rows and outputs ---------------------------------------------------------------------


def make_row(spec: RunSpec, status: str, data: dict) -> dict:
    row = {c: data.get(c, "") for c in COLUMNS}
    row.update(
        network=spec.label,
        scenario=spec.scenario,
        controller=spec.controller,
        seed=spec.seed,
        horizon=spec.horizon,
        status=status,
        error=data.get("error", ""),
    )
    return row


def sort_key(row: dict) -> tuple:
    return (row["network"], row["scenario"], row["controller"], int(row["seed"]))


def failed_rows(rows: Iterable[dict]) -> list[dict]:
    return [r for r in rows if r["status"] == "failed"]


def write_csv(rows: Sequence[dict], path: Path) -> None:
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(COLUMNS))
        writer.writeheader()
        writer.writerows(rows)


def read_csv(path: Path) -> list[dict]:
    with Path(path).open(newline="") as f:
        return list(csv.DictReader(f))


@dataclass(frozen=True)
class SweepArgs:
    networks: list[str]
    scenarios: list[str]
    controllers: list[str]
    seeds: list[int]
    horizon: float
    jobs: int
    out_dir: str


def write_outputs(
    rows: list[dict], args: SweepArgs, wall: float, command: Sequence[str] | None
) -> None:
    from .charts import write_charts  # matplotlib is slow to import; workers never need it

    out = Path(args.out_dir)
    labels = [network_label(n) for n in args.networks]
    write_csv(rows, out / "results.csv")
    text = render_tables(rows, args.seeds, args.horizon, labels, args.scenarios, args.controllers)
    (out / "tables.md").write_text(text)
    write_charts(rows, out, labels, args.scenarios, args.controllers)
    counts = {s: sum(r["status"] == s for r in rows) for s in STATUSES}
    sweep = {
        "wall_seconds": round(wall, 2),
        "finished_at": datetime.now(UTC).isoformat(timespec="seconds"),
        "arguments": asdict(args),
        "command": list(command) if command is not None else None,
        "runs": len(rows),
        **counts,
        "failures": [
            {k: r[k] for k in ("network", "scenario", "controller", "seed", "error")}
            for r in failed_rows(rows)
        ],
    }
    (out / "sweep.json").write_text(json.dumps(sweep, indent=1))


def run_sweep(
    networks: Sequence[str],
    scenarios: Sequence[str],
    controllers: Sequence[str],
    seeds: Sequence[int],
    horizon: float,
    jobs: int,
    out_dir: Path | str,
    progress: bool = True,
    command: Sequence[str] | None = None,
) -> list[dict]:
    """Run (or resume) the whole sweep and write its outputs; returns the sorted rows.

    Each row has a ``status``: 'ran' (executed now), 'resumed' (summary reused) or
    'failed' (``error`` says why). Failures do not stop the sweep; callers decide the
    exit status from them (see ``failed_rows``).
    """
    if jobs < 1:
        raise ValueError(f"jobs must be >= 1, got {jobs}")
    validate_names(networks, scenarios, controllers)
    args = SweepArgs(
        list(networks),
        list(scenarios),
        list(controllers),
        [int(s) for s in seeds],
        float(horizon),
        int(jobs),
        str(out_dir),
    )
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    specs = plan(networks, scenarios, controllers, seeds, horizon)
    results: dict[RunSpec, dict] = {}
    bar = tqdm(total=len(specs), file=sys.stderr, disable=not progress, unit="run", desc="bench")
    pending = []
    for spec in specs:
        summary = load_done(spec, out)
        if summary is not None:
            results[spec] = make_row(spec, "resumed", summary)
            bar.update()
            continue
        # a stale or mismatched summary must not survive a rerun that then fails
        (spec.folder(out) / SUMMARY_FILE).unlink(missing_ok=True)
        pending.append(spec)

    def finished(spec: RunSpec, outcome: dict) -> None:
        results[spec] = make_row(spec, "failed" if "error" in outcome else "ran", outcome)
        bar.update()
        failed = len(failed_rows(results.values()))
        if failed:
            bar.set_postfix(failed=failed)

    try:
        execute_all(pending, out, jobs, finished)
    finally:
        bar.close()
    rows = sorted(results.values(), key=sort_key)
    write_outputs(rows, args, time.perf_counter() - started, command)
    return rows
