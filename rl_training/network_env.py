"""A gymnasium environment over every signalised junction of a SUMO run at once.

Each episode is a fresh simulated hour of the ``RunSpec`` with its own seed. The action is
one phase per junction (``MultiDiscrete``, in ``network.junctions`` order, each light's own
phase count), requested through the same interlock as every controller's (so a switch may be
deferred until the minimum green has run). The observation is, per junction, each movement's
halting vehicles and occupancy (up to ``MAX_MOVEMENTS``, zero-padded; -1 where a sensor has
failed) and the current phase one-hot (up to ``MAX_PHASES``). The reward is minus the mean
number of halting vehicles per junction after the decision interval.
"""

from __future__ import annotations

from dataclasses import replace

import gymnasium as gym
import numpy as np

from advisors.rl.baseline_models import MAX_PHASES
from advisors.rl.junction_matrix import MAX_MOVEMENTS
from sumo_runtime.observation import JunctionObservation
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.sources import resolve_network

from .simulated_env import SimulatedEnv

FEATURES = 2 * MAX_MOVEMENTS + MAX_PHASES  # per junction
MAX_HALTING = 1000.0  # vehicles: more than any movement's detected lanes hold


def junction_features(obs: JunctionObservation) -> np.ndarray:
    """One junction's row of the observation."""
    row = np.zeros(FEATURES, dtype=np.float32)
    for k, m in enumerate(obs.movements[:MAX_MOVEMENTS]):
        row[2 * k] = m.queue
        row[2 * k + 1] = m.occupancy / 100.0 if m.occupancy >= 0 else -1.0
    row[2 * MAX_MOVEMENTS + min(obs.current_phase, MAX_PHASES - 1)] = 1.0
    return row


class NetworkEnv(SimulatedEnv):
    def __init__(self, spec: RunSpec | None = None, seed: int = 0):
        super().__init__()
        self.run_spec = spec or RunSpec()
        network = resolve_network(self.run_spec.network, list(self.run_spec.routes)).model(
            self.run_spec.phases, self.run_spec.timing
        )
        self.junctions = list(network.junctions)
        phases = [len(network.junctions[j].phases) for j in self.junctions]
        self.action_space = gym.spaces.MultiDiscrete(phases)
        shape = (len(self.junctions), FEATURES)
        self.observation_space = gym.spaces.Box(-1.0, MAX_HALTING, shape, dtype=np.float32)
        self.interval = self.run_spec.steps_per_decision
        self.rng = np.random.default_rng(seed)

    def _observe(self) -> tuple[np.ndarray, float]:
        """The observation, and the mean halting vehicles per junction (sensors' view)."""
        assert self.sim is not None
        observed = [self.sim.observe(j) for j in self.junctions]
        rows = np.stack([junction_features(o) for o in observed])
        halting = sum(max(m.queue, 0.0) for o in observed for m in o.movements)
        return rows, halting / len(self.junctions)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.close()
        episode_seed = int(self.rng.integers(1_000, 1_000_000))
        prepared = prepare_run(replace(self.run_spec, seed=episode_seed), self.tmp / "run")
        self.sim = prepared.simulation()
        self.sim.start()
        rows, _ = self._observe()
        return rows, {"network": self.run_spec.network, "junctions": list(self.junctions)}

    def step(self, action):
        assert self.sim is not None
        for jid, phase in zip(self.junctions, np.asarray(action).tolist(), strict=True):
            self.sim.request_phase(jid, int(phase))
        self.sim.step(self.interval)
        rows, halting = self._observe()
        done = self.sim.done
        info = self.end_episode() if done else {}
        return rows, -halting, done, False, info
