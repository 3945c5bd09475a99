"""The agent and the emergency autopilot against the best plain controller, per map and
scenario, as ratios of seed means, from sweep folders (their ``results.csv``, and for the
emergency waiting from entering the network their ``tripinfo.xml``).

    python -m benchmarks.agent_bars runs/real27 runs/bundled27 runs/normal26 ... \
        [--agent la-light] [--autopilot max_pressure+emergency] [--plain max_pressure]

"Best" is the lowest mean among static, sotl, max_pressure, unitsa and max_wave on that map and
scenario (ATT and AEWT each on its own). A run in a later folder replaces the same run of an
earlier one. Prints two markdown tables; a missing run shows n/a.
"""

from __future__ import annotations

import argparse
import math
from collections import defaultdict
from pathlib import Path

from .emergency_waiting import run_waiting
from .real_network_checks import _num, _ratio
from .sweep_csv import read_sweeps

PLAIN = ("static", "sotl", "max_pressure", "unitsa", "max_wave")


def _mean(values: list[float]) -> float:
    return math.fsum(values) / len(values) if values else math.nan


class Means:
    """Seed means per (network, scenario, controller): ATT, AEWT, AEWT from entering."""

    def __init__(self, sweeps: list[Path]):
        rows = read_sweeps([s / "results.csv" for s in sweeps if (s / "results.csv").is_file()])
        self.values: dict[tuple[str, str, str], dict[str, list[float]]] = defaultdict(
            lambda: defaultdict(list)
        )
        for r in rows:
            if r.get("status") == "failed" or r.get("att", "") == "":
                continue
            cell = self.values[r["network"], r["scenario"], r["controller"]]
            cell["att"].append(float(r["att"]))
            if int(r.get("emergency_vehicles") or 0):
                cell["aewt"].append(float(r["aewt"]))
        # the run folders, the latest sweep's where several hold one
        folders: dict[tuple[str, str, str, str], Path] = {}
        for sweep in sweeps:
            for summary in sweep.glob("runs/*/*/*/seed*/summary.json"):
                net, scen, ctl, seed = summary.parent.parts[-4:]
                folders[net, scen, ctl, seed] = summary.parent
        for (net, scen, ctl, _), folder in sorted(folders.items()):
            if scen != "emv" or not (folder / "tripinfo.xml").is_file():
                continue
            waiting = run_waiting(folder)
            if waiting is not None:
                self.values[net, scen, ctl]["entry"].append(waiting[1])

    def get(self, network: str, scenario: str, controller: str, key: str) -> float:
        return _mean(self.values.get((network, scenario, controller), {}).get(key, []))

    def best(self, network: str, scenario: str, key: str) -> tuple[float, str]:
        found = [(self.get(network, scenario, c, key), c) for c in PLAIN]
        found = [(v, c) for v, c in found if not math.isnan(v)]
        return min(found) if found else (math.nan, "n/a")

    def networks(self) -> list[str]:
        return sorted({n for n, _, _ in self.values})

    def scenarios(self, network: str) -> list[str]:
        return sorted({s for n, s, _ in self.values if n == network})


def agent_table(m: Means, agent: str) -> str:
    lines = [
        f"| network | scenario | {agent} ATT | best ATT | ATT ratio | {agent} AEWT | best AEWT "
        "| AEWT ratio | AEWT from entering, ratio |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for net in m.networks():
        for scen in m.scenarios(net):
            att, (best_att, by) = m.get(net, scen, agent, "att"), m.best(net, scen, "att")
            ratio = _ratio(att, best_att)
            row = f"| {net} | {scen} | {_num(att)} | {_num(best_att)} ({by}) | {ratio} |"
            if scen == "emv":
                aewt, (best_aewt, aby) = m.get(net, scen, agent, "aewt"), m.best(net, scen, "aewt")
                entry, (best_entry, _) = (
                    m.get(net, scen, agent, "entry"),
                    m.best(net, scen, "entry"),
                )
                row += (
                    f" {_num(aewt)} | {_num(best_aewt)} ({aby}) | {_ratio(aewt, best_aewt)} | "
                    f"{_num(entry)} / {_num(best_entry)}, {_ratio(entry, best_entry)} |"
                )
            else:
                row += " – | – | – | – |"
            lines.append(row)
    return "\n".join(lines)


def autopilot_table(m: Means, autopilot: str, plain: str = "max_pressure") -> str:
    lines = [
        f"| network | {plain} ATT / AEWT | {autopilot} ATT / AEWT | ATT ratio | AEWT ratio "
        "| AEWT from entering, ratio |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for net in m.networks():
        got = [
            m.get(net, "emv", c, k) for c in (plain, autopilot) for k in ("att", "aewt", "entry")
        ]
        p_att, p_aewt, p_entry, a_att, a_aewt, a_entry = got
        if math.isnan(a_att):
            continue
        lines.append(
            f"| {net} | {_num(p_att)} / {_num(p_aewt)} | {_num(a_att)} / {_num(a_aewt)} | "
            f"{_ratio(a_att, p_att)} | {_ratio(a_aewt, p_aewt)} | "
            f"{_num(a_entry)} / {_num(p_entry)}, {_ratio(a_entry, p_entry)} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweeps", nargs="+", type=Path, help="sweep folders")
    parser.add_argument("--agent", default="la-light")
    parser.add_argument("--autopilot", default="max_pressure+emergency")
    parser.add_argument("--plain", default="max_pressure", help="what the autopilot is against")
    args = parser.parse_args(argv)
    means = Means(args.sweeps)
    print(agent_table(means, args.agent))
    print()
    print(autopilot_table(means, args.autopilot, args.plain))


if __name__ == "__main__":
    main()
