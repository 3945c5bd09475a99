"""Rule-based traffic-signal advisors (fixed time, Webster, SOTL, max pressure), pure Python."""

from advisors.base import Advisor, Decision
from advisors.registry import ADVISORS, make_advisor

__all__ = ["ADVISORS", "Advisor", "Decision", "make_advisor"]
