"""The network supervisor (``--mode network``): one decider for every light of the map.

The simulation advances 1 s per ``step``. At each decision interval while
``get_network_situation`` names lights that need attention, and for an LLM at once when a
step reports an emergency vehicle approaching a light or a roadblock starting, one
supervision cycle runs:
the decider (an LLM conversation, or the rule reasoner) sees the whole situation, may drill
down with the perception and decision tools, and answers with decisions for any number of
lights. Each is checked by ``evaluate_action_feasibility``, applied by ``set_phase`` with a
hold and explained by ``justify_decision_logic``; the server's autopilot drives every other
light, and any light whose decision is late or stays infeasible (a fallback, logged).

Paced (``AgentConfig.pace``), the steps keep to the wall clock whether or not the decider has
answered, as a deployed system must: a cycle runs beside them, its decisions take effect when
they arrive, and its deadline is one decision interval. Unpaced, the simulation waits for
each cycle (up to ``deadline``).

Every request begins with the same prefix (the tools, then the system prompt: the task, the
network and how its lights are held), the changing situation last, for providers' prompt
caching.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any

import anyio

from .agent_loop import (
    DECISION_FAILURES,
    EXPLANATION_CHARS,
    REASON_CHARS,
    DecisionAborted,
    LaLightAgent,
    failure_reason,
)
from .decision_trace import DecisionRecord
from .llm_backends import Message
from .network_answer import DECISION_FIELDS, LightDecision, parse_answer
from .pacing import Pacer

# the tools the LLM may drill down with; control (set_phase, step) stays with the loop
SUPERVISOR_TOOLS = (
    "get_intersection_layout",
    "get_signal_phase_structure",
    "get_junction_situation",
    "get_junction_snapshot",
    "get_auxiliary_decision",
    "get_available_actions",
    "evaluate_action_feasibility",
)
# step events that call for an LLM's cycle at once. Not for the rule reasoner, which decides
# every light in attention each interval anyway and whose timing was measured at interval
# decisions: with these cycles too, emv seeds 1-3, ingolstadt21 improved (ATT 209.0 -> 206.2 s,
# AEWT 12.3 -> 6.9 s) but arterial4x4's emergency waiting from entering rose 70.3 -> 87.0 s
TRIGGERS = (" approaching ", "roadblock ")
EVENTS_SHOWN = 12  # the newest events since the last cycle shown to the decider
DEFAULT_INTERVAL = 5.0  # s, for a server that does not say its decision interval


def triggering(events: list[str]) -> bool:
    return any(t in e and not e.endswith(" cleared") for e in events for t in TRIGGERS)


class NetworkSupervisor(LaLightAgent):
    llm_tools = SUPERVISOR_TOOLS

    async def setup(self) -> list[str]:
        junctions = await super().setup()
        text = (await self.client.read_resource("lalight://scenario")).contents[0].text
        scenario = json.loads(text)["scenario"]
        self.interval = float(scenario.get("interval", DEFAULT_INTERVAL))
        paced = self.config.pace is not None
        # a paced cycle answers up to an interval late: its hold bridges that
        self.hold_s = int(self.interval * (2 if paced else 1))
        self.cycle_deadline = self.interval / self.config.pace if paced else self.config.deadline
        prompt = await self.client.get_prompt("la_light_network", {})
        listing = (await self.client.call_tool("list_junctions", {})).content[0].text
        self.system = (
            prompt.messages[0].content.text
            + "\n## The network\n"
            + listing
            + "\n\n## Holds in this loop\n"
            + f"You are asked every {self.interval:g} s while a light needs attention, and at "
            "once when a step reports an emergency vehicle approaching or a roadblock.\n"
            f'A decision holds its light {self.hold_s} s; add "until_left": "<vehicle>" to '
            'hold it until that emergency vehicle has left the light, or "hold_s": N. '
            f"Answer with JSON lines {DECISION_FIELDS}, none for a light the autopilot "
            "should keep.\n"
        )
        self.holds: dict[str, tuple[str, float, str | None]] = {}  # light -> phase, until, vehicle
        self.events: list[str] = []
        self.pacer: Pacer | None = None
        self.wall_s = 0.0  # paced: wall seconds from the first step to the horizon
        if self.rule is not None:  # it sees a light only while the light needs attention
            # every interval while it does; paced, a cycle may start a second or two late
            self.rule.watch_gap = 1.5 * self.interval
        return junctions

    # the run ----------------------------------------------------------------------------
    async def run(self) -> dict[str, Any]:
        await self.setup()
        if self.config.pace is not None:
            self.pacer = Pacer(self.config.pace, self.time)
        owed = True  # a cycle is due (at the start: whatever already needs attention)
        busy = False

        async def paced_cycle(situation: dict[str, Any], text: str) -> None:
            nonlocal busy
            try:
                await self.cycle(situation, text)
            finally:
                busy = False

        async with anyio.create_task_group() as tg:
            while True:
                if self.time % self.interval == 0:
                    owed = True
                if owed and not busy:
                    owed = False
                    situation, text, error = await self._call("get_network_situation", {})
                    if error:
                        raise RuntimeError(f"get_network_situation failed: {text}")
                    if situation["unusual"]:
                        if self.pacer is None:
                            await self.cycle(situation, text)
                        else:
                            busy = True
                            tg.start_soon(paced_cycle, situation, text)
                stepped, text, error = await self._call("step", {"seconds": 1})
                if error:
                    raise RuntimeError(f"step failed: {text}")
                self.time = stepped["time"]
                self._note_events(stepped["new_events"])
                owed = owed or (self.rule is None and triggering(stepped["new_events"]))
                if self.pacer is not None:  # the second just simulated ends on the wall clock
                    await self.pacer.wait_for(self.time)
                if stepped["done"]:
                    break
            if self.pacer is not None:
                self.wall_s = self.pacer.wall_seconds()
            tg.cancel_scope.cancel()  # a cycle still thinking at the horizon is cut off
        metrics, _, _ = await self._call("get_metrics", {})
        return metrics

    def _note_events(self, events: list[str]) -> None:
        self.events += events
        for e in events:
            if e.startswith("hold on ") and " ended: " in e:
                self.holds.pop(e.removeprefix("hold on ").split(" ended: ")[0], None)
        self.holds = {j: h for j, h in self.holds.items() if h[1] > self.time}

    # one supervision cycle --------------------------------------------------------------
    async def cycle(self, situation: dict[str, Any], text: str) -> list[DecisionRecord]:
        """Decide the lights ``situation`` names (``text``: as the decider reads it)."""
        started = time.perf_counter()
        attention = list(situation["unusual"])
        events, self.events = self.events[-EVENTS_SHOWN:], []
        records = {jid: self._record(jid) for jid in attention}
        first = records[attention[0]]  # carries the cycle's LLM requests and tool calls
        cut_off = True  # until the decider is done: the run ended (its horizon) meanwhile
        try:
            with anyio.move_on_after(self.cycle_deadline) as scope:
                try:
                    if self.rule is not None:
                        await self._rule_cycle(records)
                    else:
                        await self._llm_cycle(text, events, records, first)
                except DECISION_FAILURES as exc:  # the lights are left to the autopilot
                    for r in records.values():
                        if not r.status:
                            r.fallback_reason = failure_reason(exc)
            cut_off = False
        finally:  # written even when the run's end cancels the cycle: what it set is logged
            late = f"deadline of {self.cycle_deadline:g} s passed"
            for r in records.values():
                if r.status:
                    continue
                if cut_off:
                    r.fallback_reason = "the run reached its horizon first"
                elif scope.cancelled_caught:
                    r.fallback_reason = late
                r.fallback = bool(r.fallback_reason)
                r.status = "autopilot"
                r.explanation = (
                    f"fallback ({r.fallback_reason}): the autopilot decides"
                    if r.fallback
                    else r.explanation or "left to the autopilot"
                )[:EXPLANATION_CHARS]
            latency = round(time.perf_counter() - started, 4)
            for r in records.values():
                r.latency_s = latency
                self.trace.write(r)
        return list(records.values())

    def _record(self, junction_id: str) -> DecisionRecord:
        return DecisionRecord(self.time, junction_id, self.config.mode, self.llm_label)

    async def _rule_cycle(self, records: dict[str, DecisionRecord]) -> None:
        """The rule reasoner decides each light in turn, as in ``la-light`` mode, and sets
        it: where it follows its auxiliary decision too. Measured on ingolstadt21 ``emv``
        seed 1, leaving those lights to an ``auto+emergency`` autopilot instead let its
        emergency service undo what the rules had weighed (a vehicle held back rather than
        strand a long queue): ATT 221.1 s, AEWT 49.8 s and a gridlock, against 206.5 and
        9.0 s."""
        assert self.rule is not None
        for jid, record in records.items():

            async def call(name: str, args: dict[str, Any], record=record) -> dict[str, Any]:
                return await self._structured(name, args, record)

            draft = await self.rule.decide(jid, call, self.config.use_snapshot)
            decision, problems = await self._feasible(jid, draft.as_text(), record)
            if decision is None:
                record.fallback_reason = "infeasible rule decision: " + "; ".join(problems)
                continue
            await self._apply(LightDecision(jid, decision["phase_id"], draft.explanation), record)

    def _task(self, situation_text: str, events: list[str]) -> str:
        lines = [situation_text]
        if events:
            lines.append("events since your last decision: " + "; ".join(events))
        if self.holds:
            held = []
            for jid, (phase, until, vehicle) in sorted(self.holds.items()):
                held.append(f"{jid} {phase} until {vehicle or f't={until:g}'}")
            lines.append("your holds: " + ", ".join(held))
        return "\n".join(lines)

    async def _llm_cycle(
        self,
        situation_text: str,
        events: list[str],
        records: dict[str, DecisionRecord],
        first: DecisionRecord,
    ) -> None:
        messages = [Message("user", self._task(situation_text, events))]
        text = await self._tool_dialogue(self.system, messages, first, self.tools)
        for revision in range(self.config.max_revisions + 1):
            decisions, problems = parse_answer(text)
            retry: list[str] = list(problems)
            for d in decisions:
                scratch = self._record(d.junction_id)
                checked, why = await self._checked(d, scratch)
                if checked is None:  # an unknown light gets no record, only the server's answer
                    retry.append(f"{d.junction_id}: {'; '.join(why)}")
                    known = records.get(scratch.junction_id)
                    if known is not None and not known.status:
                        known.fallback_reason = "; ".join(why)[:REASON_CHARS]
                    continue
                # the light as the server names it (the model may give its SUMO id)
                record = records.setdefault(checked.junction_id, scratch)
                if record.status:
                    continue
                record.fallback_reason = ""
                record.tool_calls += scratch.tool_calls if record is not scratch else []
                await self._apply(checked, record)
            if not retry or revision == self.config.max_revisions:
                return
            first.revisions += 1
            messages += [
                Message("assistant", text or "(no answer)"),
                Message(
                    "user",
                    "Not feasible: " + " | ".join(retry) + ". Answer again for those lights "
                    "only, as JSON lines (none leaves a light to the autopilot).",
                ),
            ]
            text = await self._tool_dialogue(self.system, messages, first, self.tools)

    async def _checked(
        self, d: LightDecision, record: DecisionRecord
    ) -> tuple[LightDecision | None, list[str]]:
        """The decision as checked (its light and phase as the server names them), or None
        with the problems; ``record`` gets the light's name from the server too."""
        data, text, error = await self._call(
            "evaluate_action_feasibility",
            {"junction_id": d.junction_id, "decision": d.as_decision_text()},
            record,
        )
        if error:  # an unknown light, say: the server's message names what is valid
            return None, [text]
        record.junction_id = data["junction_id"]
        if not data["feasible"]:
            return None, data["problems"]
        if not data["explanation"]:
            return None, ['missing or empty "explanation" (say why this phase)']
        return LightDecision(
            data["junction_id"], data["phase_id"], data["explanation"], d.hold_s, d.until_left
        ), []

    async def _apply(self, d: LightDecision, record: DecisionRecord) -> None:
        """set_phase with the decision's hold, then justify_decision_logic."""
        hold: dict[str, Any] = {"hold_s": d.hold_s or self.hold_s}
        if d.until_left:
            hold = {"until_left": d.until_left}
        explanation = d.explanation[:EXPLANATION_CHARS]
        try:
            # the server applies a set_phase it has received whatever happens here: a deadline
            # passing meanwhile must not log the decision as the autopilot's
            with anyio.CancelScope(shield=True):
                await self._execute(
                    d.junction_id,
                    {"phase_id": d.phase_id, "explanation": explanation},
                    record,
                    hold,
                )
        except DecisionAborted as exc:  # a hold the server refused (no such vehicle, say)
            record.fallback_reason = str(exc)[:REASON_CHARS]
            record.status = ""
            return
        until = self.time + (d.hold_s or self.hold_s)
        if d.until_left:
            until = math.inf
        self.holds[d.junction_id] = (record.phase_id, until, d.until_left)
