"""Bar charts of the sweep: one PNG per scenario and metric, mean ± sample std over seeds.

Uses matplotlib's object API with the Agg canvas directly, so it never touches pyplot's
global backend state (safe in tests and headless machines).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .tables import EMERGENCY_METRICS, METRICS, has_emergency, mean_std, ok_rows

LABELS = {
    "att": "average travel time (s)",
    "awt": "average waiting time (s)",
    "aett": "average emergency travel time (s)",
    "aewt": "average emergency waiting time (s)",
    "delay": "RESCO's mean delay per vehicle (s)",
}


def chart_path(out_dir: Path, scenario: str, metric: str) -> Path:
    return Path(out_dir) / f"{scenario}_{metric}.png"


def bar_chart(
    rows: list[dict],
    scenario: str,
    metric: str,
    networks: Sequence[str],
    controllers: Sequence[str],
    path: Path,
) -> None:
    """Groups = networks, one bar per controller; error bars are the sample std."""
    fig = Figure(figsize=(max(6.0, 2.0 + 0.45 * len(networks) * len(controllers)), 4.0))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot()
    width = 0.8 / max(1, len(controllers))
    for i, c in enumerate(controllers):
        xs, means, stds = [], [], []
        for g, n in enumerate(networks):
            values = [float(r[metric]) for r in rows if r["network"] == n and r["controller"] == c]
            if values:
                stat = mean_std(values)
                xs.append(g - 0.4 + width * (i + 0.5))
                means.append(stat.mean)
                stds.append(stat.std)
        ax.bar(xs, means, width, yerr=stds, capsize=3, label=c)
    ax.set_xticks(range(len(networks)), list(networks))
    ax.set_ylabel(LABELS.get(metric, metric))
    ax.set_title(f"{metric.upper()}, scenario {scenario}: mean ± sample std over seeds")
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def write_charts(
    rows: list[dict],
    out_dir: Path,
    networks: Sequence[str],
    scenarios: Sequence[str],
    controllers: Sequence[str],
) -> list[Path]:
    """Write every chart; emergency metrics are skipped where a scenario has no EMV."""
    rows = ok_rows(rows)
    written = []
    for s in scenarios:
        here = [r for r in rows if r["scenario"] == s]
        if not here:
            continue
        for m in METRICS:
            if m in EMERGENCY_METRICS and not has_emergency(here):
                continue
            path = chart_path(out_dir, s, m)
            bar_chart(here, s, m, networks, controllers, path)
            written.append(path)
    return written
