"""The network supervisor (``--mode network``): one decider for every light, paced or not,
its LLM requests counted; against the fake OpenAI-compatible endpoint and the real server."""

from __future__ import annotations

import json
import re
from pathlib import Path

import anyio
import pytest

from client_examples.agent_loop import AgentConfig
from client_examples.agent_run import run_agent
from client_examples.decision_trace import TraceWriter, read_trace
from client_examples.llm_backends import (
    AnthropicBackend,
    Message,
    OpenAIBackend,
    RequestMeter,
    common_prefix,
    with_breakpoint,
)
from client_examples.network_answer import parse_answer
from client_examples.network_supervisor import triggering
from client_examples.pacing import Pacer
from client_examples.trace_report import summarise
from lalight.agent_command import agent_figures
from server.app import build_server
from server.session import Session
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec
from testkit.fake_llm import FakeLLM, reply_text, reply_tools

EMERGENCY = re.compile(r"^(\S+): EMERGENCY (\S+) for \S+ \d+ m[^(]*\((P\d+)", re.MULTILINE)


def _serve(spec: RunSpec, tmp: Path):
    session = Session(spec, ServerSettings(out_dir=tmp / "sim", autopilot="auto"))
    runs = []
    session.on_load.append(runs.append)
    return build_server(spec, session=session), runs


def _supervise(server, config: AgentConfig, backend, tmp: Path):
    trace = TraceWriter(tmp / "trace.jsonl")
    metrics, agent = anyio.run(run_agent, server, config, backend, trace)
    return metrics, agent, read_trace(tmp / "trace.jsonl")


# pure parts ---------------------------------------------------------------------------


def test_the_answer_is_read_from_lines_arrays_and_prose() -> None:
    text = (
        'Two lights need me.\n{"junction_id": "A", "phase_id": "P2", "explanation": "emv"}\n'
        '[{"junction_id": "B", "phase_id": "P1", "until_left": "v1"}, 7]\n'
        '{"junction_id": "C"} {"junction_id": "A", "phase_id": "P3", "hold_s": 0}\n'
        '{"junction_id": "A", "phase_id": "P4", "hold_s": 12}'
    )
    decisions, problems = parse_answer(text)
    assert [(d.junction_id, d.phase_id) for d in decisions] == [("B", "P1"), ("A", "P4")]
    assert decisions[0].until_left == "v1" and decisions[1].hold_s == 12
    assert problems == [
        "7 is not a decision object",
        "C: no phase_id",
        "A: hold_s must be a whole number of seconds, 1 or more",
    ]
    assert parse_answer("every light is normal") == ([], [])


def test_request_sizes_and_their_cacheable_prefix() -> None:
    assert common_prefix("abcdef", "abcxyz") == 3 and common_prefix("", "abc") == 0
    assert common_prefix("same", "same") == 4
    meter = RequestMeter()
    tools = [{"name": "t", "description": "d" * 500}]
    first = meter.measure(tools, [{"role": "user", "content": "situation one"}])
    second = meter.measure(tools, [{"role": "user", "content": "situation two"}])
    assert first.cacheable_chars == 0 and second.chars == first.chars
    # all but the end of the changing message is the prefix the first request began with
    assert second.cacheable_chars == second.chars - len('two"}]')
    assert (meter.requests, meter.chars) == (2, first.chars + second.chars)


def test_anthropic_requests_carry_a_cache_breakpoint_after_the_last_turn() -> None:
    turns = AnthropicBackend.convert(
        [Message("user", "situation"), Message("tool", "result", tool_call_id="t1")]
    )
    marked = with_breakpoint(turns)
    assert marked[-1]["content"][-1]["cache_control"] == {"type": "ephemeral"}
    assert "cache_control" not in turns[-1]["content"][-1]  # the dialogue itself is untouched
    assert marked[0] == turns[0]
    assert with_breakpoint([{"role": "user", "content": "t"}])[0]["content"] == [
        {"type": "text", "text": "t", "cache_control": {"type": "ephemeral"}}
    ]


def test_the_pacer_holds_a_run_to_the_wall_clock() -> None:
    now = [100.0]
    pacer = Pacer(2.0, start_time=30.0, clock=lambda: now[0])
    assert pacer.due(40.0) == 105.0  # 10 simulated s at 2 per wall s
    now[0] = 104.0
    assert pacer.lag(40.0) == -1.0 and pacer.wall_seconds() == 4.0
    with pytest.raises(ValueError, match="pace must be a positive number"):
        Pacer(0, 0)


def test_what_calls_for_a_cycle_at_once() -> None:
    assert triggering(["emv1 approaching J"]) and triggering(["roadblock rbi0 started"])
    assert not triggering(["roadblock rbi0 cleared", "emv1 left J", "hold on J ended: x"])


def test_pacing_is_for_network_mode_only() -> None:
    with pytest.raises(ValueError, match="pacing .* is for --mode network"):
        AgentConfig(mode="la-light", pace=1.0)
    with pytest.raises(ValueError, match="pace must be a positive number"):
        AgentConfig(mode="network", pace=float("nan"))
    with pytest.raises(ValueError, match="not with --mode network"):
        AgentConfig(mode="network", pictures=2)


# against the real server --------------------------------------------------------------


@pytest.mark.slow
def test_the_rule_supervisor_serves_emergency_vehicles_beside_the_autopilot(
    tmp_path: Path,
) -> None:
    spec = RunSpec(scenario="emv", horizon=600)
    server, runs = _serve(spec, tmp_path)
    metrics, agent, records = _supervise(server, AgentConfig(mode="network"), None, tmp_path)
    assert metrics["final"] and records and agent.llm_calls == 0
    set_by_it = [e for e in runs[0].log.entries if e.source == "set_phase"]
    assert set_by_it, "the supervisor set no phase"
    # it sets only in a cycle, and only what its trace says it set
    applied = {(r["time"], r["phase_id"]) for r in records if r["status"] != "autopilot"}
    assert {(e.time, e.phase_id) for e in set_by_it} == applied
    assert any(r["explanation"].startswith("emergency vehicle") for r in records)
    # the autopilot alone (auto, no emergency service) on the same run
    alone, _ = _serve(spec, tmp_path / "alone")

    async def autopilot_only() -> dict:
        from mcp import Client

        async with Client(alone) as client:
            for _ in range(10):
                await client.call_tool("step", {"seconds": 60})
            return (await client.call_tool("get_metrics", {"detail": True})).structured_content

    base = anyio.run(autopilot_only)
    assert base["final"] and metrics["aewt"] < 0.5 * base["aewt"]


def _late_every_third_cycle(delay: float, late: float):
    """A supervisor that drills down once, then frees every emergency vehicle; the answers of
    every third cycle come after ``late`` s, the others after ``delay`` s."""
    cycles: list[str] = []

    def respond(body: dict) -> tuple[dict, float]:
        messages = body["messages"]
        task = messages[1]["content"]
        if task not in cycles:
            cycles.append(task)
        wait = late if len(cycles) % 3 == 0 else delay
        lights = EMERGENCY.findall(task)
        if messages[-1]["role"] == "user" and lights:
            return reply_tools(("get_junction_situation", {"junction_id": lights[0][0]})), wait
        lines = [
            json.dumps({"junction_id": j, "phase_id": p, "until_left": v, "explanation": "frees"})
            for j, v, p in lights
        ]
        return reply_text("\n".join(lines)), wait

    return respond, cycles


@pytest.mark.slow
def test_paced_supervision_keeps_time_falls_back_when_late_and_counts_its_requests(
    tmp_path: Path,
) -> None:
    """Paced 10x (a decision interval of 5 s is 0.5 s of wall time, the cycle's deadline),
    with answers after 0.05 s, and every third cycle's after 1 s: too late."""
    spec = RunSpec(scenario="emv", horizon=150)
    server, runs = _serve(spec, tmp_path)
    respond, cycles = _late_every_third_cycle(0.05, 1.0)
    with FakeLLM(respond) as fake:
        backend = OpenAIBackend("fake", base_url=fake.base_url, api_key="k", retries=0)
        config = AgentConfig(mode="network", pace=10.0)
        metrics, agent, records = _supervise(server, config, backend, tmp_path)
        bodies = list(fake.requests)
    assert metrics["final"] and records
    figures = agent_figures(agent, agent.trace.records)
    # pacing: never ahead of the wall clock, and not held up by the slow answers
    assert 0.1 <= figures.wall_per_simulated < 0.15
    late = [r for r in records if r["fallback_reason"] == "deadline of 0.5 s passed"]
    on_time = [r for r in records if not r["fallback"]]
    assert len(late) == len(cycles[2::3]) and on_time  # four_way: one light per cycle
    assert all(r["fallback"] and r["status"] == "autopilot" and not r["phase_id"] for r in late)
    # the others that fell back asked to hold for a vehicle that had left meanwhile
    refused = [r for r in records if r["fallback"] and r not in late]
    assert all("is no emergency vehicle with J ahead" in r["fallback_reason"] for r in refused)
    # a paced decision takes effect when it arrives: the simulation went on meanwhile
    set_by_it = [e for e in runs[0].log.entries if e.source == "set_phase"]
    applied = [r for r in on_time if r["phase_id"]]
    assert applied and len(set_by_it) == len(applied)
    assert all(e.time > r["time"] for e, r in zip(set_by_it, applied, strict=True))
    # the figures: every request the endpoint got is counted, a late one included (its
    # cycle ends at the deadline, before the drill-down's answer could be sent back)
    asked = [sum(b["messages"][1]["content"] == task for b in bodies) for task in cycles]
    expected = [
        1 if k % 3 == 2 or not EMERGENCY.search(task) else 2 for k, task in enumerate(cycles)
    ]
    assert asked == expected and figures.llm_calls == len(bodies)
    sent = sum(
        len(json.dumps(b["tools"], separators=(",", ":")))
        + len(json.dumps(b["messages"], separators=(",", ":")))
        for b in bodies
    )
    assert figures.request_chars == sent
    assert figures.tokens_in == 100 * sum(r["llm_calls"] for r in records)
    # one fixed prefix (tools, then the system prompt), the situation last
    assert len({json.dumps(b["tools"]) + b["messages"][0]["content"] for b in bodies}) == 1
    assert "## The network" in bodies[0]["messages"][0]["content"]
    assert figures.cacheable_chars / figures.request_chars > 0.8
    rates = figures.rates(spec.horizon)
    assert rates["llm_calls_per_hour"] == round(figures.llm_calls * 24, 1)
    assert rates["llm_decision_share"] == round(len(on_time) / len(records), 4) < 1
    # lalight report: the answered requests of the trace, per simulated hour
    shown = summarise(records, spec.horizon)
    answered = sum(r["llm_calls"] for r in records)
    assert shown["llm_calls"] == answered < figures.llm_calls
    assert shown["llm_calls_per_hour"] == round(answered * 24, 1)
    assert shown["request_chars"] == sum(r["request_chars"] for r in records) > 0
    assert shown["phases"]["autopilot"] == len(late) + len(refused)
