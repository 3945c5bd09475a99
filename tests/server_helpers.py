"""Shared pieces of the MCP server tests: a server whose every simulated second is checked
by an independent safety monitor reading SUMO's displayed signal state."""

from __future__ import annotations

import os
import subprocess
import sys

from server.app import build_server
from server.live_run import LiveRun
from server.local_port import free_port, wait_listening
from server.session import Session
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec
from testkit.safety_monitor import SafetyMonitor

from .conftest import ROOT

# the tools the server must list, in its order: written out, not read from the server
TOOLS = (
    "list_junctions",
    "load_scenario",
    "get_intersection_layout",
    "get_signal_phase_structure",
    "get_occupancy",
    "get_queue_length",
    "get_phase_id",
    "get_junction_situation",
    "get_network_situation",
    "get_junction_snapshot",
    "render_junction",
    "get_auxiliary_decision",
    "get_available_actions",
    "evaluate_action_feasibility",
    "justify_decision_logic",
    "set_phase",
    "step",
    "get_metrics",
)
WRITING = {"load_scenario", "justify_decision_logic", "set_phase", "step"}
READ_ONLY = set(TOOLS) - WRITING
# the headings of the paper's prompt, which both LA-Light prompts keep
PROMPT_SECTIONS = (
    "Task description",
    "Tools synopsis",
    "Observations",
    "Attention points",
    "Output format",
)
# the tools that take a junction_id
JUNCTION_TOOLS = [
    t
    for t in TOOLS
    if t not in {"list_junctions", "load_scenario", "get_network_situation", "step", "get_metrics"}
]


class MonitoredServer:
    def __init__(self, spec: RunSpec, settings: ServerSettings):
        self.session = Session(spec, settings)
        self.session.on_load.append(self._attach)
        self.server = build_server(spec, session=self.session)
        self.monitors: dict[str, SafetyMonitor] = {}

    def _attach(self, run: LiveRun) -> None:
        cfg = run.spec.interlock
        self.monitors = {
            jid: SafetyMonitor([p.state for p in j.phases], cfg.yellow, cfg.min_green, cfg.all_red)
            for jid, j in run.network.junctions.items()
        }

        def check(sim) -> None:
            for jid, mon in self.monitors.items():
                mon.observe(sim.time, sim.sumo.trafficlight.getRedYellowGreenState(jid))

        run.sim.on_second.append(check)

    @property
    def violations(self) -> list:
        return [v for mon in self.monitors.values() for v in mon.violations]


def start_http_server(*args: str) -> tuple[subprocess.Popen, str]:
    """``python -m server`` over HTTP on a free loopback port, without a token; its URL."""
    port = free_port()
    env = {k: v for k, v in os.environ.items() if k != "LALIGHT_TOKEN"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "server", "--transport", "http", "--port", str(port), *args],
        cwd=ROOT,
        env={**env, "PYTHONPATH": str(ROOT)},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    if wait_listening(port):
        return proc, f"http://127.0.0.1:{port}/mcp"
    proc.kill()
    raise AssertionError("the HTTP server did not start")
