"""Scores a trained policy by simulated hours, each in a fresh process of its own: libsumo
runs one simulation per process and the trainer may be holding one; a fresh process also
runs its hour in libsumo at full speed (see ``sumo_runtime.simulation`` on later runs)."""

from __future__ import annotations

import os
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from multiprocessing import get_context
from pathlib import Path

from sumo_runtime.child_process import ctrl_c_held_from_children, die_with_parent, end_workers
from sumo_runtime.run_spec import RunSpec

VALIDATION_SEEDS = (1001, 1002)  # apart from the seeds results are reported on (1-3)


def episode_att(advisor: str, weights: str | None, spec: RunSpec) -> float:
    """One hour's ATT under ``advisor`` (its own shipped weights, or none, when None)."""
    from advisors.controller import AdvisorController
    from sumo_runtime.controller_loop import run_to_horizon
    from sumo_runtime.run_setup import prepare_run

    with tempfile.TemporaryDirectory(prefix="lalight-eval-") as out:
        prepared = prepare_run(spec, Path(out))
        params = {"weights": weights} if weights is not None else None
        controller = AdvisorController(advisor, prepared.network, spec.interval, params=params)
        return float(run_to_horizon(prepared.simulation(), controller).att)


def mean_att(
    advisor: str,
    weights: Path | None,
    spec: RunSpec,
    seeds: tuple[int, ...] = VALIDATION_SEEDS,
    workers: int = 2,
) -> float:
    """Mean ATT over ``seeds`` of ``spec`` (its own seed is not used)."""
    context = get_context("spawn")
    path = str(weights) if weights is not None else None
    with ProcessPoolExecutor(
        workers,
        mp_context=context,
        max_tasks_per_child=1,
        initializer=die_with_parent,  # a killed training takes its validation along
        initargs=(os.getpid(),),
    ) as pool:
        try:
            with ctrl_c_held_from_children():  # the workers start at the submits
                futures = [
                    pool.submit(episode_att, advisor, path, replace(spec, seed=s)) for s in seeds
                ]
            return sum(f.result() for f in futures) / len(futures)
        except BaseException:  # Ctrl-C: the hours are not waited for
            end_workers(pool)
            raise
