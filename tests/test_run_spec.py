"""One run specification: every entry point refuses the same bad timings the same way."""

from __future__ import annotations

import argparse
import math

import pytest

from lalight.cli import main
from sumo_runtime.interlock import InterlockConfig
from sumo_runtime.run_spec import RunSpec, RunSpecError, add_run_arguments, from_args

BAD = [
    (["--interval", "2.5"], "whole number of seconds"),
    (["--min-green", "nan"], "min_green must be a finite number"),
    (["--min-green", "inf"], "min_green must be a finite number"),
    (["--yellow", "nan"], "yellow must be a finite number"),
    (["--all-red", "inf"], "all_red must be a finite number"),
    (["--horizon", "nan"], "horizon must be a finite number"),
    (["--horizon", "inf"], "horizon must be a finite number"),
    (["--horizon", "1e7"], "horizon must be from 1 to 86400 s"),
    (["--timing", "resco", "--interval", "10"], "--timing resco sets the interval"),
    (["--timing", "resco", "--yellow", "3"], "leave out --yellow, or use --timing default"),
]
ENTRY_POINTS = {
    "run": ["run", "--network", "four_way"],
    "bench": ["bench", "--networks", "four_way", "--no-progress"],
    "agent": ["agent", "--network", "four_way"],
    "serve": ["serve"],
    "train": ["train"],
}


@pytest.mark.parametrize("entry", list(ENTRY_POINTS))
@pytest.mark.parametrize(("bad", "message"), BAD)
def test_every_entry_point_refuses_bad_timings_in_one_line(
    entry: str, bad: list[str], message: str, tmp_path, capsys
) -> None:
    argv = [*ENTRY_POINTS[entry], *bad, "--out", str(tmp_path / "out")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    assert err[0].startswith("lalight: error: ") and message in err[0], err[0]
    assert not (tmp_path / "out").exists()  # refused before anything was written


@pytest.mark.parametrize("blocker", [60.0, 12.5, None])
def test_argv_round_trip_gives_the_same_spec(blocker: float | None) -> None:
    spec = RunSpec(
        network="shanghai",
        routes=("a.rou.xml", "b.rou.xml"),
        scenario="emv+so",
        seed=7,
        horizon=1234.5,
        interval=3,
        interlock=InterlockConfig(yellow=4, all_red=1.5, min_green=7, max_green=60),
        detector_length=80,
        ignore_junction_blocker=blocker,
    )
    parser = argparse.ArgumentParser()
    add_run_arguments(parser)
    assert from_args(parser.parse_args(spec.to_argv())) == spec


def test_resco_timing_is_rescos_for_each_network() -> None:
    grid = RunSpec("maps/grid4x4.sumocfg", timing="resco", interlock=InterlockConfig(min_green=4))
    assert (grid.interval, grid.interlock.yellow, grid.detector_length) == (10, 3, 200)
    assert grid.interlock.min_green == 4  # what RESCO's timing does not set stays
    arterial = RunSpec("maps/arterial4x4.sumocfg", timing="resco")
    assert (arterial.interval, arterial.interlock.yellow, arterial.detector_length) == (5, 2, 200)
    assert "--interval" not in grid.to_argv() and "resco" in grid.to_argv()


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"seed": -1}, "seed must be a non-negative integer, got -1"),
        ({"scenario": "fog"}, "valid: normal, emv, rbi, so"),
        ({"detector_length": math.nan}, "detector length must be a finite number"),
        ({"interval": 0}, "from 1 to 600"),
        ({"ignore_junction_blocker": -5}, "ignore-junction-blocker must be >= 0 s, got -5"),
        ({"timing": "fast"}, "unknown timing 'fast'; valid: default, resco"),
        ({"phases": "all"}, "unknown phase set 'all'; valid: program, pairs"),
    ],
)
def test_spec_names_the_bad_field(fields: dict, message: str) -> None:
    with pytest.raises(RunSpecError, match=message):
        RunSpec(**fields)


@pytest.mark.parametrize(
    "timings",
    [
        {"min_green": math.nan},
        {"yellow": math.inf},
        {"all_red": math.nan},
        {"max_green": math.inf},
        {"min_green": 0.5},
    ],
)
def test_interlock_refuses_unsafe_timings_whatever_the_caller(timings: dict) -> None:
    with pytest.raises(ValueError, match="yellow|min_green|all_red|max_green"):
        InterlockConfig(**timings)


def test_the_junction_blocker_wait_reaches_sumo(tmp_path) -> None:
    """60 s unless asked otherwise, never (SUMO's -1: a vehicle stuck inside a junction
    blocks its foes for good) when asked, and SUMO runs with the wait that was asked for."""
    import libsumo

    from sumo_runtime.run_setup import prepare_run

    parser = argparse.ArgumentParser()
    add_run_arguments(parser, network_default="four_way")
    asked = {(): "60", ("never",): "-1", ("45",): "45"}
    for value, expected in asked.items():
        argv = ["--ignore-junction-blocker", *value] if value else []
        wait = from_args(parser.parse_args(argv)).ignore_junction_blocker
        spec = RunSpec(horizon=5, ignore_junction_blocker=wait)
        with prepare_run(spec, tmp_path / str(wait)).simulation() as sim:
            assert float(libsumo.simulation.getOption("ignore-junction-blocker")) == float(expected)
            sim.step(1)


def test_a_junction_blocker_wait_that_is_not_a_number_is_refused(capsys) -> None:
    parser = argparse.ArgumentParser()
    add_run_arguments(parser)
    with pytest.raises(SystemExit):
        parser.parse_args(["--ignore-junction-blocker", "soon"])
    assert "expected seconds or 'never', got 'soon'" in capsys.readouterr().err


def test_a_summary_from_before_the_junction_blocker_option_reads_as_never(tmp_path) -> None:
    import json

    from sumo_runtime.metrics import Metrics
    from sumo_runtime.run_summary import RunSummary

    metrics = Metrics(60.0, 10.0, 0.0, 0.0, 5, 0, 5, 0, 0, 0, 0.0, 0.0)
    summary = RunSummary("four_way", "normal", "static", 1, 60.0, metrics, 1, 0, 0.0, False,
                         spec=RunSpec(horizon=60))  # fmt: skip
    path = summary.write(tmp_path)
    assert RunSummary.read(path).spec.ignore_junction_blocker == 60.0
    older = json.loads(path.read_text())
    del older["spec"]["ignore_junction_blocker"]  # written before 2026-12-17
    path.write_text(json.dumps(older))
    assert RunSummary.read(path).spec.ignore_junction_blocker is None


def test_an_agent_summary_from_before_the_llm_figures_reads_them_as_zero(tmp_path) -> None:
    import json

    from sumo_runtime.metrics import Metrics
    from sumo_runtime.run_summary import AgentFigures, RunSummary

    metrics = Metrics(60.0, 10.0, 0.0, 0.0, 5, 0, 5, 0, 0, 0, 0.0, 0.0)
    agent = AgentFigures("openai:m", 12, 1, 0, 30, request_chars=90_000, cacheable_chars=81_000,
                         tokens_in=22_000, pace=1.0, wall_per_simulated=1.002)  # fmt: skip
    summary = RunSummary("four_way", "emv", "network", 1, 1800.0, metrics, 1, 0, 0.0, False,
                         agent=agent)  # fmt: skip
    path = summary.write(tmp_path)
    written = json.loads(path.read_text())
    # per simulated hour (the run was half an hour), per call, and the cacheable share
    assert written["llm_calls_per_hour"] == 60.0 and written["request_chars_per_hour"] == 180_000
    assert written["request_chars_per_call"] == 3000 and written["cacheable_share"] == 0.9
    assert written["llm_decision_share"] == round(11 / 12, 4)
    assert RunSummary.read(path).agent == agent
    for later in ("request_chars", "cacheable_chars", "tokens_in", "pace", "wall_per_simulated"):
        del written[later]  # written before 2026-12-21
    path.write_text(json.dumps(written))
    older = RunSummary.read(path).agent
    assert older is not None and (older.llm_calls, older.request_chars, older.pace) == (30, 0, 0.0)
