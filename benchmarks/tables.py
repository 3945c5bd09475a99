"""Markdown result tables in the paper's layout. Pure: rows in, text out, no SUMO.

One table per scenario. Columns: for each network the paper's four metrics ATT, AWT, AETT,
AEWT and RESCO's delay; rows: controllers. A cell is ``mean ± std`` over seeds, one decimal,
where std is the *sample* standard deviation (divisor n - 1; 0 when there is a single seed),
because the seeds are a small sample of the demand randomness, not the whole population.

Per column the lowest mean is **bold** and the second lowest <u>underlined</u>. Ranking
uses the means as displayed (rounded to one decimal), so two cells that read the same
get the same mark. AETT/AEWT columns show "–" when no run of that scenario on that
network had an emergency vehicle (the metrics are then all zero and meaningless), and
average only the seeds that had emergency vehicles.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from .sweep_csv import read_sweeps

METRICS: tuple[str, ...] = ("att", "awt", "aett", "aewt", "delay")
# counts that show a gridlock: trips not finished at the horizon, vehicles stuck >= 300 s
DEADLOCK_METRICS: tuple[str, ...] = ("unfinished", "stuck_vehicles")
LABELS = {"unfinished": "unfin.", "stuck_vehicles": "stuck", "delay": "delay"}
EMERGENCY_METRICS: frozenset[str] = frozenset({"aett", "aewt"})
DASH = "–"
MISSING = "n/a"


@dataclass(frozen=True)
class Stat:
    mean: float
    std: float
    n: int

    def cell(self) -> str:
        return f"{self.mean:.1f} ± {self.std:.1f}"


def mean_std(values: Sequence[float]) -> Stat:
    """Mean and sample standard deviation (n - 1); std is 0 for a single value."""
    if not values:
        raise ValueError("mean_std needs at least one value")
    n = len(values)
    mean = math.fsum(values) / n
    if n == 1:
        return Stat(mean, 0.0, 1)
    var = math.fsum((v - mean) ** 2 for v in values) / (n - 1)
    return Stat(mean, math.sqrt(var), n)


def ok_rows(rows: Iterable[dict]) -> list[dict]:
    """Rows of runs that produced metrics (a failed run has status 'failed')."""
    return [r for r in rows if r.get("status", "ok") != "failed"]


def has_emergency(rows: Iterable[dict]) -> bool:
    return any(
        float(r.get("emergency_vehicles") or 0) > 0
        or float(r.get("aett") or 0) != 0
        or float(r.get("aewt") or 0) != 0
        for r in rows
    )


def _unique(values: Iterable[str]) -> list[str]:
    return list(dict.fromkeys(values))


def _marks(stats: list[Stat | None]) -> list[str]:
    """'bold', 'under' or '' per cell: lowest and second-lowest displayed mean."""
    shown = sorted({round(s.mean, 1) for s in stats if s is not None})
    marks = dict(zip(shown[:2], ("bold", "under"), strict=False))
    return ["" if s is None else marks.get(round(s.mean, 1), "") for s in stats]


def _fmt(stat: Stat | None, mark: str, full_n: int) -> str:
    if stat is None:
        return MISSING
    text = stat.cell()
    if mark == "bold":
        text = f"**{text}**"
    elif mark == "under":
        text = f"<u>{text}</u>"
    if stat.n != full_n:
        text += f" (n={stat.n})"  # some seeds failed: say so instead of hiding it
    return text


def _column(
    rows: list[dict], network: str, metric: str, controllers: list[str], full_n: int
) -> list[str]:
    here = [r for r in rows if r["network"] == network]
    if metric in EMERGENCY_METRICS and not has_emergency(here):
        return [DASH] * len(controllers)
    if metric in EMERGENCY_METRICS:
        # a seed without emergency vehicles reports 0 there, which is no measurement
        here = [r for r in here if float(r.get("emergency_vehicles") or 0) > 0]
    stats: list[Stat | None] = []
    for c in controllers:
        # runs from before a metric existed have it empty: no measurement, not a zero
        values = [
            float(r[metric]) for r in here if r["controller"] == c and r.get(metric, "") != ""
        ]
        stats.append(mean_std(values) if values else None)
    return [_fmt(s, m, full_n) for s, m in zip(stats, _marks(stats), strict=True)]


def scenario_table(
    rows: Iterable[dict],
    scenario: str,
    networks: Sequence[str] | None = None,
    controllers: Sequence[str] | None = None,
    metrics: Sequence[str] = METRICS,
) -> str:
    """The markdown table (header, separator, one line per controller) of one scenario."""
    rows = [r for r in ok_rows(rows) if r["scenario"] == scenario]
    networks = list(networks) if networks else _unique(r["network"] for r in rows)
    controllers = list(controllers) if controllers else _unique(r["controller"] for r in rows)
    full_n = max(Counter((r["network"], r["controller"]) for r in rows).values(), default=0)
    header = ["Controller"] + [f"{n} {LABELS.get(m, m.upper())}" for n in networks for m in metrics]
    columns = [_column(rows, n, m, controllers, full_n) for n in networks for m in metrics]
    lines = [_line(header), _line(["---"] + ["---:"] * (len(header) - 1))]
    for i, c in enumerate(controllers):
        lines.append(_line([c] + [col[i] for col in columns]))
    return "\n".join(lines)


def overview_table(
    rows: Iterable[dict],
    metric: str = "att",
    networks: Sequence[str] | None = None,
    scenarios: Sequence[str] | None = None,
    controllers: Sequence[str] | None = None,
) -> str:
    """One line per controller, one column per network and scenario: the mean of ``metric``
    over seeds, best and second best marked per column."""
    rows = ok_rows(rows)
    networks = list(networks) if networks else _unique(r["network"] for r in rows)
    scenarios = list(scenarios) if scenarios else _unique(r["scenario"] for r in rows)
    controllers = list(controllers) if controllers else _unique(r["controller"] for r in rows)
    header = ["Controller"] + [f"{n} {s}" for n in networks for s in scenarios]
    columns = []
    for n in networks:
        for sc in scenarios:
            here = [r for r in rows if r["network"] == n and r["scenario"] == sc]
            stats = []
            for c in controllers:
                values = [float(r[metric]) for r in here if r["controller"] == c]
                stats.append(mean_std(values) if values else None)
            cells = []
            for stat, mark in zip(stats, _marks(stats), strict=True):
                text = MISSING if stat is None else f"{stat.mean:.1f}"
                cells.append({"bold": f"**{text}**", "under": f"<u>{text}</u>"}.get(mark, text))
            columns.append(cells)
    lines = [_line(header), _line(["---"] + ["---:"] * (len(header) - 1))]
    for i, c in enumerate(controllers):
        lines.append(_line([c] + [col[i] for col in columns]))
    return "\n".join(lines)


def _line(cells: list[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def header_line(seeds: Sequence[int], horizon: float) -> str:
    seed_text = ", ".join(str(s) for s in seeds)
    return (
        f"Seeds {seed_text} (n = {len(seeds)}), horizon {horizon:g} s. "
        "Cells: mean ± sample std (n − 1; 0 for one seed) over seeds, seconds. "
        "Per column **best** (lowest) and <u>second best</u>; "
        f"{DASH} = no emergency vehicles in this scenario."
    )


def render_tables(
    rows: Iterable[dict],
    seeds: Sequence[int],
    horizon: float,
    networks: Sequence[str] | None = None,
    scenarios: Sequence[str] | None = None,
    controllers: Sequence[str] | None = None,
) -> str:
    """The whole tables.md: a header line, then one titled table per scenario."""
    rows = list(rows)
    scenarios = list(scenarios) if scenarios else _unique(r["scenario"] for r in rows)
    parts = ["# Benchmark results", "", header_line(seeds, horizon)]
    failed = len(rows) - len(ok_rows(rows))
    if failed:
        parts += ["", f"{failed} run(s) failed and are left out; see results.csv."]
    parts += [
        "",
        "## ATT overview (mean over seeds, s)",
        "",
        overview_table(rows, "att", networks, scenarios, controllers),
    ]
    for s in scenarios:
        parts += ["", f"## Scenario: {s}", "", scenario_table(rows, s, networks, controllers)]
        if any(r.get("stuck_vehicles", "") != "" for r in rows):
            parts += [
                "",
                f"Unfinished trips and vehicles stuck (standing >= 300 s at once), {s}:",
                "",
                scenario_table(rows, s, networks, controllers, DEADLOCK_METRICS),
            ]
    return "\n".join(parts) + "\n"


def main(argv: list[str] | None = None) -> None:
    """``python -m benchmarks.tables A/results.csv [B/results.csv ...] [--networks N,..]
    [--scenarios S,..] [--controllers C,..]``: the tables of the sweeps together (e.g. a
    classical sweep and an agent sweep over the same seeds), in the given orders (default:
    as the rows come)."""
    import argparse
    import sys

    parser = argparse.ArgumentParser(description="tables.md from one or more results.csv")
    parser.add_argument("results", nargs="+", help="results.csv files of sweeps")
    for name in ("networks", "scenarios", "controllers"):
        parser.add_argument(f"--{name}", default=None, help="comma separated, in table order")
    args = parser.parse_args(argv)
    rows = read_sweeps(args.results)
    if not rows:
        parser.error("the results files hold no runs")
    seeds = sorted({int(r["seed"]) for r in rows})
    horizon = float(rows[0]["horizon"])
    orders = [
        v.split(",") if v else None for v in (args.networks, args.scenarios, args.controllers)
    ]
    sys.stdout.write(render_tables(rows, seeds, horizon, *orders))


if __name__ == "__main__":
    main()
