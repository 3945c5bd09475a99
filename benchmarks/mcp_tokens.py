"""What the MCP surface costs a model, in bytes and estimated tokens (not a test).

``python -m benchmarks.mcp_tokens [--horizon 300] [--out FILE]``

Reports, on four_way ``emv+rbi+so``:
- ``tools/list``: the JSON of the tool listing as it travels, in bytes;
- one ``get_junction_snapshot`` result as it travels (every content block and, when
  returned, the structured content), in bytes, at the first emergency vehicle;
- the bundled agent in ``la-light`` mode with an LLM (the fake OpenAI-compatible endpoint,
  scripted to observe with the snapshot, consult the advisor and follow it): characters
  sent to the LLM per decision (every request body, tool specs and system prompt included)
  and the tokenizer-free estimate of characters / 4;
and, on stderr, each figure beside the one in ``--before`` (the surface before its rework).
"""

from __future__ import annotations

import argparse
import json
import logging
import statistics
import sys
import tempfile
from pathlib import Path

import anyio
from mcp import Client

from benchmarks.agent_calls import OBSERVE_ONE, scripted
from benchmarks.result_file import report
from client_examples.agent_loop import AgentConfig
from client_examples.agent_run import run_agent
from client_examples.decision_trace import TraceWriter
from client_examples.llm_backends import OpenAIBackend
from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec
from testkit.fake_llm import FakeLLM

SCENARIO = "emv+rbi+so"
# measured on the surface before the MCP-surface rework (32 KB tools/list, text + structure)
BEFORE = Path(__file__).resolve().parent.parent / "docs" / "mcp_tokens_before.json"


def wire_bytes(model) -> int:
    """Bytes of a protocol object as JSON on the wire (aliases, no unset fields)."""
    return len(model.model_dump_json(by_alias=True, exclude_none=True).encode())


async def surface(spec: RunSpec, out: Path) -> dict:
    server = build_server(spec, ServerSettings(out_dir=out))
    async with Client(server) as c:
        listed = await c.list_tools()
        junction = (await c.call_tool("list_junctions", {})).content[0].text
        jid = "J" if "J:" in junction else junction.splitlines()[1].split(":")[0]
        snapshot = None
        while snapshot is None or "EMERGENCY" not in snapshot.content[0].text:
            snapshot = await c.call_tool("get_junction_snapshot", {"junction_id": jid})
            if (await c.call_tool("step", {})).is_error:
                break
        return {
            "tools": len(listed.tools),
            "tools_list_bytes": wire_bytes(listed),
            "snapshot_bytes": wire_bytes(snapshot),
            "snapshot_text_bytes": len(snapshot.content[0].text.encode()),
        }


def agent_exchange(spec: RunSpec, out: Path) -> dict:
    with FakeLLM(scripted(OBSERVE_ONE)) as fake:
        server = build_server(spec, ServerSettings(out_dir=out))
        backend = OpenAIBackend("fake", base_url=fake.base_url, api_key="k", retries=0)
        trace = TraceWriter(None)
        anyio.run(run_agent, server, AgentConfig(mode="la-light"), backend, trace)
        sizes = [len(json.dumps(body)) for body in fake.requests]
    decisions = len(trace.records)
    chars = sum(sizes) / decisions
    return {
        "decisions": decisions,
        "llm_requests_per_decision": round(len(sizes) / decisions, 2),
        "chars_per_decision": round(chars),
        "tokens_per_decision_est": round(chars / 4),
        "median_request_chars": round(statistics.median(sizes)),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m benchmarks.mcp_tokens")
    parser.add_argument("--horizon", type=float, default=300.0, help="simulated seconds")
    parser.add_argument("--out", default=None, help="also write the figures to this JSON file")
    parser.add_argument(
        "--before",
        default=str(BEFORE),
        help="figures of an earlier version to print beside these (default: %(default)s)",
    )
    args = parser.parse_args(argv)
    logging.getLogger("httpx").setLevel(logging.WARNING)  # one line per LLM request
    spec = RunSpec(scenario=SCENARIO, horizon=args.horizon)
    with tempfile.TemporaryDirectory(prefix="lalight-tokens-") as tmp:
        row = {"network": spec.network, "scenario": SCENARIO}
        row |= anyio.run(surface, spec, Path(tmp) / "surface")
        row |= agent_exchange(spec, Path(tmp) / "agent")
    before = Path(args.before)
    if before.is_file():
        earlier = json.loads(before.read_text())[0]
        for key in ("tools_list_bytes", "snapshot_bytes", "chars_per_decision"):
            print(f"{key}: before {earlier[key]:,}, now {row[key]:,}", file=sys.stderr)
    return report([row], args.out)


if __name__ == "__main__":
    raise SystemExit(main())
