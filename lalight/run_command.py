"""``lalight run``: one controller, one network, one scenario, one seed."""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path

from sumo_runtime.episode import run_episode
from sumo_runtime.interlock import InterlockConfig
from sumo_runtime.metrics import DEADLOCK_SHARE
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.simulation import SimulationConfig

from .controllers import AGENT_CONTROLLERS, DECISION_INTERVAL, make_controller


@dataclass(frozen=True)
class RunRequest:
    network: str
    scenario: str = "normal"
    controller: str = "static"
    seed: int = 1
    horizon: float = 3600.0
    out: Path = Path("runs/latest")
    routes: tuple[str, ...] = ()
    interval: float = DECISION_INTERVAL
    interlock: InterlockConfig = InterlockConfig()


def run(req: RunRequest) -> dict:
    if req.controller in AGENT_CONTROLLERS:
        return _run_agent(req)
    config = SimulationConfig(horizon=req.horizon, seed=req.seed, interlock=req.interlock)
    prepared = prepare_run(req.network, req.scenario, req.seed, req.out, config, list(req.routes))
    controller = make_controller(req.controller, prepared.network, req.interval)
    started = time.perf_counter()
    metrics = run_episode(prepared.simulation(), controller)
    wall = time.perf_counter() - started
    approaches = sum(len(j.incoming_edges) for j in prepared.network.junctions.values())
    summary = {
        "network": prepared.source.label,
        "scenario": req.scenario,
        "controller": req.controller,
        "seed": req.seed,
        "horizon": req.horizon,
        **metrics.as_dict(),
        "junctions": len(prepared.network.junctions),
        "incidents": len(prepared.schedule.incidents),
        "sensor_outage_share": round(prepared.schedule.outage_share(approaches), 4),
        "synthetic_network": bool(prepared.source.bundled and prepared.source.bundled.synthetic),
    }
    (req.out / "summary.json").write_text(json.dumps(summary, indent=1, sort_keys=True))
    summary["wall_seconds"] = round(wall, 2)
    return summary


def _run_agent(req: RunRequest) -> dict:
    """The agent controllers: the bundled LA-Light agent over an in-process MCP server."""
    from .agent_command import AgentRequest, default_llm, run_agent_request  # loads the MCP SDK

    llm = default_llm()
    if req.controller == "vanilla-llm" and llm == "rule":
        raise ValueError(
            "vanilla-llm needs an LLM: set LALIGHT_LLM=openai:MODEL or anthropic:MODEL "
            "(with OPENAI_BASE_URL / OPENAI_API_KEY or ANTHROPIC_API_KEY)"
        )
    return run_agent_request(
        AgentRequest(
            network=req.network,
            scenario=req.scenario,
            seed=req.seed,
            horizon=req.horizon,
            mode=req.controller,
            llm=llm,
            out=req.out,
            routes=req.routes,
            interval=req.interval,
            interlock=req.interlock,
            transport="memory",
        )
    )


def human_summary(s: dict) -> str:
    lines = [
        f"{s['network']} / {s['scenario']} / {s['controller']} / seed {s['seed']}: "
        f"{s['vehicles']} vehicles ({s['emergency_vehicles']} emergency), "
        f"{s['unfinished']} unfinished at t={s['horizon']:g} s",
        f"  ATT {s['att']:.1f} s   AWT {s['awt']:.1f} s   "
        f"AETT {s['aett']:.1f} s   AEWT {s['aewt']:.1f} s",
    ]
    if s.get("stuck_vehicles"):
        lines.append(
            f"  {s['stuck_vehicles']} vehicles stuck (stood still >= 300 s at once; "
            f"{s.get('stuck_emergency', 0)} emergency), longest stop {s['longest_stop']:.0f} s"
        )
        if s.get("stuck_share", 0) >= DEADLOCK_SHARE:
            lines.append(
                f"  DEADLOCK: stuck vehicles account for {s['stuck_share']:.0%} of all waiting; "
                "these metrics measure a gridlock more than the signal control"
            )
    if "llm" in s:
        lines.append(
            f"  decisions {s['decisions']} by {s['llm']}, fallbacks {s['fallbacks']}, "
            f"LLM calls {s['llm_calls']}"
        )
    if s.get("synthetic_network"):
        lines.append("  (shanghai is a synthetic reconstruction of the paper's network)")
    return "\n".join(lines)
