"""This project's delays beside RESCO's published ones, on RESCO's four maps.

``python -m benchmarks.resco_table A/results.csv [B/results.csv ...]`` prints a markdown table:
per map, RESCO's published medians (Ault & Sharon, NeurIPS 2021: mean delay per
vehicle over its evaluation episodes) and, per controller of the sweeps, the median over seeds of
this project's ``delay`` (the same metric, sumo_runtime.metrics). Run the sweeps with
``lalight bench --timing resco`` so that the timing is RESCO's too. Pure: rows in, text out.
"""

from __future__ import annotations

import statistics
import sys
from collections.abc import Iterable, Sequence

from .sweep_csv import read_sweeps
from .tables import ok_rows

# RESCO's medians (s): Fixed, MaxPressure and its greedy controller (MaxWave); "–" not published
RESCO = {
    "cologne1": {"Fixed": 56.9, "MaxPressure": 31.1, "MaxWave": 27.9},
    "ingolstadt21": {"Fixed": 130.4, "MaxPressure": 115.6, "MaxWave": 69.6},
    "grid4x4": {"MaxPressure": 52.6, "MaxWave": 34.4},
    "arterial4x4": {"MaxPressure": 960.0, "MaxWave": 711.0},
}
RESCO_NAMES = ("Fixed", "MaxPressure", "MaxWave")


def medians(rows: Iterable[dict]) -> dict[tuple[str, str], tuple[float, int]]:
    """(network, controller) -> (median delay over seeds, seeds). Rows of a sweep under another
    timing than RESCO's are left out (files from before the ``timing`` column are taken as
    they are)."""
    by: dict[tuple[str, str], list[float]] = {}
    for r in ok_rows(rows):
        if r.get("delay", "") != "" and r.get("timing") in (None, "", "resco"):
            by.setdefault((r["network"], r["controller"]), []).append(float(r["delay"]))
    return {k: (statistics.median(v), len(v)) for k, v in by.items()}


def resco_table(rows: Sequence[dict], controllers: Sequence[str] | None = None) -> str:
    """One line per map: RESCO's medians, this project's per controller (best in bold), and
    whether this project's best is at or under RESCO's best."""
    found = medians(rows)
    maps = [m for m in RESCO if any(n == m for n, _ in found)]
    controllers = list(controllers or dict.fromkeys(c for _, c in found))
    header = ["map", *(f"RESCO {n}" for n in RESCO_NAMES), *controllers, "best here vs RESCO's"]
    lines = ["| " + " | ".join(header) + " |", "|---" + "|---:" * (len(header) - 1) + "|"]
    for m in maps:
        ours = {c: found[m, c][0] for c in controllers if (m, c) in found}
        best = min(ours.values()) if ours else None
        cells = [m, *(_num(RESCO[m].get(n)) for n in RESCO_NAMES)]
        for c in controllers:
            value = ours.get(c)
            text = _num(value)
            cells.append(f"**{text}**" if value is not None and value == best else text)
        theirs = min(RESCO[m].values())
        verdict = "–" if best is None else f"{best / theirs:.2f}x ({best:.1f} vs {theirs:g})"
        cells.append(verdict)
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _num(value: float | None) -> str:
    return "–" if value is None else f"{value:.1f}"


def main(argv: list[str] | None = None) -> None:
    import argparse

    parser = argparse.ArgumentParser(description="delays beside RESCO's published medians")
    parser.add_argument("results", nargs="+", help="results.csv files of sweeps")
    parser.add_argument("--controllers", default=None, help="comma separated, in table order")
    args = parser.parse_args(argv)
    rows = read_sweeps(args.results)
    order = args.controllers.split(",") if args.controllers else None
    sys.stdout.write(resco_table(rows, order) + "\n")


if __name__ == "__main__":
    main()
