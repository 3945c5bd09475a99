"""``lalight run``: one controller, one network, one scenario, one seed."""

from __future__ import annotations

import contextlib
import gc
import math
import time
from dataclasses import dataclass
from pathlib import Path

from advisors.controller import make_controller
from client_examples.modes import MODES
from sumo_runtime.controller_loop import run_to_horizon
from sumo_runtime.errors import InputError
from sumo_runtime.run_setup import check_inputs, check_run, clear_outputs, prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.run_summary import RunSummary
from sumo_runtime.sources import resolve_network

from .controllers import check_controller, check_weights


@dataclass(frozen=True)
class Watching:
    """How a run can be watched; none of it changes the run's numbers."""

    gui: bool = False  # in sumo-gui over TraCI instead of libsumo
    view: bool = False  # the live web view on a free loopback port
    pace: float | None = None  # at most this many simulated seconds per wall second

    def __post_init__(self) -> None:
        if self.pace is not None and not (math.isfinite(self.pace) and self.pace > 0):
            raise InputError(f"--pace must be a positive number, got {self.pace:g}")


def run_controller(
    spec: RunSpec, controller: str, out: Path, watching: Watching = Watching()
) -> RunSummary:
    """Run ``controller`` on ``spec`` and write summary.json, tripinfo.xml and events.json
    into ``out``, after clearing what an earlier run wrote there."""
    check_controller(controller)
    if controller in MODES:
        return _run_agent(spec, controller, out, watching)
    check_weights([spec.network], [controller], spec.phases)  # before --out is touched
    if controller == "file_program" and watching.view:
        raise InputError(
            "file_program leaves the lights to SUMO, and the live view reads them through the "
            "interlock: use --gui to watch it, or static for the view"
        )
    inputs = resolve_network(spec.network, list(spec.routes)).files()
    check_inputs(out, inputs)
    network = check_run(spec)  # a mistake in the network or its demand: the folder untouched
    clear_outputs(out, inputs)
    prepared = prepare_run(spec, out, network=network)
    signals = make_controller(controller, prepared.network, spec.interval)
    if watching.view:
        from server.run_with_view import run_watched, watched  # loads the web server
    # what is loaded now lives as long as the process: spare the collector walking it in every
    # full collection of the run (the web server's modules made a --view hour 3.5% slower)
    gc.freeze()
    with contextlib.ExitStack() as stack:  # the live view, when asked for, until the end
        started = time.perf_counter()  # SUMO's start included, and the view's
        if watching.view:
            view = stack.enter_context(watched(prepared, watching.gui))
            metrics = run_watched(view, signals, watching.pace)
        else:
            metrics = run_to_horizon(prepared.simulation(gui=watching.gui), signals, watching.pace)
        wall = round(time.perf_counter() - started, 2)
        summary = RunSummary.of_run(prepared, controller, metrics, wall_seconds=wall)
        summary.write(out)
    return summary


def _run_agent(spec: RunSpec, mode: str, out: Path, watching: Watching) -> RunSummary:
    """The agent controllers: the bundled LA-Light agent over an in-process MCP server, or
    over one of its own on HTTP for the live view."""
    from .agent_command import AgentOptions, default_llm, run_agent  # loads the MCP SDK

    if watching.pace is not None and mode != "network":
        raise InputError(
            f"--pace is for the signal controllers and network; {mode} runs at its LLM's pace"
        )
    transport = "http" if watching.view else "memory"
    options = AgentOptions(
        mode=mode, llm=default_llm(), transport=transport, gui=watching.gui, pace=watching.pace
    )
    return run_agent(spec, options, out)
