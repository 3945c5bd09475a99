"""Pictures of the most interesting decisions of an agent run, taken while it runs (the
simulation is gone afterwards): ``render_junction``'s PNG at the moment of the decision.

Interest: emergency vehicles at the junction count most, then a fallback, a phase serving
only blocked movements, an anomaly in the explanation (blocked lanes, failed sensors), and a
switch. Only the ``keep`` most interesting are kept, at most one per junction in 30 s, so a
long run stores a handful of files showing different moments.
"""

from __future__ import annotations

import base64
import heapq
import json
from dataclasses import dataclass, field
from pathlib import Path

from .decision_trace import DecisionRecord

FOLDER = "pictures"
INDEX = "pictures.json"
SPACING = 30.0  # s: one picture per junction in such a span, so one event is not shown 6 times


def interest(record: DecisionRecord) -> float:
    """How interesting a decision is to look at afterwards; 0 for a routine one."""
    score = 3.0 * len(record.emergency) + 2.0 * record.fallback + 2.0 * record.blocked_phase
    text = record.explanation
    score += 1.5 * ("blocked" in text) + 1.5 * ("failed sensors" in text)
    if score:
        score += 0.5 * (record.status == "applied")
    return score


@dataclass(order=True)
class Picture:
    score: float
    time: float
    junction_id: str = field(compare=False)
    phase_id: str = field(compare=False)
    explanation: str = field(compare=False)
    caption: str = field(compare=False)
    png: bytes = field(compare=False, repr=False)


class PictureKeeper:
    """The ``keep`` most interesting decisions' pictures."""

    def __init__(self, keep: int):
        self.keep = keep
        self.heap: list[Picture] = []

    def wants(self, record: DecisionRecord, score: float) -> bool:
        if self.keep <= 0 or score <= 0:
            return False
        if any(
            p.junction_id == record.junction_id and abs(p.time - record.time) < SPACING
            for p in self.heap
        ):
            return False
        return len(self.heap) < self.keep or score > self.heap[0].score

    def add(self, record: DecisionRecord, score: float, caption: str, png_b64: str) -> None:
        picture = Picture(
            score,
            record.time,
            record.junction_id,
            record.phase_id,
            record.explanation,
            caption,
            base64.b64decode(png_b64),
        )
        if len(self.heap) < self.keep:
            heapq.heappush(self.heap, picture)
        else:
            heapq.heappushpop(self.heap, picture)

    def write(self, out: Path) -> list[dict]:
        """The pictures as PNG files under ``out/pictures`` and their index, most interesting
        first."""
        folder = out / FOLDER
        folder.mkdir(parents=True, exist_ok=True)
        index = []
        for rank, p in enumerate(sorted(self.heap, reverse=True), 1):
            name = f"{rank:02d}_t{p.time:g}_{p.junction_id}.png"
            (folder / name).write_bytes(p.png)
            index.append(
                {
                    "file": f"{FOLDER}/{name}",
                    "interest": p.score,
                    "time": p.time,
                    "junction_id": p.junction_id,
                    "phase_id": p.phase_id,
                    "caption": p.caption,
                    "explanation": p.explanation,
                }
            )
        (out / INDEX).write_text(json.dumps(index, indent=1))
        return index
