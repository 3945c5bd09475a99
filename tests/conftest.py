from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
COLOGNE1 = ROOT.parent / "shared" / "networks" / "cologne1"

needs_cologne1 = pytest.mark.skipif(
    not (COLOGNE1 / "cologne1.sumocfg").is_file(),
    reason="../shared/networks/cologne1 is not present",
)
