"""``lalight agent`` and the agent controllers of ``lalight run`` / ``bench``."""

from __future__ import annotations

import json
import os
import sys
import time
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import anyio
from mcp import Client, StdioServerParameters

from advisors import ADVISORS
from client_examples.agent_loop import MODES, AgentConfig, trace_path
from client_examples.agent_loop import run_agent as run_loop
from client_examples.decision_trace import TraceWriter
from client_examples.llm_backends import make_backend
from sumo_runtime.metrics import Metrics
from sumo_runtime.run_spec import RunSpec, finite
from sumo_runtime.run_summary import AgentFigures, RunSummary

LLM_ENV = "LALIGHT_LLM"  # e.g. openai:gpt-4o-mini; unset means the rule-based reasoner


@dataclass(frozen=True)
class AgentOptions:
    """How the agent runs; what it runs is a ``RunSpec``."""

    mode: str = "la-light"
    llm: str = "rule"
    url: str | None = None  # an MCP server already running; it keeps its own scenario
    transport: str = "stdio"  # stdio | memory (in this process, still over MCP)
    deadline: float = 20.0
    concurrency: int = 4
    use_snapshot: bool = True
    base_url: str | None = None
    autopilot: str = "max_pressure"

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"unknown mode {self.mode!r}; valid: {', '.join(MODES)}")
        if self.autopilot not in ADVISORS:
            raise ValueError(
                f"unknown autopilot {self.autopilot!r}; valid: {', '.join(sorted(ADVISORS))}"
            )
        deadline = finite("deadline", self.deadline)
        if deadline <= 0:
            raise ValueError(f"deadline must be a positive number of seconds, got {deadline:g}")
        if self.concurrency < 1:
            raise ValueError(f"concurrency must be at least 1, got {self.concurrency}")


def default_llm() -> str:
    return os.environ.get(LLM_ENV, "rule")


def _target(spec: RunSpec, options: AgentOptions, sim_out: Path) -> Any:
    if options.url:
        token = os.environ.get("LALIGHT_TOKEN")
        if not token:
            return options.url
        import httpx2
        from mcp.client.streamable_http import streamable_http_client

        http = httpx2.AsyncClient(headers={"Authorization": f"Bearer {token}"}, timeout=120)
        return streamable_http_client(options.url, http_client=http)
    if options.transport == "memory":
        from server.app import build_server
        from server.settings import ServerSettings

        return build_server(
            spec,
            ServerSettings(autopilot=options.autopilot, out_dir=sim_out),
            log_level="WARNING",  # a batch run reports through its summary, not log lines
        )
    return StdioServerParameters(
        command=sys.executable,
        args=[
            "-m",
            "server",
            *spec.to_argv(),
            "--autopilot",
            options.autopilot,
            "--out",
            str(sim_out),
        ],  # fmt: skip
        env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},
    )


def run_agent(spec: RunSpec, options: AgentOptions, out: Path) -> RunSummary:
    """Run the agent and write summary.json and trace.jsonl (plus the simulation's
    tripinfo.xml and events.json when the server ran here) into ``out``."""
    backend = make_backend(options.llm, base_url=options.base_url, timeout=options.deadline)
    config = AgentConfig(
        mode=options.mode,
        deadline=options.deadline,
        concurrency=options.concurrency,
        use_snapshot=options.use_snapshot,
    )
    out.mkdir(parents=True, exist_ok=True)
    trace = TraceWriter(trace_path(out))
    scenario: dict[str, Any] = {}

    async def remember_scenario(client: Client) -> None:
        text = (await client.read_resource("lalight://scenario")).contents[0].text
        scenario.update(json.loads(text)["scenario"])

    started = time.perf_counter()
    metrics, agent = anyio.run(
        run_loop, _target(spec, options, out / "sim"), config, backend, trace, remember_scenario
    )
    wall = round(time.perf_counter() - started, 2)
    records = trace.records
    summary = RunSummary(
        # from the server: with --url it runs its own scenario, not the one asked for here
        network=scenario.get("network", spec.network),
        scenario=scenario.get("scenario", spec.scenario),
        controller=options.mode,
        seed=scenario.get("seed", spec.seed),
        horizon=scenario.get("horizon", spec.horizon),
        metrics=Metrics(**{f.name: metrics[f.name] for f in fields(Metrics)}),
        junctions=len(scenario.get("junctions", [])),
        incidents=scenario.get("events", {}).get("roadblocks", 0),
        sensor_outage_share=scenario.get("sensor_outage_share", 0.0),
        synthetic_network=scenario.get("synthetic_network", False),
        agent=AgentFigures(
            llm=agent.llm_label,
            decisions=len(records),
            fallbacks=sum(r.fallback for r in records),
            blocked_phase_greens=sum(r.blocked_phase for r in records),
            llm_calls=agent.llm_calls,
        ),
        spec=None if options.url else spec,
        wall_seconds=wall,
    )
    summary.write(out)
    sim_trip = out / "sim" / "tripinfo.xml"
    if sim_trip.exists():
        (out / "tripinfo.xml").write_bytes(sim_trip.read_bytes())
        (out / "events.json").write_bytes((out / "sim" / "events.json").read_bytes())
    return summary
