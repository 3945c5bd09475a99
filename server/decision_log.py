"""The server's decision log (the lalight://decision-log resource): the newest entries only."""

from __future__ import annotations

import json
from collections import deque
from dataclasses import asdict, dataclass

DECISION_LOG_CAP = 2000  # entries kept (the newest)


@dataclass
class LogEntry:
    time: float
    junction_id: str
    source: str  # set_phase | justify | autopilot | the controller of lalight run --view
    phase_id: str
    status: str
    explanation: str = ""
    client: str = ""  # for set_phase and justify: the MCP client's name (its clientInfo)


class DecisionLog:
    def __init__(self) -> None:
        self.entries: deque[LogEntry] = deque(maxlen=DECISION_LOG_CAP)
        self.dropped = 0  # oldest entries the cap pushed out

    def record(self, entry: LogEntry) -> None:
        if len(self.entries) == self.entries.maxlen:
            self.dropped += 1
        self.entries.append(entry)

    def text(self) -> str:
        """One JSON line per entry; a first line counts the dropped ones, when there are any."""
        lines = [json.dumps(asdict(e)) for e in self.entries]
        if self.dropped:
            cap = self.entries.maxlen
            lines.insert(0, json.dumps({"dropped": self.dropped, "kept": len(lines), "cap": cap}))
        return "\n".join(lines)
