"""Agent cost benchmark through the fake OpenAI-compatible endpoint (not a test).

``python -m benchmarks.agent_calls [--scenario emv+rbi+so] [--horizon 3600] [--out FILE]``

The fake model observes with tools and then follows the advisor, so only the calling
pattern is measured, not decision quality. Reports, for one simulated hour of four_way:
- MCP tool round trips per decision in ``la-light`` mode with and without the snapshot tool;
- LLM calls per hour in ``la-light`` versus ``event-triggered`` mode.
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import tempfile
from pathlib import Path

import anyio

from benchmarks.result_file import report
from client_examples.agent_loop import AgentConfig
from client_examples.agent_run import run_agent
from client_examples.decision_trace import TraceWriter
from client_examples.llm_backends import OpenAIBackend
from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec
from testkit.fake_llm import FakeLLM, last, reply_text, reply_tools

OBSERVE_ONE = ("get_junction_snapshot",)
OBSERVE_MANY = (
    "get_phase_id",
    "get_queue_length",
    "get_junction_situation",
    "get_available_actions",
)


def scripted(observe: tuple[str, ...]):
    """A model that calls ``observe`` tools one per turn, then the advisor, then follows it."""

    def respond(body: dict) -> tuple[dict, float]:
        msg = last(body)
        done = sum(1 for m in body["messages"] if m["role"] == "tool")
        jid = re.search(r"junction (\S+)\.", body["messages"][1]["content"]).group(1)
        if done < len(observe):
            return reply_tools((observe[done], {"junction_id": jid})), 0.0
        if done == len(observe):
            return reply_tools(("get_auxiliary_decision", {"junction_id": jid})), 0.0
        phase = re.search(r"suggests (P\d+)", msg["content"]).group(1)
        return reply_text(json.dumps({"phase_id": phase, "explanation": "follow advisor"})), 0.0

    return respond


def measure(
    mode: str, observe: tuple[str, ...], scenario: str, horizon: float, use_snapshot: bool
) -> dict:
    tmp = Path(tempfile.mkdtemp(prefix="lalight-agent-"))
    with FakeLLM(scripted(observe)) as fake:
        server = build_server(
            RunSpec(scenario=scenario, horizon=horizon), ServerSettings(out_dir=tmp)
        )
        backend = OpenAIBackend("fake", base_url=fake.base_url, api_key="k", retries=0)
        trace = TraceWriter(None)
        config = AgentConfig(mode=mode, use_snapshot=use_snapshot)
        metrics, agent = anyio.run(run_agent, server, config, backend, trace)
    records = trace.records
    return {
        "mode": mode,
        "snapshot_tool": use_snapshot,
        "decisions": len(records),
        "llm_calls_per_hour": round(agent.llm_calls * 3600 / horizon, 1),
        "round_trips_per_decision": round(statistics.mean(r.round_trips for r in records), 2),
        "att": metrics["att"],
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.agent_calls")
    parser.add_argument("--scenario", default="emv+rbi+so")
    parser.add_argument("--horizon", type=float, default=3600.0)
    parser.add_argument("--out", default=None)
    args = parser.parse_args(argv)
    rows = [
        measure("la-light", OBSERVE_ONE, args.scenario, args.horizon, True),
        measure("la-light", OBSERVE_MANY, args.scenario, args.horizon, False),
        measure("event-triggered", OBSERVE_ONE, args.scenario, args.horizon, True),
    ]
    return report(rows, args.out)


if __name__ == "__main__":
    raise SystemExit(main())
