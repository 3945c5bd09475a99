"""Sweeps as Ray tasks on a local Ray: the same results as the local executor, a killed
worker retried, and runs that reach the driver only through what the task returns."""

from __future__ import annotations

import json
import os
import pickle
import sys
from pathlib import Path

import pytest

from benchmarks.harness import BenchRun, run_sweep
from benchmarks.ray_executor import ray_module, run_in_scratch
from lalight.cli import main
from lalight.run_command import run_controller
from sumo_runtime.run_spec import RunSpec

from .conftest import ROOT
from .ray_runners import KILL, MARKERS, killed_once, where_it_wrote

# one at a time (pyproject.toml): two local Rays at once would share /tmp and the cores
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("ray")]
SWEEP = (["four_way"], ["emv"], ["static", "max_pressure"], [1, 2])


@pytest.fixture
def workers_import_tests(monkeypatch) -> None:
    # a local Ray's workers inherit the driver's environment: they can import tests.*
    monkeypatch.setenv("PYTHONPATH", str(ROOT))


def files_of(out: Path) -> list[str]:
    return sorted(str(p.relative_to(out)) for p in (out / "runs").rglob("*") if p.is_file())


def test_a_ray_sweep_gives_the_local_sweeps_results_byte_for_byte(tmp_path: Path) -> None:
    spec = RunSpec(horizon=300)
    local = run_sweep(*SWEEP, spec, 2, tmp_path / "local", run_controller, progress=False)
    ray = run_sweep(
        *SWEEP, spec, 2, tmp_path / "ray", run_controller, progress=False, executor="ray"
    )
    assert [r["status"] for r in local + ray] == ["ran"] * 8
    csv = (tmp_path / "local" / "results.csv").read_bytes()
    assert csv == (tmp_path / "ray" / "results.csv").read_bytes()
    assert files_of(tmp_path / "local") == files_of(tmp_path / "ray")
    # a second Ray sweep on the folder resumes every run, as a local one does
    again = run_sweep(
        *SWEEP, spec, 2, tmp_path / "ray", run_controller, progress=False, executor="ray"
    )
    assert [r["status"] for r in again] == ["resumed"] * 4


@pytest.mark.parametrize("victim", ["worker", "simulation"])
def test_a_killed_worker_is_run_again_and_every_run_is_there_once(
    victim: str, tmp_path: Path, monkeypatch, workers_import_tests
) -> None:
    markers = tmp_path / "markers"
    markers.mkdir()
    monkeypatch.setenv(MARKERS, str(markers))
    monkeypatch.setenv(KILL, victim)
    rows = run_sweep(
        *SWEEP, RunSpec(horizon=1800), 2, tmp_path / "out", killed_once, progress=False,
        executor="ray",
    )  # fmt: skip
    assert (markers / "static-seed1").is_file()  # the first attempt was killed
    runs = [(r["controller"], r["seed"], r["status"]) for r in rows]
    assert sorted(runs) == [(c, s, "ran") for c in ("max_pressure", "static") for s in (1, 2)]
    assert all(r["att"] > 0 for r in rows)


def test_a_task_carries_no_driver_path_and_returns_its_files_as_bytes(
    tmp_path: Path, workers_import_tests
) -> None:
    ray = ray_module()
    run = BenchRun(RunSpec(horizon=120), "static")
    sweep_folder = tmp_path / "sweep"
    assert str(sweep_folder).encode() not in pickle.dumps((where_it_wrote, run))
    ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False, configure_logging=False)
    try:
        task = ray.remote(max_calls=1, num_cpus=1)(run_in_scratch)
        outcome, files = ray.get(task.remote(where_it_wrote, run))
    finally:
        ray.shutdown()
    assert "error" not in outcome and outcome["vehicles"] > 0
    assert {"summary.json", "tripinfo.xml", "events.json", "folder.txt"} <= set(files)
    scratch = Path(files["folder.txt"].decode())
    assert scratch.name.startswith("lalight-ray-") and not scratch.exists()  # removed
    assert not sweep_folder.exists()  # nothing reached the driver's folder by itself


def test_without_ray_the_executor_names_the_extra(monkeypatch, capsys, tmp_path) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # as if not installed
    code = main(["bench", "--networks", "four_way", "--executor", "ray", "--out", str(tmp_path)])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        "lalight: error: --executor ray needs Ray, which is not installed: "
        "pip install -e '.[cluster]'"
    ]


def test_training_candidates_on_ray_ship_the_best_as_the_local_path_does(tmp_path: Path) -> None:
    from lalight.train_command import TrainJob, train_candidates

    job = TrainJob("intellilight", 200, 1, RunSpec(horizon=300), None, 100, "lalight train x")
    local = train_candidates(job, [1, 2], tmp_path / "local")
    ray = train_candidates(job, [1, 2], tmp_path / "ray", executor="ray")
    for out, shipped in ((tmp_path / "local", local), (tmp_path / "ray", ray)):
        scores = {c["seed"]: c["validation_att"] for c in shipped["candidates"]}
        assert shipped["chosen_seed"] == min(scores, key=scores.get)
        assert shipped["validation"]["shipped_att"] == scores[shipped["chosen_seed"]]
        for seed in (1, 2):  # every candidate is kept, with its own record
            kept = json.loads(
                (out / "candidates" / f"seed{seed}" / "intellilight.json").read_text()
            )
            assert kept["seed"] == seed and kept["validation"]["shipped_att"] == scores[seed]
            assert kept["command"] == "lalight train x"  # the driver's, not a Ray worker's
        assert json.loads((out / "intellilight.json").read_text()) == json.loads(
            json.dumps(shipped)
        )
    # the same seeds train the same candidates wherever they run
    assert [c["validation_att"] for c in ray["candidates"]] == [
        c["validation_att"] for c in local["candidates"]
    ]
    assert (tmp_path / "ray" / "intellilight.pt").read_bytes() == (
        tmp_path / "local" / "intellilight.pt"
    ).read_bytes()


def test_a_dead_workers_scratch_folder_is_removed_by_the_next_task(tmp_path: Path) -> None:
    from benchmarks.ray_executor import SCRATCH, clear_dead_scratch

    dead = tmp_path / f"{SCRATCH}999999999-abc"  # no such process
    alive = tmp_path / f"{SCRATCH}{os.getpid()}-abc"
    for folder in (dead, alive):
        (folder / "runs").mkdir(parents=True)
    clear_dead_scratch(tmp_path)
    assert not dead.exists() and alive.exists()


def test_a_killed_driver_leaves_no_ray_process_nor_folder(tmp_path: Path) -> None:
    """kill -9 of a driver that started a local Ray left Ray's agents running and its
    session folder behind; the reaper that watches the driver ends and removes both."""
    import subprocess
    import time

    from benchmarks.ray_reaper import alive, holders

    driver = (
        "import time\n"
        "from benchmarks.ray_executor import ray_session\n"
        "with ray_session(None, 1) as ray:\n"
        "    print('up', flush=True)\n"
        "    time.sleep(600)\n"
    )
    before = set(Path("/tmp").glob("lalight-raycluster-*"))
    proc = subprocess.Popen(
        [sys.executable, "-c", driver],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    assert proc.stdout.readline().strip() == "up"
    (folder,) = set(Path("/tmp").glob("lalight-raycluster-*")) - before
    ray_processes = holders(folder)
    assert ray_processes  # Ray's own processes write their logs there
    proc.kill()
    proc.wait()
    deadline = time.monotonic() + 60
    while (folder.exists() or any(map(alive, ray_processes))) and time.monotonic() < deadline:
        time.sleep(0.5)
    assert not [p for p in ray_processes if alive(p)]
    assert not folder.exists()
