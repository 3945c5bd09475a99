"""The causes found on real maps (ingolstadt21, arterial4x4), each on a hand-made input."""

from __future__ import annotations

from pathlib import Path

import pytest

from advisors.max_pressure import MaxPressure
from advisors.sotl import SOTL
from sumo_runtime.detection import detection_layout
from sumo_runtime.network_file import load_network
from sumo_runtime.network_model import serving_phases
from sumo_runtime.observation import JunctionObservation, MovementObservation

from .conftest import needs_shared, shared_config

# A signal at node c fed by the chain u -> m -> a (nodes p and q have no signal) and by b.
# Lane a_0 is 40 m long, m_0 60 m, u_0 200 m, so a 150 m zone covers a_0, m_0 and 50 m of u_0.
# m_0 feeds a_0 and a_1 and counts half towards each; m_1 feeds a_1 alone. One signal index (0)
# drives all three connections of approach a, as RESCO's ingolstadt21 does.
CHAIN = """<?xml version="1.0"?>
<net>
  <edge id="u" from="n0" to="p"><lane id="u_0" index="0" length="200"/></edge>
  <edge id="m" from="p" to="q"><lane id="m_0" index="0" length="60"/>
                               <lane id="m_1" index="1" length="60"/></edge>
  <edge id="a" from="q" to="c"><lane id="a_0" index="0" length="40"/>
                               <lane id="a_1" index="1" length="40"/></edge>
  <edge id="b" from="n2" to="c"><lane id="b_0" index="0" length="300"/></edge>
  <edge id="x" from="c" to="n3"><lane id="x_0" index="0" length="100"/></edge>
  <edge id="y" from="c" to="n4"><lane id="y_0" index="0" length="100"/></edge>
  <tlLogic id="c" type="static" programID="0" offset="0">
    <phase duration="30" state="Gr"/>
    <phase duration="3" state="yr"/>
    <phase duration="30" state="rG"/>
    <phase duration="3" state="ry"/>
  </tlLogic>
  <junction id="c" type="traffic_light"/>
  <junction id="p" type="priority"/>
  <junction id="q" type="priority"/>
  <connection from="u" to="m" fromLane="0" toLane="0"/>
  <connection from="u" to="m" fromLane="0" toLane="1"/>
  <connection from="m" to="a" fromLane="0" toLane="0"/>
  <connection from="m" to="a" fromLane="0" toLane="1"/>
  <connection from="m" to="a" fromLane="1" toLane="1"/>
  <connection from="a" to="x" fromLane="0" toLane="0" tl="c" linkIndex="0" dir="s"/>
  <connection from="a" to="y" fromLane="1" toLane="0" tl="c" linkIndex="0" dir="l"/>
  <connection from="a" to="x" fromLane="1" toLane="0" tl="c" linkIndex="0" dir="s"/>
  <connection from="b" to="y" fromLane="0" toLane="0" tl="c" linkIndex="1" dir="s"/>
</net>
"""


@pytest.fixture
def chain(tmp_path: Path):
    path = tmp_path / "chain.net.xml"
    path.write_text(CHAIN)
    return load_network(path)


def test_every_connection_of_a_shared_signal_index_is_a_movement(chain) -> None:
    j = chain.junctions["c"]
    assert [m.id for m in j.movements] == ["a-s", "a-l", "b-s"]
    assert j.movement("a-s").lanes == ("a_0", "a_1")  # before: only the last connection kept
    assert [p.movements for p in j.phases] == [("a-s", "a-l"), ("b-s",)]


def test_detection_zone_continues_upstream_through_unsignalised_nodes(chain) -> None:
    layout = detection_layout(chain, 150.0)
    assert set(layout.zones["a_0"]) == {"a_0", "m_0", "u_0"}
    assert set(layout.zones["a_1"]) == {"a_1", "m_0", "m_1", "u_0"}
    assert layout.zones["b_0"] == ("b_0",)  # long enough on its own
    assert layout.detectors["a_0"] == (0.0, 40.0)
    assert layout.detectors["m_0"] == (0.0, 60.0)
    assert layout.detectors["u_0"] == (150.0, 200.0)  # only the 50 m still missing
    assert layout.detectors["b_0"] == (150.0, 300.0)
    # m_0 and u_0 feed both signalised lanes of a, m_1 only a_1
    assert layout.shares["m_0"] == layout.shares["u_0"] == 0.5
    assert layout.shares["m_1"] == layout.shares["a_0"] == 1.0


def test_zone_reading_adds_upstream_queues_with_their_share(chain) -> None:
    layout = detection_layout(chain, 150.0)
    raw = {
        "a_0": (100.0, 6.0, 40.0, 8.0),
        "a_1": (0.0, 0.0, 0.0, 0.0),
        "m_0": (50.0, 4.0, 30.0, 6.0),
        "m_1": (0.0, 0.0, 0.0, 0.0),
        "u_0": (0.0, 2.0, 10.0, 4.0),
        "b_0": (10.0, 1.0, 5.0, 1.0),
    }
    occupancy, halting, jam, vehicles = layout.combine("a_0", raw)
    assert halting == pytest.approx(6 + 4 / 2 + 2 / 2)
    assert vehicles == pytest.approx(8 + 6 / 2 + 4 / 2)
    assert jam == pytest.approx(40 + 30 / 2 + 10 / 2)
    # length-weighted over 40 + 60 + 50 m
    assert occupancy == pytest.approx((100 * 40 + 50 * 60) / 150)
    assert layout.combine("b_0", raw) == (10.0, 1.0, 5.0, 1.0)


def movement(mid: str, lanes: tuple[str, ...], queue: float, down: float = 0.0):
    return MovementObservation(mid, mid[-1], lanes, 0.0, queue, 0.0, down)


def shared_lane_junction(phase_age: float = 30.0) -> JunctionObservation:
    # E1's one lane carries through, left and right; P1 serves all three, P2 serves E2-s.
    moves = (
        movement("E1-s", ("e1",), 6),
        movement("E1-l", ("e1",), 6),
        movement("E1-r", ("e1",), 6),
        movement("E2-s", ("e2a", "e2b"), 10),
    )
    return JunctionObservation(
        "J", 100.0, moves, (("E1-s", "E1-l", "E1-r"), ("E2-s",)), 0, phase_age, False
    )


def test_max_pressure_counts_a_shared_lane_once() -> None:
    # the 6 vehicles of lane e1 were counted three times (18 > 10): P1 kept the green
    decision = MaxPressure().decide(shared_lane_junction())
    assert decision.phase == 1, decision.rationale
    assert "P1 6" in decision.rationale and "P2 10" in decision.rationale


def test_sotl_counts_a_shared_lane_once() -> None:
    sotl = SOTL(theta=1.0, mu=10.0)
    obs = shared_lane_junction()
    sotl.decide(obs)
    # 6 vehicles on the green's one lane form a platoon of 6 (<= mu): the green is kept;
    # counted once per movement it was 18 and was cut
    again = JunctionObservation(obs.junction_id, 110.0, obs.movements, obs.phases, 0, 40.0, False)
    decision = sotl.decide(again)
    assert decision.phase == 0 and "platoon of 6" in decision.rationale


@needs_shared("ingolstadt21")
def test_ingolstadt21_junctions_see_their_whole_approaches() -> None:
    net = load_network(shared_config("ingolstadt21").parent / "ingolstadt21.net.xml")
    j = net.junctions["243641585"]
    # all four connections of 23166741#5 share signal index 0
    assert {"23166741#5-r", "23166741#5-s", "23166741#5-l"} <= {m.id for m in j.movements}
    layout = detection_layout(net, 150.0)
    short = [lane for lane in layout.zones if net.lanes[lane].length < 150]
    extended = [lane for lane in short if len(layout.zones[lane]) > 1]
    assert len(extended) > 0.8 * len(short)


@pytest.mark.slow
@needs_shared("ingolstadt21")
def test_same_seed_same_numbers_under_any_hash_seed(tmp_path: Path) -> None:
    import json
    import os
    import subprocess
    import sys

    # fractional shared-lane counts summed in a hash-dependent order once gave two results
    # for one seed (seen over a whole hour); this guards the short run against that kind
    summaries = []
    for hash_seed in ("1", "2"):
        out = tmp_path / f"hash{hash_seed}"
        subprocess.run(
            [
                sys.executable,
                "-m",
                "lalight.cli",
                "run",
                "--network",
                str(shared_config("ingolstadt21")),
                "--controller",
                "sotl",
                "--horizon",
                "900",
                "--seed",
                "1",
                "--out",
                str(out),
            ],
            check=True,
            capture_output=True,
            env={**os.environ, "PYTHONHASHSEED": hash_seed},
        )
        summary = json.loads((out / "summary.json").read_text())
        summaries.append({k: v for k, v in summary.items() if k != "wall_seconds"})
    assert summaries[0] == summaries[1]


def partial_green_network(tmp_path: Path, states: tuple[str, ...]):
    """Approach a (two through lanes, signal links 0 and 1) and approach b (link 2) at light c,
    with the given green states, each followed by a yellow."""
    phases = "".join(
        f'<phase duration="20" state="{s}"/><phase duration="3" state="{s.replace("G", "y")}"/>'
        for s in states
    )
    path = tmp_path / "partial.net.xml"
    path.write_text(f"""<?xml version="1.0"?>
<net>
  <edge id="a" from="n1" to="c"><lane id="a_0" index="0" length="200"/>
                                <lane id="a_1" index="1" length="200"/></edge>
  <edge id="b" from="n2" to="c"><lane id="b_0" index="0" length="200"/></edge>
  <edge id="x" from="c" to="n3"><lane id="x_0" index="0" length="100"/>
                                <lane id="x_1" index="1" length="100"/></edge>
  <edge id="y" from="c" to="n4"><lane id="y_0" index="0" length="100"/></edge>
  <tlLogic id="c" type="static" programID="0" offset="0">{phases}</tlLogic>
  <junction id="c" type="traffic_light"/>
  <connection from="a" to="x" fromLane="0" toLane="0" tl="c" linkIndex="0" dir="s"/>
  <connection from="a" to="x" fromLane="1" toLane="1" tl="c" linkIndex="1" dir="s"/>
  <connection from="b" to="y" fromLane="0" toLane="0" tl="c" linkIndex="2" dir="s"/>
</net>
""")
    return load_network(path).junctions["c"]


def test_a_phase_that_greens_some_lanes_of_a_movement_does_not_serve_it(tmp_path) -> None:
    """ingolstadt21's cluster_306484187 greens two of 104012170's four lanes in P3, and all
    four in P2. Credited to P3 as well, the movement's whole queue made P3 win, and a vehicle
    on lane 3 stood red for the hour under MaxPressure."""
    from server.perception_models import PhaseStructure
    from sumo_runtime.interlock import InterlockConfig

    junction = partial_green_network(tmp_path, ("GrG", "GGr"))
    assert [p.movements for p in junction.phases] == [("b-s",), ("a-s",)]
    assert [p.partly for p in junction.phases] == [("a-s",), ()]
    # the phase-structure tool says so, rather than leave a green lane unexplained
    text = PhaseStructure.of(junction, InterlockConfig(), "c").to_text()
    assert text.startswith("P1: b-s (some lanes of a-s too)\nP2: a-s\n"), text
    obs = JunctionObservation(
        junction_id="c",
        time=100.0,
        movements=(
            MovementObservation("a-s", "s", ("a_0", "a_1"), 40.0, 8.0, 600.0, 0.0),
            MovementObservation("b-s", "s", ("b_0",), 20.0, 3.0, 300.0, 0.0),
        ),
        phases=tuple(p.movements for p in junction.phases),
        current_phase=0,
        phase_age=30.0,
        in_transition=False,
    )
    assert MaxPressure().decide(obs).phase == 1  # the phase that greens all of a's lanes


def test_a_movement_no_phase_greens_whole_is_served_where_any_lane_is_green(tmp_path) -> None:
    junction = partial_green_network(tmp_path, ("GrG", "rGr"))
    assert [p.movements for p in junction.phases] == [("a-s", "b-s"), ("a-s",)]
    assert [p.partly for p in junction.phases] == [(), ()]


@needs_shared("ingolstadt21")
def test_a_give_way_left_turn_standing_is_served_by_the_phase_giving_it_right_of_way() -> None:
    # gneJ257: P1 (GGrrrrGg) lets -174800513-l turn only through gaps in 201238718#1-s;
    # P2 (rrrrrrGG) gives it the junction
    junction = load_network(shared_config("ingolstadt21").with_suffix(".net.xml")).junctions[
        "gneJ257"
    ]
    p1, p2 = junction.phases[0], junction.phases[1]
    assert "-174800513-l" in p1.movements and p1.yielding == ("-174800513-l",)
    assert p2.yielding == ()
    assert serving_phases("-174800513-l", junction.phases, standing=True) == [p2]
    assert serving_phases("-174800513-l", junction.phases) == [p1, p2]  # moving: either
    assert serving_phases("-174800513-s", junction.phases, standing=True) == [p1, p2]


def test_the_phase_structure_says_which_green_gives_way(tmp_path) -> None:
    from server.perception_models import PhaseStructure
    from sumo_runtime.interlock import InterlockConfig

    # P1 gives b-s a give-way green (g) beside a-s; P2 gives b-s the junction
    junction = partial_green_network(tmp_path, ("GGg", "rrG"))
    assert [p.yielding for p in junction.phases] == [("b-s",), ()]
    text = PhaseStructure.of(junction, InterlockConfig(), "c").to_text()
    assert text.startswith("P1: a-s + b-s (b-s giving way)\nP2: b-s\n"), text
