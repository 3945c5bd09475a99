"""``--gui``: the same run in sumo-gui over TraCI, on a virtual display (Xvfb from the
distribution, started by ``xvfb-run``), gives the summary of the libsumo run of its seed."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from lalight.cli import main

from .conftest import ROOT

pytestmark = pytest.mark.slow
RUN = ["--network", "four_way", "--scenario", "emv+rbi+so", "--seed", "2", "--horizon", "60"]


def xvfb_run() -> str:
    found = shutil.which("xvfb-run")
    if found is None:
        pytest.fail("no xvfb-run: run `bash tests/system_packages.sh` (apt-get install xvfb)")
    return found


def summary(folder: Path) -> dict:
    return json.loads((folder / "summary.json").read_text())


def under_xvfb(*module_args: str) -> str:
    """``python -m MODULE_ARGS`` on a virtual display; what it printed."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    env.pop("DISPLAY", None)  # xvfb-run's display, not the developer's desktop
    done = subprocess.run(
        [xvfb_run(), "-a", sys.executable, "-m", *module_args],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    return done.stdout


@pytest.mark.parametrize("command", [["run", "--controller", "max_pressure"], ["agent"]])
def test_a_sumo_gui_run_gives_the_summary_of_the_libsumo_run(command, tmp_path: Path) -> None:
    under_xvfb("lalight.cli", *command, *RUN, "--gui", "--out", str(tmp_path / "gui"))
    assert main([*command, *RUN, "--out", str(tmp_path / "libsumo")]) == 0
    gui, plain = summary(tmp_path / "gui"), summary(tmp_path / "libsumo")
    assert plain["vehicles"] > 20 and plain["incidents"] > 0
    assert gui == plain


def test_without_a_display_gui_says_so_in_one_line(tmp_path: Path, monkeypatch, capsys) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["run", *RUN, "--gui", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "--gui needs a display" in err and "xvfb-run" in err


def test_a_closed_window_a_next_run_and_a_load_error(tmp_path: Path) -> None:
    printed = under_xvfb("tests.gui_session", str(tmp_path))
    said = dict(line.split(": ", 1) for line in printed.splitlines())
    assert said["step"].startswith("sumo-gui closed its connection")
    assert "has no final metrics" in said["close"]
    assert int(said["next run vehicles"]) > 0  # the process can start sumo-gui again
    assert said["load"].startswith("SUMO could not load the scenario: ")
    assert "unterminated start tag 'nonsense'" in said["load"]  # SUMO's own words
