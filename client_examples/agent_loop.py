"""The five-step LA-Light loop of the paper's Algorithm 1, over MCP.

Every decision interval, for each junction (bounded concurrency):
1. task planning: the task description and the memory M go to the decider;
2. tool selection and 3. tool execution: the LLM picks perception/decision tools, the agent
   calls them over MCP and hands back the observations, until the LLM answers;
4. decision unit: ``evaluate_action_feasibility`` checks the answer; an infeasible answer is
   sent back with the problems for revision (at most ``max_revisions`` times);
5. execute and explain: ``set_phase`` through the server's interlock, then
   ``justify_decision_logic`` records the explanation.
Then ``step`` advances the simulation. When the deadline passes, or the answer is still
infeasible after the revisions, the auxiliary decision is applied and a fallback is logged:
the signal is never left without a decision.

Modes: ``la-light`` (tools and reasoning), ``vanilla-llm`` (the paper's baseline: no tools,
the observation as text, a direct answer) and ``event-triggered`` (the server's autopilot
decides unless ``get_junction_situation`` reports an anomaly; then the decider does).
``network`` is not a loop per junction: one supervisor decides for the whole map
(``network_supervisor``).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import anyio
from mcp import Client

from .decision_pictures import PictureKeeper, interest
from .decision_trace import DecisionRecord, ToolCallRecord, TraceWriter, digest
from .errors import ClientInputError
from .llm_backends import LLMBackend, LLMFailure, Message, ToolSpec
from .memory import CycleNote, DialogueMemory
from .modes import MODES
from .rule_reasoner import LABEL as RULE_LABEL
from .rule_reasoner import RuleReasoner

EXPLANATION_CHARS = 1000  # what the log keeps of an explanation (the tools accept 4000)
REASON_CHARS = 300
# tools the LLM may choose from; control stays with the loop
LLM_TOOLS = (
    "get_intersection_layout",
    "get_signal_phase_structure",
    "get_occupancy",
    "get_queue_length",
    "get_phase_id",
    "get_junction_situation",
    "get_junction_snapshot",
    "get_auxiliary_decision",
    "get_available_actions",
    "evaluate_action_feasibility",
)


@dataclass(frozen=True)
class AgentConfig:
    mode: str = "la-light"
    deadline: float = 20.0  # seconds per decision before the fallback applies
    max_revisions: int = 2
    max_tool_rounds: int = 8
    concurrency: int = 4
    use_snapshot: bool = True
    memory_tokens: int = 1200
    images: bool = False  # show the LLM render_junction's picture with each task (vision models)
    pictures: int = 0  # keep render_junction's picture of this many most interesting decisions
    # network mode: at most this many simulated seconds per wall second, the simulation not
    # waiting for the decider (1.0: real time); None: as fast as the decider allows
    pace: float | None = None

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ClientInputError(f"unknown mode {self.mode!r}; valid: {', '.join(MODES)}")
        if self.pace is not None and self.mode != "network":
            raise ClientInputError(
                f"pacing (--realtime, --pace) is for --mode network: {self.mode} decides every "
                "junction each interval while the simulation waits"
            )
        if self.pace is not None and not (math.isfinite(self.pace) and self.pace > 0):
            raise ClientInputError(f"pace must be a positive number, got {self.pace:g}")
        if self.mode == "network" and (self.images or self.pictures):
            raise ClientInputError(
                "--images and --pictures show one junction per decision: not with --mode network"
            )


def without_detail(schema: dict[str, Any]) -> dict[str, Any]:
    props = {k: v for k, v in schema.get("properties", {}).items() if k != "detail"}
    return {**schema, "properties": props}


class DecisionAborted(Exception):
    """A tool the decision needs answered with an error."""


# what makes one decision fall back: anything else (a bug in the reasoner, a lost
# connection to the server) ends the run with its traceback instead of hiding as fallbacks
DECISION_FAILURES = (LLMFailure, DecisionAborted)


def failure_reason(exc: Exception) -> str:
    """``exc`` as a fallback's reason: an LLM failure as the SDK's error."""
    text = str(exc) if isinstance(exc, LLMFailure) else f"{type(exc).__name__}: {exc}"
    return text[:REASON_CHARS]


class LaLightAgent:
    llm_tools = LLM_TOOLS

    def __init__(
        self,
        client: Client,
        config: AgentConfig,
        backend: LLMBackend | None,
        trace: TraceWriter,
    ):
        if backend is None and config.mode == "vanilla-llm":
            raise ClientInputError(
                "vanilla-llm mode needs an LLM (openai:MODEL or anthropic:MODEL)"
            )
        self.client = client
        self.config = config
        self.backend = backend
        self.rule = RuleReasoner() if backend is None else None
        self.llm_label = backend.label if backend else RULE_LABEL
        self.trace = trace
        self.memory = DialogueMemory(config.memory_tokens)
        self.tools: list[ToolSpec] = []
        self.prompts: dict[str, str] = {}
        self.llm_calls = 0
        self.time = 0.0  # simulation time, from the server's answers
        self.pictures = PictureKeeper(config.pictures)

    # MCP ------------------------------------------------------------------------------
    async def _call(
        self,
        name: str,
        args: dict[str, Any],
        record: DecisionRecord | None = None,
        detail: bool = True,
    ) -> tuple[dict[str, Any], str, bool]:
        """The structured result (asked for with detail unless ``detail`` is False: what an
        LLM sees is the text), the text, and whether it is an error."""
        result = await self.client.call_tool(name, {**args, "detail": True} if detail else args)
        text = result.content[0].text if result.content else ""
        if record is not None:
            record.tool_calls.append(ToolCallRecord(name, args, digest(text), result.is_error))
        return result.structured_content or {}, text, bool(result.is_error)

    async def _structured(self, name: str, args: dict[str, Any], record: DecisionRecord) -> dict:
        data, text, error = await self._call(name, args, record)
        if error:
            raise DecisionAborted(f"{name} failed: {text}")
        return data

    async def setup(self) -> list[str]:
        listed = await self.client.list_tools()
        allowed = set(self.llm_tools) - (
            set() if self.config.use_snapshot else {"get_junction_snapshot"}
        )
        # the LLM reads text answers: the detail switch would only cost it tokens
        self.tools = [
            ToolSpec(t.name, t.description or "", without_detail(t.input_schema))
            for t in listed.tools
            if t.name in allowed
        ]
        junctions, _, _ = await self._call("list_junctions", {})
        self.time = junctions["time"]
        return [j["junction_id"] for j in junctions["junctions"]]

    async def _system_prompt(self, jid: str) -> str:
        if jid not in self.prompts:
            prompt = await self.client.get_prompt("la_light", {"junction_id": jid})
            self.prompts[jid] = prompt.messages[0].content.text
        return self.prompts[jid]

    # the run ----------------------------------------------------------------------------
    async def run(self) -> dict[str, Any]:
        junctions = await self.setup()
        limiter = anyio.CapacityLimiter(self.config.concurrency)
        while True:
            async with anyio.create_task_group() as tg:
                for jid in junctions:
                    tg.start_soon(self._decide_limited, jid, limiter)
            stepped, text, error = await self._call("step", {})
            if error:
                raise RuntimeError(f"step failed: {text}")
            self.time = stepped["time"]
            if stepped["done"]:
                break
        metrics, _, _ = await self._call("get_metrics", {})
        return metrics

    async def _decide_limited(self, jid: str, limiter: anyio.CapacityLimiter) -> None:
        async with limiter:
            await self.decide(jid)

    async def decide(self, jid: str) -> DecisionRecord | None:
        started = time.perf_counter()
        record = DecisionRecord(
            time=self.time, junction_id=jid, mode=self.config.mode, llm=self.llm_label
        )
        if self.config.mode == "event-triggered":
            situation, _, error = await self._call(
                "get_junction_situation", {"junction_id": jid}, record
            )
            if error or not situation["anomaly"]:
                return None  # the server's autopilot advisor keeps this junction
        decision: dict[str, str] | None = None
        with anyio.move_on_after(self.config.deadline) as scope:
            try:
                decision = await self._decision(jid, record)
            except DECISION_FAILURES as exc:  # the signal is never left undecided
                record.fallback_reason = failure_reason(exc)
        if scope.cancelled_caught:
            record.fallback_reason = f"deadline of {self.config.deadline:g} s passed"
        if decision is None:
            decision = await self._fallback(jid, record)
        decision["explanation"] = decision["explanation"][:EXPLANATION_CHARS]
        await self._execute(jid, decision, record)
        record.latency_s = round(time.perf_counter() - started, 4)
        score = interest(record)
        if self.pictures.wants(
            record, score
        ):  # taken now: the moment is gone once the run steps on
            shot = await self.client.call_tool("render_junction", {"junction_id": jid})
            images = [c.data for c in shot.content if c.type == "image"]
            if images and not shot.is_error:
                self.pictures.add(record, score, shot.content[-1].text, images[0])
        self.memory.remember(
            jid, CycleNote(record.time, record.phase_id, record.explanation, record.fallback)
        )
        self.trace.write(record)
        return record

    async def _decision(self, jid: str, record: DecisionRecord) -> dict[str, str] | None:
        """Steps 1-4: a feasible decision, or None when the revisions ran out."""
        if self.rule is not None:

            async def call(name: str, args: dict[str, Any]) -> dict[str, Any]:
                return await self._structured(name, args, record)

            draft = await self.rule.decide(jid, call, self.config.use_snapshot)
            decision, problems = await self._feasible(jid, draft.as_text(), record)
            if decision is None:
                record.fallback_reason = "infeasible rule decision: " + "; ".join(problems)
            return decision
        if self.config.mode == "vanilla-llm":
            return await self._vanilla(jid, record)
        return await self._la_light(jid, record)

    async def _feasible(
        self, jid: str, text: str, record: DecisionRecord
    ) -> tuple[dict[str, str] | None, list[str]]:
        """Step 4: the checked decision, or None with the problems to revise."""
        check = await self._structured(
            "evaluate_action_feasibility", {"junction_id": jid, "decision": text}, record
        )
        if not check["feasible"]:
            return None, check["problems"]
        if not check["explanation"]:  # the paper's format: every decision says why
            return None, ['missing or empty "explanation" (say why this phase)']
        return {"phase_id": check["phase_id"], "explanation": check["explanation"]}, []

    async def _llm(
        self,
        system: str,
        messages: list[Message],
        record: DecisionRecord,
        tools: list[ToolSpec] | None,
    ):
        assert self.backend is not None
        reply = await self.backend.complete(system, messages, tools)
        self.llm_calls += 1
        record.llm_calls += 1
        record.llm_latency_s = round(record.llm_latency_s + reply.latency, 4)
        record.tokens_in += reply.tokens_in
        record.tokens_out += reply.tokens_out
        record.tokens_cached += reply.tokens_cached
        record.request_chars += reply.request.chars
        record.cacheable_chars += reply.request.cacheable_chars
        record.response_chars += reply.response_chars
        return reply

    def _task(self, jid: str, time_s: float) -> str:
        return (
            f"t={time_s:g} s. Decide the next green phase for junction {jid}. "
            "Use the tools to observe the junction and consult the auxiliary decision, reason "
            "step by step about emergency vehicles, blocked lanes and failed sensors, then "
            'answer with JSON only: {"phase_id": "P<n>", "explanation": "..."}.\n'
            + self.memory.context(jid)
        )

    async def _la_light(self, jid: str, record: DecisionRecord) -> dict[str, str] | None:
        system = await self._system_prompt(jid)
        messages = [Message("user", self._task(jid, record.time), images=await self._picture(jid))]
        text = await self._tool_dialogue(system, messages, record, self.tools)
        problems: list[str] = []
        for revision in range(self.config.max_revisions + 1):
            decision, problems = await self._feasible(jid, text, record)
            if decision is not None:
                return decision
            if revision == self.config.max_revisions:
                break
            record.revisions += 1
            messages += [
                Message("assistant", text or "(no answer)"),  # providers reject empty turns
                Message(
                    "user",
                    "That decision is not feasible: "
                    + "; ".join(problems)
                    + '. Revise it and answer with JSON only: {"phase_id": "P<n>", '
                    '"explanation": "..."}.',
                ),
            ]
            text = await self._tool_dialogue(system, messages, record, self.tools)
        record.fallback_reason = (
            f"still infeasible after {self.config.max_revisions} revisions: " + "; ".join(problems)
        )
        return None

    async def _tool_dialogue(
        self,
        system: str,
        messages: list[Message],
        record: DecisionRecord,
        tools: list[ToolSpec] | None,
    ) -> str:
        """Steps 2-3: let the LLM call tools until it answers in text."""
        allowed = {t.name for t in tools or []}
        for _ in range(self.config.max_tool_rounds):
            reply = await self._llm(system, messages, record, tools)
            if not reply.tool_calls:
                return reply.text
            messages.append(Message("assistant", reply.text, reply.tool_calls))
            for call in reply.tool_calls:
                if call.name not in allowed:
                    content = f"unknown tool {call.name!r}; available: {', '.join(sorted(allowed))}"
                elif call.raw_arguments:
                    content = f"arguments are not valid JSON: {call.raw_arguments[:200]}"
                else:
                    _, content, _ = await self._call(
                        call.name, call.arguments, record, detail=False
                    )
                messages.append(Message("tool", content, tool_call_id=call.id))
        return ""

    async def _picture(self, jid: str) -> list[str]:
        """render_junction's PNG (base64) when images are on; none otherwise or on error."""
        if not self.config.images:
            return []
        result = await self.client.call_tool("render_junction", {"junction_id": jid})
        return [c.data for c in result.content if c.type == "image"] if not result.is_error else []

    async def _vanilla(self, jid: str, record: DecisionRecord) -> dict[str, str] | None:
        _, observation, _ = await self._call(
            "get_junction_snapshot", {"junction_id": jid}, record, detail=False
        )
        _, phases, _ = await self._call(
            "get_signal_phase_structure", {"junction_id": jid}, record, detail=False
        )
        prompt = (
            f"You control the traffic signal of junction {jid}.\nPhases:\n{phases}\n"
            f"Current state:\n{observation}\n"
            'Which phase should be green next? Answer with JSON only: {"phase_id": "P<n>", '
            '"explanation": "..."}.'
        )
        reply = await self._llm(
            "You are a traffic signal controller.", [Message("user", prompt)], record, None
        )
        decision, problems = await self._feasible(jid, reply.text, record)
        if decision is None:
            record.fallback_reason = "infeasible answer: " + "; ".join(problems)
        return decision

    async def _fallback(self, jid: str, record: DecisionRecord) -> dict[str, str]:
        record.fallback = True
        record.fallback_reason = record.fallback_reason[:REASON_CHARS]
        aux = await self._structured("get_auxiliary_decision", {"junction_id": jid}, record)
        return {
            "phase_id": aux["phase_id"],
            "explanation": f"fallback ({record.fallback_reason}); {aux['advisor']}: "
            f"{aux['rationale']}",
        }

    async def _execute(
        self,
        jid: str,
        decision: dict[str, str],
        record: DecisionRecord,
        hold: dict[str, Any] | None = None,
    ) -> None:
        """Step 5: apply through the interlock (with ``hold``: set_phase's hold_s or
        until_left), then record the explanation."""
        args = {"junction_id": jid, "phase_id": decision["phase_id"]}
        applied = await self._structured(
            "set_phase", {**args, "explanation": decision["explanation"], **(hold or {})}, record
        )
        justified = await self._structured(
            "justify_decision_logic", {**args, "explanation": decision["explanation"]}, record
        )
        record.phase_id = applied["phase_id"]
        record.status = applied["status"]
        record.explanation = decision["explanation"]
        record.blocked_phase = justified["fully_blocked"]
        record.queue_total = justified["queue_total"]
        record.emergency = justified["emergency_vehicles"]


def trace_path(out_dir: Path) -> Path:
    return out_dir / "trace.jsonl"
