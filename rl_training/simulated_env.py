"""What the gymnasium environments over a SUMO run share: a scratch folder for each episode's
files, the simulation of the current episode, and its end."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import gymnasium as gym

from sumo_runtime.simulation import Simulation


class SimulatedEnv(gym.Env):
    metadata = {"render_modes": []}

    def __init__(self) -> None:
        self.tmp = Path(tempfile.mkdtemp(prefix="lalight-rl-"))  # first: __del__ removes it
        self.sim: Simulation | None = None

    def end_episode(self) -> dict:
        """The info of the episode's last step: its hour's ATT (the trainer's progress
        line); the simulation is closed."""
        assert self.sim is not None
        info = {"episode_att": self.sim.close().att}
        self.sim = None
        return info

    def close(self) -> None:
        if self.sim is not None:
            self.sim.close()
            self.sim = None

    def __del__(self) -> None:
        shutil.rmtree(self.tmp, ignore_errors=True)
