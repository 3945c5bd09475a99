"""Checks of the RL advisors in a sweep, as ratios of seed means of `normal`, from results.csv.

    python -m benchmarks.rl_checks runs/sweep/results.csv [MORE.csv ...]

Per network and RL advisor: its ATT against the network's own program's (static), FixedTime's
and MaxPressure's, and its unfinished trips beside MaxPressure's (a gridlock shows there).
Prints one markdown table; a missing run shows n/a.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

from advisors.registry import RL_ADVISORS

from .real_network_checks import _mean, _num, _ratio
from .sweep_csv import read_sweeps
from .tables import _line

HEADER = [
    "network",
    "advisor",
    "ATT",
    "/ static ATT",
    "/ fixed_time ATT",
    "/ max_pressure ATT",
    "unfinished",
    "max_pressure unfinished",
]


def check_rows(rows: list[dict]) -> list[list[str]]:
    out = []
    for network in dict.fromkeys(r["network"] for r in rows):
        for advisor in RL_ADVISORS:

            def m(controller: str, key: str, network: str = network) -> float:
                return _mean(rows, network, "normal", controller, key)

            att = m(advisor, "att")
            if math.isnan(att):
                continue
            out.append(
                [
                    network,
                    advisor,
                    _num(att),
                    _ratio(att, m("static", "att")),
                    _ratio(att, m("fixed_time", "att")),
                    _ratio(att, m("max_pressure", "att")),
                    _num(m(advisor, "unfinished")),
                    _num(m("max_pressure", "unfinished")),
                ]
            )
    return out


def render(lines: list[list[str]]) -> str:
    aligns = ["---", "---"] + ["---:"] * (len(HEADER) - 2)
    return "\n".join(_line(row) for row in (HEADER, aligns, *lines))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", type=Path, nargs="+", help="results.csv files of sweeps")
    args = parser.parse_args(argv)
    print(render(check_rows(read_sweeps(args.results))))


if __name__ == "__main__":
    main()
