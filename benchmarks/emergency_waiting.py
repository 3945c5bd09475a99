"""Emergency waiting with and without the insertion queue, per network and controller.

AEWT (``summary.json``) counts an emergency vehicle's wait from its scheduled departure, so
SUMO's first-in first-out insertion queue, which no signal clears, is in it; on an
oversaturated map (arterial4x4) it is most of it. This reads the sweeps' ``tripinfo.xml`` and
``events.json`` and gives both: AEWT as reported, and the waiting from entering the network
(SUMO's ``waitingTime``, over the emergency vehicles that entered), means over seeds.

    python -m benchmarks.emergency_waiting runs/emv26 [more sweep folders]
"""

from __future__ import annotations

import json
import sys
import xml.etree.ElementTree as ET
from collections import defaultdict
from pathlib import Path
from statistics import mean


def run_waiting(folder: Path) -> tuple[float, float] | None:
    """(AEWT as reported, AEWT from entering the network) of one run; None without
    emergency vehicles."""
    ids = {e["id"] for e in json.loads((folder / "events.json").read_text())["emergency_vehicles"]}
    total, on_road = [], []
    for _, el in ET.iterparse(folder / "tripinfo.xml"):
        if el.tag == "tripinfo" and el.get("id") in ids:
            waiting = max(0.0, float(el.get("waitingTime", "0")))
            total.append(waiting + max(0.0, float(el.get("departDelay", "0"))))
            if float(el.get("depart", "-1")) >= 0:
                on_road.append(waiting)
        el.clear()
    if not total:
        return None
    return mean(total), mean(on_road) if on_road else 0.0


def table(sweeps: list[Path]) -> str:
    """Markdown rows: network, scenario, controller, seeds, AEWT, AEWT from entry."""
    found: dict[tuple[str, str, str], list[tuple[float, float]]] = defaultdict(list)
    for sweep in sweeps:
        for info in sorted(sweep.glob("runs/*/*/*/seed*/tripinfo.xml")):
            folder = info.parent
            if not (folder / "summary.json").is_file() or not (folder / "events.json").is_file():
                continue  # unfinished
            waiting = run_waiting(folder)
            if waiting is not None:
                network, scenario, controller = folder.parts[-4:-1]
                found[(network, scenario, controller)].append(waiting)
    lines = [
        "| network | scenario | controller | seeds | AEWT (s) | AEWT from entering (s) |",
        "|---|---|---|---:|---:|---:|",
    ]
    for (network, scenario, controller), runs in sorted(found.items()):
        lines.append(
            f"| {network} | {scenario} | {controller} | {len(runs)} | "
            f"{mean(r[0] for r in runs):.1f} | {mean(r[1] for r in runs):.1f} |"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__.strip().splitlines()[-1].strip())
    print(table([Path(p) for p in sys.argv[1:]]))
