"""``lalight agent`` and the agent controllers of ``lalight run`` / ``bench``."""

from __future__ import annotations

import json
import os
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import anyio
from mcp import Client, StdioServerParameters

from client_examples.agent_loop import MODES, AgentConfig, run_agent, trace_path
from client_examples.decision_trace import TraceWriter
from client_examples.llm_backends import make_backend
from sumo_runtime.interlock import InterlockConfig

LLM_ENV = "LALIGHT_LLM"  # e.g. openai:gpt-4o-mini; unset means the rule-based reasoner


@dataclass(frozen=True)
class AgentRequest:
    network: str
    scenario: str = "normal"
    seed: int = 1
    horizon: float = 3600.0
    mode: str = "la-light"
    llm: str = "rule"
    out: Path = Path("runs/agent")
    url: str | None = None
    routes: tuple[str, ...] = ()
    interval: float = 5.0
    interlock: InterlockConfig = InterlockConfig()
    transport: str = "stdio"  # stdio | memory (in this process, still over MCP)
    deadline: float = 20.0
    concurrency: int = 4
    use_snapshot: bool = True
    base_url: str | None = None
    autopilot: str = "max_pressure"


def default_llm() -> str:
    return os.environ.get(LLM_ENV, "rule")


def _serve_args(req: AgentRequest, sim_out: Path) -> list[str]:
    cfg = req.interlock
    args = [
        "--network",
        req.network,
        "--scenario",
        req.scenario,
        "--seed",
        str(req.seed),
        "--horizon",
        f"{req.horizon:g}",
        "--interval",
        f"{req.interval:g}",
        "--yellow",
        f"{cfg.yellow:g}",
        "--all-red",
        f"{cfg.all_red:g}",
        "--min-green",
        f"{cfg.min_green:g}",
        "--autopilot",
        req.autopilot,
        "--out",
        str(sim_out),
    ]
    if cfg.max_green is not None:
        args += ["--max-green", f"{cfg.max_green:g}"]
    if req.routes:
        args += ["--routes", ",".join(req.routes)]
    return args


def _target(req: AgentRequest, sim_out: Path) -> Any:
    if req.url:
        token = os.environ.get("LALIGHT_TOKEN")
        if not token:
            return req.url
        import httpx2
        from mcp.client.streamable_http import streamable_http_client

        http = httpx2.AsyncClient(headers={"Authorization": f"Bearer {token}"}, timeout=120)
        return streamable_http_client(req.url, http_client=http)
    if req.transport == "memory":
        from server.app import build_server
        from server.live_run import LoadOptions

        return build_server(
            LoadOptions(
                network=req.network,
                scenario=req.scenario,
                seed=req.seed,
                horizon=req.horizon,
                routes=req.routes,
                interval=req.interval,
                interlock=req.interlock,
                autopilot=req.autopilot,
                out_dir=sim_out,
            ),
            log_level="WARNING",  # a batch run reports through its summary, not log lines
        )
    return StdioServerParameters(
        command=sys.executable,
        args=["-m", "server", *_serve_args(req, sim_out)],
        env={**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)},
    )


def run_agent_request(req: AgentRequest) -> dict[str, Any]:
    if req.mode not in MODES:
        raise ValueError(f"unknown mode {req.mode!r}; valid: {', '.join(MODES)}")
    backend = make_backend(req.llm, base_url=req.base_url, timeout=req.deadline)
    config = AgentConfig(
        mode=req.mode,
        deadline=req.deadline,
        concurrency=req.concurrency,
        use_snapshot=req.use_snapshot,
    )
    req.out.mkdir(parents=True, exist_ok=True)
    trace = TraceWriter(trace_path(req.out))
    scenario: dict[str, Any] = {}

    async def remember_scenario(client: Client) -> None:
        text = (await client.read_resource("lalight://scenario")).contents[0].text
        scenario.update(json.loads(text)["scenario"])

    started = time.perf_counter()
    metrics, agent = anyio.run(
        run_agent, _target(req, req.out / "sim"), config, backend, trace, remember_scenario
    )
    wall = time.perf_counter() - started
    records = trace.records
    summary = {
        # from the server: with --url it runs its own scenario, not the one asked for here
        "network": scenario.get("network", req.network),
        "scenario": scenario.get("scenario", req.scenario),
        "controller": req.mode,
        "llm": agent.llm_label,
        "seed": scenario.get("seed", req.seed),
        "horizon": scenario.get("horizon", req.horizon),
        **{k: v for k, v in metrics.items() if k not in ("time", "final")},
        "junctions": len(scenario.get("junctions", [])),
        "incidents": scenario.get("events", {}).get("roadblocks", 0),
        "sensor_outage_share": scenario.get("sensor_outage_share", 0.0),
        "synthetic_network": scenario.get("synthetic_network", False),
        "decisions": len(records),
        "fallbacks": sum(r.fallback for r in records),
        "blocked_phase_greens": sum(r.blocked_phase for r in records),
        "llm_calls": agent.llm_calls,
    }
    (req.out / "summary.json").write_text(json.dumps(summary, indent=1, sort_keys=True))
    sim_trip = req.out / "sim" / "tripinfo.xml"
    if sim_trip.exists():
        (req.out / "tripinfo.xml").write_bytes(sim_trip.read_bytes())
        (req.out / "events.json").write_bytes((req.out / "sim" / "events.json").read_bytes())
    summary["wall_seconds"] = round(wall, 2)
    return summary
