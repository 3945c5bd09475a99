"""``lalight run``: one controller, one network, one scenario, one seed."""

from __future__ import annotations

import time
from pathlib import Path

from advisors.controller import make_controller
from client_examples.modes import MODES
from sumo_runtime.episode import run_episode
from sumo_runtime.run_setup import clear_outputs, prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.run_summary import RunSummary
from sumo_runtime.sources import resolve_network

from .controllers import check_controller


def run_controller(spec: RunSpec, controller: str, out: Path) -> RunSummary:
    """Run ``controller`` on ``spec`` and write summary.json, tripinfo.xml and events.json
    into ``out``, after clearing what an earlier run wrote there."""
    check_controller(controller)
    if controller in MODES:
        return _run_agent(spec, controller, out)
    clear_outputs(out, resolve_network(spec.network, list(spec.routes)).files())
    prepared = prepare_run(spec, out)
    started = time.perf_counter()
    metrics = run_episode(
        prepared.simulation(), make_controller(controller, prepared.network, spec.interval)
    )
    wall = round(time.perf_counter() - started, 2)
    summary = RunSummary.of_run(prepared, controller, metrics, wall_seconds=wall)
    summary.write(out)
    return summary


def _run_agent(spec: RunSpec, mode: str, out: Path) -> RunSummary:
    """The agent controllers: the bundled LA-Light agent over an in-process MCP server."""
    from .agent_command import AgentOptions, default_llm, run_agent  # loads the MCP SDK

    options = AgentOptions(mode=mode, llm=default_llm(), transport="memory")
    return run_agent(spec, options, out)
