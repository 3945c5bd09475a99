"""Checks of a sweep on real networks, as ratios of seed means, from its results.csv.

    python -m benchmarks.real_network_checks runs/real/results.csv [MORE.csv ...] [--aux unitsa]

Per network: whether `emv` leaves emergency vehicles stuck beyond what `normal` leaves (an
emergency vehicle caught in a gridlock that `normal` has too is not the emergency trip's
doing), the static program's `emv` against its `normal` ATT, MaxPressure and SOTL against the
static program in `normal` (ATT and unfinished trips), and the agent (`la-light`) against its
auxiliary advisor in `emv` (ATT and AEWT). Prints one markdown table; a missing run shows n/a.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from .sweep_csv import read_sweeps


def _mean(rows: list[dict], network: str, scenario: str, controller: str, key: str) -> float:
    values = [
        float(r[key])
        for r in rows
        if r["network"] == network
        and r["scenario"] == scenario
        and r["controller"] == controller
        and r.get("status") != "failed"
        and r.get(key, "") != ""
    ]
    return math.fsum(values) / len(values) if values else math.nan


def _ratio(a: float, b: float) -> str:
    return "n/a" if math.isnan(a) or math.isnan(b) or b == 0 else f"{a / b:.3f}"


def _num(x: float) -> str:
    return "n/a" if math.isnan(x) else f"{x:.1f}"


def check_rows(rows: list[dict], aux: str = "unitsa") -> list[list[str]]:
    networks = list(dict.fromkeys(r["network"] for r in rows))
    out = []
    for n in networks:

        def m(scenario: str, controller: str, key: str, n: str = n) -> float:
            return _mean(rows, n, scenario, controller, key)

        static_normal = m("normal", "static", "att")
        out.append(
            [
                n,
                _num(m("emv", "static", "stuck_emergency")),
                _num(
                    m("emv", "static", "stuck_vehicles") - m("normal", "static", "stuck_vehicles")
                ),
                _ratio(m("emv", "static", "att"), static_normal),
                _ratio(m("normal", "max_pressure", "att"), static_normal),
                f"{_num(m('normal', 'max_pressure', 'unfinished'))} / "
                f"{_num(m('normal', 'static', 'unfinished'))}",
                _ratio(m("normal", "sotl", "att"), static_normal),
                _num(m("normal", "sotl", "unfinished")),
                _ratio(m("emv", "la-light", "att"), m("emv", aux, "att")),
                _ratio(m("emv", "la-light", "aewt"), m("emv", aux, "aewt")),
            ]
        )
    return out


HEADER = [
    "network",
    "static emv: stuck emergency",
    "static emv-normal: stuck",
    "static emv/normal ATT",
    "max_pressure/static ATT",
    "max_pressure / static unfinished",
    "sotl/static ATT",
    "sotl unfinished",
    "la-light/aux ATT (emv)",
    "la-light/aux AEWT (emv)",
]


def render(lines: list[list[str]]) -> str:
    table = [HEADER, ["---"] + ["---:"] * (len(HEADER) - 1), *lines]
    return "\n".join("| " + " | ".join(row) + " |" for row in table)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", type=Path, nargs="+", help="results.csv files of sweeps")
    parser.add_argument("--aux", default="unitsa", help="the agent's auxiliary advisor")
    args = parser.parse_args(argv)
    print(render(check_rows(read_sweeps(args.results), args.aux)))


if __name__ == "__main__":
    main()
