"""What a server adds to the run it serves (the run itself is a ``RunSpec``)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from advisors import check_name

AUTOPILOT = "auto+emergency"
ADVISOR = "auto"


@dataclass(frozen=True)
class ServerSettings:
    autopilot: str = AUTOPILOT  # drives every junction no client sets a phase on
    default_advisor: str = ADVISOR  # of get_auxiliary_decision
    out_dir: Path | None = None  # SUMO's outputs; a temporary folder when None
    gui: bool = False  # the run in sumo-gui over TraCI instead of libsumo

    def __post_init__(self) -> None:
        check_name(self.autopilot, "autopilot")
        check_name(self.default_advisor, "advisor", emergency=False)
