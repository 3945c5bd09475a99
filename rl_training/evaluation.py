"""Scores a trained policy by simulated hours, each in a fresh process of its own: libsumo
runs one simulation per process, the trainer may be holding one, and a second simulation in
one process does not always repeat a first one's numbers (measured: the static program on
cologne1, seed 2, ATT 54.978 s in a fresh process, 55.48 s in a reused one)."""

from __future__ import annotations

import tempfile
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from pathlib import Path

VALIDATION_SEEDS = (1001, 1002)  # apart from the seeds results are reported on (1-3)


def episode_att(advisor: str, weights: str, network: str, scenario: str, seed: int) -> float:
    from lalight.controllers import AdvisorController
    from sumo_runtime.episode import run_episode
    from sumo_runtime.run_setup import prepare_run
    from sumo_runtime.simulation import SimulationConfig

    with tempfile.TemporaryDirectory(prefix="lalight-eval-") as out:
        prepared = prepare_run(
            network, scenario, seed, Path(out), SimulationConfig(horizon=3600.0, seed=seed)
        )
        controller = AdvisorController(advisor, prepared.network, params={"weights": weights})
        return float(run_episode(prepared.simulation(), controller).as_dict()["att"])


def mean_att(
    advisor: str,
    weights: Path,
    network: str = "four_way",
    seeds: tuple[int, ...] = VALIDATION_SEEDS,
    workers: int = 2,
) -> float:
    context = get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=context, max_tasks_per_child=1) as pool:
        futures = [
            pool.submit(episode_att, advisor, str(weights), network, "normal", s) for s in seeds
        ]
        return sum(f.result() for f in futures) / len(futures)
