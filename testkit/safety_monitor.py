"""An independent check of what a signal displays, second by second.

It knows only the program's green states and the timing rules, not how the interlock
works, so it can catch the interlock's own mistakes. Violations:
- ``conflict``: links showing green or yellow together that no program green phase allows;
- ``skipped_yellow``: a link went from green to red without its full yellow time;
- ``short_green``: a link's green ended before the minimum green;
- ``no_all_red``: a link turned green before the all-red clearance had passed.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Violation:
    time: float
    kind: str
    detail: str


@dataclass
class SafetyMonitor:
    green_states: list[str]
    yellow: float = 3.0
    min_green: float = 5.0
    all_red: float = 0.0
    violations: list[Violation] = field(default_factory=list)
    observations: int = 0

    def __post_init__(self) -> None:
        self._allowed = [
            frozenset(i for i, c in enumerate(s) if c in "Gg") for s in self.green_states
        ]
        self._last: str | None = None
        self._since: list[float] = []
        self._last_yellow_end = -1e9

    def observe(self, time: float, state: str) -> None:
        self.observations += 1
        active = frozenset(i for i, c in enumerate(state) if c in "GgyY")
        if not any(active <= allowed for allowed in self._allowed):
            self._flag(time, "conflict", f"state {state} matches no program phase")
        if self._last is None:
            self._last = state
            self._since = [time] * len(state)
            return
        for i, (old, new) in enumerate(zip(self._last, state, strict=True)):
            if old == new or (old in "Gg" and new in "Gg"):
                continue
            held = time - self._since[i]
            if old in "Gg" and held < self.min_green:
                self._flag(time, "short_green", f"link {i} green for {held:g} s")
            if old in "Gg" and new in "rs":
                self._flag(time, "skipped_yellow", f"link {i} went green to red")
            if old in "yY" and new not in "yY":
                if held < self.yellow:
                    self._flag(time, "skipped_yellow", f"link {i} yellow for {held:g} s")
                self._last_yellow_end = time
            if old not in "GgyY" and new in "Gg" and time - self._last_yellow_end < self.all_red:
                self._flag(time, "no_all_red", f"link {i} green too soon after yellow")
            self._since[i] = time
        self._last = state

    def _flag(self, time: float, kind: str, detail: str) -> None:
        self.violations.append(Violation(time, kind, detail))
