"""A gymnasium environment around one signalised junction of a SUMO run.

Each episode is a fresh simulated hour with its own seed, on one of the environment's
networks (drawn at random when it has several: UniTSA trains one model over several junction
shapes), and one junction, drawn at random, learns; on a network of several junctions the
others follow MaxPressure meanwhile (a junction nobody drives would stay on its first phase
and jam its neighbours). UniTSA's traffic-state augmentations are applied here: movement
shuffling (a random row order per episode), movement masking (rows blanked at random), flow
scaling (the demand of the episode scaled at random) and noise on the matrix.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

import numpy as np

from advisors.max_pressure import MaxPressure
from advisors.rl.junction_matrix import MAX_MOVEMENTS
from sumo_runtime.errors import InputError
from sumo_runtime.observation import JunctionObservation
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec

from .encodings import Augmentation, Encoding, Episode, UniTSAEncoding
from .simulated_env import SimulatedEnv


class JunctionEnv(SimulatedEnv):
    def __init__(
        self,
        spec: RunSpec | Sequence[RunSpec] | None = None,
        seed: int = 0,
        augmentation: Augmentation | None = None,
        encoding: Encoding | None = None,
    ):
        """``spec``: the network, scenario, horizon and timings of every episode, or several
        of them (same decision interval), one drawn per episode; each episode draws its own
        simulation seed from ``seed``."""
        super().__init__()
        specs = [RunSpec()] if spec is None else [spec] if isinstance(spec, RunSpec) else spec
        if not specs:
            raise InputError("no network to train on")
        if len({s.steps_per_decision for s in specs}) != 1:
            raise InputError("the training networks need one decision interval between them")
        self.specs = list(specs)
        self.run_spec = self.specs[0]  # the current episode's
        self.interval = self.run_spec.steps_per_decision
        self.encoding = encoding or UniTSAEncoding()
        self.augmentation = augmentation or self.encoding.augmentation
        self.rng = np.random.default_rng(seed)
        self.observation_space = self.encoding.observation_space
        self.action_space = self.encoding.action_space
        self.obs: JunctionObservation | None = None  # the observation the last step ended on
        self.junction = ""
        self.neighbours: dict[str, MaxPressure] = {}  # the other junctions, and who drives them
        self.episode = Episode(self.rng)

    def _frame(self, obs: JunctionObservation) -> np.ndarray:
        return self.encoding.frame(obs, self.episode)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if seed is not None:
            self.rng = np.random.default_rng(seed)
        self.close()
        aug = self.augmentation
        if len(self.specs) > 1:
            self.run_spec = self.specs[int(self.rng.integers(0, len(self.specs)))]
        episode_seed = int(self.rng.integers(1_000, 1_000_000))
        scale = float(self.rng.uniform(*aug.scale))
        prepared = prepare_run(
            replace(self.run_spec, seed=episode_seed), self.tmp / "run", demand_scale=scale
        )
        self.sim = prepared.simulation()
        self.sim.start()
        ids = sorted(prepared.network.junctions)
        self.junction = ids[int(self.rng.integers(0, len(ids)))]
        self.neighbours = {jid: MaxPressure() for jid in ids if jid != self.junction}
        count = min(len(prepared.network.junctions[self.junction].movements), MAX_MOVEMENTS)
        episode = Episode(self.rng, aug.noise)
        episode.order = list(self.rng.permutation(count)) if aug.shuffle else None
        episode.masked[:count] = self.rng.random(count) < aug.mask_probability
        self.episode = episode
        self.obs = self.sim.observe(self.junction)
        return self._frame(self.obs), {"junction": self.junction, "network": self.run_spec.network}

    def step(self, action: int):
        assert self.sim is not None
        obs = self.obs  # what the last step ended on: nothing has moved since
        assert obs is not None
        # exactly as an advisor acts when deployed: the chosen phase (the current one for
        # "keep") is requested every decision, which also withdraws a deferred switch;
        # during a transition the action changes nothing
        target = None if obs.in_transition else self.encoding.target(obs, int(action))
        if not obs.in_transition:
            chosen = obs.current_phase if target is None else target
            self.sim.request_phase(self.junction, chosen)
        for jid, advisor in self.neighbours.items():
            self.sim.request_phase(jid, advisor.decide(self.sim.observe(jid)).phase)
        self.sim.step(self.interval)
        self.obs = obs = self.sim.observe(self.junction)
        reward = self.encoding.reward(obs, target is not None)
        done = self.sim.done
        info = self.end_episode() if done else {}
        return self._frame(obs), reward, done, False, info
