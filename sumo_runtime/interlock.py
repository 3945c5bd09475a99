"""The safety interlock: the only component that decides what a signal shows.

Pure state machine, no SUMO calls. Callers request a green phase; the interlock runs
yellow (and optional all-red) for the links losing green, enforces minimum green and
optional maximum green, and defers early requests instead of executing them.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from enum import Enum, StrEnum

from .errors import InputError


@dataclass(frozen=True)
class InterlockConfig:
    yellow: float = 3.0
    all_red: float = 0.0
    min_green: float = 5.0
    max_green: float | None = None

    def __post_init__(self) -> None:
        # refused here whatever the caller: a NaN or infinite timing would switch the
        # minimum green off or freeze the signals
        timings = {"yellow": self.yellow, "all_red": self.all_red, "min_green": self.min_green}
        if self.max_green is not None:
            timings["max_green"] = self.max_green
        for name, value in timings.items():
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise InputError(f"{name} must be a number of seconds, got {value!r}")
            if not math.isfinite(value):
                raise InputError(f"{name} must be a finite number of seconds, got {value}")
        if self.yellow < 1 or self.all_red < 0 or self.min_green < 1:
            raise InputError(
                f"yellow and min_green must be >= 1 s and all_red >= 0 s, got yellow "
                f"{self.yellow:g}, min_green {self.min_green:g}, all_red {self.all_red:g}"
            )
        if self.max_green is not None and self.max_green < self.min_green:
            raise InputError(
                f"max_green ({self.max_green:g} s) must be at least min_green "
                f"({self.min_green:g} s)"
            )


class Stage(Enum):
    GREEN = "green"
    YELLOW = "yellow"
    ALL_RED = "all_red"


class RequestStatus(StrEnum):
    """What became of a phase request."""

    APPLIED = "applied"  # the transition to it started
    KEPT = "kept"  # it shows already, or the transition to it runs
    DEFERRED = "deferred"  # queued until the minimum green allows it


@dataclass(frozen=True)
class RequestResult:
    status: RequestStatus
    phase: int
    green_at: float  # when the requested green starts (or started)
    reason: str


def conflicting_greens(
    state: str, conflicts: Mapping[int, frozenset[int]]
) -> list[tuple[int, int]]:
    """Pairs of links of ``state`` that conflict and both have priority green (G), the lower
    index first. A give-way green (g) is not one: SUMO makes it yield to the other."""
    green = [i for i, ch in enumerate(state) if ch == "G"]
    lit = set(green)
    return [(i, j) for i in green for j in sorted(conflicts.get(i, ())) if j > i and j in lit]


def transition_states(current: str, target: str) -> tuple[str, str]:
    """Yellow and all-red states between two green states.

    Links green in both states stay green; links losing green turn yellow, then red.
    """
    yellow = []
    red = []
    for a, b in zip(current, target, strict=True):
        if a in "Gg" and b in "Gg":
            yellow.append(a)
            red.append(a)
        elif a in "Gg":
            yellow.append("y")
            red.append("r")
        else:
            yellow.append(a)
            red.append(a)
    return "".join(yellow), "".join(red)


class SignalInterlock:
    """Phase transitions of one traffic light. ``conflicts`` (signal index -> the indices it
    conflicts with), when given, is checked against every green state: one that gives two
    conflicting links priority green is refused, so no generated phase can show them at once."""

    def __init__(
        self,
        green_states: list[str],
        config: InterlockConfig,
        now: float = 0.0,
        conflicts: Mapping[int, frozenset[int]] | None = None,
    ):
        if not green_states:
            raise InputError("a signal needs at least one green phase")
        for k, state in enumerate(green_states):
            clash = conflicting_greens(state, conflicts or {})
            if clash:
                i, j = clash[0]
                raise InputError(
                    f"phase P{k + 1} ({state}) gives links {i} and {j}, which conflict, "
                    "priority green at once; the interlock shows no such green"
                )
        self.green_states = list(green_states)
        self.config = config
        self.stage = Stage.GREEN
        self.phase = 0  # current green, or the target while transitioning
        self.previous = 0
        self.stage_since = now
        self.green_since = now
        self.pending: int | None = None
        self.state = self.green_states[0]
        self.forced_switches = 0

    @property
    def num_phases(self) -> int:
        return len(self.green_states)

    def phase_age(self, now: float) -> float:
        return now - self.green_since if self.stage is Stage.GREEN else 0.0

    @property
    def clearance(self) -> float:
        """Seconds between one green and the next: yellow plus all-red."""
        return self.config.yellow + self.config.all_red

    def earliest_switch(self, now: float) -> float:
        """First time a new transition may start."""
        if self.stage is Stage.GREEN:
            return max(now, self.green_since + self.config.min_green)
        return self._green_start() + self.config.min_green

    def earliest_green(self, phase: int, now: float) -> float:
        """The soonest time ``phase`` can show green: its green start when it is the current
        phase or the target of the running transition, else the earliest switch plus the
        clearance."""
        self._check(phase)
        if phase == self.phase:
            return self._green_start()
        return self.earliest_switch(now) + self.clearance

    def _green_start(self) -> float:
        if self.stage is Stage.GREEN:
            return self.green_since
        if self.stage is Stage.YELLOW:
            return self.stage_since + self.config.yellow + self.config.all_red
        return self.stage_since + self.config.all_red

    def _check(self, phase: int) -> None:
        if not 0 <= phase < self.num_phases:
            raise InputError(
                f"phase {phase} does not exist; valid phases are 0..{self.num_phases - 1}"
            )

    def request(self, phase: int, now: float) -> RequestResult:
        self._check(phase)
        green = self.stage is Stage.GREEN
        # a queued request this one replaces is named in the reply: nothing is dropped silently
        replaced = self.pending if self.pending not in (None, phase) else None
        note = "" if replaced is None else f"; replaces the queued request for P{replaced + 1}"
        if phase == self.phase:
            self.pending = None
            reason = "phase is already green" if green else "already switching to it"
            return RequestResult(RequestStatus.KEPT, phase, self._green_start(), reason + note)
        age = now - self.green_since
        if green and age >= self.config.min_green:
            self.pending = None
            self._start_transition(phase, now)
            return RequestResult(
                RequestStatus.APPLIED,
                phase,
                self._green_start(),
                "transition started (yellow first)" + note,
            )
        self.pending = phase
        if green:
            why = f"minimum green {self.config.min_green:g} s: current phase green for {age:g} s"
        else:
            why = (
                f"a transition to P{self.phase + 1} is running and that green must last "
                f"{self.config.min_green:g} s"
            )
        at = self.earliest_switch(now)
        return RequestResult(
            RequestStatus.DEFERRED,
            phase,
            self.earliest_green(phase, now),
            f"{why}; switch queued for t={at:g}{note}",
        )

    def _start_transition(self, target: int, now: float) -> None:
        self.previous = self.phase
        self.phase = target
        self.stage = Stage.YELLOW
        self.stage_since = now
        yellow, _ = transition_states(self.green_states[self.previous], self.green_states[target])
        self.state = yellow

    def advance(self, now: float) -> str | None:
        """Move the clock to ``now``; return the new state when the display changes."""
        before = self.state
        if self.stage is Stage.YELLOW and now - self.stage_since >= self.config.yellow:
            if self.config.all_red > 0:
                self.stage = Stage.ALL_RED
                self.stage_since = self.stage_since + self.config.yellow
                _, self.state = transition_states(
                    self.green_states[self.previous], self.green_states[self.phase]
                )
            else:
                self._begin_green(self.stage_since + self.config.yellow)
        if self.stage is Stage.ALL_RED and now - self.stage_since >= self.config.all_red:
            self._begin_green(self.stage_since + self.config.all_red)
        if self.stage is Stage.GREEN:
            age = now - self.green_since
            if self.pending is not None and age >= self.config.min_green:
                target, self.pending = self.pending, None
                if target != self.phase:
                    self._start_transition(target, now)
            elif (
                self.config.max_green is not None
                and self.pending is None
                and age >= self.config.max_green
                and self.num_phases > 1
            ):
                self.forced_switches += 1
                self._start_transition((self.phase + 1) % self.num_phases, now)
        return self.state if self.state != before else None

    def _begin_green(self, at: float) -> None:
        self.stage = Stage.GREEN
        self.stage_since = at
        self.green_since = at
        self.state = self.green_states[self.phase]
