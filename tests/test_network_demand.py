"""A network's own demand: emergency vehicles converted from it, events on driven approaches."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from sumo_runtime.events import roadblocks, sensor_outages
from sumo_runtime.network_file import load_network
from sumo_runtime.route_demand import pick_emergency, read_vehicles
from sumo_runtime.run_setup import prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.scenarios import BUNDLED

from .conftest import needs_shared, shared_config

ROUTES = """<routes>
  <vType id="car" vClass="passenger"/>
  <vType id="lorry" vClass="truck"/>
  <route id="r1" edges="E1 -E3"/>
  {vehicles}
</routes>
"""


def route_file(tmp_path: Path, count: int = 400) -> Path:
    rows = []
    for k in range(count):
        kind = k % 4
        if kind == 0:
            rows.append(f'<vehicle id="v{k}" type="car" depart="{k * 9}" route="r1"/>')
        elif kind == 1:
            rows.append(f'<trip id="t{k}" depart="{k * 9}" from="E2" to="-E4"/>')
        elif kind == 2:
            rows.append(f'<vehicle id="l{k}" type="lorry" depart="{k * 9}" route="r1"/>')
        else:
            rows.append(
                f'<vehicle id="w{k}" type="car" depart="{k * 9}"><route edges="E4 -E2"/></vehicle>'
            )
    rows.append('<vehicle id="late" type="car" depart="triggered" route="r1"/>')
    path = tmp_path / "own.rou.xml"
    path.write_text(ROUTES.format(vehicles="\n  ".join(rows)))
    return path


def test_own_vehicles_are_read_with_class_and_route(tmp_path: Path) -> None:
    vehicles = {v.id: v for v in read_vehicles([route_file(tmp_path)])}
    assert "late" not in vehicles  # no numeric departure
    assert vehicles["v0"].edges == ("E1", "-E3") and vehicles["v0"].vclass == "passenger"
    assert vehicles["t1"].origin == "E2" and vehicles["t1"].edges == ()
    assert vehicles["l2"].vclass == "truck"
    assert vehicles["w3"].destination == "-E2"


def test_one_percent_of_the_cars_are_picked_spread_over_the_hour(tmp_path: Path) -> None:
    vehicles = read_vehicles([route_file(tmp_path)])
    picked = pick_emergency(vehicles, 0.0, 3600.0, seed=1)
    assert len(picked) == 4  # 1% of the 400 departing in the hour
    assert all(v.vclass == "passenger" for v in picked)  # never a lorry made an ambulance
    quarters = {int(v.depart // 900) for v in picked}
    assert quarters == {0, 1, 2, 3}
    assert picked == pick_emergency(vehicles, 0.0, 3600.0, seed=1)
    assert picked != pick_emergency(vehicles, 0.0, 3600.0, seed=2)
    assert len(pick_emergency(vehicles, 0.0, 1800.0, seed=1)) == 2  # 200 depart in 30 min


def test_events_only_on_driven_approaches() -> None:
    net = load_network(BUNDLED["four_way"].net_file)
    for seed in (1, 2, 3):
        for inc in roadblocks(net, seed, 3600.0, driven={"E1", "E3"}):
            assert inc.edge in ("E1", "E3")
        assert {o.edge for o in sensor_outages(net, seed, 3600.0, driven={"E2"})} <= {"E2"}
    # where every approach is driven the schedules are what they were without the restriction
    every = {e for j in net.junctions.values() for e in j.incoming_edges}
    assert roadblocks(net, 1, 3600.0, every) == roadblocks(net, 1, 3600.0)
    assert sensor_outages(net, 1, 3600.0, every) == sensor_outages(net, 1, 3600.0)


@pytest.mark.slow
@needs_shared("ingolstadt21")
def test_ingolstadt21_emergency_vehicles_are_its_own(tmp_path: Path) -> None:
    prepared = prepare_run(
        RunSpec(network=str(shared_config("ingolstadt21")), scenario="emv+rbi", horizon=600),
        tmp_path,
    )
    events = json.loads((tmp_path / "events.json").read_text())
    own = {v.id: v for v in read_vehicles(list(prepared.source.route_files))}
    converted = events["emergency_vehicles"]
    assert converted and all(e["id"] in own for e in converted)
    assert all(e["converted_from"] == own[e["id"]].vtype for e in converted)
    # no made-up trip: the generated file holds the vTypes only
    assert not ET.parse(tmp_path / "demand.rou.xml").getroot().findall("trip")
    net = prepared.network
    for inc in prepared.schedule.incidents:  # never a whole approach, sidewalks aside
        cars = [
            lane
            for lane in net.edge_lanes[inc.edge]
            if lane in net.junctions[inc.junction].incoming_lanes
        ]
        assert 0 < len(inc.lanes) < len(cars)


@pytest.mark.slow
@needs_shared("ingolstadt21")
def test_emergency_vehicles_are_seen_on_the_whole_approach(tmp_path: Path) -> None:
    from sumo_runtime.situation import junction_situation

    prepared = prepare_run(
        RunSpec(network=str(shared_config("ingolstadt21")), scenario="emv", horizon=900), tmp_path
    )
    net = prepared.network
    links = net.links_from_lights(150.0)  # the detector length
    upstream, before = [], []
    with prepared.simulation() as sim:
        while not sim.done:
            sim.step(5)
            for jid, junction in net.junctions.items():
                for e in junction_situation(sim, jid).emergency:
                    assert e.movement is None or e.movement in {m.id for m in junction.movements}
                    stop_edge = {m.id: m.edge for m in junction.movements}.get(e.movement)
                    if e.via is not None:  # at the light before, over a short link to this one
                        assert links[jid][stop_edge] == e.via and e.distance <= 150.0
                        assert e.lane in sim.zone_lanes[e.via]
                        before.append(e.vehicle)
                    if stop_edge and e.distance > max(
                        net.lanes[lane].length for lane in net.edge_lanes[stop_edge]
                    ):
                        upstream.append(e.vehicle)
    # on this map most stop-line edges are short: vehicles are seen before they reach them
    assert upstream
    assert before


def test_only_driven_routes_must_be_connected_and_demand_may_be_in_additional_files(
    tmp_path: Path,
) -> None:
    from sumo_runtime.network_model import NetworkError
    from sumo_runtime.route_demand import check_routes

    network = load_network(BUNDLED["four_way"].net_file)
    dead = '<route id="dead" edges="-E3 E3"/>'  # four_way has no U-turn
    unused = tmp_path / "unused.rou.xml"
    unused.write_text(f'<routes>{dead}<trip id="t" depart="0" from="E1" to="-E3"/></routes>')
    check_routes([unused], network)  # SUMO never drives a route no vehicle names
    driven = tmp_path / "driven.rou.xml"
    driven.write_text(f'<routes>{dead}<vehicle id="v" depart="0" route="dead"/></routes>')
    with pytest.raises(NetworkError, match="route 'dead' goes from edge '-E3' to edge 'E3'"):
        check_routes([driven], network)
    only_types = tmp_path / "types.rou.xml"
    only_types.write_text('<routes><vType id="car"/></routes>')
    flows = tmp_path / "flows.add.xml"
    flows.write_text(
        '<additional><flow id="f" begin="0" end="60" number="3" from="E1" to="-E3"/></additional>'
    )
    check_routes([only_types], network, [flows])  # the demand is in an additional file
    with pytest.raises(NetworkError, match="has no <vehicle>, <trip> or <flow>"):
        check_routes([only_types], network)
