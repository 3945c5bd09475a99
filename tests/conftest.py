from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
COLOGNE1 = ROOT.parent / "shared" / "networks" / "cologne1"

needs_cologne1 = pytest.mark.skipif(
    not (COLOGNE1 / "cologne1.sumocfg").is_file(),
    reason="../shared/networks/cologne1 is not present",
)

SHARED = ROOT.parent / "shared" / "networks"


@pytest.fixture(autouse=True, scope="session")
def users_weights_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The user's weights folder of every test and the commands it starts: an empty one of
    its own, so a test neither reads weights a developer trained nor writes into theirs."""
    from advisors.rl.weights_folders import USER_ENV

    folder = tmp_path_factory.mktemp("users-weights")
    os.environ[USER_ENV] = str(folder)
    return folder


REAL_NETWORKS = ("cologne1", "ingolstadt21", "arterial4x4", "grid4x4")


def shared_config(name: str) -> Path:
    return SHARED / name / f"{name}.sumocfg"


def needs_shared(name: str) -> pytest.MarkDecorator:
    return pytest.mark.skipif(
        not shared_config(name).is_file(), reason=f"../shared/networks/{name} is not present"
    )


def small_unitsa_ppo(env, own_critic: bool):
    """A UniTSA-shaped PPO over ``env`` that updates after 16 steps (SB3 loads lazily)."""
    from stable_baselines3 import PPO

    from rl_training.train import ppo_policy_kwargs

    return PPO(
        "MlpPolicy",
        env,
        n_steps=16,
        batch_size=16,
        device="cpu",
        seed=0,
        policy_kwargs=ppo_policy_kwargs("unitsa", own_critic=own_critic),
    )


# a bundled grid of 18 lights, and a real map of 21 (clustered junctions, 166-character SUMO
# ids, 2 to 8 phases): the pair that tests checking every junction of a map run on
GRID_AND_CITY = [
    pytest.param(("shanghai", 18), id="shanghai"),
    pytest.param(
        (str(shared_config("ingolstadt21")), 21),
        id="ingolstadt21",
        marks=needs_shared("ingolstadt21"),
    ),
]


def bundled_model(name: str):
    """The NetworkModel of bundled network ``name``, named as runs name it."""
    from sumo_runtime.network_file import load_network
    from sumo_runtime.scenarios import BUNDLED

    return load_network(BUNDLED[name].net_file, name)


def cologne1_named(folder: Path, name: str) -> Path:
    """A .sumocfg called ``name`` in ``folder`` that runs cologne1's network and demand."""
    config = folder / f"{name}.sumocfg"
    config.write_text(
        f'<configuration><input><net-file value="{COLOGNE1 / "cologne1.net.xml"}"/>'
        f'<route-files value="{COLOGNE1 / "cologne1.rou.xml"}"/></input>'
        '<time><begin value="25200"/><end value="28800"/></time></configuration>'
    )
    return config
