"""The teacher and the DAgger warm start of UniTSA."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from rl_training.imitation import Dataset, clone, dagger, discounted
from rl_training.junction_env import JunctionEnv
from rl_training.teacher import CyclicPressure
from sumo_runtime.observation import JunctionObservation, MovementObservation
from sumo_runtime.run_spec import RunSpec

from .conftest import small_unitsa_ppo


def junction(queues: dict[str, float], age: float = 20.0, transition: bool = False):
    moves = tuple(
        MovementObservation(mid, mid[-1], (f"{mid}_0",), 10.0, q, 300.0, 0.0)
        for mid, q in queues.items()
    )
    phases = (("N-s", "S-s"), ("N-l", "S-l"), ("E-s", "W-s"))
    return JunctionObservation("J", 100.0, moves, phases, 0, age, transition)


QUEUES = {"N-s": 6.0, "S-s": 4.0, "N-l": 3.0, "S-l": 2.0, "E-s": 30.0, "W-s": 30.0}


def test_teacher_moves_on_only_when_the_next_phase_is_clearly_fuller() -> None:
    teacher = CyclicPressure(margin=12.0)
    assert teacher.decide(junction(QUEUES)).phase == 0  # next (5) is not 12 above current (10)
    fuller_next = {**QUEUES, "N-l": 15.0, "S-l": 10.0}
    assert teacher.decide(junction(fuller_next)).phase == 1  # the next one, never phase 2
    assert teacher.decide(junction(fuller_next, age=3.0)).phase == 0  # within its first green
    empty_current = {**QUEUES, "N-s": 0.0, "S-s": 0.0}
    assert teacher.decide(junction(empty_current)).phase == 1


def test_discounted_returns() -> None:
    assert discounted([1.0, 1.0, 1.0], 0.5) == [1.75, 1.5, 1.0]


@pytest.mark.slow
def test_cloning_reproduces_the_labels(tmp_path) -> None:
    env = JunctionEnv(RunSpec(horizon=60))
    policy = small_unitsa_ppo(env, own_critic=True).policy
    rng = np.random.default_rng(0)
    data = Dataset()
    for k in range(64):
        frame = np.zeros(env.observation_space.shape, np.float32)
        frame[:, :, -1] = 1.0
        label = k % 2
        frame[:, :, 1] = 2.0 * label  # full queues: move on; empty: keep
        data.frames.append(frame)
        data.labels.append(label)
    clone(policy, data, epochs=30, rng=rng)
    actions, _ = policy.predict(np.stack(data.frames[:2]), deterministic=True)
    assert actions.tolist() == [0, 1]


@pytest.mark.slow
def test_dagger_labels_states_and_fits_the_value_head() -> None:
    env = JunctionEnv(RunSpec(horizon=120))
    policy = small_unitsa_ppo(env, own_critic=True).policy
    before = [p.detach().clone() for p in policy.value_net.parameters()]
    report = dagger(policy, env, "cyclic_pressure", rounds=2, episodes=1, epochs=1)
    assert report["labelled_states"] > 30  # 2 episodes x 24 decisions, less transitions
    assert len(report["agreement_per_round"]) == 2
    assert all(0.0 <= a <= 1.0 for a in report["agreement_per_round"])
    after = list(policy.value_net.parameters())
    assert any(not torch.equal(a, b) for a, b in zip(before, after, strict=True))
