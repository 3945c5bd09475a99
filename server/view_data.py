"""What the live web view shows, as JSON: the network drawn from its own lane shapes (once),
and the signals, queues, emergency vehicles, incidents, sensors, decisions and metrics now
(polled). Reads the run the way the tools do; the page itself is ``view/index.html``."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from importlib.resources import files
from typing import Any

from advisors.base import phase_label

from .decision_log import LogEntry
from .junction_picture import junction_drawing
from .live_run import LiveRun

DECISIONS_SHOWN = 12  # newest decisions per junction in the state
PAGE = files("server").joinpath("view/index.html")


def run_id(run: LiveRun) -> str:
    """Which loaded scenario this is: a page seeing it change fetches the new geometry. A
    count of the runs loaded, not a memory address (which a new run may reuse, and which
    says nothing to a viewer)."""
    spec = run.spec
    return f"{spec.network}|{spec.scenario}|{spec.seed}|{run.serial}"


def page() -> str:
    return PAGE.read_text()


def _points(shape: tuple[tuple[float, float], ...]) -> list[list[float]]:
    return [[round(x, 1), round(y, 1)] for x, y in shape]


def network_geometry(run: LiveRun) -> dict[str, Any]:
    """Every car lane's centre line, and each junction's name, SUMO id and incoming lanes."""
    net = run.network
    lanes = {lid: _points(info.shape) for lid, info in net.lanes.items() if len(info.shape) >= 2}
    xs = [p[0] for shape in lanes.values() for p in shape] or [0.0]
    ys = [p[1] for shape in lanes.values() for p in shape] or [0.0]
    junctions = {}
    for jid, j in net.junctions.items():
        ends = [net.lanes[lane].shape[-1] for lane in j.incoming_lanes if net.lanes[lane].shape]
        centre = [sum(p[i] for p in ends) / len(ends) for i in (0, 1)] if ends else [0.0, 0.0]
        junctions[run.names.name[jid]] = {
            "sumo_id": jid,
            "centre": [round(c, 1) for c in centre],
            "incoming": list(j.incoming_lanes),
        }
    return {
        "run": run_id(run),
        "network": run.prepared.source.label,
        "scenario": run.spec.scenario,
        "bounds": [min(xs), min(ys), max(xs), max(ys)],
        "lanes": lanes,
        "junctions": junctions,
        # the network's order: a page's object keeps number-like names in numeric order
        "order": list(junctions),
    }


@dataclass(frozen=True)
class StateFacts:
    """What the view's state needs from a running run, read under its lock; turning it into
    JSON (the larger part of the work on a big network) needs no SUMO and no lock."""

    run: LiveRun
    time: float
    readings: dict[str, tuple[float, float, float, float]]
    closed: set[str]
    signals: dict[str, tuple[int, bool, str]]  # per junction: phase, changing, signal state
    unusual: dict[str, str]
    decisions: list[LogEntry]
    metrics: dict[str, Any]
    emergency: list[list[Any]]


def state_facts(run: LiveRun) -> StateFacts | dict[str, Any]:
    """The facts of the state now, or, once the simulation is closed, the whole state (only
    its final metrics remain)."""
    sim = run.sim
    if run.final is not None:
        return {"run": run_id(run), "time": sim.time, "final": True,
                "metrics": run.final.as_dict(), "emergency": [], "junctions": {}}  # fmt: skip
    signals = {
        jid: (il.phase, il.stage.value != "green", il.state) for jid, il in sim.interlocks.items()
    }
    metrics = sim.live_metrics().as_dict()
    if not run.view_history or run.view_history[-1][0] < sim.time:
        run.view_history.append((sim.time, metrics))
    return StateFacts(
        run=run,
        time=sim.time,
        readings=sim.lane_readings_all(),
        closed=set(sim.schedule.closed_lanes(sim.time)),
        signals=signals,
        unusual=run.get_network_situation().unusual,
        decisions=list(run.log.entries),
        metrics=metrics,
        emergency=[list(p) for p in sim.emergency_positions()],
    )


def state_json(facts: StateFacts | dict[str, Any]) -> dict[str, Any]:
    """The state of every junction, with the newest decisions and the running metrics."""
    if isinstance(facts, dict):
        return facts
    run = facts.run
    decisions: dict[str, list[LogEntry]] = {}
    for entry in reversed(facts.decisions):  # the newest few of each junction, newest first
        shown = decisions.setdefault(entry.junction_id, [])
        if len(shown) < DECISIONS_SHOWN:
            shown.append(entry)
    junctions = {}
    for jid, j in run.network.junctions.items():
        name = run.names.name[jid]
        phase, changing, state = facts.signals[jid]
        # the lanes as the junction picture draws them
        drawn, _ = junction_drawing(j, run.network.lanes, state, facts.readings, facts.closed, ())
        lanes = {
            d.lane: {
                "signal": d.signal,
                "queue_m": d.queue_m,
                "failed": d.failed,
                "blocked": d.blocked,
            }
            for d in drawn
            if d.incoming
        }
        junctions[name] = {
            "phase": phase_label(phase),
            "changing": changing,
            "lanes": lanes,
            "situation": facts.unusual.get(name, ""),
            "decisions": [asdict(e) for e in reversed(decisions.get(name, []))],
        }
    return {
        "run": run_id(run),
        "time": facts.time,
        "final": False,
        "metrics": facts.metrics,
        "emergency": facts.emergency,
        "junctions": junctions,
    }


def view_history(run: LiveRun) -> dict[str, Any]:
    """The running metrics as the view has read them so far, oldest first."""
    return {"run": run_id(run), "samples": [{"time": t, "metrics": m} for t, m in run.view_history]}
