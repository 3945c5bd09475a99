"""Advisors by name, as configuration files and the server refer to them."""

from __future__ import annotations

from collections.abc import Callable

from advisors.base import Advisor
from advisors.fixed_time import FixedTime
from advisors.max_pressure import MaxPressure
from advisors.sotl import SOTL
from advisors.webster import Webster

ADVISORS: dict[str, Callable[..., Advisor]] = {
    "fixed_time": FixedTime,
    "webster": Webster,
    "sotl": SOTL,
    "max_pressure": MaxPressure,
}


def make_advisor(name: str, **params: object) -> Advisor:
    """New advisor ``name`` built with ``params`` (the class's constructor arguments)."""
    try:
        factory = ADVISORS[name]
    except KeyError:
        valid = ", ".join(sorted(ADVISORS))
        raise ValueError(f"unknown advisor {name!r}; valid names: {valid}") from None
    return factory(**params)
