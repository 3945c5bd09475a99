"""``lalight train --seeds``: one training candidate per seed, on this machine one after the
other or as Ray tasks, and the candidate with the best validation score shipped (its ATT, or on
several networks its mean ATT relative to MaxPressure's: ``train``'s ``shipped_att``).

A candidate trains in a temporary folder of its own and hands back its record and its files
(weights and record) as bytes, so Ray workers need no shared filesystem with the driver.
Every candidate's files are kept under ``<out>/candidates/seed<k>/``; the shipped record
lists all candidates and says which one was chosen.
"""

from __future__ import annotations

import json
import shutil
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass, replace
from pathlib import Path

from sumo_runtime.errors import InputError
from sumo_runtime.run_spec import RunSpec

Result = tuple[dict, dict[str, bytes]]  # a candidate's record and its files


@dataclass(frozen=True)
class TrainJob:
    advisor: str
    steps: int
    jobs: int  # environments of one candidate, one SUMO process each
    spec: RunSpec  # its seed is the candidate's
    imitate: str | None
    eval_every: int
    command: str | None = None  # the driver's command line, for every candidate's record
    networks: tuple[str, ...] = ()  # further networks mixed into the training (UniTSA)


def train_in_scratch(job: TrainJob) -> Result:
    """Train one candidate in a temporary folder: its record and files (name -> bytes)."""
    from rl_training.train import train  # torch loads only when training

    scratch = Path(tempfile.mkdtemp(prefix="lalight-train-"))
    try:
        record = train(
            job.advisor,
            job.steps,
            job.jobs,
            job.spec,
            scratch,
            None,
            job.imitate,
            job.eval_every,
            job.command,
            networks=job.networks,
        )
        files = {p.name: p.read_bytes() for p in scratch.iterdir() if p.is_file()}
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return record, files


def _on_ray(jobs: list[TrainJob], address: str | None) -> Iterator[tuple[TrainJob, Result]]:
    """Each job's result as it finishes, trained as Ray tasks."""
    from benchmarks.ray_executor import as_completed, ray_session

    cpus = max(j.jobs for j in jobs)
    with ray_session(address, cpus) as ray:
        task = ray.remote(num_cpus=cpus, max_retries=2)(train_in_scratch)
        for job, ref in as_completed(ray, task, {j: (j,) for j in jobs}):
            yield job, ray.get(ref)


def train_candidates(
    job: TrainJob,
    seeds: list[int],
    out_dir: Path,
    executor: str = "local",
    ray_address: str | None = None,
) -> dict:
    """Train ``job`` once per seed and ship the best candidate's weights and record to
    ``out_dir``; returns the shipped record."""
    if not seeds:
        raise InputError("no seed given; e.g. --seeds 1,2,3")
    jobs = [replace(job, spec=replace(job.spec, seed=k)) for k in seeds]
    if executor == "ray":
        finished = _on_ray(jobs, ray_address)
    elif executor == "local":
        finished = ((j, train_in_scratch(j)) for j in jobs)
    else:
        raise InputError(f"unknown executor {executor!r}; valid: local, ray")
    results: dict[int, Result] = {}
    for done, result in finished:  # each candidate kept as soon as it is trained
        seed = done.spec.seed
        folder = out_dir / "candidates" / f"seed{seed}"
        folder.mkdir(parents=True, exist_ok=True)
        for name, data in result[1].items():
            (folder / name).write_bytes(data)
        results[seed] = result
    results = {seed: results[seed] for seed in seeds}
    best_seed, (best, _) = min(results.items(), key=lambda c: c[1][0]["validation"]["shipped_att"])
    for suffix in (".pt", ".json"):
        name = f"{job.advisor}{suffix}"
        shutil.copyfile(out_dir / "candidates" / f"seed{best_seed}" / name, out_dir / name)
    shipped = {
        **best,
        "candidates": [
            {
                "seed": seed,
                "validation_att": record["validation"]["shipped_att"],
                "wall_seconds": record["wall_seconds"],
                "files": f"candidates/seed{seed}/",
            }
            for seed, (record, _) in results.items()
        ],
        "chosen_seed": best_seed,
        "executor": executor,
    }
    (out_dir / f"{job.advisor}.json").write_text(json.dumps(shipped, indent=1))
    return shipped
