from __future__ import annotations

import json
import pickle
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import torch

from advisors.rl.attention_model import PolicyHead
from advisors.rl.baseline_models import ShippedPolicy, attendlight_state, presslight_state
from advisors.rl.junction_matrix import (
    FEATURES,
    MAX_MOVEMENTS,
    MatrixHistory,
    junction_matrix,
    next_phase,
)
from advisors.rl.unitsa import UniTSA
from rl_training.train import train
from sumo_runtime.observation import FAILED, JunctionObservation, MovementObservation
from sumo_runtime.run_spec import RunSpec

from .conftest import small_unitsa_ppo


def obs(movements: int = 8, failed: tuple[str, ...] = (), uturns: int = 0) -> JunctionObservation:
    moves = []
    for k in range(movements):
        mid = f"E{k // 2 + 1}-{'sl'[k % 2]}"
        bad = mid in failed
        moves.append(
            MovementObservation(
                mid,
                mid[-1],
                (f"{mid}_0",),
                FAILED if bad else 30.0,
                FAILED if bad else 4.0,
                FAILED if bad else 600.0,
                1.0,
                not bad,
            )
        )
    moves += [MovementObservation(f"U{k}-t", "t", ("u",), 5, 1, 10, 0) for k in range(uturns)]
    ids = [m.movement_id for m in moves]
    phases = (tuple(ids[0::4] + ids[2::4]), tuple(ids[1::4] + ids[3::4]))
    return JunctionObservation("J", 100.0, tuple(moves), phases, 0, 12.0, False)


def test_junction_matrix_rows_and_failed_sensors() -> None:
    m = junction_matrix(obs(failed=("E1-s",)))
    assert m.shape == (MAX_MOVEMENTS, FEATURES)
    assert m[:8, -1].tolist() == [1.0] * 8 and m[8:].sum() == 0  # padding rows are empty
    assert m[0, 3] == 0.0 and m[0, 1] == 0.0  # failed: sensor flag off, no made-up queue
    assert m[2, 3] == 1.0 and m[2, 1] == 4.0 / 20.0
    assert m[0, 8] == 1.0 and m[1, 9] == 1.0  # in the current phase / in the next one


def test_u_turns_give_way_when_a_junction_has_too_many_movements() -> None:
    m = junction_matrix(obs(movements=12, uturns=4))
    assert m[:, 4:7].sum(axis=1).tolist() == [1.0] * 12  # every row s, l or r: no u-turn


def test_history_stacks_the_last_frames() -> None:
    history = MatrixHistory()
    first = history.push(np.ones((MAX_MOVEMENTS, FEATURES), np.float32))
    assert first.shape[0] == 4 and first[:3].sum() == 0 and first[3].sum() > 0


def test_baseline_states_describe_the_phases() -> None:
    state = attendlight_state(obs())
    assert state[:8, 6:8].sum() == 8  # each movement belongs to one of the two phases
    assert presslight_state(obs()).shape == (MAX_MOVEMENTS * 2 + 8,)


@pytest.mark.slow
def test_training_runs_end_to_end(tmp_path: Path) -> None:
    record = train("intellilight", 1_100, 1, RunSpec(seed=5, horizon=900), out_dir=tmp_path)
    assert record["steps"] == 1_100 and record["weights_bytes"] > 0
    policy = ShippedPolicy("intellilight", tmp_path / "intellilight.pt")
    # IntelliLight keeps or moves on in program order: from P3 of four, only P3 or P4
    base = obs()
    ids = [m.movement_id for m in base.movements]
    four = tuple((ids[k], ids[k + 1]) for k in range(0, 8, 2))
    at_p3 = JunctionObservation("J", 100.0, base.movements, four, 2, 30.0, False)
    assert policy.decide(at_p3).phase in (2, 3)


@pytest.mark.slow
def test_unitsa_export_matches_the_trained_policy(tmp_path: Path) -> None:
    """The exported inference network acts exactly like the SB3 policy it came from."""
    from rl_training.junction_env import JunctionEnv
    from rl_training.train import inference_network

    env = JunctionEnv(RunSpec(horizon=60))
    model = small_unitsa_ppo(env, own_critic=False)
    torch.save(inference_network("unitsa", model).state_dict(), tmp_path / "unitsa.pt")
    head = PolicyHead()
    head.load_state_dict(torch.load(tmp_path / "unitsa.pt", weights_only=True))
    frame, _ = env.reset(seed=3)
    env.close()
    x = torch.as_tensor(frame).unsqueeze(0)
    with torch.no_grad():
        expected = model.policy.get_distribution(x).distribution.logits
        assert torch.allclose(torch.log_softmax(head(x), dim=1), expected, atol=1e-5)
    # the advisor acts as the SB3 policy would on the same (first) frame
    o = obs()
    first = MatrixHistory().push(junction_matrix(o))
    with torch.no_grad():
        move = int(model.policy.get_distribution(torch.as_tensor(first).unsqueeze(0)).mode())
    expected = next_phase(o) if move == 1 else o.current_phase
    assert UniTSA(tmp_path / "unitsa.pt").decide(o).phase == expected


def test_next_skips_a_phase_that_only_keeps_current_movements_green() -> None:

    base = obs(movements=4)
    ids = [m.movement_id for m in base.movements]
    # cologne1's shape: a permissive phase, then a protected turn of its own movements
    phases = ((ids[0], ids[1]), (ids[1],), (ids[2], ids[3]), (ids[3],))
    at = {k: JunctionObservation("J", 0.0, base.movements, phases, k, 9.0, False) for k in range(4)}
    assert [next_phase(at[k]) for k in range(4)] == [2, 2, 0, 0]
    assert next_phase(obs()) == 1  # disjoint phases: plain program order


def with_readings(o: JunctionObservation, readings: dict[str, tuple[float, float]]):
    """``o`` with (occupancy, queue) replaced for the named movements."""
    moves = tuple(
        replace(m, occupancy=readings[m.movement_id][0], queue=readings[m.movement_id][1])
        if m.movement_id in readings
        else m
        for m in o.movements
    )
    return replace(o, movements=moves)


def test_next_skips_a_phase_nobody_waits_for() -> None:
    base = obs(movements=6)
    ids = [m.movement_id for m in base.movements]
    three = replace(base, phases=((ids[0], ids[1]), (ids[2], ids[3]), (ids[4], ids[5])))
    empty = {ids[2]: (0.0, 0.0), ids[3]: (0.0, 0.0)}
    assert next_phase(three) == 1  # P2 has vehicles waiting: program order
    assert next_phase(with_readings(three, empty)) == 2  # nobody on P2's detectors: P3
    # one vehicle driving over P2's detectors (occupancy, no queue) is a call
    assert next_phase(with_readings(three, {**empty, ids[3]: (4.0, 0.0)})) == 1
    # a failed sensor is never read as "nobody waits"
    assert next_phase(with_readings(three, {**empty, ids[2]: (FAILED, FAILED)})) == 1
    # no phase wanted: the next one that releases something new
    idle = {mid: (0.0, 0.0) for mid in ids}
    assert next_phase(with_readings(three, idle)) == 1
    # from the last phase the search wraps round: P1 empty, so P2
    last = replace(three, current_phase=2)
    assert next_phase(with_readings(last, {ids[0]: (0.0, 0.0), ids[1]: (0.0, 0.0)})) == 1
    # no phase wanted, and P2 adds nothing to P1: the first that releases something new
    subset = replace(three, phases=((ids[0], ids[1]), (ids[1],), (ids[4], ids[5])))
    assert next_phase(with_readings(subset, idle)) == 2
    # a call for a movement the current phase already serves keeps a phase in the cycle
    shared = replace(three, phases=((ids[0], ids[1]), (ids[1], ids[2]), (ids[4], ids[5])))
    assert next_phase(with_readings(shared, {ids[2]: (0.0, 0.0)})) == 1


@pytest.mark.slow
@pytest.mark.parametrize("advisor", ["unitsa", "presslight"])
def test_training_environment_passes_gymnasium_checks(advisor: str) -> None:
    from gymnasium.utils.env_checker import check_env

    from rl_training.junction_env import JunctionEnv
    from rl_training.train import RECIPES

    env = JunctionEnv(RunSpec(horizon=60), encoding=RECIPES[advisor].encoding())
    try:
        check_env(env, skip_render_check=True)
    finally:
        env.close()


@pytest.mark.slow
def test_on_a_grid_the_other_junctions_follow_max_pressure_while_one_learns() -> None:
    """One junction of shanghai learns (here it only ever keeps); every other one is driven,
    not left on its first phase."""
    from rl_training.junction_env import JunctionEnv

    env = JunctionEnv(RunSpec(network="shanghai", horizon=300), seed=4)
    try:
        env.reset()
        assert len(env.neighbours) == 17 and env.junction not in env.neighbours
        served = {jid: set() for jid in env.neighbours}
        for _ in range(50):
            env.step(0)
            for jid in served:
                served[jid].add(env.sim.observe(jid).current_phase)
        assert env.sim.observe(env.junction).current_phase == 0
        assert all(len(phases) > 1 for phases in served.values())
    finally:
        env.close()


def test_every_rl_advisor_has_one_training_recipe() -> None:
    from advisors.registry import RL_ADVISORS
    from rl_training.train import RECIPES

    assert tuple(RECIPES) == RL_ADVISORS


# the training the resume tests stop after its first validation
INTERRUPTED_SPEC = RunSpec(seed=7, horizon=600, ignore_junction_blocker=None)


@pytest.fixture(scope="module")
def interrupted(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The resume point of an IntelliLight training of 1,300 steps stopped by a Ctrl-C right
    after its first validation (600 steps); each test works on a copy."""
    from rl_training import train as training

    folder = tmp_path_factory.mktemp("interrupted")
    saved = training.ResumePoint.save

    def save_then_stop(self, *args) -> None:
        saved(self, *args)
        raise KeyboardInterrupt  # as a user's Ctrl-C right after the first validation

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(training.ResumePoint, "save", save_then_stop)
        with pytest.raises(KeyboardInterrupt):
            train("intellilight", 1_300, 1, INTERRUPTED_SPEC, out_dir=folder, eval_every=600)
    return folder


@pytest.mark.slow
def test_an_interrupted_training_resumes_from_its_last_validation(
    tmp_path: Path, interrupted: Path, capsys
) -> None:
    import shutil

    spec = INTERRUPTED_SPEC
    shutil.copytree(interrupted, tmp_path, dirs_exist_ok=True)
    assert (tmp_path / "intellilight.resume.zip").is_file()
    assert not (tmp_path / "intellilight.pt").exists()  # nothing shipped from half a training
    point = tmp_path / "intellilight.resume.json"
    state = json.loads(point.read_text())
    assert state["run"][-2:] == ["--ignore-junction-blocker", "never"]
    state["run"] = state["run"][:-2]  # as saved before the option, when leaving it out meant never
    point.write_text(json.dumps(state))
    with pytest.raises(ValueError, match="differs in steps"):
        train("intellilight", 2_000, 1, spec, out_dir=tmp_path, eval_every=600, resume=True)
    record = train("intellilight", 1_300, 1, spec, out_dir=tmp_path, eval_every=600, resume=True)
    assert record["resumed_at_steps"] == [600]
    steps = [s for s, _ in record["validation"]["att_by_steps"]]
    assert steps == [600, 1_200, 1_300]  # the first from before the interruption
    assert not list(tmp_path.glob("*.resume*"))  # the resume point goes with the shipped weights
    said = capsys.readouterr().err
    line = r"intellilight: [\d,]+/1,300 steps, episode ATT [\d.]+ s \(last \d\), "
    assert re.search(line + r"best validation [\d.]+ s at 600, \d+ s", said), said
    with pytest.raises(ValueError, match="nothing to resume"):
        train("intellilight", 1_300, 1, spec, out_dir=tmp_path, resume=True)


def test_a_training_environment_over_several_networks_draws_one_per_episode() -> None:
    """UniTSA's one model trains over several junction shapes: each hour is on one of them,
    drawn from the environment's seed, so the same seed gives the same sequence."""
    from rl_training.junction_env import JunctionEnv

    specs = [RunSpec(network="four_way", horizon=30), RunSpec(network="t_2lane", horizon=30)]

    def drawn(seed: int) -> list[tuple[str, int]]:
        env = JunctionEnv(specs, seed=seed)
        try:
            out = []
            for _ in range(6):
                _, info = env.reset()
                movements = len(env.sim.network.junctions[env.junction].movements)
                out.append((info["network"], movements))
            return out
        finally:
            env.close()

    first = drawn(3)
    assert first == drawn(3)
    # both shapes come up, each with its own junction: 12 movements on the cross, 6 on the T
    assert {n for n, _ in first} == {"four_way", "t_2lane"}
    assert {n: m for n, m in first} == {"four_way": 12, "t_2lane": 6}
    with pytest.raises(ValueError, match="one decision interval"):
        JunctionEnv([specs[0], replace(specs[1], interval=10.0)])


def test_a_baseline_refuses_several_training_networks(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="presslight is trained per network"):
        train("presslight", 100, 1, RunSpec(), out_dir=tmp_path, networks=("t_2lane",))
    with pytest.raises(ValueError, match="teacher must be one of: cyclic_pressure"):
        train("unitsa", 100, 1, RunSpec(), out_dir=tmp_path, imitate="sotl", networks=("t_2lane",))


@pytest.mark.slow
def test_unitsa_trains_over_several_networks_and_scores_them_against_max_pressure(
    tmp_path: Path,
) -> None:
    spec = RunSpec(horizon=300)
    record = train(
        "unitsa", 300, 1, spec, out_dir=tmp_path, imitate="none", eval_every=300,
        networks=("t_2lane", "cross_3x2"),
    )  # fmt: skip
    assert set(record["networks"]) == {"four_way", "t_2lane", "cross_3x2"}
    validation = record["validation"]
    assert set(validation["reference_att"]) == set(record["networks"])
    steps, each = validation["att_by_network_by_steps"][-1]
    score = dict(validation["att_by_steps"])[steps]
    # the score is the mean over the networks of ATT relative to MaxPressure's
    relative = [each[n] / validation["reference_att"][n] for n in each]
    assert score == pytest.approx(sum(relative) / len(relative), abs=1e-3)
    assert validation["shipped_att"] == min(s for _, s in validation["att_by_steps"])
    UniTSA(weights=str(tmp_path / "unitsa.pt"))  # the shipped file loads as a UniTSA


class _Planted:
    """A pickle that, when read, leaves a file behind (as a hostile one would run code)."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


class _ResumeCopies:
    """Copies of an interrupted training's folder, one per damage done to it."""

    def __init__(self, tmp_path: Path, interrupted: Path):
        import shutil

        self.tmp_path = tmp_path
        shutil.copytree(interrupted, tmp_path / "good")

    def damaged(self, name: str) -> Path:
        import shutil

        folder = self.tmp_path / name
        shutil.copytree(self.tmp_path / "good", folder)
        return folder

    @staticmethod
    def rewrite_data(folder: Path, change) -> None:
        import zipfile

        path = folder / "intellilight.resume.zip"
        with zipfile.ZipFile(path) as archive:
            entries = {n: archive.read(n) for n in archive.namelist()}
        data = json.loads(entries["data"])
        change(data)
        entries["data"] = json.dumps(data).encode()
        with zipfile.ZipFile(path, "w") as archive:
            for n, content in entries.items():
                archive.writestr(n, content)

    @staticmethod
    def resumed(folder: Path):
        spec = INTERRUPTED_SPEC
        return train("intellilight", 1_300, 1, spec, out_dir=folder, eval_every=600, resume=True)


@pytest.mark.slow
def test_a_resume_point_is_read_without_unpickling_and_damage_is_one_error(
    tmp_path: Path, interrupted: Path
) -> None:
    """--resume once unpickled the SB3 zip's ``:serialized:`` entries and the replay buffer,
    so a planted file ran code; now neither is unpickled, and a damaged file is one error
    naming it."""
    import base64

    import cloudpickle

    from rl_training.resume_point import ResumeError

    copies = _ResumeCopies(tmp_path, interrupted)
    marker = tmp_path / "code-ran"
    planted = base64.b64encode(cloudpickle.dumps(_Planted(marker))).decode()
    # a pickle in place of a setting the recipe makes: never read, the recipe's own stands in
    swapped = copies.damaged("swapped")
    copies.rewrite_data(swapped, lambda d: d.update(lr_schedule={":serialized:": planted}))
    (swapped / "intellilight.resume.buffer.pkl").write_bytes(pickle.dumps(_Planted(marker)))
    record = copies.resumed(swapped)
    assert record["resumed_at_steps"] == [600] and not marker.exists()

    foreign = copies.damaged("foreign")
    copies.rewrite_data(foreign, lambda d: d.update(evil={":serialized:": planted}))
    with pytest.raises(ResumeError, match=r"holds pickled entries this training does not make"):
        copies.resumed(foreign)
    assert not marker.exists()

    for suffix, content in (
        (".zip", b"PK\x03\x04 truncated"),
        (".best.pt", b"not torch"),
        (".buffer.npz", b"not numpy"),
        (".json", b"{"),
    ):
        folder = copies.damaged("bad" + suffix)
        (folder / f"intellilight.resume{suffix}").write_bytes(content)
        with pytest.raises(ResumeError) as error:
            copies.resumed(folder)
        assert f"intellilight.resume{suffix} cannot be read" in str(error.value)
        assert "start afresh" in str(error.value)
    objects = copies.damaged("objects")
    np.savez(objects / "intellilight.resume.buffer.npz", meta=np.array([0, 0]),
             observations=np.array([object()], dtype=object))  # fmt: skip
    with pytest.raises(ResumeError, match="buffer.npz cannot be read"):
        copies.resumed(objects)
    assert not marker.exists()


def test_the_junction_environment_is_registered_and_passes_gymnasiums_checks() -> None:
    import gymnasium
    from gymnasium.utils.env_checker import check_env

    from rl_training import JUNCTION_ENV

    env = gymnasium.make(JUNCTION_ENV, spec=RunSpec(network="three_way", horizon=60))
    try:
        check_env(env.unwrapped, skip_render_check=True)
        obs, info = env.reset(seed=3)
        assert env.observation_space.contains(obs) and info["network"] == "three_way"
        steps, done = 0, False
        while not done:
            obs, reward, done, truncated, info = env.step(env.action_space.sample())
            steps += 1
        assert steps == 12 and info["episode_att"] > 0  # 60 s in decisions of 5 s
    finally:
        env.close()


def test_the_network_environment_drives_every_light_and_passes_gymnasiums_checks() -> None:
    import gymnasium
    from gymnasium.utils.env_checker import check_env

    from rl_training import NETWORK_ENV

    env = gymnasium.make(NETWORK_ENV, spec=RunSpec(network="shanghai", horizon=60))
    try:
        check_env(env.unwrapped, skip_render_check=True)
        obs, info = env.reset(seed=3)
        assert obs.shape[0] == len(info["junctions"]) == 18
        assert list(env.action_space.nvec) == [
            len(env.unwrapped.sim.network.junctions[j].phases) for j in info["junctions"]
        ]
        steps, done, rewards = 0, False, []
        while not done:
            obs, reward, done, truncated, info = env.step(env.action_space.sample())
            steps, rewards = steps + 1, [*rewards, reward]
        assert steps == 12 and info["episode_att"] > 0 and all(r <= 0 for r in rewards)
    finally:
        env.close()
