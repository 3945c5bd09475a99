"""The trained RL advisors that ship inside the package."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import torch

from advisors import make_advisor
from advisors.controller import AdvisorController
from advisors.registry import PER_NETWORK, RL_ADVISORS
from advisors.rl.attention_model import PolicyHead
from advisors.rl.baseline_models import build_network, shipped_weights
from advisors.rl.weights_folders import SHIPPED as WEIGHTS
from sumo_runtime.controller_loop import run_to_horizon
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.sources import network_name

from .conftest import COLOGNE1, GRID_AND_CITY, bundled_model, needs_cologne1


def test_weights_ship_small_with_the_record_that_made_them() -> None:
    """UniTSA's one model, and each baseline's weights for every network they ship for
    (four_way at least), each beside the record of its training on that network."""
    shipped = sorted(p for p in WEIGHTS.rglob("*.pt") if ".resume." not in p.name)
    names = {p.stem for p in shipped}
    assert names == set(RL_ADVISORS) and (WEIGHTS / "unitsa.pt") in shipped
    assert {p.stem for p in shipped if p.parent.name == "four_way"} == set(PER_NETWORK)
    for weights in shipped:
        meta = json.loads(weights.with_suffix(".json").read_text())
        assert meta["advisor"] == weights.stem and meta["steps"] > 0 and meta["wall_seconds"] > 0
        assert meta["command"].startswith("lalight train") and "seed" in meta
        assert meta["weights_bytes"] == weights.stat().st_size
        if weights.parent != WEIGHTS:  # trained on the network it is shipped for
            assert network_name(meta["network"]) == weights.parent.name
            assert shipped_weights(weights.stem, bundled_model(weights.parent.name)) == weights
        else:  # UniTSA: three_way and shanghai, on which results are reported, stay zero-shot
            trained_on = {network_name(n) for n in meta.get("networks", [meta["network"]])}
            assert trained_on and trained_on.isdisjoint({"three_way", "shanghai"})
        net = build_network(weights.stem) if weights.parent != WEIGHTS else PolicyHead()
        net.load_state_dict(torch.load(weights, weights_only=True))  # today's shapes
    assert sum(p.stat().st_size for p in shipped) < 10 * 1024 * 1024


def _short_run(network: str, controller: str, tmp_path: Path, horizon: float = 300.0):
    prepared = prepare_run(RunSpec(network=network, horizon=horizon), tmp_path)
    ctl = AdvisorController(controller, prepared.network)
    return ctl, run_to_horizon(prepared.simulation(), ctl)


@pytest.mark.slow
@pytest.mark.parametrize("name", RL_ADVISORS)
def test_every_rl_advisor_drives_four_way(name: str, tmp_path: Path) -> None:
    _, metrics = _short_run("four_way", name, tmp_path)
    assert metrics.finished > 0


@pytest.mark.slow
def test_unitsa_runs_zero_shot_on_every_shanghai_junction(tmp_path: Path) -> None:
    ctl, metrics = _short_run("shanghai", "unitsa", tmp_path, horizon=200.0)
    assert len(ctl.advisors) == 18 and metrics.finished > 0


@pytest.mark.slow
def test_unitsa_switches_phases_and_explains_why(tmp_path: Path) -> None:
    prepared = prepare_run(RunSpec(seed=2, horizon=600), tmp_path)
    sim = prepared.simulation()
    advisor = make_advisor("unitsa")
    phases, reasons = set(), set()
    with sim:
        while not sim.done:
            obs = sim.observe("J")
            decision = advisor.decide(obs)
            sim.request_phase("J", decision.phase)
            phases.add(obs.current_phase)
            reasons.add(decision.rationale.split(" ")[1])
            sim.step(5)
    assert len(phases) == 4  # it serves every phase of the cycle within ten minutes
    assert {"keeps", "moves"} <= reasons


@pytest.mark.slow
@needs_cologne1
def test_unitsa_runs_unmodified_on_cologne1(tmp_path: Path) -> None:
    _, metrics = _short_run(str(COLOGNE1 / "cologne1.sumocfg"), "unitsa", tmp_path)
    assert metrics.finished > 0


@pytest.mark.slow
@pytest.mark.parametrize("network", GRID_AND_CITY)
@pytest.mark.parametrize("name", RL_ADVISORS)
def test_one_forward_pass_decides_as_one_pass_per_junction(
    name: str, network: tuple[str, int], tmp_path: Path
) -> None:
    """Every junction for ten minutes: the batched decisions (one forward pass per interval)
    are the decisions of each junction's own pass, reason and all. (Batched logits are not
    bit-identical, about 1e-6 apart, so only a decision that close to its threshold could
    differ.)"""
    path, lights = network
    prepared = prepare_run(RunSpec(network=path, horizon=600), tmp_path)
    junctions = sorted(prepared.network.junctions)
    # the four_way weights (a policy's origin does not matter to how it batches)
    batched = [make_advisor(name, bundled_model("four_way")) for _ in junctions]
    alone = [make_advisor(name, bundled_model("four_way")) for _ in junctions]
    decide_all = type(batched[0]).decide_all
    compared = 0
    with prepared.simulation() as sim:
        while not sim.done:
            observations = [sim.observe(j) for j in junctions]
            together = decide_all(batched, observations)
            assert together == [a.decide(o) for a, o in zip(alone, observations, strict=True)]
            for jid, decision in zip(junctions, together, strict=True):
                sim.request_phase(jid, decision.phase)
            compared += len(together)
            sim.step(5)
    assert compared == lights * 120


def test_loading_a_policy_sets_inference_to_one_thread() -> None:
    import torch

    from advisors.rl.unitsa import _load

    torch.set_num_threads(2)
    _load.cache_clear()  # a fresh load, as in a new process
    make_advisor("unitsa")
    assert torch.get_num_threads() == 1
