from __future__ import annotations

from pathlib import Path

import pytest

from sumo_runtime.network_file import load_network
from sumo_runtime.network_model import NetworkError
from sumo_runtime.scenarios import BUNDLED, TRAINING
from sumo_runtime.scenarios.network_generator import generate_all

from .conftest import COLOGNE1, needs_cologne1

HAND_MADE = """<?xml version="1.0"?>
<net>
  <edge id="a" from="n1" to="c"><lane id="a_0" index="0" length="200"/></edge>
  <edge id="b" from="n2" to="c"><lane id="b_0" index="0" length="120"/>
                                <lane id="b_1" index="1" length="120"/></edge>
  <edge id="x" from="c" to="n3"><lane id="x_0" index="0" length="100"/></edge>
  <edge id="y" from="c" to="n4"><lane id="y_0" index="0" length="100"/></edge>
  <edge id=":c_0" function="internal"><lane id=":c_0_0" index="0" length="5"/></edge>
  <tlLogic id="c" type="static" programID="0" offset="0">
    <phase duration="20" state="GGrg"/>
    <phase duration="3" state="yyrg"/>
    <phase duration="15" state="rrGg"/>
    <phase duration="3" state="rryg"/>
  </tlLogic>
  <junction id="c" type="traffic_light"/>
  <connection from="a" to="x" fromLane="0" toLane="0" tl="c" linkIndex="0" dir="s"/>
  <connection from="a" to="y" fromLane="0" toLane="0" tl="c" linkIndex="1" dir="L"/>
  <connection from="b" to="y" fromLane="1" toLane="0" tl="c" linkIndex="2" dir="s"/>
  <connection from="b" to="x" fromLane="0" toLane="0" tl="c" linkIndex="3" dir="r"/>
  <connection from=":c_0" to="x" fromLane="0" toLane="0" dir="s"/>
</net>
"""


def test_hand_made_network_derivation(tmp_path: Path) -> None:
    path = tmp_path / "hand.net.xml"
    path.write_text(HAND_MADE)
    j = load_network(path).junctions["c"]
    assert [m.id for m in j.movements] == ["a-s", "a-l", "b-s", "b-r"]
    assert j.movement("a-l").out_edges == ("y",)  # partial left L counts as l
    assert j.movement("b-s").lanes == ("b_1",)
    # link 3 is green in every state: a permissive movement, not a phase
    assert j.permissive == ("b-r",)
    assert [p.movements for p in j.phases] == [("a-s", "a-l"), ("b-s",)]
    assert [p.duration for p in j.phases] == [20.0, 15.0]
    assert [p.label for p in j.phases] == ["P1", "P2"]


def test_four_way_matches_the_paper_layout() -> None:
    j = load_network(BUNDLED["four_way"].net_file).junctions["J"]
    assert [p.movements for p in j.phases] == [
        ("E1-s", "E3-s"),
        ("E1-l", "E3-l"),
        ("E2-s", "E4-s"),
        ("E2-l", "E4-l"),
    ]
    for edge in ("E1", "E2", "E3", "E4"):
        assert len(load_network(BUNDLED["four_way"].net_file).edge_lanes[edge]) == 3
        assert len(j.movement(f"{edge}-s").lanes) == 2
        assert len(j.movement(f"{edge}-l").lanes) == 1
    assert set(j.permissive) == {"E1-r", "E2-r", "E3-r", "E4-r"}


def test_three_way_and_shanghai_structure() -> None:
    three = load_network(BUNDLED["three_way"].net_file)
    (j,) = three.junctions.values()
    assert len(j.incoming_edges) == 3 and len(j.phases) == 3
    assert all(len(three.edge_lanes[e]) == 3 for e in j.incoming_edges)
    grid = load_network(BUNDLED["shanghai"].net_file)
    arms = sorted(len(j.incoming_edges) for j in grid.junctions.values())
    assert arms.count(4) == 12 and arms.count(3) == 6
    lanes = {len(grid.edge_lanes[e]) for j in grid.junctions.values() for e in j.incoming_edges}
    assert lanes == {2, 3}
    # detection needs 150 m plus storage on the isolated junctions
    assert min(three.lanes[lane].length for lane in j.incoming_lanes) >= 280


@pytest.mark.slow
def test_generator_regenerates_committed_networks_identically(tmp_path: Path) -> None:
    generate_all(tmp_path)
    for name, spec in BUNDLED.items():
        assert (tmp_path / name / f"{name}.net.xml").read_bytes() == spec.net_file.read_bytes()
    for name, spec in TRAINING.items():
        made = tmp_path / "training" / name / f"{name}.net.xml"
        assert made.read_bytes() == spec.net_file.read_bytes()


@needs_cologne1
def test_cologne1_loads_unmodified() -> None:
    net = load_network(COLOGNE1 / "cologne1.net.xml")
    (j,) = net.junctions.values()
    assert j.id == "GS_cluster_357187_359543"
    assert len(j.incoming_edges) == 4
    assert len(j.phases) == 4
    assert {m.direction for m in j.movements} >= {"s", "l", "r"}
    # every non-permissive movement is served by at least one phase
    served = {m for p in j.phases for m in p.movements}
    assert served | set(j.permissive) == {m.id for m in j.movements}


def test_network_errors(tmp_path: Path) -> None:
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge id='a'")
    with pytest.raises(NetworkError, match="not readable"):
        load_network(bad)
    no_tls = tmp_path / "plain.net.xml"
    no_tls.write_text('<net><edge id="a" from="x" to="y"><lane id="a_0" length="9"/></edge></net>')
    with pytest.raises(NetworkError, match="no signalised junction"):
        load_network(no_tls)
    with pytest.raises(NetworkError, match="not found"):
        load_network(tmp_path / "missing.net.xml")
    wrong = tmp_path / "routes.net.xml"
    wrong.write_text("<routes/>")
    with pytest.raises(NetworkError, match="not a SUMO network"):
        load_network(wrong)


def test_links_from_lights_are_the_direct_links_no_longer_than_asked() -> None:
    grid = load_network(TRAINING["grid2x2"].net_file)  # four lights 200 m apart
    assert all(not links for links in grid.links_from_lights(150.0).values())
    links = grid.links_from_lights(250.0)
    assert links["J00"] == {"J10_J00": "J10", "J01_J00": "J01"}
    assert all(len(into) == 2 for into in links.values())
    for light, into in links.items():
        for edge, upstream in into.items():
            assert grid.edge_from[edge] == upstream and grid.edge_to[edge] == light
            assert grid.edge_length(edge) <= 250.0
    # the bundled maps have none within a detector's reach
    for name in ("four_way", "three_way", "shanghai"):
        net = load_network(BUNDLED[name].net_file)
        assert all(not links for links in net.links_from_lights(150.0).values())


def test_lights_without_a_green_phase_are_left_to_their_program_not_fatal(tmp_path, caplog):
    """netgenerate's corner lights (one all-green phase) made the whole network refused; they
    are left to their own program now, and named once."""
    import subprocess

    import sumo

    from sumo_runtime.network_file import load_network

    net = tmp_path / "g3.net.xml"
    netgenerate = str(Path(sumo.SUMO_HOME) / "bin" / "netgenerate")
    subprocess.run([netgenerate, "--grid", "--grid.number", "3", "--default-junction-type",
                    "traffic_light", "-o", str(net)], check=True, capture_output=True)  # fmt: skip
    model = load_network(net)
    corners = ("A0", "A2", "C0", "C2")
    assert model.left_to_program == corners
    assert not set(corners) & set(model.junctions) and len(model.junctions) == 5
    said = [r.getMessage() for r in caplog.records if "left to their own program" in r.message]
    assert said == [f"{net}: 4 light(s) left to their own program, whose programs have no "
                    "green phase to choose: A0, A2, C0, C2"]  # fmt: skip
