from __future__ import annotations

import json
import re
from pathlib import Path

import anyio
import pytest

from client_examples.agent_loop import AgentConfig
from client_examples.agent_run import run_agent
from client_examples.decision_trace import TraceWriter, read_trace
from client_examples.llm_backends import OpenAIBackend
from client_examples.rule_reasoner import RuleReasoner
from server.app import build_server
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec
from testkit.fake_llm import FakeLLM, last, reply_text, reply_tools


def _previous_tool(body: dict) -> str | None:
    for message in reversed(body["messages"]):
        if message["role"] == "assistant" and message.get("tool_calls"):
            return message["tool_calls"][-1]["function"]["name"]
        if message["role"] == "user":
            return None
    return None


def run_with(
    fake: FakeLLM,
    tmp: Path,
    *,
    scenario: str = "normal",
    horizon: float = 60,
    mode: str = "la-light",
    deadline: float = 20.0,
    use_snapshot: bool = True,
    images: bool = False,
):
    server = build_server(
        RunSpec(scenario=scenario, horizon=horizon), ServerSettings(out_dir=tmp / "sim")
    )
    backend = OpenAIBackend(
        "fake-model", base_url=fake.base_url, api_key="k", timeout=10, retries=0
    )
    trace = TraceWriter(tmp / "trace.jsonl")
    config = AgentConfig(mode=mode, deadline=deadline, use_snapshot=use_snapshot, images=images)
    metrics, agent = anyio.run(run_agent, server, config, backend, trace)
    return metrics, agent, read_trace(tmp / "trace.jsonl")


def cooperative(body: dict) -> tuple[dict, float]:
    """Observe with the snapshot, consult the advisor, then follow it."""
    msg = last(body)
    if msg["role"] == "user":
        jid = re.search(r"junction (\S+)\.", msg["content"]).group(1)
        return reply_tools(("get_junction_snapshot", {"junction_id": jid})), 0.0
    if _previous_tool(body) == "get_junction_snapshot":
        return reply_tools(("get_auxiliary_decision", {"junction_id": "J"})), 0.0
    phase = re.search(r"suggests (P\d+)", msg["content"]).group(1)
    return reply_text(json.dumps({"phase_id": phase, "explanation": "advisor agrees"})), 0.0


@pytest.mark.slow
def test_normal_multi_tool_cycle(tmp_path: Path) -> None:
    with FakeLLM(cooperative) as fake:
        metrics, agent, records = run_with(fake, tmp_path)
    assert metrics["final"] and len(records) == 12  # one decision per 5 s for a minute
    for r in records:
        names = [c["name"] for c in r["tool_calls"]]
        assert names[:2] == ["get_junction_snapshot", "get_auxiliary_decision"]
        assert names[-3:] == ["evaluate_action_feasibility", "set_phase", "justify_decision_logic"]
        assert r["llm_calls"] == 3 and not r["fallback"] and r["explanation"] == "advisor agrees"
        assert r["tokens_in"] == 300 and r["llm"] == "openai:fake-model"
    first = fake.requests[0]
    assert first["messages"][0]["role"] == "system"
    assert "Attention points" in first["messages"][0]["content"]
    offered = {t["function"]["name"] for t in first["tools"]}
    assert "get_junction_snapshot" in offered and "set_phase" not in offered
    snapshot = next(t for t in first["tools"] if t["function"]["name"] == "get_junction_snapshot")
    # the tool's own schema, without the detail switch the LLM does not need
    assert set(snapshot["function"]["parameters"]["properties"]) == {"junction_id"}
    assert snapshot["function"]["parameters"]["required"] == ["junction_id"]
    # the memory M carries the previous decision and its explanation into the next cycle
    assert "Previous decision" in fake.requests[3]["messages"][1]["content"]
    assert "advisor agrees" in fake.requests[3]["messages"][1]["content"]


@pytest.mark.slow
def test_malformed_answer_is_revised(tmp_path: Path) -> None:
    def respond(body: dict) -> tuple[dict, float]:
        if "not feasible" in last(body)["content"]:
            return reply_text('{"phase_id": "P2", "explanation": "revised"}'), 0.0
        return reply_text("I would give the green to phase two."), 0.0

    with FakeLLM(respond) as fake:
        _, _, records = run_with(fake, tmp_path, horizon=20)
    assert records and all(r["revisions"] == 1 and not r["fallback"] for r in records)
    assert {r["phase_id"] for r in records} == {"P2"}
    revision_prompt = fake.requests[1]["messages"][-1]["content"]
    assert "no JSON object found" in revision_prompt


@pytest.mark.slow
def test_hallucinated_phase_is_rejected_then_falls_back(tmp_path: Path) -> None:
    with FakeLLM(lambda body: (reply_text('{"phase_id": "P7", "explanation": "x"}'), 0.0)) as f:
        _, agent, records = run_with(f, tmp_path, horizon=20)
    for r in records:
        assert r["fallback"] and r["revisions"] == 2 and r["llm_calls"] == 3
        assert "still infeasible after 2 revisions" in r["fallback_reason"]
        assert "no phase 'P7'" in r["fallback_reason"]
        assert r["tool_calls"][-3]["name"] == "get_auxiliary_decision"
        assert r["status"] in ("applied", "kept", "deferred")
    assert agent.llm_calls == 3 * len(records)


@pytest.mark.slow
def test_slow_reply_hits_the_deadline(tmp_path: Path) -> None:
    with FakeLLM(lambda body: (reply_text('{"phase_id": "P1", "explanation": "x"}'), 2.0)) as f:
        _, _, records = run_with(f, tmp_path, horizon=10, deadline=0.5)
    assert len(records) == 2
    for r in records:
        assert r["fallback"] and "deadline of 0.5 s" in r["fallback_reason"]
        assert r["latency_s"] < 1.8  # the signal did not wait for the slow model
        assert r["phase_id"] and r["status"]


@pytest.mark.slow
def test_vanilla_llm_gets_the_observation_and_no_tools(tmp_path: Path) -> None:
    with FakeLLM(lambda body: (reply_text('{"phase_id": "P3", "explanation": "v"}'), 0.0)) as f:
        _, _, records = run_with(f, tmp_path, horizon=15, mode="vanilla-llm")
    assert all("tools" not in body for body in f.requests)
    prompt = f.requests[0]["messages"][-1]["content"]
    assert "occupancy" in prompt and "P1: E1-s + E3-s" in prompt
    assert {r["phase_id"] for r in records} == {"P3"} and not any(r["fallback"] for r in records)


@pytest.mark.slow
def test_event_triggered_asks_the_llm_only_in_trouble(tmp_path: Path) -> None:
    with FakeLLM(cooperative) as fake:
        _, agent, records = run_with(
            fake, tmp_path, scenario="so", horizon=600, mode="event-triggered"
        )
    intervals = 600 // 5
    assert 0 < len(records) < intervals
    # each recorded decision had an anomaly (here: a failed sensor) at its time
    for r in records:
        assert r["tool_calls"][0]["name"] == "get_junction_situation"
        assert "sensors failed" in r["tool_calls"][0]["result"]
    assert agent.llm_calls == 3 * len(records)


@pytest.mark.slow
@pytest.mark.parametrize("use_snapshot, expected", [(True, 5), (False, 8)])
def test_rule_reasoner_round_trips(use_snapshot: bool, expected: int, tmp_path: Path) -> None:
    server = build_server(RunSpec(horizon=30), ServerSettings(out_dir=tmp_path / "sim"))
    trace = TraceWriter(None)
    config = AgentConfig(use_snapshot=use_snapshot)
    metrics, agent = anyio.run(run_agent, server, config, None, trace)
    later = trace.records[1:]  # the first decision also reads the static layout once
    assert agent.llm_label == "rule (no LLM)" and agent.llm_calls == 0
    assert {r.round_trips for r in later} == {expected}
    assert metrics["final"]


def _innermost(exc: BaseException) -> BaseException:
    while isinstance(exc, BaseExceptionGroup) and len(exc.exceptions) == 1:
        exc = exc.exceptions[0]
    return exc


@pytest.mark.slow
def test_the_rule_agent_never_falls_back_and_its_bugs_are_no_fallbacks(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    spec = RunSpec(scenario="emv+rbi+so+surge", seed=3, horizon=900)
    server = build_server(spec, ServerSettings(out_dir=tmp_path / "sim"))
    trace = TraceWriter(None)
    metrics, agent = anyio.run(run_agent, server, AgentConfig(), None, trace)
    assert metrics["final"] and len(trace.records) == 180
    assert [r for r in trace.records if r.fallback] == []
    said = " ".join(r.explanation for r in trace.records)
    for event in ("emergency vehicle", "blocked", "failed sensors", "demand surge"):
        assert event in said  # every kind of event was met and decided by the rules

    async def broken(*_: object, **__: object) -> None:
        raise KeyError("eta_s")

    monkeypatch.setattr(RuleReasoner, "decide", broken)
    server = build_server(RunSpec(horizon=10), ServerSettings(out_dir=tmp_path / "again"))
    with pytest.raises(BaseException) as raised:
        anyio.run(run_agent, server, AgentConfig(), None, TraceWriter(None))
    assert isinstance(_innermost(raised.value), KeyError)


@pytest.mark.slow
def test_llm_failures_and_long_answers_never_stop_the_run(tmp_path: Path) -> None:
    calls = {"n": 0}

    def respond(body: dict):
        calls["n"] += 1
        if calls["n"] % 2:
            return None, 0.0  # the provider fails: HTTP 500
        return reply_text(json.dumps({"phase_id": "P2", "explanation": "x" * 6000})), 0.0

    with FakeLLM(respond) as fake:
        metrics, _, records = run_with(fake, tmp_path, horizon=20)
    assert metrics["final"] and len(records) == 4
    failed = [r for r in records if r["fallback"]]
    assert failed and all("InternalServerError" in r["fallback_reason"] for r in failed)
    kept = [r for r in records if not r["fallback"]]
    assert all(r["phase_id"] == "P2" and len(r["explanation"]) == 1000 for r in kept)


@pytest.mark.slow
def test_the_junction_picture_reaches_the_llm_in_both_backend_formats(tmp_path: Path) -> None:
    import base64

    from client_examples.llm_backends import AnthropicBackend, Message

    def answer(body: dict) -> tuple[dict, float]:
        return reply_text(json.dumps({"phase_id": "P1", "explanation": "seen"})), 0.0

    with FakeLLM(answer) as fake:
        metrics, _, records = run_with(fake, tmp_path, scenario="emv", horizon=10, images=True)
    assert metrics["final"] and records
    task = fake.requests[0]["messages"][1]
    text, image = task["content"]
    assert text["type"] == "text" and "Decide the next green phase for junction J" in text["text"]
    assert image["type"] == "image_url"
    url = image["image_url"]["url"]
    assert url.startswith("data:image/png;base64,")
    png = base64.b64decode(url.removeprefix("data:image/png;base64,"))
    assert png.startswith(b"\x89PNG") and len(png) <= 100 * 1024
    # the same turn for Anthropic: an image block beside the text
    b64 = url.removeprefix("data:image/png;base64,")
    (turn,) = AnthropicBackend.convert([Message("user", "decide", images=[b64])])
    assert turn["content"] == [
        {"type": "text", "text": "decide"},
        {"type": "image", "source": {"type": "base64", "media_type": "image/png", "data": b64}},
    ]


def test_the_decision_log_names_the_agent_and_its_reasoner(tmp_path: Path) -> None:
    from server.session import Session

    session = Session(RunSpec(scenario="emv", horizon=30), ServerSettings(out_dir=tmp_path))
    runs = []
    session.on_load.append(runs.append)
    server = build_server(session.spec, session=session)
    trace = TraceWriter(tmp_path / "trace.jsonl")
    anyio.run(run_agent, server, AgentConfig(), None, trace)
    by_client = [e for e in runs[0].log.entries if e.source in ("set_phase", "justify")]
    assert by_client, "the agent set no phase"
    assert {e.client for e in by_client} == {"lalight agent, la-light, rule (no LLM)"}
    assert all(e.client == "" for e in runs[0].log.entries if e.source == "autopilot")
