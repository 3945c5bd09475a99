"""What each RL method sees, does and is rewarded for, plugged into the one environment
(in the manner of sumo-rl's observation and reward functions)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import gymnasium as gym
import numpy as np

from advisors.rl.baseline_models import (
    ACTIONS,
    ATTEND_FEATURES,
    MAX_PHASES,
    PHASE_SLOT,
    STATE_SIZES,
    STATES,
    action_count,
    next_in_program,
)
from advisors.rl.junction_matrix import (
    FEATURES,
    HISTORY,
    MAX_MOVEMENTS,
    MatrixHistory,
    junction_matrix,
    next_phase,
)
from sumo_runtime.observation import JunctionObservation


@dataclass(frozen=True)
class Augmentation:
    """UniTSA's traffic-state augmentations, drawn per episode."""

    shuffle: bool = True  # a random movement-row order
    mask_probability: float = 0.1  # per movement row and episode
    scale: tuple[float, float] = (0.6, 1.25)  # demand multiplier per episode
    noise: float = 0.02  # std of Gaussian noise on every feature

    @staticmethod
    def none() -> Augmentation:
        return Augmentation(False, 0.0, (1.0, 1.0), 0.0)


@dataclass
class Episode:
    """What one episode has drawn: the row order and masked rows, and its frame history."""

    rng: np.random.Generator
    noise: float = 0.0
    order: list[int] | None = None
    masked: np.ndarray = field(default_factory=lambda: np.zeros(MAX_MOVEMENTS, dtype=bool))
    history: MatrixHistory = field(default_factory=MatrixHistory)


def queue_sum(obs: JunctionObservation) -> float:
    return sum(max(m.queue, 0.0) for m in obs.movements)


class Encoding(Protocol):
    observation_space: gym.spaces.Box
    action_space: gym.spaces.Discrete
    augmentation: Augmentation  # what the training episodes vary

    def frame(self, obs: JunctionObservation, episode: Episode) -> np.ndarray: ...

    def target(self, obs: JunctionObservation, action: int) -> int | None: ...

    def reward(self, obs: JunctionObservation, switched: bool) -> float: ...


def keep_or_next(obs: JunctionObservation, action: int) -> int | None:
    return next_phase(obs) if action == 1 else None


def chosen_phase(obs: JunctionObservation, action: int) -> int | None:
    # a phase the junction does not have means "keep the current one"; so does a choice
    # within the current phase's slot, as the deployed advisor holds it
    if obs.phase_age < PHASE_SLOT:
        return None
    return action if action < len(obs.phases) and action != obs.current_phase else None


@dataclass
class UniTSAEncoding:
    observation_space = gym.spaces.Box(0.0, 4.0, (HISTORY, MAX_MOVEMENTS, FEATURES), np.float32)
    action_space = gym.spaces.Discrete(2)
    augmentation: Augmentation = field(default_factory=Augmentation)

    def frame(self, obs: JunctionObservation, episode: Episode) -> np.ndarray:
        matrix = junction_matrix(obs, episode.order)
        matrix[episode.masked] = 0.0
        if episode.noise:
            noise = episode.rng.normal(0.0, episode.noise, matrix.shape)
            matrix = np.where(matrix[:, -1:] > 0, np.clip(matrix + noise, 0.0, 4.0), 0.0)
        return episode.history.push(matrix.astype(np.float32))

    def target(self, obs: JunctionObservation, action: int) -> int | None:
        return keep_or_next(obs, action)

    def reward(self, obs: JunctionObservation, switched: bool) -> float:
        return -queue_sum(obs) / 20.0


@dataclass
class BaselineEncoding:
    """IntelliLight, PressLight or AttendLight (see advisors.rl.baseline_models); they train
    as published, without UniTSA's augmentations."""

    name: str
    augmentation: Augmentation = field(default_factory=Augmentation.none)

    def __post_init__(self) -> None:
        if self.name == "attendlight":
            shape: tuple[int, ...] = (MAX_MOVEMENTS, ATTEND_FEATURES + MAX_PHASES)
        else:
            shape = (STATE_SIZES[self.name],)
        self.observation_space = gym.spaces.Box(-4.0, 4.0, shape, np.float32)
        self.action_space = gym.spaces.Discrete(action_count(self.name))

    def frame(self, obs: JunctionObservation, episode: Episode) -> np.ndarray:
        return STATES[self.name](obs)

    def target(self, obs: JunctionObservation, action: int) -> int | None:
        if ACTIONS[self.name] == "keep_next":
            return next_in_program(obs) if action == 1 else None
        return chosen_phase(obs, action)

    def reward(self, obs: JunctionObservation, switched: bool) -> float:
        if self.name == "presslight":
            pressure = sum(max(m.queue, 0.0) - max(m.downstream_queue, 0.0) for m in obs.movements)
            return -abs(pressure) / 20.0
        if self.name == "intellilight":
            occupancy = sum(max(m.occupancy, 0.0) for m in obs.movements) / 100.0
            return -(0.5 * queue_sum(obs) / 20.0 + 0.5 * occupancy) - 0.25 * switched
        return -queue_sum(obs) / 20.0
