"""Starting SUMO: libsumo in this process, or sumo-gui over TraCI, with its load errors
caught from file descriptor 2 or its log and raised as one ``SumoStartError``."""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import libsumo
import sumo
import traci
from sumolib.miscutils import getFreeSocketPort

from .errors import SimulationError, SumoStartError
from .run_spec import RunSpec

TELEPORT_AFTER = -1.0  # teleporting disabled: a gridlock must stay visible in the metrics


@contextlib.contextmanager
def _stderr_into(path: Path) -> Iterator[None]:
    """SUMO's C++ code writes its load errors to file descriptor 2, not to its log: catch
    them in ``path`` while it loads."""
    sys.stderr.flush()
    saved = os.dup(2)
    with path.open("wb") as f:
        os.dup2(f.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved, 2)
            os.close(saved)


def _sumo_errors(path: Path) -> str:
    """SUMO's ``Error:`` lines from ``path``, joined into one."""
    try:
        lines = path.read_text(errors="replace").splitlines()
    except OSError:
        return ""
    errors = [
        x.removeprefix("Error:").strip()
        for x in lines
        if x.startswith("Error:") or "unable to open display" in x  # sumo-gui without X
    ]
    return "; ".join(dict.fromkeys(errors))[:1000]


def _gui_command() -> list[str]:
    """sumo-gui from the installed SUMO, started running and closed at the end; a clear
    error where there is no display for it."""
    if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise SumoStartError(
            "--gui needs a display and none is set (DISPLAY is empty): run on a desktop, "
            "under a virtual one (xvfb-run -a lalight ...), or without --gui"
        )
    binary = Path(sumo.SUMO_HOME) / "bin" / "sumo-gui"
    if not binary.is_file():
        raise SumoStartError(f"--gui needs sumo-gui, which is not in {binary.parent}")
    return [str(binary), "--start", "--quit-on-end"]


class GuiCalls:
    """TraCI for sumo-gui, with a connection that sumo-gui closed (its window was closed, or
    it crashed) raised as SimulationError, like any other failure of the run."""

    def __init__(self, target: object):
        self._target = target

    def __getattr__(self, name: str) -> object:
        value = getattr(self._target, name)
        if isinstance(value, type):  # exception classes, for callers' except clauses
            return value
        if callable(value):

            def call(*args: object, **kwargs: object) -> object:
                try:
                    return value(*args, **kwargs)
                except traci.FatalTraCIError:
                    raise SimulationError(
                        "sumo-gui closed its connection (was its window closed?); "
                        "the run cannot go on"
                    ) from None

            return call
        return GuiCalls(value)  # a TraCI domain: vehicle, lane, ...


def sumo_api(gui: bool) -> Any:
    """The SUMO API a run calls: libsumo, or TraCI to sumo-gui."""
    return GuiCalls(traci) if gui else libsumo


def sumo_options(
    config: RunSpec,
    net: Path,
    routes: Sequence[Path],
    additional: Sequence[Path],
    begin: float,
    out_dir: Path,
) -> list[str]:
    """SUMO's options for a run (the binary not included)."""
    options = {
        "-n": str(net),
        "-r": ",".join(str(p) for p in routes),
        "-a": ",".join(str(p) for p in additional),
        "--begin": f"{begin:g}",
        "--seed": str(config.seed),
        "--tripinfo-output": str(out_dir / "tripinfo.xml"),
        "--tripinfo-output.write-unfinished": "true",
        "--tripinfo-output.write-undeparted": "true",
        "--time-to-teleport": f"{TELEPORT_AFTER:g}",
        # remember all waiting so live metrics can read each vehicle's total
        "--waiting-time-memory": f"{config.horizon + 1:g}",
        "--ignore-route-errors": "true",
        "--no-step-log": "true",
        "--no-warnings": "true",
        "--duration-log.disable": "true",
        "--log": str(out_dir / "sumo.log"),
    }
    if config.ignore_junction_blocker is not None:
        options["--ignore-junction-blocker"] = f"{config.ignore_junction_blocker:g}"
    return [part for pair in options.items() for part in pair]


def start_sumo(options: list[str], gui: bool, out_dir: Path) -> None:
    """Start SUMO with ``options``; its load errors as one SumoStartError."""
    cmd = [*(_gui_command() if gui else ["sumo"]), *options]
    errors = out_dir / "sumo.err"
    try:
        with _stderr_into(errors):
            if gui:  # TraCI prints its connection retries: keep stdout clean
                with contextlib.redirect_stdout(sys.stderr):
                    # a port of its own: a sumo-gui that exits is reported at once
                    port = getFreeSocketPort()
                    # a label of its own: the connection of a sumo-gui that died stays
                    # registered under its old label, and must not block this one
                    label = f"lalight-{port}"
                    traci.start(cmd, port=port, label=label, stdout=subprocess.DEVNULL)
            else:
                libsumo.start(cmd)
    except Exception as exc:  # libsumo and TraCI raise their own exception types
        # sumo-gui writes its load errors to its log, libsumo to file descriptor 2
        log = out_dir / "sumo.log"
        why = _sumo_errors(errors) or _sumo_errors(log) or f"{exc}; see {log}"
        raise SumoStartError(f"SUMO could not load the scenario: {why}") from None
