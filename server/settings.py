"""What a server adds to the run it serves (the run itself is a ``RunSpec``)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from advisors import ADVISORS


@dataclass(frozen=True)
class ServerSettings:
    autopilot: str = "max_pressure"  # drives every junction no client sets a phase on
    default_advisor: str = "unitsa"  # of get_auxiliary_decision
    out_dir: Path | None = None  # SUMO's outputs; a temporary folder when None
    gui: bool = False  # the run in sumo-gui over TraCI instead of libsumo

    def __post_init__(self) -> None:
        for kind, name in (("autopilot", self.autopilot), ("advisor", self.default_advisor)):
            if name not in ADVISORS:
                raise ValueError(f"unknown {kind} {name!r}; valid: {', '.join(sorted(ADVISORS))}")
