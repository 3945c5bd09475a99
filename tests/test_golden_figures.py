"""Golden figures: a short run whose exact metrics are pinned. A change meant to leave the
published figures alone (a refactor, a new event kind, a faster sensor cache) must leave
these to the last digit; a change that moves them on purpose updates them here, in the same
commit, and says why. Measured 2026-12-24 (libsumo 1.28, the pinned requirements.lock)."""

from __future__ import annotations

from pathlib import Path

import pytest

from lalight.run_command import run_controller
from sumo_runtime.run_spec import RunSpec

SPEC = RunSpec(network="four_way", scenario="emv+rbi+so", seed=1, horizon=900)
# att, awt, aett, aewt, delay, vehicles, finished, emergency vehicles
GOLDEN = {
    "max_pressure": (83.125, 15.292, 69.0, 16.714, 26.243, 617, 555, 7),
    "la-light": (83.457, 15.703, 52.571, 0.571, 26.592, 617, 554, 7),
}


@pytest.mark.slow
@pytest.mark.parametrize("controller", list(GOLDEN))
def test_a_short_run_repeats_its_pinned_figures(controller: str, tmp_path: Path) -> None:
    m = run_controller(SPEC, controller, tmp_path).metrics
    got = (m.att, m.awt, m.aett, m.aewt, m.delay, m.vehicles, m.finished, m.emergency_vehicles)
    assert got == GOLDEN[controller]
