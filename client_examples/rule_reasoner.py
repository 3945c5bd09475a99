"""The offline reasoner: deterministic rules, no LLM, walking the same MCP tools.

It follows the reasoning of the paper's case studies:
1. an approaching emergency vehicle's phase is served where a green helps it, late (see
   ``emergency_choice``: standing in its queue, or moving and within the transition plus the
   start-up loss of the stop line, by the timing of the server's ``+emergency`` autopilot;
   a green serving it is kept rather than switched; not when an incident or a backed-up
   exit holds it, a green does not move it, or the switch strands a long queue; one on a
   permissive turn gets the phase that clears its shared lane; one standing at the light
   before a short link only while that link holds a queue); otherwise it is left to the
   auxiliary decision, and the reason is logged either way;
2. a phase whose movements an incident blocks completely cannot discharge: when the
   auxiliary decision (which sees no incident) asks for one, the phase with the most
   vehicles able to move is chosen instead, a partly blocked movement counting in proportion
   to its open lanes;
3. a failed sensor (-1, shown as -100%) is unknown, not empty: its queue is estimated from
   the opposite approach's movement in the same phase and from its own last good reading,
   and a movement so estimated to hold vehicles is served once it has stood red for
   ``UNSEEN_RED`` s (an advisor reading the failure as an empty road never would);
4. otherwise it follows the auxiliary decision (the advisor), which sees downstream queues:
   measured, the reasoner's own queue-only choice under incidents and outages lost to it
   (four_way ``so`` 96.3 s against UniTSA's 94.3 s);
5. events of the kinds without a field of their own (a demand surge) are named in the reason
   and left to the advisor, whose queue readings grow with them: measured, turning the
   advisor's switches towards the phase with the most vehicles weighted by the surge's factor
   lost to it (surge, seeds 1-3: four_way ATT 162.0 s against SOTL's 155.7 s, cologne1 53.1
   against 50.5).
"""

from __future__ import annotations

import json
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field
from typing import Any

from .situation_records import EmergencyFact, SituationRecord

LABEL = "rule (no LLM)"
UNSEEN_RED = 90.0  # s a movement behind a failed sensor, estimated to hold vehicles, stays red
STOPPED = 1.0  # m/s: slower than this it is standing in a queue
STRAND_SLACK = 8  # vehicles a switch may strand on top of twice what it serves
FUTILE_AFTER = 15.0  # s of green given to one vehicle: it must have made progress by then
PROGRESS = 2 * 7.5  # m it must move in each such window: two standing cars' worth
IMMINENT = 8.0  # s: this close it is served even if the switch strands a larger queue
STRAND_RATIO = 2.0  # a switch that strands this many times the queue it serves waits
STARTUP = 2.0  # s lost when a green starts
ToolCaller = Callable[[str, dict[str, Any]], Awaitable[dict[str, Any]]]


def service_lead(yellow: float, all_red: float) -> float:
    """s to the stop line (at the speed limit, its way clear: the server's ``clear_s``) from
    which a moving emergency vehicle's phase is asked for or its green kept: the transition
    plus the start-up loss.
    The timing of the server's ``+emergency`` autopilot, which this client cannot import (it
    reaches the server only through MCP); why this and not earlier is measured there."""
    return yellow + all_red + STARTUP


@dataclass
class JunctionMemory:
    last_good: dict[str, float] = field(default_factory=dict)
    partners: dict[str, str] = field(default_factory=dict)
    phases: dict[str, list[str]] = field(default_factory=dict)
    lanes: dict[str, list[str]] = field(default_factory=dict)  # movement -> its lanes
    # emergency vehicle -> (start of the current window of green for it, its distance and
    # the vehicles ahead of it then)
    served: dict[str, tuple[float, float, int]] = field(default_factory=dict)
    # vehicles a green did not move -> their distance then (left alone until they move)
    futile: dict[str, float] = field(default_factory=dict)
    yellow: float = 3.0
    all_red: float = 0.0
    last_green: dict[str, float] = field(default_factory=dict)  # movement -> time last green
    seen_at: float = -1e9  # when the reasoner last decided this light


@dataclass(frozen=True)
class JunctionNow:
    """One decision's inputs: the light's state, its queues and its situation."""

    now: float
    current: str  # the phase showing
    in_yellow: bool
    movable: dict[str, float]  # vehicles able to move, per phase
    queued: dict[str, float]  # vehicles, per movement (failed sensors estimated)
    situation: SituationRecord
    fully_blocked: set[str]  # phases whose movements an incident closes completely

    @property
    def affected(self) -> set[str]:
        return {b.movement for b in self.situation.blocked}


def _not_served_because(
    e: EmergencyFact, green_now: bool, at: JunctionNow, mem: JunctionMemory
) -> str | None:
    """Why an emergency vehicle with a phase is left to the advisor now (None: served)."""
    phase = e.phase_id
    lead = service_lead(mem.yellow, mem.all_red)
    stopped = e.speed < STOPPED
    if e.vehicle in mem.futile:
        return (
            f"{FUTILE_AFTER:g} s of green moved it less than {PROGRESS:g} m: "
            "left to the advisor until it has moved"
        )
    if e.movement in at.situation.spillback:
        return f"the exit of {e.movement} is backing up: a green would not move it"
    if stopped and e.movement in at.affected:
        return f"it stands on {e.movement}, which an incident partly blocks"
    if stopped and e.via and at.queued.get(e.movement, 0.0) < 1:
        return f"it stands at {e.via} and the link from there is clear: {e.via} frees it"
    if not stopped and e.clear_s > lead:
        how = "its green is kept" if green_now else f"{phase} is asked for"
        return f"{e.clear_s:.0f} s away: {how} from {lead:g} s"
    if phase != at.current and e.clear_s > IMMINENT:
        stranded, served = at.movable.get(at.current, 0.0), at.movable.get(phase, 0.0)
        if stranded > STRAND_RATIO * (served + 1) + STRAND_SLACK:
            return f"switching would strand {stranded:.0f} vehicles on {at.current}"
    return None


def _green_was_futile(e: EmergencyFact, at: JunctionNow, mem: JunctionMemory) -> str | None:
    """A vehicle whose green is held: each window of FUTILE_AFTER s of it must move the
    vehicle, or (deep in a queue, which the green's start takes a while to reach) the queue
    ahead of it; a crawl is no better than a standstill. The note when it did not."""
    start, was_at, ahead = mem.served.setdefault(e.vehicle, (at.now, e.distance_m, e.queued_ahead))
    if at.now - start < FUTILE_AFTER:
        return None
    del mem.served[e.vehicle]
    if was_at - e.distance_m < PROGRESS and e.queued_ahead >= ahead:
        mem.futile[e.vehicle] = e.distance_m
        return (
            f"{e.vehicle} moved {was_at - e.distance_m:.0f} m in {at.now - start:.0f} s of "
            "green: what holds it is not this signal; not held for"
        )
    mem.served[e.vehicle] = (at.now, e.distance_m, e.queued_ahead)
    return None


def emergency_choice(
    emergencies: list[EmergencyFact], at: JunctionNow, mem: JunctionMemory
) -> tuple[str | None, str]:
    """The phase to give an emergency vehicle now, or None to follow the auxiliary decision;
    with the reason either way. ``emergencies`` have a phase and are not fully blocked. One
    waiting at the light before (``via``) is served here only to clear the link between."""
    where = {e.vehicle: e.distance_m for e in emergencies}
    for vid in [v for v in mem.served if v not in where]:
        del mem.served[vid]
    # one a green did not move is left to the advisor until it has moved: held again and
    # again, the junction's other approaches fill up behind it (the +emergency autopilot's
    # lesson on ingolstadt21)
    mem.futile = {v: d for v, d in mem.futile.items() if v in where and d - where[v] < PROGRESS}
    serve: list[tuple[float, int, EmergencyFact]] = []
    skipped = []
    for e in emergencies:
        # the current green may serve it too, not only phase_id: any phase that frees it (a
        # give-way green does not, where a phase gives its movement right of way)
        freed_by = e.freed_by or [p for p, ms in mem.phases.items() if e.movement in ms]
        green_now = at.current in freed_by
        e = e.served_by(at.current if green_now else e.phase_id)
        why = _not_served_because(e, green_now, at, mem)
        if why is not None:
            skipped.append(
                f"{e.vehicle} on {e.movement} ({e.phase_id}, {e.distance_m:.0f} m) "
                f"not served: {why}"
            )
            continue
        # the nearest in time first (the +emergency autopilot's order), a kept green before
        # a switch: kept greens first held one vehicle's green while a nearer one stood
        # (arterial4x4 emv seeds 1-3: waiting from entering 81.6 -> 70.3 s)
        serve.append((e.clear_s, 0 if e.phase_id == at.current else 1, e))
    for _, _, e in sorted(serve, key=lambda x: (x[0], x[1])):
        vid, phase = e.vehicle, e.phase_id
        held = phase == at.current and not at.in_yellow
        # the window of green runs only while its green lasts: served otherwise, it restarts
        for other in [v for v in mem.served if v != vid or not held]:
            del mem.served[other]
        if held and (futile := _green_was_futile(e, at, mem)) is not None:
            skipped.append(futile)
            continue  # the next vehicle, if any, may still be served
        how = "keeps its green" if phase == at.current else "serves it first"
        state = "standing" if e.speed < STOPPED else f"{e.clear_s:.0f} s away"
        place = f"at {e.via}, next on" if e.via else "approaches on"
        reason = (
            f"emergency vehicle {vid} {place} {e.movement} ({e.distance_m:.0f} m, "
            f"{state}): {phase} {how}"
        )
        return phase, "; ".join([reason, *skipped])
    mem.served.clear()
    return None, "; ".join(skipped)


@dataclass
class RuleDecision:
    phase_id: str
    explanation: str

    def as_text(self) -> str:
        return json.dumps({"phase_id": self.phase_id, "explanation": self.explanation})


@dataclass
class RuleReasoner:
    memory: dict[str, JunctionMemory] = field(default_factory=dict)
    # s between two decisions of a light beyond which what the reasoner remembers of it (its
    # last good readings, when each movement was last green) is stale: forgotten, as if it
    # began watching the light now. None: it decides every light every interval (la-light)
    watch_gap: float | None = None

    async def _static(self, jid: str, call: ToolCaller) -> JunctionMemory:
        mem = self.memory.get(jid)
        if mem is None:
            structure = await call("get_signal_phase_structure", {"junction_id": jid})
            layout = await call("get_intersection_layout", {"junction_id": jid})
            mem = JunctionMemory(
                phases=structure["phases"],
                yellow=structure["yellow"],
                all_red=structure["all_red"],
            )
            directions = {mid: mv["direction"] for mid, mv in layout["movements"].items()}
            mem.lanes = {mid: list(mv.get("lanes", [])) for mid, mv in layout["movements"].items()}
            for movements in mem.phases.values():
                for a in movements:
                    for b in movements:
                        if a != b and directions[a] == directions[b]:
                            mem.partners.setdefault(a, b)
            self.memory[jid] = mem
        return mem

    async def decide(self, jid: str, call: ToolCaller, use_snapshot: bool = True) -> RuleDecision:
        mem = await self._static(jid, call)
        phase, queues, situation, actions = await self._read(jid, call, use_snapshot)
        current = phase["phase_id"]
        now = float(phase.get("time", 0.0))
        if self.watch_gap is not None and now - mem.seen_at > self.watch_gap:
            # a light the network supervisor left to the autopilot: a reading or a green from
            # before is no clue now (four_way so: a movement "red" since the last outage was
            # served at once)
            mem.last_good.clear()
            mem.last_green.clear()
            mem.served.clear()
        mem.seen_at = now
        # consulted at every decision, so that a stateful advisor (timers, history) keeps in
        # step with the junction whoever decides
        aux = await call("get_auxiliary_decision", {"junction_id": jid})
        if not phase["in_yellow"]:
            for m in mem.phases.get(current, ()):
                mem.last_green[m] = now
        record = SituationRecord.of(situation)
        q = self._repaired_queues(mem, queues, record)
        at = JunctionNow(
            now=now,
            current=current,
            in_yellow=phase["in_yellow"],
            movable={p: sum(q[m] for m in ms) for p, ms in mem.phases.items()},
            queued=q,
            situation=record,
            fully_blocked={a["phase_id"] for a in actions if a["fully_blocked"]},
        )
        emv_note = ""
        emergencies = self._servable(mem, at)
        if emergencies:
            chosen, emv_note = emergency_choice(emergencies, at, mem)
            if chosen is not None:
                return RuleDecision(chosen, emv_note)
            emv_note += "; "
        return self._without_emergency(mem, at, aux, emv_note)

    @staticmethod
    async def _read(
        jid: str, call: ToolCaller, use_snapshot: bool
    ) -> tuple[dict[str, Any], dict[str, Any], dict[str, Any], list[dict[str, Any]]]:
        """The light's phase, queues, situation and actions: one snapshot, or four calls."""
        if use_snapshot:
            snap = await call("get_junction_snapshot", {"junction_id": jid})
            return snap["phase"], snap["queues"], snap["situation"], snap["actions"]
        phase = await call("get_phase_id", {"junction_id": jid})
        queues = (await call("get_queue_length", {"junction_id": jid}))["queues"]
        situation = await call("get_junction_situation", {"junction_id": jid})
        actions = (await call("get_available_actions", {"junction_id": jid}))["actions"]
        return phase, queues, situation, actions

    def _servable(self, mem: JunctionMemory, at: JunctionNow) -> list[EmergencyFact]:
        """The emergency vehicles a phase can help: one stuck behind a full closure gains
        nothing from a green; one the light's detectors do not see yet is coming, no more:
        acted on from the detectors, as the +emergency autopilot does (from its first
        warning, standing ones far back in a queue were served: four_way emv ATT +1.5%,
        1.022 -> 1.038 of the best)."""
        freeing = (
            self._phase_that_frees(mem, e, at.current) for e in at.situation.emergency if e.detected
        )
        return [e for e in freeing if e.phase_id and e.phase_id not in at.fully_blocked]

    def _without_emergency(
        self, mem: JunctionMemory, at: JunctionNow, aux: dict[str, Any], emv_note: str
    ) -> RuleDecision:
        """Roadblocks, failed sensors and other events; the advisor's phase otherwise."""
        blocked, failed = at.situation.blocked, at.situation.failed
        advice = f"{aux['advisor']}: {aux['rationale']}"
        events = "; ".join(n.text for n in at.situation.events)
        if not blocked and not failed:
            if events:  # the advisor sees their queues as they grow (the module's point 5)
                kind = f"{events}: left to the advisor, which sees their queues"
            else:
                kind = "no anomaly to act on" if emv_note else "normal traffic"
            return RuleDecision(aux["phase_id"], f"{emv_note}{kind}; {advice}")
        notes = [emv_note.removesuffix("; ")] if emv_note else []
        notes += [events] if events else []
        if blocked:
            notes.append(
                "blocked: "
                + ", ".join(f"{b.movement} ({b.lanes_blocked}/{b.lanes} lanes)" for b in blocked)
            )
        if failed:
            notes.append(f"failed sensors estimated: {', '.join(failed)}")
        listing = ", ".join(f"{p} {at.movable[p]:.0f}" for p in mem.phases)
        candidates = [p for p in mem.phases if p not in at.fully_blocked] or list(mem.phases)

        def most_movable(phases: list[str]) -> str:
            return max(phases, key=lambda p: (at.movable[p], p == at.current))

        if aux["phase_id"] in at.fully_blocked and candidates != list(mem.phases):
            best = most_movable(candidates)
            return RuleDecision(
                best,
                f"{aux['advisor']} asks for {aux['phase_id']}, which an incident blocks; {best} "
                f"has the most vehicles able to move ({listing}); " + "; ".join(notes),
            )
        unseen = [
            (at.now - mem.last_green.setdefault(m, at.now), m)
            for m in failed
            if at.queued.get(m, 0.0) >= 1 and any(m in ms for ms in mem.phases.values())
        ]
        waited, starved = max(unseen, default=(0.0, ""))
        if waited >= UNSEEN_RED and not at.in_yellow:
            best = most_movable([p for p in candidates if starved in mem.phases[p]] or candidates)
            return RuleDecision(
                best,
                f"{starved} (failed sensor, about {at.queued[starved]:.0f} veh) has been red "
                f"for {waited:.0f} s: {best} serves it ({listing}); " + "; ".join(notes),
            )
        return RuleDecision(aux["phase_id"], f"{advice}; " + "; ".join(notes))

    @staticmethod
    def _phase_that_frees(mem: JunctionMemory, e: EmergencyFact, current: str) -> EmergencyFact:
        """An emergency vehicle on a movement no phase lists (a permissive right turn) waits
        behind whatever shares its lane: the phase serving that movement frees it."""
        if e.phase_id or not e.movement:
            return e
        own = set(mem.lanes.get(e.movement, ()))
        freeing = [
            p for p, ms in mem.phases.items() if any(own & set(mem.lanes.get(m, ())) for m in ms)
        ]
        if not freeing:
            return e
        return e.served_by(current if current in freeing else freeing[0])

    def _repaired_queues(
        self, mem: JunctionMemory, queues: dict[str, Any], situation: SituationRecord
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
        for b in situation.blocked:
            if b.movement in repaired:
                repaired[b.movement] *= b.open_share
        return repaired
