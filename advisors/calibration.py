"""The ``auto`` advisor: on each network, the candidate with the lowest ATT in a calibration.

No one advisor is best everywhere (MaxPressure on ingolstadt21 and arterial4x4, SOTL on
cologne1 and four_way, UniTSA on three_way, MaxWave on grid4x4 and shanghai; docs/results.md),
so ``lalight calibrate`` runs each candidate on the network's own demand under ``normal``, on
seeds that are never reported (1001-1004: two seeds once chose wrong on ingolstadt21), and
records the one with the lowest mean ATT. The record is kept by the network's name and checked
against the network file's SHA-256, so another file of the same name is not taken for it.
Records ship for the bundled and the shared benchmark maps; a user's own ``lalight calibrate``
writes to ``$LALIGHT_CALIBRATION_DIR`` (default ``~/.cache/lalight/calibration``), which is
read first. A run under RESCO's timing or the ``pairs`` phase set has a record of its own
(``<network>.<regime>.json``): under RESCO's timing ranked by RESCO's delay, the figure RESCO's
tables compare. A network with no record runs ``FALLBACK`` (MaxPressure, which needs neither
training nor a parameter fitted to the map) and says so.
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path

from sumo_runtime.errors import InputError
from sumo_runtime.network_model import NetworkModel
from sumo_runtime.sources import file_sha256

AUTO = "auto"
CANDIDATES = ("max_pressure", "sotl", "unitsa", "max_wave")
SEEDS = (1001, 1002, 1003, 1004)
FALLBACK = "max_pressure"
SHIPPED = Path(__file__).parent / "calibrations"
FOLDER_ENV = "LALIGHT_CALIBRATION_DIR"


def user_folder() -> Path:
    return Path(os.environ.get(FOLDER_ENV) or Path.home() / ".cache" / "lalight" / "calibration")


def record_name(network: str, regime: str = "") -> str:
    """The file of a network's calibration under a run regime (NetworkModel.regime)."""
    return f"{network}.json" if not regime else f"{network}.{regime}.json"


def metric_of(regime: str) -> str:
    """What a calibration ranks by: RESCO's delay under RESCO's timing, else ATT."""
    return "delay" if "resco" in regime.split("+") else "att"


@dataclass(frozen=True)
class Calibration:
    network: str
    net_sha256: str
    chosen: str
    att: dict[str, float]  # mean ATT of each candidate over the seeds
    seeds: tuple[int, ...]
    horizon: int
    command: str
    regime: str = ""  # records before 2026-12-22: the default timing and program phases
    delay: dict[str, float] = field(default_factory=dict)  # mean RESCO delay, where ranked by

    def write(self, folder: Path) -> Path:
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / record_name(self.network, self.regime)
        path.write_text(json.dumps({**asdict(self), "seeds": list(self.seeds)}, indent=1) + "\n")
        return path

    @classmethod
    def read(cls, path: Path) -> Calibration:
        data = json.loads(path.read_text())
        return cls(**{**data, "seeds": tuple(data["seeds"])})


def choose(att: Mapping[str, float]) -> str:
    """The candidate with the lowest score (ATT or delay); a tie goes to the earlier one in
    ``CANDIDATES``."""
    if not att:
        raise InputError("no candidate finished its calibration runs")
    order = {name: k for k, name in enumerate(CANDIDATES)}
    return min(att, key=lambda name: (att[name], order.get(name, len(order))))


def find(network: NetworkModel) -> Calibration | None:
    """The calibration of this very network file under its regime, the user's before the
    shipped one."""
    sha = None
    for folder in (user_folder(), SHIPPED):
        path = folder / record_name(network.name, network.regime)
        if not path.is_file():
            continue
        record = Calibration.read(path)
        sha = sha or file_sha256(network.path)
        if record.net_sha256 == sha:
            return record
    return None


def resolve(network: NetworkModel | None) -> tuple[str, str]:
    """The advisor ``auto`` runs on ``network``, and why, in a few words."""
    record = find(network) if network is not None else None
    if record is None:
        under = f" under {network.regime}" if network is not None and network.regime else ""
        return FALLBACK, (
            f"auto: {FALLBACK}, no calibration for this network{under} (lalight calibrate)"
        )
    return record.chosen, f"auto: {record.chosen}, best in calibration"
