"""Benchmark harness: the result tables on hand-made rows, and one small real sweep."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from benchmarks.harness import LOCK_FILE, run_sweep
from benchmarks.sim_speed import METHODS, Sample, schedule, summarise
from benchmarks.sweep_csv import read_csv
from benchmarks.tables import DASH, mean_std, overview_table, render_tables, scenario_table
from lalight import bench_command
from lalight.cli import main as lalight_main
from lalight.run_command import run_controller
from sumo_runtime.run_spec import RunSpec

# --- tables on hand-made rows ---------------------------------------------------------------


def row(
    controller: str,
    seed: int,
    att: float,
    awt: float = 1.0,
    aett: float = 0.0,
    aewt: float = 0.0,
    network: str = "four_way",
    scenario: str = "normal",
    emv: int = 0,
    status: str = "ran",
    delay: float = 5.0,
) -> dict:
    return {
        "network": network,
        "scenario": scenario,
        "controller": controller,
        "seed": seed,
        "att": att,
        "awt": awt,
        "aett": aett,
        "aewt": aewt,
        "delay": delay,
        "emergency_vehicles": emv,
        "status": status,
    }


def parse(table: str) -> tuple[list[str], dict[str, list[str]]]:
    """Header cells and {controller: cells} of a markdown table."""
    lines = [ln.strip().strip("|").split("|") for ln in table.strip().splitlines()]
    cells = [[c.strip() for c in ln] for ln in lines]
    return cells[0], {r[0]: r[1:] for r in cells[2:]}


def test_cells_are_mean_and_sample_std() -> None:
    rows = [row("static", k, att) for k, att in ((1, 10.0), (2, 12.0), (3, 14.0))]
    _, body = parse(scenario_table(rows, "normal"))
    # sample std of 10, 12, 14 is 2.0 (the population std would be 1.6)
    assert body["static"][0] == "**12.0 ± 2.0**"
    stat = mean_std([10.0, 12.0, 14.0])
    assert (stat.mean, stat.std, stat.n) == (12.0, 2.0, 3)


def test_overview_has_one_column_per_network_and_scenario() -> None:
    rows = [row("a", k, 10.0 + k) for k in (1, 2)] + [row("b", 1, 20.0)]
    rows += [row("a", 1, 50.0, scenario="emv"), row("b", 1, 40.0, scenario="emv")]
    header, body = parse(overview_table(rows))
    assert header == ["Controller", "four_way normal", "four_way emv"]
    assert body["a"] == ["**11.5**", "<u>50.0</u>"] and body["b"] == ["<u>20.0</u>", "**40.0**"]


def test_single_seed_has_zero_std() -> None:
    assert mean_std([7.25]).std == 0.0
    _, body = parse(scenario_table([row("static", 1, 7.25)], "normal"))
    assert body["static"][0] == "**7.2 ± 0.0**"


def test_best_bold_second_underlined_per_column() -> None:
    rows = []
    for k in (1, 2):
        rows += [
            row("a", k, att=10.0 + k, awt=30.0),
            row("b", k, att=20.0, awt=20.0),
            row("c", k, att=30.0, awt=10.0 + k),
        ]
    header, body = parse(scenario_table(rows, "normal", controllers=["a", "b", "c"]))
    assert header[:3] == ["Controller", "four_way ATT", "four_way AWT"]
    assert [body[c][0] for c in "abc"] == ["**11.5 ± 0.7**", "<u>20.0 ± 0.0</u>", "30.0 ± 0.0"]
    assert [body[c][1] for c in "abc"] == ["30.0 ± 0.0", "<u>20.0 ± 0.0</u>", "**11.5 ± 0.7**"]


def test_ties_share_the_mark() -> None:
    rows = [row("a", 1, 10.0), row("b", 1, 10.0), row("c", 1, 12.0)]
    _, body = parse(scenario_table(rows, "normal"))
    assert [body[c][0] for c in "abc"] == ["**10.0 ± 0.0**", "**10.0 ± 0.0**", "<u>12.0 ± 0.0</u>"]


def test_emergency_columns_dash_without_emergency_vehicles() -> None:
    rows = [row("a", 1, 10.0), row("b", 1, 11.0)]
    rows += [
        row("a", 1, 10.0, aett=50.0, aewt=5.0, scenario="emv", emv=2),
        row("b", 1, 11.0, aett=40.0, aewt=6.0, scenario="emv", emv=2),
    ]
    _, normal = parse(scenario_table(rows, "normal"))
    assert normal["a"][2:4] == [DASH, DASH] and normal["b"][2:4] == [DASH, DASH]
    _, emv = parse(scenario_table(rows, "emv"))
    assert emv["a"][2:4] == ["<u>50.0 ± 0.0</u>", "**5.0 ± 0.0**"]
    assert emv["b"][2:4] == ["**40.0 ± 0.0**", "<u>6.0 ± 0.0</u>"]


def test_networks_give_five_columns_each_and_failed_runs_are_left_out() -> None:
    rows = [
        row("a", 1, 10.0),
        row("a", 2, 12.0),
        row("a", 1, 99.0, network="shanghai"),
        row("a", 2, 0.0, network="shanghai", status="failed"),
    ]
    header, body = parse(scenario_table(rows, "normal", networks=["four_way", "shanghai"]))
    assert header[1:] == [
        f"{n} {m}"
        for n in ("four_way", "shanghai")
        for m in ("ATT", "AWT", "AETT", "AEWT", "delay")
    ]
    assert body["a"][0] == "**11.0 ± 1.4**"
    assert body["a"][5] == "**99.0 ± 0.0** (n=1)"  # the failed seed is not averaged in


def test_render_tables_header_names_seeds_and_horizon() -> None:
    text = render_tables([row("a", 1, 10.0), row("a", 3, 10.0)], [1, 3], 1800.0)
    assert "Seeds 1, 3 (n = 2), horizon 1800 s" in text
    assert "## Scenario: normal" in text


# --- command line ---------------------------------------------------------------------------


def bench_args(**over: str) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    sub = parser.add_subparsers(dest="command")
    bench_command.add_parser(sub)
    argv = ["bench"]
    for k, v in over.items():
        argv += [f"--{k}", v]
    return parser.parse_args(argv)


@pytest.mark.parametrize(
    ("option", "value", "named"),
    [
        ("networks", "four_way,atlantis", "shanghai"),
        ("scenarios", "normal,flood", "emv"),
        ("controllers", "static,magic", "max_pressure"),
    ],
)
def test_unknown_names_name_the_valid_ones(option: str, value: str, named: str) -> None:
    with pytest.raises(ValueError, match=named) as err:
        bench_command.parse_config(bench_args(**{option: value}))
    assert value.split(",")[1] in str(err.value)


def test_jobs_must_be_positive() -> None:
    with pytest.raises(ValueError, match="jobs"):
        bench_command.parse_config(bench_args(jobs="0"))


def test_config_parses_lists() -> None:
    cfg = bench_command.parse_config(
        bench_args(networks="four_way, three_way,four_way", seeds="3,1", horizon="600", jobs="2")
    )
    assert cfg.networks == ["four_way", "three_way"]
    assert (cfg.seeds, cfg.base.horizon, cfg.jobs) == ([3, 1], 600.0, 2)
    assert cfg.controllers[0] == "static" and "max_pressure" in cfg.controllers


# --- sim_speed helpers ----------------------------------------------------------------------


def test_speed_schedule_interleaves_and_rotates() -> None:
    order = schedule(3)
    assert len(order) == 9
    firsts = [order[i][1].name for i in (0, 3, 6)]
    assert firsts == [m.name for m in METHODS]
    assert all(
        {m.name for _, m in order[i : i + 3]} == {m.name for m in METHODS} for i in (0, 3, 6)
    )


def test_speed_ratio_of_medians() -> None:
    samples = [
        Sample(m.name, r, wall, wall + 1.0, "summary")
        for m, walls in zip(
            METHODS, ((1.0, 2.0, 9.0), (3.0, 4.0, 4.0), (5.0, 5.0, 5.0)), strict=True
        )
        for r, wall in enumerate(walls)
    ]
    result = summarise(samples)
    assert result["medians"]["four_way/static"]["run_wall_s"] == 2.0
    assert result["ratio_of_medians"]["run_wall_s"] == pytest.approx(2.0)
    assert result["ratio_of_medians"]["process_wall_s"] == pytest.approx(5.0 / 3.0)


# --- one real sweep -------------------------------------------------------------------------

SWEEP = dict(
    networks=["four_way"],
    scenarios=["normal"],
    controllers=["static", "max_pressure"],
    seeds=[1, 2],
    base=RunSpec(horizon=300),
    jobs=2,
    runner=run_controller,
)


def mtimes(out: Path) -> dict[str, int]:
    return {str(p): p.stat().st_mtime_ns for p in sorted(out.glob("runs/**/summary.json"))}


def _check_tables(tables: str, csv_rows: list[dict]) -> None:
    """tables.md of the small sweep: its cells are the means of results.csv, the best in
    bold, the second underlined, no emergency columns filled in normal."""
    assert "Seeds 1, 2 (n = 2), horizon 300 s" in tables
    section = tables.split("## Scenario: normal", 1)[1]
    table, counts = section.split("Unfinished trips and vehicles stuck", 1)
    header, body = parse(table)
    count_header, count_body = parse(counts.split("\n", 1)[1])
    assert count_header == ["Controller", "four_way unfin.", "four_way stuck"]
    for c in count_body:
        unfinished = mean_std([float(r["unfinished"]) for r in csv_rows if r["controller"] == c])
        assert unfinished.cell() in count_body[c][0]
    assert header == [
        "Controller",
        "four_way ATT",
        "four_way AWT",
        "four_way AETT",
        "four_way AEWT",
        "four_way delay",
    ]
    assert list(body) == ["static", "max_pressure"]
    for col, metric in ((0, "att"), (1, "awt"), (4, "delay")):
        cells = {}
        for c in body:
            stat = mean_std([float(r[metric]) for r in csv_rows if r["controller"] == c])
            cells[c] = stat
            assert stat.cell() in body[c][col]
        best = min(cells, key=lambda c: cells[c].mean)
        second = max(cells, key=lambda c: cells[c].mean)
        if round(cells[best].mean, 1) != round(cells[second].mean, 1):
            assert body[best][col].startswith("**") and body[second][col].startswith("<u>")
    assert all(body[c][2:4] == [DASH, DASH] for c in body)  # normal: no emergency vehicles


@pytest.mark.slow
def test_small_sweep_writes_outputs_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "sweep"
    rows = run_sweep(**SWEEP, out_dir=out, progress=False)
    assert [r["status"] for r in rows] == ["ran"] * 4

    csv_rows = read_csv(out / "results.csv")
    keys = [(r["controller"], int(r["seed"])) for r in csv_rows]
    assert keys == [("max_pressure", 1), ("max_pressure", 2), ("static", 1), ("static", 2)]
    assert all(float(r["att"]) > 0 and float(r["horizon"]) == 300 for r in csv_rows)
    for r in csv_rows:
        summary = out / "runs/four_way/normal" / r["controller"] / f"seed{r['seed']}"
        assert json.loads((summary / "summary.json").read_text())["att"] == float(r["att"])

    _check_tables((out / "tables.md").read_text(), csv_rows)

    for metric in ("att", "awt"):
        png = out / f"normal_{metric}.png"
        assert png.stat().st_size > 1000 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (out / "normal_aett.png").exists()
    sweep = json.loads((out / "sweep.json").read_text())
    assert sweep["arguments"]["jobs"] == 2 and sweep["ran"] == 4 and sweep["wall_seconds"] > 0
    assert not (out / LOCK_FILE).exists()  # a finished sweep leaves no lock behind

    before = mtimes(out)
    assert len(before) == 4
    again = run_sweep(**SWEEP, out_dir=out, progress=False)
    assert [r["status"] for r in again] == ["resumed"] * 4
    assert mtimes(out) == before
    assert [r["att"] for r in again] == [r["att"] for r in rows]
    assert json.loads((out / "sweep.json").read_text())["ran"] == 0

    # a stored run of another horizon does not count as done: only that one is redone
    stale = out / "runs/four_way/normal/static/seed1/summary.json"
    data = json.loads(stale.read_text())
    data["spec"]["horizon"] = 120
    stale.write_text(json.dumps({**data, "horizon": 120}))
    third = run_sweep(**SWEEP, out_dir=out, progress=False)
    assert [(r["controller"], r["seed"]) for r in third if r["status"] == "ran"] == [("static", 1)]
    assert json.loads(stale.read_text())["horizon"] == 300


@pytest.mark.slow
def test_failed_run_is_recorded_and_sweep_exits_nonzero(tmp_path: Path, capsys) -> None:
    broken = tmp_path / "broken.sumocfg"
    broken.write_text(
        '<configuration><input><net-file value="missing.net.xml"/></input></configuration>'
    )
    out = tmp_path / "sweep"
    argv = [
        "--networks",
        f"four_way,{broken}",
        "--controllers",
        "static",
        "--seeds",
        "1",
        "--scenarios",
        "normal",
        "--horizon",
        "60",
        "--jobs",
        "1",
        "--out",
        str(out),
        "--no-progress",
    ]
    assert lalight_main(["bench", *argv]) == 1
    rows = {r["network"]: r for r in read_csv(out / "results.csv")}
    assert rows["four_way"]["status"] == "ran"
    assert rows["broken"]["status"] == "failed" and "missing.net.xml" in rows["broken"]["error"]
    assert "FAILED broken/normal/static/seed1" in capsys.readouterr().err
    assert json.loads((out / "sweep.json").read_text())["failed"] == 1


def test_real_network_checks_are_ratios_of_seed_means() -> None:
    from benchmarks.real_network_checks import HEADER, check_rows

    def r(scenario: str, controller: str, seed: int, **values: float) -> dict:
        base = {"network": "net", "scenario": scenario, "controller": controller, "seed": seed}
        return base | {k: str(v) for k, v in values.items()}

    rows = [
        r("normal", "static", 1, att=100, unfinished=10, stuck_vehicles=2),
        r("normal", "static", 2, att=300, unfinished=30, stuck_vehicles=4),
        r("emv", "static", 1, att=210, stuck_vehicles=3, stuck_emergency=1),
        r("emv", "static", 2, att=210, stuck_vehicles=5, stuck_emergency=0),
        r("normal", "max_pressure", 1, att=150, unfinished=5),
        r("normal", "sotl", 1, att=220, unfinished=40),
        r("emv", "unitsa", 1, att=100, aewt=40),
        r("emv", "la-light", 1, att=103, aewt=10),
    ]
    (line,) = check_rows(rows)
    cells = dict(zip(HEADER, line, strict=True))
    assert cells["static emv: stuck emergency"] == "0.5"
    assert cells["static emv-normal: stuck"] == "1.0"
    assert cells["static emv/normal ATT"] == "1.050"
    assert cells["max_pressure/static ATT"] == "0.750"
    assert cells["max_pressure / static unfinished"] == "5.0 / 20.0"
    assert cells["sotl/static ATT"] == "1.100"
    assert cells["la-light/aux ATT (emv)"] == "1.030"
    assert cells["la-light/aux AEWT (emv)"] == "0.250"


def test_rl_checks_compare_each_rl_advisor_in_normal_traffic() -> None:
    from benchmarks.rl_checks import HEADER, check_rows

    def r(scenario: str, controller: str, seed: int, att: float, unfinished: float) -> dict:
        base = {"network": "net", "scenario": scenario, "controller": controller, "seed": seed}
        return base | {"att": str(att), "unfinished": str(unfinished)}

    rows = [
        r("normal", "static", 1, 160, 25),
        r("normal", "fixed_time", 1, 200, 30),
        r("normal", "max_pressure", 1, 100, 10),
        r("normal", "max_pressure", 2, 140, 20),
        r("normal", "presslight", 1, 120, 12),
        r("normal", "presslight", 2, 144, 20),
        r("emv", "presslight", 1, 900, 99),  # another scenario: not counted
    ]
    (line,) = check_rows(rows)  # no row for an advisor that did not run
    cells = dict(zip(HEADER, line, strict=True))
    assert cells["advisor"] == "presslight" and cells["ATT"] == "132.0"
    assert cells["/ static ATT"] == "0.825"
    assert cells["/ fixed_time ATT"] == "0.660"
    assert cells["/ max_pressure ATT"] == "1.100"
    assert cells["unfinished"] == "16.0" and cells["max_pressure unfinished"] == "15.0"


def test_tables_of_several_sweeps_render_together(tmp_path: Path, capsys) -> None:
    from benchmarks.tables import main

    header = "network,scenario,controller,seed,horizon,status,att,awt,aett,aewt\n"
    a, b = tmp_path / "a.csv", tmp_path / "b.csv"
    a.write_text(header + "net,normal,static,1,600,ran,50,10,0,0\n")
    b.write_text(header + "net,normal,la-light,1,600,ran,40,8,0,0\n")
    main([str(a), str(b)])
    out = capsys.readouterr().out
    assert "Seeds 1 (n = 1), horizon 600 s" in out
    assert "| la-light | **40.0** |" in out and "| static | <u>50.0</u> |" in out
    assert out.index("| static |") < out.index("| la-light |")  # as the rows came
    main([str(a), str(b), "--controllers", "la-light,static"])
    out = capsys.readouterr().out
    assert out.index("| la-light |") < out.index("| static |")  # as asked


def test_a_later_results_file_replaces_the_same_runs(tmp_path: Path, capsys) -> None:
    """A partial rerun laid over a whole sweep: its runs replace the sweep's, the rest stay."""
    from benchmarks.sweep_csv import read_sweeps
    from benchmarks.tables import main

    header = "network,scenario,controller,seed,horizon,status,att,awt,aett,aewt\n"
    whole, rerun = tmp_path / "whole.csv", tmp_path / "rerun.csv"
    whole.write_text(
        header + "a,normal,static,1,600,ran,50,10,0,0\nb,normal,static,1,600,ran,70,20,0,0\n"
    )
    rerun.write_text(header + "b,normal,static,1,600,ran,60,15,0,0\n")
    rows = read_sweeps([whole, rerun])
    assert [(r["network"], r["att"]) for r in rows] == [("a", "50"), ("b", "60")]
    main([str(whole), str(rerun)])
    out = capsys.readouterr().out
    assert "| static | **50.0** | **60.0** |" in out and "70.0" not in out  # the overview


def test_agent_bars_take_the_best_plain_controller_per_cell(tmp_path: Path) -> None:
    from benchmarks.agent_bars import Means, agent_table, autopilot_table
    from benchmarks.sweep_csv import write_csv

    rows = [
        row("max_pressure", 1, 100.0, aewt=40.0, scenario="emv", emv=1),
        row("sotl", 1, 90.0, aewt=60.0, scenario="emv", emv=1),
        row("la-light", 1, 99.0, aewt=10.0, scenario="emv", emv=1),
        row("max_pressure+emergency", 1, 101.0, aewt=20.0, scenario="emv", emv=1),
        row("static", 1, 80.0),
        row("la-light", 1, 84.0),
    ]
    sweep = tmp_path / "sweep"
    sweep.mkdir()
    write_csv(rows, sweep / "results.csv")
    # the agent's emergency vehicle waited 6 s on the road after 30 s in the insertion queue
    run = sweep / "runs/four_way/emv/la-light/seed1"
    run.mkdir(parents=True)
    (run / "summary.json").write_text("{}")
    (run / "events.json").write_text(json.dumps({"emergency_vehicles": [{"id": "e1"}]}))
    (run / "tripinfo.xml").write_text(
        '<tripinfos><tripinfo id="e1" depart="30" departDelay="30" waitingTime="6"/>'
        '<tripinfo id="c1" depart="0" departDelay="0" waitingTime="50"/></tripinfos>'
    )
    means = Means([sweep])
    assert means.best("four_way", "emv", "att") == (90.0, "sotl")
    assert means.best("four_way", "emv", "aewt") == (40.0, "max_pressure")
    _, agent = parse(agent_table(means, "la-light").replace("| four_way | ", "| "))
    emv_row, normal_row = agent["emv"], agent["normal"]
    assert emv_row[:3] == ["99.0", "90.0 (sotl)", "1.100"]
    assert emv_row[3:6] == ["10.0", "40.0 (max_pressure)", "0.250"]
    assert emv_row[6] == "6.0 / n/a, n/a"  # no plain run's trips here to count from entry
    assert normal_row[:3] == ["84.0", "80.0 (static)", "1.050"]
    _, autopilot = parse(autopilot_table(means, "max_pressure+emergency"))
    assert autopilot["four_way"][:4] == ["100.0 / 40.0", "101.0 / 20.0", "1.010", "0.500"]


def test_a_ray_runs_files_are_written_with_the_summary_last(tmp_path: Path) -> None:
    from benchmarks.ray_executor import write_files

    (tmp_path / "blocker").write_text("a file where the run wants a folder")
    files = {"summary.json": b"{}", "demand.rou.xml": b"<routes/>", "blocker/worker.log": b"x"}
    with pytest.raises(OSError):
        write_files(tmp_path, files)  # a driver stopped half way
    # before: summary.json came first (rglob order), and the run counted as finished
    assert not (tmp_path / "summary.json").exists()
    assert (tmp_path / "demand.rou.xml").read_bytes() == b"<routes/>"
    assert not list(tmp_path.glob("*.part"))
    write_files(tmp_path / "whole", files)
    assert (tmp_path / "whole" / "summary.json").read_bytes() == b"{}"


@pytest.mark.slow
def test_an_interrupted_rerun_leaves_results_csv_in_step_with_the_run_folders(
    tmp_path: Path, monkeypatch
) -> None:
    """A rerun with another horizon, interrupted after its first run, left the first sweep's
    results.csv beside run folders of the second; the table now lists what the folders
    hold, written on the interrupt too."""
    from benchmarks import harness

    out = tmp_path / "sweep"
    run_sweep(**SWEEP, out_dir=out, progress=False)
    real = harness.execute_all

    def one_then_ctrl_c(pending, *args) -> None:
        real(pending[:1], *args)
        raise KeyboardInterrupt

    monkeypatch.setattr(harness, "execute_all", one_then_ctrl_c)
    with pytest.raises(KeyboardInterrupt):
        run_sweep(**{**SWEEP, "base": RunSpec(horizon=200)}, out_dir=out, progress=False)
    rows = read_csv(out / "results.csv")
    held = {
        str(p.relative_to(out)): json.loads(p.read_text())["horizon"]
        for p in out.glob("runs/**/summary.json")
    }
    assert [(r["controller"], r["seed"], r["status"]) for r in rows] == [("static", "1", "ran")]
    assert held == {"runs/four_way/normal/static/seed1/summary.json": 200}
    assert json.loads((out / "sweep.json").read_text())["arguments"]["horizon"] == 200
