"""The decision trace: one JSON line per decision, everything needed to audit it."""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any


def digest(text: str) -> str:
    """Short, comparable digest of a tool result: its start plus a hash of the whole."""
    head = " ".join(text.split())[:160]
    return f"{head} #{hashlib.sha256(text.encode()).hexdigest()[:10]}"


@dataclass
class ToolCallRecord:
    name: str
    arguments: dict[str, Any]
    result: str  # digest
    error: bool = False


@dataclass
class DecisionRecord:
    time: float
    junction_id: str
    mode: str
    llm: str
    phase_id: str = ""
    explanation: str = ""
    status: str = ""  # the interlock's answer: applied | kept | deferred
    tool_calls: list[ToolCallRecord] = field(default_factory=list)
    llm_calls: int = 0
    revisions: int = 0
    fallback: bool = False
    fallback_reason: str = ""
    latency_s: float = 0.0
    llm_latency_s: float = 0.0
    tokens_in: int = 0
    tokens_out: int = 0
    # what the LLM requests cost (see llm_backends); in network mode a supervision cycle's
    # requests are counted on its first record
    request_chars: int = 0
    cacheable_chars: int = 0
    response_chars: int = 0
    tokens_cached: int = 0
    queue_total: float = 0.0
    emergency: list[str] = field(default_factory=list)
    blocked_phase: bool = False  # the phase applied serves only blocked movements

    @property
    def round_trips(self) -> int:
        return len(self.tool_calls)


# fields a trace written before they existed lacks (read as 0)
LATER_FIELDS = ("request_chars", "cacheable_chars", "response_chars", "tokens_cached")


class TraceWriter:
    def __init__(self, path: Path | None):
        self.path = path
        self.records: list[DecisionRecord] = []
        if path is not None:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text("")

    def write(self, record: DecisionRecord) -> None:
        self.records.append(record)
        if self.path is not None:
            with self.path.open("a") as f:
                f.write(json.dumps(asdict(record)) + "\n")


def read_trace(path: Path) -> list[dict[str, Any]]:
    return [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
