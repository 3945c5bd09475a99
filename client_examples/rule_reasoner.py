"""The offline reasoner: deterministic rules, no LLM, walking the same MCP tools.

It follows the reasoning of the paper's case studies:
1. an approaching emergency vehicle's phase is served first (the nearest one wins);
2. a movement whose lanes are all blocked by an incident cannot discharge, so its queue
   counts for nothing, and a partly blocked one counts in proportion to its open lanes;
3. a failed sensor (-1, shown as -100%) is unknown, not empty: its queue is estimated from
   the opposite approach's movement in the same phase and from its own last good reading;
4. otherwise it follows the auxiliary decision (the advisor), which sees downstream queues.
With an anomaly present it chooses the phase with the most vehicles able to move (the
repaired queues, no downstream term), holding a choice for at least ``slot`` seconds as the
max-pressure advisor does.
"""

from __future__ import annotations

import json
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from typing import Any

LABEL = "rule (no LLM)"
ToolCaller = Callable[[str, dict[str, Any]], Awaitable[dict[str, Any]]]


@dataclass
class JunctionMemory:
    last_good: dict[str, float] = field(default_factory=dict)
    partners: dict[str, str] = field(default_factory=dict)
    phases: dict[str, list[str]] = field(default_factory=dict)


@dataclass
class RuleDecision:
    phase_id: str
    explanation: str

    def as_text(self) -> str:
        return json.dumps({"phase_id": self.phase_id, "explanation": self.explanation})


@dataclass
class RuleReasoner:
    slot: float = 10.0
    memory: dict[str, JunctionMemory] = field(default_factory=dict)

    async def _static(self, jid: str, call: ToolCaller) -> JunctionMemory:
        mem = self.memory.get(jid)
        if mem is None:
            structure = await call("get_signal_phase_structure", {"junction_id": jid})
            layout = await call("get_intersection_layout", {"junction_id": jid})
            mem = JunctionMemory(phases=structure["phases"])
            directions = {mid: mv["direction"] for mid, mv in layout["movements"].items()}
            for movements in mem.phases.values():
                for a in movements:
                    for b in movements:
                        if a != b and directions[a] == directions[b]:
                            mem.partners.setdefault(a, b)
            self.memory[jid] = mem
        return mem

    async def decide(self, jid: str, call: ToolCaller, use_snapshot: bool = True) -> RuleDecision:
        mem = await self._static(jid, call)
        if use_snapshot:
            snap = await call("get_junction_snapshot", {"junction_id": jid})
            phase, queues, situation = snap["phase"], snap["queues"], snap["situation"]
            actions = snap["actions"]
        else:
            phase = await call("get_phase_id", {"junction_id": jid})
            queues = (await call("get_queue_length", {"junction_id": jid}))["queues"]
            situation = await call("get_junction_situation", {"junction_id": jid})
            actions = (await call("get_available_actions", {"junction_id": jid}))["actions"]
        current = phase["phase_id"]

        fully_blocked = {a["phase_id"] for a in actions if a["fully_blocked"]}
        # an emergency vehicle stuck behind a full closure gains nothing from a green
        emergencies = [
            e
            for e in situation["emergency_vehicles"]
            if e["phase_id"] and e["phase_id"] not in fully_blocked
        ]
        if emergencies:
            # the nearest one first: a halted vehicle near the stop line has a huge ETA
            e = min(emergencies, key=lambda x: x["distance_m"])
            return RuleDecision(
                e["phase_id"],
                f"emergency vehicle {e['vehicle']} approaches on {e['movement']} "
                f"({e['distance_m']:.0f} m, ETA {e['eta_s']:.0f} s): {e['phase_id']} serves it "
                "first",
            )

        q = self._repaired_queues(mem, queues, situation)
        blocked = situation["blocked_movements"]
        failed = [m for m, s in situation["sensor_status"].items() if s != "ok"]
        if not blocked and not failed:
            aux = await call("get_auxiliary_decision", {"junction_id": jid})
            return RuleDecision(
                aux["phase_id"], f"normal traffic; {aux['advisor']}: {aux['rationale']}"
            )

        movable = {p: sum(q[m] for m in ms) for p, ms in mem.phases.items()}
        notes = []
        if blocked:
            notes.append(
                "blocked: "
                + ", ".join(
                    f"{b['movement']} ({b['lanes_blocked']}/{b['lanes']} lanes)" for b in blocked
                )
            )
        if failed:
            notes.append(f"failed sensors estimated: {', '.join(failed)}")
        age = phase["phase_age"]
        if not phase["in_yellow"] and age < self.slot and current not in fully_blocked:
            return RuleDecision(
                current,
                f"keeping {current} for its {self.slot:g} s slot "
                f"(green {age:g} s); " + "; ".join(notes),
            )
        candidates = [p for p in mem.phases if p not in fully_blocked] or list(mem.phases)
        best = max(candidates, key=lambda p: (movable[p], p == current))
        listing = ", ".join(f"{p} {movable[p]:.0f}" for p in mem.phases)
        return RuleDecision(
            best,
            f"{best} has the most vehicles able to move ({listing}); " + "; ".join(notes),
        )

    def _repaired_queues(
        self, mem: JunctionMemory, queues: dict[str, Any], situation: dict[str, Any]
    ) -> dict[str, float]:
        raw = {m: v["vehicles"] for m, v in queues.items()}
        for m, v in raw.items():
            if v >= 0:
                mem.last_good[m] = v
        known = [v for v in raw.values() if v >= 0]
        repaired = {}
        for m, v in raw.items():
            if v >= 0:
                repaired[m] = v
                continue
            clues = []
            partner = mem.partners.get(m)
            if partner is not None and raw.get(partner, -1) >= 0:
                clues.append(raw[partner])
            if m in mem.last_good:
                clues.append(mem.last_good[m])
            if not clues and known:
                clues.append(sum(known) / len(known))
            repaired[m] = sum(clues) / len(clues) if clues else 0.0
        for b in situation["blocked_movements"]:
            m = b["movement"]
            if m in repaired:
                open_share = 0.0 if b["fully_blocked"] else 1 - b["lanes_blocked"] / b["lanes"]
                repaired[m] *= open_share
        return repaired
