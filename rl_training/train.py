"""``lalight train``: stable-baselines3 over vectorised SUMO environments (PPO for UniTSA and
AttendLight, DQN for IntelliLight and PressLight, as their papers train them).

Every environment runs in its own process (libsumo holds one simulation per process). The
trained policy is exported as a small state dict that ``advisors.rl`` loads with PyTorch
alone, together with a JSON record of the command, seed, steps and wall time.
"""

from __future__ import annotations

import json
import shutil
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path
from typing import Any

import torch
from gymnasium import spaces
from stable_baselines3 import DQN, PPO
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv
from torch import nn

from advisors import ADVISORS
from advisors.registry import PER_NETWORK
from advisors.rl.attention_model import MovementAttention, PolicyHead
from advisors.rl.baseline_models import MAX_PHASES, PhaseAttention, build_network
from advisors.rl.weights_folders import user_weights
from sumo_runtime.child_process import ctrl_c_held_from_children
from sumo_runtime.errors import InputError
from sumo_runtime.run_setup import check_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.sources import file_sha256, network_name, resolve_network

from .encodings import BaselineEncoding, Encoding, UniTSAEncoding
from .imitation import TEACHERS, dagger
from .junction_env import JunctionEnv
from .resume_point import ResumeError, ResumePoint
from .validation import VALIDATION_SEEDS, mean_att


class _NetworkExtractor(BaseFeaturesExtractor):
    """SB3's feature-extractor interface around one of the inference networks' front ends."""

    network: type[nn.Module]

    def __init__(self, observation_space: spaces.Box):
        net = self.network()
        super().__init__(observation_space, net.features_dim)
        self.net = net

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return self.net(observations)


class UniTSAExtractor(_NetworkExtractor):
    network = MovementAttention


class AttendLightExtractor(_NetworkExtractor):
    network = PhaseAttention


class _LogitsAndCritic(nn.Module):
    """AttendLight's latent: its phase logits as they are for the actor, one layer over the
    junction's pooled state for the critic."""

    latent_dim_pi = MAX_PHASES

    def __init__(self, features_dim: int, hidden: int, activation: type[nn.Module]):
        super().__init__()
        self.latent_dim_vf = hidden
        self.value = nn.Sequential(nn.Linear(features_dim - MAX_PHASES, hidden), activation())

    def forward(self, features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        return self.forward_actor(features), self.forward_critic(features)

    def forward_actor(self, features: torch.Tensor) -> torch.Tensor:
        return features[..., :MAX_PHASES]

    def forward_critic(self, features: torch.Tensor) -> torch.Tensor:
        return self.value(features[..., MAX_PHASES:])


class PhaseScorePolicy(ActorCriticPolicy):
    """PPO's actor-critic with AttendLight's phase logits as the action logits, unchanged
    (SB3's usual linear action layer would mix the phases again); the critic is the first
    ``vf`` layer of ``net_arch`` over the pooled state."""

    def _build_mlp_extractor(self) -> None:
        hidden = self.net_arch["vf"][0]  # type: ignore[index]
        self.mlp_extractor = _LogitsAndCritic(self.features_dim, hidden, self.activation_fn)

    def _build(self, lr_schedule) -> None:
        super()._build(lr_schedule)
        self.action_net = nn.Identity()
        self.optimizer = self.optimizer_class(
            self.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs
        )


def _unitsa_network(policy) -> nn.Module:
    net = PolicyHead()
    net.features.load_state_dict(policy.features_extractor.net.state_dict())
    net.policy[0].load_state_dict(policy.mlp_extractor.policy_net[0].state_dict())
    net.action.load_state_dict(policy.action_net.state_dict())
    return net


def _attendlight_network(policy) -> nn.Module:
    net = build_network("attendlight")
    net.attention.load_state_dict(policy.features_extractor.net.state_dict())
    return net


def _q_network(advisor: str) -> Callable[[object], nn.Module]:
    def export(policy) -> nn.Module:
        net = build_network(advisor)
        net.load_state_dict(policy.q_net.q_net.state_dict())
        return net

    return export


@dataclass(frozen=True)
class Recipe:
    """How one RL advisor trains, as its paper does."""

    encoding: Callable[[], Encoding]  # what it sees, does and is rewarded for
    algorithm: type[PPO] | type[DQN]
    export: Callable[[object], nn.Module]  # the SB3 policy's acting part -> inference network
    extractor: type[_NetworkExtractor] | None = None  # the PPO front end
    teacher: str | None = None  # imitation warm start unless told otherwise
    policy: type[ActorCriticPolicy] | str = "MlpPolicy"  # the PPO actor-critic


RECIPES = {
    "unitsa": Recipe(UniTSAEncoding, PPO, _unitsa_network, UniTSAExtractor, "cyclic_pressure"),
    # both papers train a deep Q-network
    "intellilight": Recipe(
        partial(BaselineEncoding, "intellilight"), DQN, _q_network("intellilight")
    ),
    "presslight": Recipe(partial(BaselineEncoding, "presslight"), DQN, _q_network("presslight")),
    "attendlight": Recipe(
        partial(BaselineEncoding, "attendlight"),
        PPO,
        _attendlight_network,
        AttendLightExtractor,
        policy=PhaseScorePolicy,
    ),
}


def ppo_policy_kwargs(advisor: str, own_critic: bool = False) -> dict:
    """The actor-critic shape of the PPO advisors (a critic of its own after a warm start)."""
    return {
        "features_extractor_class": RECIPES[advisor].extractor,
        "net_arch": {"pi": [64], "vf": [64]},
        "activation_fn": nn.Tanh,
        "share_features_extractor": not own_critic,
    }


def _make_env(rank: int, specs: Sequence[RunSpec], advisor: str):
    def build() -> JunctionEnv:
        encoding = RECIPES[advisor].encoding()
        return JunctionEnv(specs, seed=specs[0].seed * 1000 + rank, encoding=encoding)

    return build


def _model(advisor: str, vec, seed: int, tensorboard: str | None, fine_tune: bool = False):
    common = {"seed": seed, "device": "cpu", "tensorboard_log": tensorboard, "verbose": 0}
    if RECIPES[advisor].algorithm is DQN:
        return DQN(
            "MlpPolicy",
            vec,
            policy_kwargs={"net_arch": [64, 64]},
            learning_rate=5e-4,
            buffer_size=100_000,
            learning_starts=1_000,
            batch_size=64,
            gamma=0.95,
            train_freq=1,
            target_update_interval=500,
            exploration_fraction=0.1,
            exploration_final_eps=0.01,
            **common,
        )
    return PPO(
        RECIPES[advisor].policy,
        vec,
        # a critic of its own can be fitted to the warm start's returns without touching
        # the cloned actor
        policy_kwargs=ppo_policy_kwargs(advisor, own_critic=fine_tune),
        n_steps=512,
        batch_size=256,
        n_epochs=5,
        # after cloning, small careful steps keep PPO from undoing the warm start
        learning_rate=2e-5 if fine_tune else 3e-4,
        clip_range=0.1 if fine_tune else 0.2,
        target_kl=0.01 if fine_tune else None,
        gamma=0.95,
        ent_coef=0.0 if fine_tune else 0.01,
        **common,
    )


def inference_network(advisor: str, model) -> nn.Module:
    """Copy the parts of the SB3 policy that act into the inference network."""
    return RECIPES[advisor].export(model.policy)


def next_multiple(steps: int, every: int) -> int:
    """The first multiple of ``every`` after ``steps``."""
    return (steps // every + 1) * every


REFERENCE = "max_pressure"  # what validation on several networks measures against


class BestCheckpoint(BaseCallback):
    """Every ``every`` steps, scores the policy on validation hours (seeds apart from the
    reported ones) and keeps the best; training curves of these methods are noisy, and the
    last policy is not always the best one seen. The score is the ATT on one network; on
    several, the mean over them of ATT / MaxPressure's ATT on the same hours (networks of
    different sizes weigh the same)."""

    def __init__(self, advisor: str, specs: Sequence[RunSpec], path: Path, every: int):
        super().__init__()
        self.advisor, self.specs, self.path, self.every = advisor, list(specs), path, every
        self.reference: dict[str, float] = {}  # network -> MaxPressure's validation ATT
        self.by_network: list[tuple[int, dict[str, float]]] = []
        # candidates are scored from a scratch file: the weights at ``path`` stay as they
        # were until training ends, even if it is interrupted
        self.scratch = Path(tempfile.mkdtemp(prefix="lalight-train-")) / f"{advisor}.pt"
        self.best: tuple[float, int, dict] | None = None
        self.scores: list[tuple[int, float]] = []
        self.next_at = every
        self.after_score: Callable[[], None] | None = None  # e.g. save a resume point

    @property
    def relative(self) -> bool:
        return len(self.specs) > 1

    def describe(self, score: float) -> str:
        return f"{score:.3f}x {REFERENCE}" if self.relative else f"{score:.1f} s"

    def score(self, model, steps: int) -> None:
        net = inference_network(self.advisor, model)
        torch.save(net.state_dict(), self.scratch)
        atts = {s.network: mean_att(self.advisor, self.scratch, s) for s in self.specs}
        if self.relative:
            for s in self.specs:
                if s.network not in self.reference:
                    self.reference[s.network] = round(mean_att(REFERENCE, None, s), 2)
            score = sum(atts[n] / self.reference[n] for n in atts) / len(atts)
            self.by_network.append((steps, {n: round(a, 2) for n, a in atts.items()}))
            shown = self.describe(score)
            shown += " (" + ", ".join(f"{n} {a:.1f} s" for n, a in atts.items()) + ")"
        else:
            score = next(iter(atts.values()))
            shown = f"ATT {self.describe(score)}"
        print(f"{self.advisor}: {steps} steps, validation {shown}", file=sys.stderr)
        self.scores.append((steps, round(score, 4 if self.relative else 2)))
        if self.best is None or score < self.best[0]:
            self.best = (score, steps, {k: v.clone() for k, v in net.state_dict().items()})
        if self.after_score is not None:
            self.after_score()

    def _on_training_start(self) -> None:
        self.next_at = next_multiple(self.model.num_timesteps, self.every)  # after a resume

    def _on_step(self) -> bool:
        if self.num_timesteps >= self.next_at:
            self.next_at += self.every
            self.score(self.model, self.num_timesteps)
        return True

    def save_best(self) -> None:
        assert self.best is not None
        self.path.parent.mkdir(parents=True, exist_ok=True)
        torch.save(self.best[2], self.path)

    def remove_scratch(self) -> None:
        shutil.rmtree(self.scratch.parent, ignore_errors=True)


class Progress(BaseCallback):
    """A line on stderr about every 5% of the steps: steps done, the latest episodes' ATT and
    the best validation so far."""

    def __init__(self, advisor: str, total: int, best: BestCheckpoint, started: float):
        super().__init__()
        self.advisor, self.total, self.best, self.started = advisor, total, best, started
        self.every = max(total // 20, 1)
        self.next_at = self.every
        self.episodes: list[float] = []  # ATT of each finished training hour

    def _on_training_start(self) -> None:
        self.next_at = next_multiple(self.model.num_timesteps, self.every)  # after a resume

    def _on_step(self) -> bool:
        self.episodes += [i["episode_att"] for i in self.locals["infos"] if "episode_att" in i]
        if self.num_timesteps >= self.next_at:
            self.next_at += self.every
            print(self.line(), file=sys.stderr, flush=True)
        return True

    def line(self) -> str:
        parts = [f"{self.advisor}: {self.num_timesteps:,}/{self.total:,} steps"]
        if self.episodes:
            recent = self.episodes[-5:]
            parts.append(f"episode ATT {sum(recent) / len(recent):.1f} s (last {len(recent)})")
        if self.best.best is not None:
            score, steps, _ = self.best.best
            parts.append(f"best validation {self.best.describe(score)} at {steps:,}")
        parts.append(f"{time.perf_counter() - self.started:.0f} s")
        return ", ".join(parts)


def resume_point(
    point: ResumePoint,
    fresh,
    vec,
    checkpoints: BestCheckpoint,
    expected: dict,
    tensorboard: str | None,
) -> tuple[object, dict]:
    """The saved model on ``vec`` and the saved state, after checking it is the same
    training (advisor, run specification, seed, steps); ``fresh``: a new model of the
    recipe."""
    state = point.record()
    differs = [k for k, v in expected.items() if state.get(k) != v]
    if differs:
        raise InputError(
            f"the training to resume in {point.folder} differs in {', '.join(differs)}; "
            "give the command it was started with, or drop --resume to start afresh"
        )
    model = point.load_model(fresh, vec, tensorboard)
    if model.num_timesteps != state.get("at_steps"):
        raise InputError(f"the resume point in {point.folder} is incomplete; start afresh")
    try:
        checkpoints.scores = [tuple(s) for s in state["scores"]]
        checkpoints.reference = state.get("reference", {})
        checkpoints.by_network = [(k, dict(v)) for k, v in state.get("by_network", [])]
        checkpoints.best = (state["best"]["att"], state["best"]["steps"], point.best())
        state["wall_seconds"] = float(state["wall_seconds"])
        state["resumed_at_steps"] = list(state["resumed_at_steps"])
        state["warm_start"] = state.get("warm_start")
        return model, state
    except ResumeError:
        raise
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(
            f"{point.file('.json')} lacks what a resume needs ({exc}); start afresh"
        ) from None


def save_point(point: ResumePoint, model, checkpoints: BestCheckpoint, state: dict) -> None:
    assert checkpoints.best is not None
    best = {"att": checkpoints.best[0], "steps": checkpoints.best[1]}
    record = {**state, "at_steps": model.num_timesteps}
    record |= {"scores": checkpoints.scores, "best": best}
    record |= {"reference": checkpoints.reference, "by_network": checkpoints.by_network}
    point.save(model, checkpoints.best, record)


def weights_folder(advisor: str, spec: RunSpec) -> Path:
    """Where a training without ``--out`` puts ``advisor``'s weights, in the user's weights
    folder (never the package's): UniTSA's one model for every layout at its top, a
    baseline's in <name of the network it is trained on>/."""
    user = user_weights()
    return user / network_name(spec.network) if advisor in PER_NETWORK else user


def own_command() -> str:
    return " ".join(["lalight", "train", *sys.argv[2:]]) if len(sys.argv) > 1 else ""


def _checked(
    advisor: str,
    steps: int,
    jobs: int,
    eval_every: int,
    imitate: str | None,
    spec: RunSpec,
    networks: Sequence[str],
) -> tuple[str | None, list[RunSpec]]:
    """The teacher of the warm start (None: none) and the training networks' specs; one
    InputError for a mistake in any of them, before anything runs or is written."""
    if advisor not in RECIPES:
        raise InputError(f"unknown advisor {advisor!r} to train; valid: {', '.join(RECIPES)}")
    if steps < 1 or jobs < 1 or eval_every < 1:
        raise InputError("steps, jobs and eval_every must be at least 1")
    imitate = RECIPES[advisor].teacher if imitate is None else imitate
    imitate = None if imitate == "none" else imitate
    if imitate and imitate not in TEACHERS and imitate not in ADVISORS:
        valid = ", ".join([*TEACHERS, *sorted(ADVISORS), "none"])
        raise InputError(f"unknown teacher {imitate!r} to imitate; valid: {valid}")
    if imitate and RECIPES[advisor].algorithm is not PPO:
        raise InputError("imitation warm start is for the policy-gradient advisors")
    # each network once: a repeat would weigh it twice in training but once in validation
    names = list(dict.fromkeys([spec.network, *networks]))
    specs = [spec, *(replace(spec, network=n, routes=()) for n in names[1:])]
    if len(specs) > 1 and advisor in PER_NETWORK:
        raise InputError(f"{advisor} is trained per network: give it one --network")
    if len(specs) > 1 and imitate and imitate not in TEACHERS:
        valid = ", ".join(TEACHERS)
        raise InputError(f"on several networks the warm start's teacher must be one of: {valid}")
    for s in specs:  # a mistake in a network or its demand: one error here, not a worker's
        check_run(s)
    return imitate, specs


@dataclass
class _Learned:
    model: Any
    imitation: dict | None  # the warm start's record
    spent: float  # wall seconds of the interrupted trainings this one resumed
    resumed: list[int]  # the steps it was resumed at


def _learn(
    advisor: str,
    specs: list[RunSpec],
    steps: int,
    jobs: int,
    tensorboard: str | None,
    imitate: str | None,
    resume: bool,
    point: ResumePoint,
    same: dict,
    checkpoints: BestCheckpoint,
) -> _Learned:
    """The training itself, validated and saved at every ``eval_every`` steps."""
    seed = specs[0].seed
    started = time.perf_counter()
    envs = [_make_env(k, specs, advisor) for k in range(jobs)]
    vec = None
    try:
        # a Ctrl-C is ours to answer, not each environment's; one held while they start is
        # raised here, inside the try that closes them
        with ctrl_c_held_from_children():
            vec = SubprocVecEnv(envs, start_method="spawn") if jobs > 1 else DummyVecEnv(envs)
        fresh = _model(advisor, vec, seed, tensorboard, fine_tune=bool(imitate))
        if resume:
            model, state = resume_point(point, fresh, vec, checkpoints, same, tensorboard)
            done = _Learned(
                model,
                state["warm_start"],
                state["wall_seconds"],
                [*state["resumed_at_steps"], model.num_timesteps],
            )
        else:
            done = _Learned(fresh, None, 0.0, [])
            if imitate:
                teacher_env = _make_env(99, specs, advisor)()
                done.imitation = dagger(fresh.policy, teacher_env, imitate, seed=seed)

        def save() -> None:
            wall = done.spent + time.perf_counter() - started
            state = {**same, "warm_start": done.imitation, "wall_seconds": wall}
            save_point(point, done.model, checkpoints, {**state, "resumed_at_steps": done.resumed})

        checkpoints.after_score = save
        if done.imitation and not resume:
            checkpoints.score(done.model, 0)
        progress = Progress(advisor, steps, checkpoints, started - done.spent)
        done.model.learn(
            total_timesteps=steps - done.model.num_timesteps,
            progress_bar=False,
            callback=CallbackList([checkpoints, progress]),
            reset_num_timesteps=not resume,
        )
        if not checkpoints.scores or checkpoints.scores[-1][0] != done.model.num_timesteps:
            checkpoints.score(done.model, done.model.num_timesteps)
    finally:
        if vec is not None:
            vec.close()
        checkpoints.remove_scratch()  # a failed or interrupted training leaves no folder
    done.spent += time.perf_counter() - started
    return done


def _record(
    advisor: str,
    specs: list[RunSpec],
    steps: int,
    jobs: int,
    command: str | None,
    done: _Learned,
    weights: Path,
    checkpoints: BestCheckpoint,
) -> dict:
    """What the weights' JSON record says: how they were trained and validated."""
    spec = specs[0]
    hashes = {
        s.network: file_sha256(resolve_network(s.network, list(s.routes)).net_file) for s in specs
    }
    assert checkpoints.best is not None
    record = {
        "advisor": advisor,
        "command": command if command is not None else own_command(),
        "network": spec.network,
        "net_sha256": hashes[spec.network],
        "phases": spec.phases,
        **({"networks": hashes} if len(specs) > 1 else {}),
        "seed": spec.seed,
        "steps": steps,
        "jobs": jobs,
        "wall_seconds": round(done.spent, 1),
        "resumed_at_steps": done.resumed,
        "weights_bytes": weights.stat().st_size,
        "algorithm": type(done.model).__name__ + " (stable-baselines3), 5 s decisions",
        "warm_start": done.imitation,
        "validation": {
            "seeds": list(VALIDATION_SEEDS),
            "att_by_steps": checkpoints.scores,
            "shipped_after_steps": checkpoints.best[1],
            "shipped_att": round(checkpoints.best[0], 4 if checkpoints.relative else 2),
        },
    }
    if checkpoints.relative:
        # the scores above are then mean ATT / MaxPressure's ATT over the networks
        record["validation"] |= {
            "score": f"mean over the networks of ATT / {REFERENCE} ATT",
            "reference_att": checkpoints.reference,
            "att_by_network_by_steps": checkpoints.by_network,
        }
    return record


def train(
    advisor: str,
    steps: int,
    jobs: int,
    spec: RunSpec,
    out_dir: Path | None = None,
    tensorboard: str | None = None,
    imitate: str | None = None,
    eval_every: int = 10_000,
    command: str | None = None,
    resume: bool = False,
    networks: Sequence[str] = (),
) -> dict:
    """``spec``: the network, scenario, horizon and timings of the training hours, and the
    training seed. ``networks``: further networks (bundled or training shapes) whose hours
    are mixed in, one network drawn per episode; UniTSA's one model for every layout.
    ``imitate``: the teacher of the warm start; None means the advisor's default (its
    recipe's teacher), "none" none at all. ``command``: the command line the record keeps
    (default: this process's own). ``resume``: continue the interrupted training of the
    same command from its last validation (``ResumePoint``)."""
    imitate, specs = _checked(advisor, steps, jobs, eval_every, imitate, spec, networks)
    out_dir = weights_folder(advisor, spec) if out_dir is None else out_dir
    out_dir.mkdir(parents=True, exist_ok=True)
    point = ResumePoint(out_dir, advisor)
    same = {"advisor": advisor, "run": spec.to_argv(), "steps": steps, "jobs": jobs}
    if len(specs) > 1:
        same["networks"] = [s.network for s in specs]
    same |= {"imitate": imitate, "eval_every": eval_every}
    if resume and not point.exists():
        raise InputError(
            f"nothing to resume in {out_dir}: no {advisor}.resume.json there; "
            "start without --resume"
        )
    torch.manual_seed(spec.seed)
    # the environments already keep the cores busy: more torch threads only contend
    torch.set_num_threads(1)
    weights = out_dir / f"{advisor}.pt"
    checkpoints = BestCheckpoint(advisor, specs, weights, eval_every)
    done = _learn(
        advisor, specs, steps, jobs, tensorboard, imitate, resume, point, same, checkpoints
    )
    checkpoints.save_best()
    point.remove()
    record = _record(advisor, specs, steps, jobs, command, done, weights, checkpoints)
    (out_dir / f"{advisor}.json").write_text(json.dumps(record, indent=1))
    return record
