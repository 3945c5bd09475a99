"""``lalight report TRACE``: what the agent did, in numbers and three plots."""

from __future__ import annotations

import json
import statistics
from collections import Counter, defaultdict
from dataclasses import fields
from pathlib import Path
from typing import Any

from .decision_pictures import INDEX as PICTURE_INDEX
from .decision_trace import LATER_FIELDS, DecisionRecord
from .errors import ClientInputError

FIELDS = tuple(f.name for f in fields(DecisionRecord) if f.name not in LATER_FIELDS)
JUNCTIONS_PLOTTED = 6  # junctions a plot shows at most
PHASE_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
                 "#bcbd22", "#17becf", "#d62728")  # fmt: skip


def read_records(trace: Path) -> list[dict[str, Any]]:
    """The decision records of ``trace``; ValueError names the line that is not one (a file
    lalight agent did not write, or a record of another version)."""
    if not trace.is_file():
        raise ClientInputError(f"trace file not found: {trace}")
    records = []
    for n, line in enumerate(trace.read_text().splitlines(), start=1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as exc:
            raise ClientInputError(f"{trace} line {n} is not JSON ({exc.msg})") from None
        missing = (
            [f for f in FIELDS if f not in record] if isinstance(record, dict) else list(FIELDS)
        )
        if missing:
            raise ClientInputError(
                f"{trace} line {n} is not a decision record of lalight agent "
                f"(no {', '.join(missing[:3])}{', ...' if len(missing) > 3 else ''})"
            )
        records.append(record)
    return records


def llm_figures(records: list[dict[str, Any]], horizon: float | None) -> dict[str, Any]:
    """What the LLM's requests cost: in all, per request, per simulated hour (with the run's
    ``horizon``) and the share of request characters a prompt cache could serve."""
    calls = sum(r["llm_calls"] for r in records)
    if not calls:
        return {}
    sent = sum(r.get("request_chars", 0) for r in records)
    figures: dict[str, Any] = {
        "request_chars": sent,
        "request_chars_per_call": round(sent / calls),
        "cacheable_share": round(sum(r.get("cacheable_chars", 0) for r in records) / sent, 4)
        if sent
        else 0.0,
        "response_chars": sum(r.get("response_chars", 0) for r in records),
        "tokens_cached": sum(r.get("tokens_cached", 0) for r in records),
    }
    if horizon:
        hours = horizon / 3600
        figures["llm_calls_per_hour"] = round(calls / hours, 1)
        figures["request_chars_per_hour"] = round(sent / hours)
        figures["tokens_in_per_hour"] = round(sum(r["tokens_in"] for r in records) / hours)
    return figures


def summarise(records: list[dict[str, Any]], horizon: float | None = None) -> dict[str, Any]:
    if not records:
        return {"decisions": 0}
    latencies = [r["latency_s"] for r in records]
    llm = [r["llm_latency_s"] for r in records if r["llm_calls"]]
    return {
        "decisions": len(records),
        "junctions": len({r["junction_id"] for r in records}),
        "modes": sorted({r["mode"] for r in records}),
        "llm": sorted({r["llm"] for r in records}),
        "fallbacks": sum(r["fallback"] for r in records),
        "fallback_reasons": dict(
            Counter(r["fallback_reason"].split(":")[0] for r in records if r["fallback"])
        ),
        "revisions": sum(r["revisions"] for r in records),
        "llm_calls": sum(r["llm_calls"] for r in records),
        "tokens_in": sum(r["tokens_in"] for r in records),
        "tokens_out": sum(r["tokens_out"] for r in records),
        **llm_figures(records, horizon),
        "tool_round_trips_per_decision": round(
            statistics.mean(len(r["tool_calls"]) for r in records), 2
        ),
        "decision_latency_p50_s": round(statistics.median(latencies), 4),
        "llm_latency_p50_s": round(statistics.median(llm), 4) if llm else 0.0,
        "blocked_phase_greens": sum(r["blocked_phase"] for r in records),
        "decisions_with_emergency": sum(bool(r["emergency"]) for r in records),
        # in network mode a light left to the autopilot has no phase of the decider's
        "phases": dict(Counter(r["phase_id"] or "autopilot" for r in records)),
    }


def plotted_junctions(by_junction: dict[str, list[dict[str, Any]]]) -> tuple[list[str], str]:
    """A readable number of junctions, the busiest (most queued vehicles over their
    decisions) in name order, and what a plot's title adds to say so ("" for all)."""
    busiest = sorted(by_junction, key=lambda j: -sum(r["queue_total"] for r in by_junction[j]))
    shown = sorted(busiest[:JUNCTIONS_PLOTTED])
    if len(shown) == len(by_junction):
        return shown, ""
    return shown, f" ({len(shown)} busiest of {len(by_junction)} junctions)"


def _phase_timeline(fig: Any, by_junction: dict[str, list[dict]], shown: list[str], which: str):
    """One band per junction, coloured by the phase chosen, from each decision to the next:
    an hour of 5 s decisions stays readable, where a step line of them was a solid block."""
    from matplotlib.patches import Patch

    ax = fig.add_subplot(1, 1, 1)
    colours: dict[str, str] = {}
    for row, jid in enumerate(shown):
        rs = by_junction[jid]
        ends = [r["time"] for r in rs[1:]] + [rs[-1]["time"] + rs[-1].get("interval", 5.0)]
        for r, end in zip(rs, ends, strict=True):
            phase = r["phase_id"]
            colour = colours.setdefault(phase, PHASE_COLOURS[len(colours) % len(PHASE_COLOURS)])
            ax.broken_barh([(r["time"], end - r["time"])], (row - 0.35, 0.7), color=colour)
        fb = [r["time"] for r in rs if r["fallback"]]
        ax.scatter(fb, [row + 0.45] * len(fb), color="red", marker="v", s=10, zorder=3)
    ax.set_yticks(range(len(shown)), shown)
    ax.set_xlabel("simulation time (s)")
    handles = [
        Patch(color=c, label=p) for p, c in sorted(colours.items(), key=lambda x: int(x[0][1:]))
    ]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize="small")
    ax.set_title(f"Phase chosen at each decision (red marks: fallback decisions){which}")
    fig.tight_layout()


def _queues(fig: Any, by_junction: dict[str, list[dict]], shown: list[str], which: str):
    ax = fig.add_subplot(1, 1, 1)
    for jid in shown:
        rs = by_junction[jid]
        ax.plot([r["time"] for r in rs], [r["queue_total"] for r in rs], label=jid)
    ax.set_xlabel("simulation time (s)")
    ax.set_ylabel("halting vehicles")
    ax.set_title(f"Queues at decision times{which}")
    ax.legend(loc="upper right", fontsize="small")


def _emergency(fig: Any, by_junction: dict[str, list[dict]], shown: list[str], which: str):
    ax = fig.add_subplot(1, 1, 1)
    for k, jid in enumerate(shown):
        times = [r["time"] for r in by_junction[jid] if r["emergency"]]
        ax.scatter(times, [k] * len(times), s=10)
    ax.set_yticks(range(len(shown)), shown)
    ax.set_xlabel("simulation time (s)")
    ax.set_title(f"Decisions with an emergency vehicle approaching{which}")


def plot(records: list[dict[str, Any]], out_dir: Path) -> list[Path]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    out_dir.mkdir(parents=True, exist_ok=True)
    by_junction: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for r in records:
        if r["phase_id"]:  # network mode: a light left to the autopilot got no phase
            by_junction[r["junction_id"]].append(r)
    if not by_junction:
        return []
    shown, which = plotted_junctions(by_junction)
    paths = []
    charts = [
        (_phase_timeline, (10, 1.4 + 0.5 * len(shown)), "phase_timeline.png"),
        (_queues, (10, 4), "queues.png"),
        (_emergency, (10, 4), "emergency_passages.png"),
    ]
    for draw, size, name in charts:
        fig = Figure(figsize=size)
        draw(fig, by_junction, shown, which)
        FigureCanvasAgg(fig)
        path = out_dir / name
        fig.savefig(path, dpi=110)
        paths.append(path)
    return paths


def _plain(value: Any) -> str:
    """A summary value as a reader wants it: "a 3, b 4" for a mapping, "x, y" for a list."""
    if isinstance(value, dict):
        return ", ".join(f"{k} {_plain(v)}" for k, v in value.items()) or "none"
    if isinstance(value, list | tuple):
        return ", ".join(_plain(v) for v in value) or "none"
    return str(value)


def report(trace: Path, out_dir: Path | None = None, pictures: int = 0) -> str:
    records = read_records(trace)
    summary = summarise(records, run_horizon(trace.parent))
    lines = [f"{k}: {_plain(v)}" for k, v in summary.items()]
    paths = plot(records, out_dir or trace.parent) if records else []
    if paths:
        lines.append("plots: " + ", ".join(str(p) for p in paths))
    if pictures:
        lines += picture_lines(trace.parent, out_dir, pictures)
    return "\n".join(lines)


def run_horizon(run_dir: Path) -> float | None:
    """The simulated seconds of the run whose summary.json lies beside the trace, if any."""
    try:
        return float(json.loads((run_dir / "summary.json").read_text())["horizon"])
    except (OSError, ValueError, KeyError, TypeError):
        return None


def picture_lines(run_dir: Path, out_dir: Path | None, count: int) -> list[str]:
    """The ``count`` most interesting decisions' pictures of the run (copied to ``out_dir``
    when given), one line each; ValueError when the run took none."""
    index_path = run_dir / PICTURE_INDEX
    if not index_path.is_file():
        raise ClientInputError(
            f"no decision pictures beside the trace ({index_path} is missing): run "
            "lalight agent with --pictures N"
        )
    index = json.loads(index_path.read_text())[:count]
    lines = [f"pictures: the {len(index)} most interesting decisions"]
    for p in index:
        source = run_dir / p["file"]
        shown = source
        if out_dir is not None:
            shown = out_dir / source.name
            shown.write_bytes(source.read_bytes())
        lines.append(
            f"  {shown} (interest {p['interest']:g}): {p['caption']} | {p['phase_id']}: "
            f"{p['explanation'][:160]}"
        )
    return lines
