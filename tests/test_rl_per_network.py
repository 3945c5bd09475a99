"""The baselines are trained where they run: weights per network, chosen by network name,
and one clear error where a network has none. AttendLight scores every phase with one shared
scorer (what made it learn)."""

from __future__ import annotations

from pathlib import Path

import anyio
import numpy as np
import pytest
import torch
from mcp import Client
from stable_baselines3.common.vec_env import DummyVecEnv

from advisors import make_advisor
from advisors.registry import PER_NETWORK
from advisors.rl.baseline_models import (
    MAX_PHASES,
    NO_PHASE,
    ShippedPolicy,
    attendlight_state,
    build_network,
    shipped_weights,
)
from advisors.rl.weights_folders import SHIPPED, user_weights
from rl_training.train import _make_env, _model, inference_network, weights_folder
from server.settings import ServerSettings
from sumo_runtime.network_file import load_network
from sumo_runtime.observation import JunctionObservation, MovementObservation
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.scenarios import BUNDLED

from .conftest import COLOGNE1, ROOT, bundled_model, cologne1_named, needs_cologne1
from .server_helpers import MonitoredServer
from .test_cli_errors import _cli, _one_error


@pytest.mark.parametrize("name", PER_NETWORK)
def test_a_baseline_loads_the_weights_of_its_network(name: str) -> None:
    four_way = bundled_model("four_way")
    assert shipped_weights(name, four_way) == SHIPPED / "four_way" / f"{name}.pt"
    assert isinstance(make_advisor(name, four_way), ShippedPolicy)
    with pytest.raises(ValueError) as missing:
        make_advisor(name, load_network(BUNDLED["four_way"].net_file, "atlantis"))
    message = str(missing.value)
    assert f"{name} has no weights for network 'atlantis'" in message
    assert "four_way" in message  # a network that has them
    assert f"lalight train --advisor {name} --network <atlantis's .sumocfg>" in message
    with pytest.raises(ValueError, match="trained per network"):
        make_advisor(name)


@pytest.mark.parametrize("name", PER_NETWORK)
def test_another_network_of_the_same_name_does_not_get_its_weights(name: str) -> None:
    """A user's own four_way.sumocfg is not the bundled four_way its weights were trained on."""
    impostor = load_network(BUNDLED["three_way"].net_file, "four_way")
    with pytest.raises(ValueError, match="trained on another network of that name"):
        make_advisor(name, impostor)


def test_training_writes_a_baseline_beside_its_network_name_in_the_users_folder() -> None:
    user = user_weights()
    assert weights_folder("presslight", RunSpec(network="three_way")) == user / "three_way"
    assert weights_folder("unitsa", RunSpec(network="three_way")) == user  # one model
    assert not user.is_relative_to(SHIPPED.parent)


@needs_cologne1
def test_no_weights_for_the_network_is_one_cli_error(tmp_path: Path) -> None:
    city = str(cologne1_named(tmp_path, "no_weights_city"))
    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text("{}")  # an earlier run's: the errors leave it alone
    for command in (
        ["run", "--controller", "attendlight"],
        ["agent", "--autopilot", "attendlight+emergency"],
    ):
        proc = _cli(*command, "--network", city, "--horizon", "60", "--out", str(out))
        _one_error(proc, "attendlight has no weights for network 'no_weights_city'")
        assert [p.name for p in out.iterdir()] == ["summary.json"]
    proc = _cli("serve", "--network", city, "--autopilot", "presslight")
    _one_error(proc, "presslight has no weights for network 'no_weights_city'")
    proc = _cli("bench", "--networks", f"four_way,{city}", "--controllers", "presslight")
    _one_error(proc, "presslight has no weights for network 'no_weights_city'")
    assert not (ROOT / "runs" / "sweep" / "runs" / "no_weights_city").exists()  # none started


@needs_cologne1
def test_no_weights_for_the_network_is_a_clear_tool_error(tmp_path: Path) -> None:
    city = str(cologne1_named(tmp_path, "no_weights_city"))
    srv = MonitoredServer(RunSpec(network=city, horizon=60), ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(srv.server) as c:
            asked = await c.call_tool(
                "get_auxiliary_decision", {"junction_id": "L1", "advisor": "intellilight"}
            )
            after = await c.call_tool("step", {"seconds": 5})
        return asked, after

    asked, after = anyio.run(go)
    # an RL advisor without weights for the served network is not offered at all: asked for,
    # it is refused with the usable ones named
    assert asked.is_error
    text = asked.content[0].text
    assert text.startswith('get_auxiliary_decision: advisor="intellilight" is not valid')
    assert '"max_pressure"' in text and '"auto"' in text and "presslight" not in text
    assert not after.is_error  # the run goes on


def _junction(phases: tuple[tuple[str, ...], ...], current: int = 0) -> JunctionObservation:
    queues = {"N-s": 12.0, "S-s": 10.0, "E-s": 1.0, "W-s": 0.0}
    moves = tuple(
        MovementObservation(m, "s", (f"{m}_0",), 5 * q, q, 300.0, 0.0) for m, q in queues.items()
    )
    return JunctionObservation("J", 100.0, moves, phases, current, 30.0, False)


def test_attendlight_judges_a_phase_by_its_movements_not_its_index(tmp_path: Path) -> None:
    """The exported network is the SB3 policy's actor; phases the junction lacks get no
    probability; swapping two phases swaps their logits (one scorer for every phase)."""
    vec = DummyVecEnv([_make_env(0, [RunSpec(horizon=60)], "attendlight")])
    model = _model("attendlight", vec, 1, None)
    frame = vec.reset()
    vec.close()
    net = inference_network("attendlight", model)
    x = torch.as_tensor(frame)
    with torch.no_grad():
        expected = model.policy.get_distribution(x).distribution.logits
        assert torch.allclose(torch.log_softmax(net(x), dim=1), expected, atol=1e-5)
    torch.save(net.state_dict(), tmp_path / "attendlight.pt")
    loaded = build_network("attendlight")
    loaded.load_state_dict(torch.load(tmp_path / "attendlight.pt", weights_only=True))

    ns, ew = ("N-s", "S-s"), ("E-s", "W-s")
    with torch.no_grad():
        one = loaded(torch.as_tensor(attendlight_state(_junction((ns, ew))))[None])[0]
        swapped = loaded(torch.as_tensor(attendlight_state(_junction((ew, ns))))[None])[0]
    assert one[2:].tolist() == [NO_PHASE] * (MAX_PHASES - 2)
    assert np.allclose(one[:2].numpy(), swapped[:2].flip(0).numpy(), atol=1e-5)
    assert one[0] != one[1]  # the two phases' queues differ, and so do their logits
    advisor = ShippedPolicy("attendlight", tmp_path / "attendlight.pt")
    assert advisor.decide(_junction((ns, ew))).phase in (0, 1)


@needs_cologne1
def test_training_a_copy_under_a_bundled_name_leaves_the_shipped_weights_alone(
    tmp_path: Path, users_weights_folder: Path
) -> None:
    """cologne1 under the bundled name four_way, trained without --out: the weights go to
    the user's folder, the package's four_way weights stay byte for byte, and each network
    still runs on the weights trained on its own file."""
    shipped = SHIPPED / "four_way" / "presslight.pt"
    before = {p.name: p.read_bytes() for p in shipped.parent.iterdir()}
    city = cologne1_named(tmp_path, "four_way")
    trained = _cli("train", "--advisor", "presslight", "--network", str(city), "--steps", "60",
                   "--eval-every", "60", "--horizon", "120")  # fmt: skip
    assert trained.returncode == 0, trained.stderr
    assert {p.name: p.read_bytes() for p in shipped.parent.iterdir()} == before
    mine = users_weights_folder / "four_way" / "presslight.pt"
    assert mine.is_file() and not list(mine.parent.glob("*.resume.*"))
    nets = {"four_way": BUNDLED["four_way"].net_file, str(city): COLOGNE1 / "cologne1.net.xml"}
    for network, weights in (("four_way", shipped), (str(city), mine)):
        assert shipped_weights("presslight", load_network(nets[network], "four_way")) == weights
        run = _cli("run", "--network", network, "--controller", "presslight", "--horizon", "60",
                   "--out", str(tmp_path / Path(network).stem / "run"))  # fmt: skip
        assert run.returncode == 0, run.stderr
        assert ("using your own weights" in run.stderr) == (weights == mine), run.stderr
