"""A sweep's CSV files: the columns of results.csv and timings.csv, writing and reading
them, and laying several sweeps over one another."""

from __future__ import annotations

import csv
from collections.abc import Sequence
from dataclasses import fields
from pathlib import Path

from sumo_runtime.metrics import Metrics

# the metrics as ``Metrics`` defines them (stuck_at, a list, is in each run's summary.json)
METRIC_COLUMNS = tuple(f.name for f in fields(Metrics) if f.name != "stuck_at")
COLUMNS: tuple[str, ...] = (
    *("network", "scenario", "controller", "seed", "horizon", "timing", "phases", "status"),
    *METRIC_COLUMNS,
    *("junctions", "incidents", "sensor_outage_share", "synthetic_network", "error"),
)
# wall time is not a result: it goes to timings.csv, so results.csv repeats byte for byte
TIMING_COLUMNS: tuple[str, ...] = ("network", "scenario", "controller", "seed", "status")
TIMING_COLUMNS += ("wall_seconds",)


def write_csv(rows: Sequence[dict], path: Path, columns: Sequence[str] = COLUMNS) -> None:
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(columns), extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)


def read_csv(path: Path) -> list[dict]:
    with Path(path).open(newline="") as f:
        return list(csv.DictReader(f))


def read_sweeps(paths: Sequence[Path | str]) -> list[dict]:
    """The runs of several results.csv files, in the order they come. A run (network,
    scenario, controller, seed) in a later file replaces the same run of an earlier one, so a
    partial rerun can be laid over a whole sweep."""
    runs: dict[tuple[str, str, str, str], dict] = {}
    for path in paths:
        for row in read_csv(Path(path)):
            runs[row["network"], row["scenario"], row["controller"], row["seed"]] = row
    return list(runs.values())
