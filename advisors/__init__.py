"""Traffic-signal advisors: the classical ones (fixed time, Webster, SOTL, max pressure) and
the RL ones (UniTSA, IntelliLight, PressLight, AttendLight) with their shipped weights."""

from advisors.base import Advisor, Decision
from advisors.registry import (
    ADVISORS,
    advisor_names,
    check_advisor,
    check_name,
    controller_advisor_names,
    describe,
    make_advisor,
)

__all__ = [
    "ADVISORS",
    "Advisor",
    "Decision",
    "advisor_names",
    "check_advisor",
    "check_name",
    "controller_advisor_names",
    "describe",
    "make_advisor",
]
