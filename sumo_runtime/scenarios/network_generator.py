"""Regenerates the bundled scenario networks with SUMO's netconvert.

Run ``python -m sumo_runtime.scenarios.network_generator`` to rewrite the committed
``*.net.xml`` files; the output is byte-identical for identical inputs, because the
layout below is fixed (no randomness is involved in the networks, only in demand).

Each junction gets explicit lane-to-lane connections and a hand-built signal program
in the paper's style: protected through and left phases, right turns permissive
(green with yield) in every phase, 3 s yellow between greens.
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).resolve().parent
SPEED = 13.9  # m/s, the speed limit of DESIGN.md
ARMS = ("N", "E", "S", "W")  # clockwise, so turning maths is index arithmetic
OFFSET = {"N": (0.0, 1.0), "E": (1.0, 0.0), "S": (0.0, -1.0), "W": (-1.0, 0.0)}
YELLOW = 3


def turn_target(arm: str, turn: str) -> str:
    """Arm that a vehicle arriving from ``arm`` reaches when it turns (right-hand traffic)."""
    i = ARMS.index(arm)
    return ARMS[(i + {"l": 1, "s": 2, "r": 3}[turn]) % 4]


def lane_turns(available: set[str], lanes: int) -> list[str]:
    """Turns allowed per lane, lane 0 being the rightmost (SUMO's numbering)."""
    if lanes == 1:
        return ["".join(t for t in "srl" if t in available)]
    if "s" not in available:  # side road of a T-junction: rights on lane 0, lefts elsewhere
        return ["r"] + ["l"] * (lanes - 1)
    turns = ["s"] * lanes
    if "l" in available:
        turns[-1] = "l"
    if "r" in available:
        turns[0] = "sr"
    return turns


@dataclass
class JunctionSpec:
    node: str
    x: float
    y: float
    # arm -> (neighbour node id, incoming edge id, outgoing edge id, lanes)
    arms: dict[str, tuple[str, str, str, int]] = field(default_factory=dict)
    through_green: int = 30
    left_green: int = 20


def phase_plan(j: JunctionSpec) -> list[list[tuple[str, str]]]:
    """Green phases as lists of (arm, turn); right turns are added to every phase."""
    present = set(j.arms)
    if len(present) == 4:
        return [
            [("N", "s"), ("S", "s")],
            [("N", "l"), ("S", "l")],
            [("E", "s"), ("W", "s")],
            [("E", "l"), ("W", "l")],
        ]
    (missing,) = set(ARMS) - present
    side = turn_target(missing, "s")  # the arm opposite the missing one
    with_left = next(a for a in present if a != side and turn_target(a, "l") == side)
    other = next(a for a in present if a not in (side, with_left))
    return [
        [(other, "s"), (with_left, "s")],
        [(with_left, "s"), (with_left, "l")],
        [(side, "l")],
    ]


def plain_xml(junctions: list[JunctionSpec], fringe: dict[str, tuple[float, float]]):
    nodes = ET.Element("nodes")
    for j in junctions:
        ET.SubElement(
            nodes, "node", id=j.node, x=f"{j.x:.2f}", y=f"{j.y:.2f}", type="traffic_light"
        )
    for nid, (x, y) in fringe.items():
        ET.SubElement(nodes, "node", id=nid, x=f"{x:.2f}", y=f"{y:.2f}", type="priority")
    edges = ET.Element("edges")
    cons = ET.Element("connections")
    seen: set[str] = set()
    for j in junctions:
        for arm, (other, inc, out, lanes) in j.arms.items():
            for eid, frm, to in ((inc, other, j.node), (out, j.node, other)):
                if eid not in seen:
                    seen.add(eid)
                    ET.SubElement(
                        edges,
                        "edge",
                        id=eid,
                        attrib={"from": frm, "to": to},
                        numLanes=str(lanes),
                        speed=f"{SPEED}",
                    )
            available = {t for t in "lsr" if turn_target(arm, t) in j.arms}
            per_lane = lane_turns(available, lanes)
            for lane, turns in enumerate(per_lane):
                for t in turns:
                    target = j.arms[turn_target(arm, t)]
                    out_lanes = target[3]
                    # lanes sharing a turn fan out onto distinct target lanes
                    if t == "l":
                        rank = sum(t in x for x in per_lane[lane + 1 :])
                        to_lane = max(out_lanes - 1 - rank, 0)
                    else:
                        rank = sum(t in x for x in per_lane[:lane])
                        to_lane = min(rank, out_lanes - 1)
                    ET.SubElement(
                        cons,
                        "connection",
                        attrib={"from": inc, "to": target[2]},
                        fromLane=str(lane),
                        toLane=str(to_lane),
                    )
    return nodes, edges, cons


def netconvert() -> str:
    import sumo  # the eclipse-sumo wheel ships the binaries

    return str(Path(sumo.SUMO_HOME) / "bin" / "netconvert")


def tl_programs(net_file: Path, junctions: list[JunctionSpec]) -> ET.Element:
    """Build each junction's program from the link indices netconvert assigned."""
    root = ET.parse(net_file).getroot()
    add = ET.Element("additional")
    for j in junctions:
        arm_of_edge = {spec[1]: arm for arm, spec in j.arms.items()}
        links: dict[int, tuple[str, str]] = {}
        for c in root.iter("connection"):
            if c.get("tl") == j.node:
                links[int(c.get("linkIndex"))] = (arm_of_edge[c.get("from")], c.get("dir"))
        size = max(links) + 1
        greens = []
        for plan in phase_plan(j):
            members = set(plan)
            state = "".join(
                "g" if links[i][1] == "r" else ("G" if links[i] in members else "r")
                for i in range(size)
            )
            greens.append((state, j.left_green if plan[-1][1] == "l" else j.through_green))
        tl = ET.SubElement(add, "tlLogic", id=j.node, type="static", programID="0", offset="0")
        for k, (state, dur) in enumerate(greens):
            nxt = greens[(k + 1) % len(greens)][0]
            yellow = "".join(
                "y" if a in "Gg" and b == "r" else a for a, b in zip(state, nxt, strict=True)
            )
            ET.SubElement(tl, "phase", duration=str(dur), state=state)
            ET.SubElement(tl, "phase", duration=str(YELLOW), state=yellow)
    return add


def _netconvert(*args: str) -> None:
    subprocess.run(
        [
            netconvert(),
            *args,
            "--no-turnarounds",
            "true",
            "--offset.disable-normalization",
            "true",
            "--output.street-names",
            "false",
            "--no-warnings",
            "true",
        ],  # fmt: skip
        check=True,
        capture_output=True,
    )


def build(
    name: str,
    junctions: list[JunctionSpec],
    fringe: dict[str, tuple[float, float]],
    root: Path = HERE,
) -> Path:
    out_dir = root / name
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / f"{name}.net.xml"
    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        for tag, element in zip(("nod", "edg", "con"), plain_xml(junctions, fringe), strict=True):
            ET.indent(element)
            ET.ElementTree(element).write(t / f"x.{tag}.xml", encoding="utf-8")
        _netconvert(
            "-n", str(t / "x.nod.xml"),
            "-e", str(t / "x.edg.xml"),
            "-x", str(t / "x.con.xml"),
            "-o", str(t / "first.net.xml"),
        )  # fmt: skip
        add = tl_programs(t / "first.net.xml", junctions)
        ET.indent(add)
        ET.ElementTree(add).write(t / "tls.add.xml", encoding="utf-8")
        _netconvert(
            "-s", str(t / "first.net.xml"),
            "--tllogic-files", str(t / "tls.add.xml"),
            "-o", str(t / "final.net.xml"),
        )  # fmt: skip
        text = (t / "final.net.xml").read_text()
        # netconvert's header comment holds temp paths and a date: drop it so reruns are identical
        start = text.find("<!-- generated on")
        if start != -1:
            end = text.index("-->", start) + len("-->")
            text = text[:start] + text[end:].lstrip("\n")
        target.write_text(text)
    return target


def isolated(
    name: str, arms: list[str], lanes: int | dict[str, int], length: float, root: Path
) -> None:
    """One signalised junction; ``lanes``: per approach, or one count for all of them."""
    j = JunctionSpec(node="J", x=0.0, y=0.0)
    fringe = {}
    for k, arm in enumerate(a for a in ARMS if a in arms):
        dx, dy = OFFSET[arm]
        fringe[f"n{arm}"] = (dx * length, dy * length)
        count = lanes if isinstance(lanes, int) else lanes[arm]
        j.arms[arm] = (f"n{arm}", f"E{k + 1}", f"-E{k + 1}", count)
    build(name, [j], fringe, root)


# The synthetic Chenta Road grid: 3 rows x 6 columns, unequal blocks.
GRID_X = (0.0, 220.0, 530.0, 710.0, 970.0, 1210.0)
GRID_Y = (0.0, 250.0, 450.0)
ARTERIAL_ROW = 1  # the middle row carries 3 lanes each way; all other streets 2
STUB = 300.0
# Boundary junctions without an external arm become the six T-junctions.
T_JUNCTIONS = {(2, 1): "N", (2, 2): "N", (2, 4): "N", (0, 1): "S", (0, 3): "S", (0, 4): "S"}


GRID_STEP = {"N": (0, 1), "E": (1, 0), "S": (0, -1), "W": (-1, 0)}  # arm -> (columns, rows)


def build_grid(
    name: str,
    xs: tuple[float, ...],
    ys: tuple[float, ...],
    stub: float,
    lanes: Callable[[int, str], int],
    root: Path,
    missing: dict[tuple[int, int], str] | None = None,
) -> None:
    """Signalised junctions at every (x, y); neighbours joined both ways, the outer arms led
    ``stub`` m to a fringe node. ``lanes(row, arm)``: an arm's lane count; ``missing``: the
    arm a junction lacks (a T-junction)."""
    junctions = {
        (r, c): JunctionSpec(node=f"J{r}{c}", x=x, y=y)
        for r, y in enumerate(ys)
        for c, x in enumerate(xs)
    }
    fringe: dict[str, tuple[float, float]] = {}
    for (r, c), j in junctions.items():
        for arm in ARMS:
            if (missing or {}).get((r, c)) == arm:
                continue
            dc, dr = GRID_STEP[arm]
            if (r + dr, c + dc) in junctions:
                other = junctions[(r + dr, c + dc)].node
            else:
                other = f"F{r}{c}{arm}"
                dx, dy = OFFSET[arm]
                fringe[other] = (j.x + dx * stub, j.y + dy * stub)
            j.arms[arm] = (other, f"{other}_{j.node}", f"{j.node}_{other}", lanes(r, arm))
    build(name, list(junctions.values()), fringe, root)


def shanghai(root: Path) -> None:
    def lanes(row: int, arm: str) -> int:
        return 3 if arm in "EW" and row == ARTERIAL_ROW else 2

    build_grid("shanghai", GRID_X, GRID_Y, STUB, lanes, root, missing=T_JUNCTIONS)


def grid(name: str, cols: int, rows: int, block: float, lanes: int, root: Path) -> None:
    """``cols`` x ``rows`` signalised crosses ``block`` m apart, every street ``lanes`` lanes."""
    xs = tuple(c * block for c in range(cols))
    ys = tuple(r * block for r in range(rows))
    build_grid(name, xs, ys, block, lambda _row, _arm: lanes, root)


def generate_all(root: Path = HERE) -> None:
    isolated("three_way", ["W", "E", "S"], lanes=3, length=300.0, root=root)
    isolated("four_way", ["N", "E", "S", "W"], lanes=3, length=300.0, root=root)
    shanghai(root)
    # UniTSA's training shapes besides four_way: none of them is a network results are
    # reported on, so three_way and shanghai stay zero-shot
    training = root / "training"
    isolated("cross_2lane", ["N", "E", "S", "W"], lanes=2, length=250.0, root=training)
    isolated("t_2lane", ["W", "E", "S"], lanes=2, length=250.0, root=training)
    major_minor = {"N": 3, "S": 3, "E": 2, "W": 2}
    isolated("cross_3x2", ["N", "E", "S", "W"], lanes=major_minor, length=250.0, root=training)
    grid("grid2x2", 2, 2, block=200.0, lanes=2, root=training)


def main() -> int:
    if shutil.which(netconvert()) is None:
        print("netconvert not found: install the eclipse-sumo wheel", file=sys.stderr)
        return 1
    generate_all(Path(sys.argv[1]) if len(sys.argv) > 1 else HERE)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
