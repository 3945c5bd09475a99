"""Sweep runs as Ray tasks: the same runs as the local executor, on a laptop, a workstation or
a cluster. Ray is an optional extra (``pip install -e '.[cluster]'``), imported only here.

What travels: to a worker, the run (its ``RunSpec`` and controller) and the runner, by name;
back, the run's outcome and every file it wrote, as bytes. A worker runs in a temporary
folder of its own and removes it; only the driver writes into the sweep folder, so no
shared filesystem is assumed. Each task takes one CPU and runs its simulation in a fresh
process spawned by the worker, as the local executor does (libsumo: one simulation per
process), so Ray's workers are reused: a fresh Ray worker per task (``max_calls=1``) cost
0.35 s more per run here. A task is run again when its simulation's process or its worker
dies.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
import tempfile
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import Any, TypeVar

from sumo_runtime.errors import InputError
from sumo_runtime.run_summary import SUMMARY_FILE

from .bench_run import BenchRun, Runner, RunProcessDied, run_in_child

EXTRA = "pip install -e '.[cluster]'"
Key = TypeVar("Key")
RETRIES = 2  # a task whose worker dies (crash, kill, lost node) is run again this often


def ray_module() -> Any:
    """The ray package, or ValueError naming the extra that installs it."""
    try:
        import ray
    except ImportError:
        raise InputError(f"--executor ray needs Ray, which is not installed: {EXTRA}") from None
    return ray


SCRATCH = "lalight-ray-"  # + the worker's pid: a folder of a dead worker is removed later
CLUSTER_SCRATCH = "lalight-raycluster-"  # a local Ray's own folder (benchmarks.ray_reaper)


def clear_dead_scratch(base: Path) -> None:
    """Remove the scratch folders of workers that died mid-run (killed, or their node lost),
    which could not remove their own."""
    for folder in base.glob(f"{SCRATCH}*"):
        pid = folder.name.removeprefix(SCRATCH).split("-", 1)[0]
        if pid.isdigit() and not _alive(int(pid)):
            shutil.rmtree(folder, ignore_errors=True)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's process: alive
        return True
    return True


def run_in_scratch(runner: Runner, run: BenchRun) -> tuple[dict, dict[str, bytes]]:
    """One run in a temporary folder of this process: its outcome and its files (relative
    path -> bytes). The folder is removed before returning."""
    clear_dead_scratch(Path(tempfile.gettempdir()))
    scratch = Path(tempfile.mkdtemp(prefix=f"{SCRATCH}{os.getpid()}-"))
    try:
        outcome = run_in_child(runner, run, str(scratch))
        files = {
            str(p.relative_to(scratch)): p.read_bytes() for p in scratch.rglob("*") if p.is_file()
        }
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return outcome, files


def write_files(folder: Path, files: dict[str, bytes]) -> None:
    """A run's files into ``folder``, ``summary.json`` last and each whole or not at all (a
    temporary name, then renamed), as the local executor leaves them: a driver killed half
    way leaves a run without summary.json, which the next sweep runs again, not one that
    counts as finished without its files."""
    for name in sorted(files, key=lambda n: n == SUMMARY_FILE):
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        part = path.with_name(path.name + ".part")
        part.write_bytes(files[name])
        os.replace(part, path)


@contextlib.contextmanager
def ray_session(address: str | None, local_cpus: int) -> Iterator[Any]:
    """The ray module, connected: to the Ray this process already uses, else to ``address``
    ("auto", "ray://HOST:PORT"), else to a local Ray with ``local_cpus`` CPUs started here
    (and stopped on leaving)."""
    ray = ray_module()
    started_here = not ray.is_initialized()
    reaper, folder = None, None
    try:
        if started_here:
            options: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
            if address is None:  # a local Ray, in a folder of its own that a reaper watches
                # short: Ray's socket paths under it must stay within 107 characters
                base = "/tmp" if Path("/tmp").is_dir() else None
                folder = Path(tempfile.mkdtemp(prefix=CLUSTER_SCRATCH, dir=base))
                options |= {"num_cpus": local_cpus, "_temp_dir": str(folder)}
                reaper = subprocess.Popen(
                    [sys.executable, "-m", "benchmarks.ray_reaper", str(os.getpid()), str(folder)],
                    cwd=Path(__file__).resolve().parent.parent,
                    stdin=subprocess.DEVNULL,
                    stdout=subprocess.DEVNULL,
                    stderr=subprocess.DEVNULL,
                    start_new_session=True,  # neither a Ctrl-C nor the driver's end reach it
                )
            ray.init(address=address, configure_logging=False, **options)
        yield ray
    finally:
        if started_here and ray.is_initialized():
            ray.shutdown()
        if reaper is not None:
            reaper.kill()
            reaper.wait()
        if folder is not None:
            shutil.rmtree(folder, ignore_errors=True)


def as_completed(ray: Any, task: Any, calls: dict[Key, tuple]) -> Iterator[tuple[Key, Any]]:
    """Submit ``task`` once per call (key -> arguments); each key with its object ref as it
    finishes. Leaving early (Ctrl-C, an error) cancels the tasks still outstanding."""
    pending = {task.remote(*args): key for key, args in calls.items()}
    try:
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            yield pending.pop(done[0]), done[0]
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)


def execute_all_ray(
    runs: Iterable[BenchRun],
    out_dir: Path,
    jobs: int,
    runner: Runner,
    on_done: Callable[[BenchRun, dict], None],
    address: str | None = None,
) -> None:
    """Run ``runs`` as Ray tasks (see ``ray_session`` for which Ray) and write each run's
    files into its folder under ``out_dir``."""
    with ray_session(address, jobs) as ray:
        task = ray.remote(num_cpus=1, max_retries=RETRIES, retry_exceptions=[RunProcessDied])(
            run_in_scratch
        )
        for run, ref in as_completed(ray, task, {run: (runner, run) for run in runs}):
            try:
                outcome, files = ray.get(ref)
            except ray.exceptions.RayError as exc:
                outcome, files = {"error": f"ray task failed: {type(exc).__name__}"}, {}
            folder = run.folder(out_dir)
            folder.mkdir(parents=True, exist_ok=True)
            write_files(folder, files)
            on_done(run, outcome)
