from __future__ import annotations

import csv
import json
import subprocess
import sys
from pathlib import Path

import pytest

from lalight.cli import main

from .conftest import COLOGNE1, ROOT, needs_cologne1


def run_cli(tmp: Path, *args: str) -> dict:
    assert main(["run", *args, "--out", str(tmp)]) == 0
    return json.loads((tmp / "summary.json").read_text())


@pytest.mark.slow
def test_emv_run_reports_emergency_vehicles(tmp_path: Path) -> None:
    s = run_cli(tmp_path, "--network", "four_way", "--scenario", "emv", "--seed", "1")
    assert s["emergency_vehicles"] >= 5
    assert s["aett"] > 0 and s["aewt"] > 0
    for key in (
        "network",
        "scenario",
        "controller",
        "seed",
        "horizon",
        "att",
        "awt",
        "vehicles",
        "unfinished",
    ):
        assert key in s
    events = json.loads((tmp_path / "events.json").read_text())
    assert len(events["emergency_vehicles"]) == s["emergency_vehicles"]
    assert (tmp_path / "tripinfo.xml").stat().st_size > 0
    # the static program gives ATT in the paper's range on four_way
    assert 90 <= s["att"] <= 150


@pytest.mark.slow
def test_same_seed_same_summary_other_seed_differs(tmp_path: Path) -> None:
    args = (
        "--network",
        "four_way",
        "--scenario",
        "emv+rbi+so",
        "--controller",
        "max_pressure",
        "--horizon",
        "1200",
    )
    a = run_cli(tmp_path / "a", *args, "--seed", "5")
    b = run_cli(tmp_path / "b", *args, "--seed", "5")
    c = run_cli(tmp_path / "c", *args, "--seed", "6")
    assert (tmp_path / "a" / "summary.json").read_bytes() == (
        tmp_path / "b" / "summary.json"
    ).read_bytes()
    assert a == b and a != c
    ev_a = (tmp_path / "a" / "events.json").read_text()
    assert ev_a == (tmp_path / "b" / "events.json").read_text()
    assert ev_a != (tmp_path / "c" / "events.json").read_text()


@pytest.mark.slow
def test_roadblocks_cost_travel_time_and_outages_cover_a_tenth(tmp_path: Path) -> None:
    normal = run_cli(tmp_path / "n", "--network", "four_way", "--scenario", "normal")
    rbi = run_cli(tmp_path / "r", "--network", "four_way", "--scenario", "rbi")
    assert rbi["att"] > normal["att"] + 2.0
    assert rbi["incidents"] >= 1
    so = run_cli(
        tmp_path / "s", "--network", "four_way", "--scenario", "so", "--controller", "max_pressure"
    )
    assert 0.07 <= so["sensor_outage_share"] <= 0.13


@pytest.mark.slow
@needs_cologne1
def test_cologne1_runs_its_hour(tmp_path: Path) -> None:
    s = run_cli(tmp_path, "--network", str(COLOGNE1 / "cologne1.sumocfg"), "--scenario", "emv")
    assert s["network"] == "cologne1" and s["junctions"] == 1
    assert s["vehicles"] >= 2000 and s["finished"] > 0.95 * s["vehicles"]
    assert 30 < s["att"] < 120
    assert s["emergency_vehicles"] >= 5


def _cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "lalight.cli", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )


@pytest.mark.parametrize(
    "args, expected",
    [
        (["--network", "atlantis"], "valid: a bundled network (three_way, four_way, shanghai)"),
        (["--network", "four_way", "--scenario", "fog"], "valid: normal, emv, rbi, so"),
        (["--network", "four_way", "--controller", "magic"], "valid: static, fixed_time"),
        (["--network", "four_way", "--horizon", "-10"], "horizon must be from 1 to 86400 s"),
        (["--network", "four_way", "--horizon", "abc"], "--horizon: invalid float value"),
        (["--network", "missing.sumocfg"], "configuration file not found"),
    ],
)
@pytest.mark.slow
def test_bad_input_gives_one_clear_line(args: list[str], expected: str, tmp_path: Path) -> None:
    proc = _cli("run", *args, "--out", str(tmp_path))
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and expected in lines[0], proc.stderr


@pytest.mark.slow
def test_bad_files_give_one_clear_line(tmp_path: Path) -> None:
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge")
    routes = tmp_path / "r.rou.xml"
    routes.write_text("<routes/>")
    plain = tmp_path / "plain.net.xml"
    plain.write_text('<net><edge id="a" from="x" to="y"><lane id="a_0" length="9"/></edge></net>')
    cases = [
        ([str(broken), "--routes", str(routes)], "not readable SUMO XML"),
        ([str(plain), "--routes", str(routes)], "no signalised junction"),
        ([str(plain)], "needs demand: pass --routes"),
    ]
    for network, expected in cases:
        proc = _cli("run", "--network", *network, "--out", str(tmp_path / "out"))
        assert proc.returncode == 2 and "Traceback" not in proc.stderr
        assert len(proc.stderr.strip().splitlines()) == 1 and expected in proc.stderr


def test_a_controller_of_ones_own_runs_under_run_and_bench(tmp_path: Path) -> None:
    """The controller list was fixed; now module:Name names one's own advisor class."""
    from .test_cli_errors import _cli, _one_error

    mine = "tests.own_controller:LongestQueue"
    run = _cli("run", "--network", "four_way", "--controller", mine, "--horizon", "300",
               "--out", str(tmp_path / "run"))  # fmt: skip
    assert run.returncode == 0, run.stderr
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["controller"] == mine and summary["vehicles"] > 0
    sweep = _cli("bench", "--networks", "four_way", "--scenarios", "normal", "--controllers",
                 f"{mine},static", "--seeds", "1", "--horizon", "300", "--jobs", "2",
                 "--no-progress", "--out", str(tmp_path / "sweep"))  # fmt: skip
    assert sweep.returncode == 0, sweep.stderr
    rows = list(csv.DictReader((tmp_path / "sweep" / "results.csv").open()))
    assert sorted(r["controller"] for r in rows) == sorted([mine, "static"])
    ours = next(r for r in rows if r["controller"] == mine)
    assert float(ours["att"]) == summary["att"]  # the same run as lalight run's
    for bad, said in (
        ("nosuch_pkg.mod:X", "cannot import 'nosuch_pkg.mod'"),
        ("tests.own_controller:Missing", "has no class or function 'Missing'"),
        ("tests.own_controller:not_an_advisor", "lacks decide(), reset()"),
    ):
        _one_error(_cli("run", "--network", "four_way", "--controller", bad), said)


def test_events_json_of_a_short_run_lists_only_its_emergency_vehicles(tmp_path: Path) -> None:
    """A 600 s run's events.json listed the hour's 29 emergency vehicles."""
    from .test_cli_errors import _cli

    run = _cli("run", "--network", "four_way", "--scenario", "emv", "--horizon", "600",
               "--out", str(tmp_path))  # fmt: skip
    assert run.returncode == 0, run.stderr
    listed = json.loads((tmp_path / "events.json").read_text())["emergency_vehicles"]
    assert listed and all(v["depart"] < 600 for v in listed)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert len(listed) >= summary["emergency_vehicles"]  # every one that drove is listed


@pytest.mark.parametrize(
    "network",
    ["four_way", pytest.param(str(COLOGNE1 / "cologne1.sumocfg"), marks=needs_cologne1)],
)
def test_file_program_is_each_lights_program_as_sumo_runs_it(network: str, tmp_path: Path):
    """``static`` replays the programs through the interlock (its 3 s yellows, not cologne1's
    5 s); ``file_program`` leaves every light to SUMO: each state SUMO shows is one of the
    file's, held for exactly the file's duration."""
    import xml.etree.ElementTree as ET

    from advisors.controller import make_controller
    from sumo_runtime.controller_loop import run_to_horizon
    from sumo_runtime.run_setup import prepare_run
    from sumo_runtime.run_spec import RunSpec

    prepared = prepare_run(RunSpec(network=network, horizon=600), tmp_path)
    programs = {
        tl.get("id"): [(p.get("state"), float(p.get("duration"))) for p in tl.iter("phase")]
        for tl in ET.parse(prepared.network.path).getroot().iter("tlLogic")
    }
    shown: dict[str, list[str]] = {jid: [] for jid in prepared.network.junctions}

    def watch(sim) -> None:
        for jid in shown:
            shown[jid].append(sim.sumo.trafficlight.getRedYellowGreenState(jid))

    sim = prepared.simulation()
    sim.on_second.append(watch)
    metrics = run_to_horizon(sim, make_controller("file_program", prepared.network))
    assert metrics.vehicles > 0
    for jid, states in shown.items():
        runs, previous = [], None
        for state in states:
            if state == previous:
                runs[-1][1] += 1
            else:
                runs.append([state, 1])
                previous = state
        durations = dict(programs[jid])
        assert all(state in durations for state, _ in runs), jid
        whole = runs[1:-1]  # the first and the last may be cut by the run's start and end
        assert whole and all(n == durations[state] for state, n in whole), (jid, whole[:6])
