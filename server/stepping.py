"""A step of the served run: the autopilot drives the junctions no client set, the clock
advances interval by interval, and the reply says what happened (roadblocks, emergency
vehicles reaching and leaving junctions, what the autopilot did)."""

from __future__ import annotations

import math
from collections.abc import Callable

from advisors.base import phase_label
from sumo_runtime.interlock import RequestStatus
from sumo_runtime.simulation import Simulation

from . import control_models as cm
from .autopilot import Autopilot
from .consulted_advisors import ConsultedAdvisors
from .decision_log import DecisionLog, LogEntry
from .errors import UserError
from .junction_names import JunctionNames

MAX_STEP = 3600  # s in one step


def step_length(seconds: int | None, interval: int, now: float, horizon: float) -> int:
    """The seconds a step advances: ``seconds``, or one decision interval; never past the
    horizon (the default step's last one may be shorter than an interval)."""
    remaining = math.ceil(horizon - now)
    seconds = min(interval, remaining) if seconds is None else int(seconds)
    if not 1 <= seconds <= MAX_STEP:
        raise UserError(f"seconds must be between 1 and {MAX_STEP}, got {seconds}")
    if seconds > remaining:
        raise UserError(
            f"cannot step {seconds} s: only {remaining} s remain until the horizon "
            f"(t={horizon:g} s)"
        )
    return seconds


class Stepper:
    def __init__(
        self,
        sim: Simulation,
        autopilot: Autopilot,
        names: JunctionNames,
        log: DecisionLog,
        advisor: str,
        consulted: ConsultedAdvisors,
    ):
        self.sim, self.autopilot, self.names, self.log = sim, autopilot, names, log
        self.advisor = advisor
        self.consulted = consulted

    def step(
        self,
        seconds: int | None,
        progress: Callable[[float, float], None] | None,
        abandoned: Callable[[], bool],
    ) -> cm.StepResult:
        """``abandoned``: asked at each decision interval; True (the caller has gone) ends
        the step there, a whole number of intervals in."""
        sim = self.sim
        interval = int(sim.config.interval)
        seconds = step_length(seconds, interval, sim.time, sim.config.horizon)
        arrived = departed = done = 0
        events: list[str] = []
        drove: set[str] = set()
        switches: list[str] = []
        while done < seconds:
            if sim.time % interval == 0:
                self._drive_free_junctions(drove, switches)
                self.consulted.keep_in_step()
            chunk = min(seconds - done, interval - int(sim.time) % interval)
            report = sim.step(chunk)
            done += chunk
            arrived += report.arrived
            departed += report.departed
            events += [f"roadblock {i} started" for i in report.started_incidents]
            events += [f"roadblock {i} cleared" for i in report.ended_incidents]
            events += [f"{what} at {self.names.name[j]}" for j, what in report.notes]
            events += [
                f"{e.vehicle} {e.kind} {self.names.name[e.light]}"
                for e in sim.emergency_route.drain()
            ]
            if progress is not None:
                progress(done, seconds)
            if abandoned() and done < seconds:
                break
        self.autopilot.end_step()
        events += [f"hold on {self.names.name[j]} ended: {why}" for j, why in self.autopilot.ended]
        self.autopilot.ended.clear()
        return cm.StepResult(
            time=sim.time,
            stepped=done,
            arrived=arrived,
            departed=departed,
            vehicles_running=sim.departed - sim.arrived,
            new_events=events,
            autopilot=self.advisor,
            autopilot_drove=[name for jid, name in self.names.name.items() if jid in drove],
            autopilot_switches=switches,
            done=sim.done,
        )

    def _drive_free_junctions(self, drove: set[str], switches: list[str]) -> None:
        free, applied = self.autopilot.drive(self.sim)
        drove.update(free)
        for jid, decision in applied:
            label, name = phase_label(decision.phase), self.names.name[jid]
            switches.append(f"{name} {label} t={self.sim.time:g}")
            self.log.record(
                LogEntry(
                    self.sim.time,
                    name,
                    "autopilot",
                    label,
                    RequestStatus.APPLIED,
                    decision.rationale,
                )
            )
