"""Shared pieces of the MCP server tests: a server whose every simulated second is checked
by an independent safety monitor reading SUMO's displayed signal state."""

from __future__ import annotations

import libsumo

from server.app import build_server
from server.live_run import LiveRun
from server.session import Session
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.safety_monitor import SafetyMonitor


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
                mon.observe(sim.time, libsumo.trafficlight.getRedYellowGreenState(jid))

        run.sim.on_second.append(check)

    @property
    def violations(self) -> list:
        return [v for mon in self.monitors.values() for v in mon.violations]
