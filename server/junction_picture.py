"""A picture of one junction now, for a model that looks instead of reading: approaches and
lanes to scale, the signal colour at each stop line, queue bars, emergency vehicles, blocked
lanes and failed sensors. Pure drawing over plain data (no SUMO, no MCP); PNG bytes out."""

from __future__ import annotations

import io
import math
import textwrap
from collections.abc import Sequence
from dataclasses import dataclass

from sumo_runtime.network_model import Junction, LaneInfo
from sumo_runtime.situation import ApproachingEmergency

Point = tuple[float, float]

APPROACH_M = 80.0  # metres of each incoming lane drawn back from its stop line
EXIT_M = 30.0  # metres of each outgoing lane drawn
MIN_WINDOW_M = 120.0  # the picture spans at least this much
SIZE_PX = 360
CAPTION_CHARS = 68  # of the 8-point caption that fit across SIZE_PX
COLOURS = {"G": "#1a9e2f", "g": "#8fd19e", "y": "#f2c200", "r": "#d62728", "": "#9e9e9e"}
RANK = "rygG"  # a lane used by several movements shows its most permissive signal


@dataclass(frozen=True)
class LaneDrawing:
    shape: tuple[Point, ...]  # centre line, start to end
    incoming: bool
    signal: str = ""  # "G", "g", "y", "r" at the stop line of an incoming lane
    queue_m: float = 0.0  # metres of queue back from the stop line
    failed: bool = False  # its sensor reads -1: drawn grey, queue unknown
    blocked: bool = False  # closed by an incident
    lane: str = ""  # its SUMO id


@dataclass(frozen=True)
class EmergencyMark:
    label: str
    lane_shape: tuple[Point, ...]  # the lane it is on or will use
    distance_m: float  # back from the end of that lane


@dataclass(frozen=True)
class PictureParts:
    """One junction's picture before it is drawn: read from the run under its lock, drawn
    (the costly part) without it."""

    junction_id: str
    time: float
    lanes: list[LaneDrawing]
    marks: list[EmergencyMark]
    caption: str

    def draw(self) -> bytes:
        return draw_junction(self.lanes, self.marks, self.caption)


def lane_signal(states: Sequence[str]) -> str:
    """The most permissive of a lane's signal states."""
    known = [s for s in states if s in RANK]
    return max(known, key=RANK.index) if known else "r"


def length(shape: Sequence[Point]) -> float:
    return sum(math.dist(a, b) for a, b in zip(shape, shape[1:], strict=False))


def tail(shape: Sequence[Point], metres: float) -> list[Point]:
    """The last ``metres`` of a polyline."""
    return head(list(reversed(shape)), metres)[::-1]


def head(shape: Sequence[Point], metres: float) -> list[Point]:
    """The first ``metres`` of a polyline."""
    out = [shape[0]]
    left = metres
    for a, b in zip(shape, shape[1:], strict=False):
        step = math.dist(a, b)
        if step >= left:
            t = left / step if step else 0.0
            out.append((a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t))
            return out
        out.append(b)
        left -= step
    return out


def point_back(shape: Sequence[Point], metres: float) -> Point:
    """The point ``metres`` back from a polyline's end (its start if it is shorter)."""
    return head(list(reversed(shape)), metres)[-1]


def draw_junction(
    lanes: Sequence[LaneDrawing], emergency: Sequence[EmergencyMark], title: str
) -> bytes:
    """The PNG of the junction (about SIZE_PX square)."""
    # a figure of its own, not pyplot's: the host process's backend and figures stay as they are
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(SIZE_PX / 90, SIZE_PX / 90), dpi=90)
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    for lane in lanes:
        _draw_lane(ax, lane)
    for e in emergency:
        if len(e.lane_shape) >= 2:
            # one further away than the drawn approach waits at its edge, with its distance
            back = min(e.distance_m, APPROACH_M, length(e.lane_shape))
            x, y = point_back(e.lane_shape, back)
            ax.plot(x, y, marker="*", markersize=14, color="#1f5fd6", zorder=6)
            ax.annotate(f"{e.label} {e.distance_m:.0f} m", (x, y), xytext=(4, 4),
                        textcoords="offset points", fontsize=7, color="#1f5fd6",
                        zorder=7, parse_math=False)  # fmt: skip
    _square_window(ax, lanes)
    ax.axis("off")
    # as written: SUMO ids may hold "$", which matplotlib would read as mathtext and fail on
    ax.set_title(caption_lines(title), fontsize=8, parse_math=False)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=90)
    return buffer.getvalue()


def caption_lines(title: str) -> str:
    """The caption in lines that fit the picture's width (one long line was clipped)."""
    return "\n".join(textwrap.wrap(title, CAPTION_CHARS)) or title


def _square_window(ax, lanes: Sequence[LaneDrawing]) -> None:
    """A square view of what is drawn, at least MIN_WINDOW_M across, so a junction with one
    approach is not squeezed into a sliver."""
    points = [p for lane in lanes for p in _drawn_part(lane)]
    if points:
        xs, ys = [p[0] for p in points], [p[1] for p in points]
        cx, cy = (min(xs) + max(xs)) / 2, (min(ys) + max(ys)) / 2
        half = max(max(xs) - min(xs), max(ys) - min(ys), MIN_WINDOW_M) / 2 + 5
        ax.set_xlim(cx - half, cx + half)
        ax.set_ylim(cy - half, cy + half)
    ax.set_aspect("equal")


def _drawn_part(lane: LaneDrawing) -> list[Point]:
    if len(lane.shape) < 2:
        return []
    return tail(lane.shape, APPROACH_M) if lane.incoming else head(lane.shape, EXIT_M)


def _draw_lane(ax, lane: LaneDrawing) -> None:
    part = _drawn_part(lane)
    if not part:
        return
    xs, ys = zip(*part, strict=True)
    style = "--" if lane.failed else "-"
    ax.plot(xs, ys, style, color="#cfcfcf" if lane.failed else "#7a7a7a", linewidth=5,
            solid_capstyle="butt", zorder=1)  # fmt: skip
    if not lane.incoming:
        return
    if lane.queue_m > 0 and not lane.failed:
        q = tail(lane.shape, min(lane.queue_m, APPROACH_M))
        qx, qy = zip(*q, strict=True)
        ax.plot(qx, qy, color="#ff7f0e", linewidth=3.5, solid_capstyle="butt", zorder=2)
    end = part[-1]
    ax.plot(*end, marker="s", markersize=6, color=COLOURS.get(lane.signal, "#9e9e9e"), zorder=4)
    if lane.blocked:
        ax.plot(*end, marker="x", markersize=11, markeredgewidth=2.5, color="black", zorder=5)
    if lane.failed:
        ax.annotate("?", end, xytext=(-9, -9), textcoords="offset points", fontsize=8, zorder=5)


def junction_drawing(
    junction: Junction,
    lanes_info: dict[str, LaneInfo],
    state: str,
    readings: dict[str, tuple[float, float, float, float]],
    closed: set[str],
    emergency: Sequence[ApproachingEmergency],
) -> tuple[list[LaneDrawing], list[EmergencyMark]]:
    """What to draw for ``junction`` (a network model Junction) from plain readings: the
    signal ``state`` string, lane -> (occupancy, halting, queue metres; -1 failed), the lanes
    incidents close, and the junction's ApproachingEmergency facts."""
    signals: dict[str, list[str]] = {}
    exits: set[str] = set()
    for mv in junction.movements:
        for lane in mv.lanes:
            signals.setdefault(lane, []).extend(state[i] for i in mv.links if i < len(state))
        exits.update(mv.out_lanes)
    drawn = []
    for lane, states in signals.items():
        occupancy, _, queue, _ = readings.get(lane, (0.0,) * 4)
        drawn.append(
            LaneDrawing(
                shape=lanes_info[lane].shape,
                incoming=True,
                signal=lane_signal(states),
                queue_m=max(queue, 0.0),
                failed=occupancy < 0,
                blocked=lane in closed,
                lane=lane,
            )
        )
    drawn += [
        LaneDrawing(lanes_info[lane].shape, incoming=False, lane=lane) for lane in sorted(exits)
    ]
    marks = []
    for e in emergency:
        lane = e.lane if e.lane in signals else None
        if lane is None and e.movement:
            lane = next((m.lanes[0] for m in junction.movements if m.id == e.movement), None)
        if lane is not None:
            marks.append(EmergencyMark(e.vehicle, lanes_info[lane].shape, e.distance))
    return drawn, marks
