"""The server's decision log (the lalight://decision-log resource): the newest entries only."""

from __future__ import annotations

import json
import math
from collections import deque
from dataclasses import asdict, dataclass

from .errors import UserError

DECISION_LOG_CAP = 2000  # entries kept (the newest)
SOURCES = ("set_phase", "justify", "autopilot")  # what the MCP server's runs record
# a read without limit: the newest entries that fit, its first line included (on a big map
# the autopilot logs several KB a minute, more than a model wants in one read)
READ_BYTES = 8_000
HEADER_BYTES = 120  # kept for the first line


@dataclass
class LogEntry:
    time: float
    junction_id: str
    source: str  # set_phase | justify | autopilot | the controller of lalight run --view
    phase_id: str
    status: str
    explanation: str = ""
    client: str = ""  # for set_phase and justify: the client (server.client_labels)


class DecisionLog:
    def __init__(self) -> None:
        self.cap = DECISION_LOG_CAP
        self.entries: deque[LogEntry] = deque(maxlen=self.cap)
        self.dropped = 0  # oldest entries the cap pushed out

    def record(self, entry: LogEntry) -> None:
        if len(self.entries) == self.cap:
            self.dropped += 1
        self.entries.append(entry)

    def text(
        self,
        junction: str | None = None,
        source: str | None = None,
        since: str | None = None,
        limit: str | None = None,
    ) -> str:
        """One JSON line per entry, oldest first: those of ``junction`` (its name as logged)
        from ``source`` at ``since`` (simulation seconds) or later; the newest ``limit`` of
        them, or without a limit as many as fit in READ_BYTES. ``since`` and ``limit`` are
        text, as a URI's query gives them; a bad value is a UserError naming what is valid.
        A first line says what is left out, when anything is: the entries the cap dropped,
        and of those matching, how many are shown."""
        valid = list(dict.fromkeys([*SOURCES, *(e.source for e in self.entries)]))
        if source is not None and source not in valid:
            raise UserError(f"unknown source {source[:40]!r}; valid: {', '.join(valid)}")
        start = -math.inf if since is None else _number("since", since, 0, math.inf)
        count = None if limit is None else int(_number("limit", limit, 1, self.cap, whole=True))
        matched = [
            json.dumps(asdict(e))
            for e in self.entries
            if e.time >= start and junction in (None, e.junction_id) and source in (None, e.source)
        ]
        lines = _newest(matched, READ_BYTES - HEADER_BYTES) if count is None else matched[-count:]
        header: dict[str, int] = {}
        if self.dropped:
            header.update(dropped=self.dropped, kept=len(self.entries), cap=self.cap)
        if len(lines) < len(matched):
            header.update(matched=len(matched), shown=len(lines))
        return "\n".join([json.dumps(header), *lines] if header else lines)


def _number(name: str, text: str, low: float, high: float, whole: bool = False) -> float:
    try:
        value = int(text) if whole else float(text)
    except ValueError:
        value = math.nan
    if not (math.isfinite(value) and low <= value <= high):
        kind = "a whole number" if whole else "a number of seconds"
        span = f"from {low:g} to {high:g}" if math.isfinite(high) else f">= {low:g}"
        raise UserError(f"{name}={text[:40]!r} is not valid; expected {kind} {span}")
    return value


def _newest(lines: list[str], budget: int) -> list[str]:
    """The newest of ``lines`` that fit, one a line, in ``budget`` characters (the newest
    one always: an entry is never cut)."""
    shown = used = 0
    for line in reversed(lines):
        used += len(line) + 1
        if shown and used > budget:
            break
        shown += 1
    return lines[len(lines) - shown :]
