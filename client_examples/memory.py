"""The dialogue memory M of Algorithm 1, bounded by a token budget.

The newest cycle keeps its full explanation; older cycles shrink to one line each, and
those beyond the budget are folded into a count per phase.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field


def estimate_tokens(text: str) -> int:
    # about four characters per token for English text and JSON
    return max(1, len(text) // 4)


@dataclass(frozen=True)
class CycleNote:
    time: float
    phase_id: str
    explanation: str
    fallback: bool = False


@dataclass
class DialogueMemory:
    budget_tokens: int = 1200
    notes: dict[str, list[CycleNote]] = field(default_factory=dict)

    def remember(self, junction_id: str, note: CycleNote) -> None:
        self.notes.setdefault(junction_id, []).append(note)

    def context(self, junction_id: str) -> str:
        notes = self.notes.get(junction_id, [])
        if not notes:
            return "Memory: this is the first decision for this junction."
        last = notes[-1]
        lines = [
            f"Previous decision (t={last.time:g} s): {last.phase_id}"
            + (" [fallback]" if last.fallback else "")
            + f" because {last.explanation}"
        ]
        used = estimate_tokens(lines[0])
        earlier = []
        folded: Counter[str] = Counter()
        for note in reversed(notes[:-1]):
            line = f"t={note.time:g}: {note.phase_id}"
            if not folded and used + estimate_tokens(line) <= self.budget_tokens:
                earlier.append(line)
                used += estimate_tokens(line)
            else:
                folded[note.phase_id] += 1
        if earlier:
            lines.append("Earlier decisions (newest first): " + "; ".join(earlier))
        if folded:
            counts = ", ".join(f"{p} x{n}" for p, n in sorted(folded.items()))
            lines.append(f"{sum(folded.values())} older decisions: {counts}")
        return "\n".join(lines)
