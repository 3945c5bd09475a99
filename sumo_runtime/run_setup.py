"""Everything a run needs before SUMO starts: network, demand, event schedule, files."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from pathlib import Path

from .demand import emergency_trips, generate_trips, write_routes
from .events import EventSchedule, build_schedule, parse_scenario
from .network_model import NetworkModel, load_network
from .scenarios import bundled_demand, generic_demand
from .simulation import Simulation, SimulationConfig
from .sources import NetworkSource, resolve_network


@dataclass
class PreparedRun:
    source: NetworkSource
    network: NetworkModel
    schedule: EventSchedule
    route_files: list[Path]
    out_dir: Path
    config: SimulationConfig

    def simulation(self) -> Simulation:
        return Simulation(
            self.network,
            self.schedule,
            self.config,
            self.route_files,
            self.out_dir,
            self.source.additional_files,
            self.source.begin,
        )


def _flow_count(el: ET.Element) -> float:
    """Vehicles a <flow> emits, from whichever of its rate attributes it uses."""
    if el.get("number"):
        return float(el.get("number", "0"))
    span = float(el.get("end", "3600")) - float(el.get("begin", "0"))
    for key, per_second in (("vehsPerHour", 1 / 3600), ("perHour", 1 / 3600)):
        if el.get(key):
            return span * float(el.get(key, "0")) * per_second
    if el.get("period"):
        return span / max(float(el.get("period", "1").removeprefix("exp(").rstrip(")")), 1e-9)
    if el.get("probability"):
        return span * float(el.get("probability", "0"))
    return 0.0


def count_route_vehicles(paths: list[Path]) -> int:
    """Vehicles in a user's route files: vehicles, trips and what flows emit."""
    count = 0.0
    for p in paths:
        for _, el in ET.iterparse(p):
            if el.tag in ("vehicle", "trip"):
                count += 1
            elif el.tag == "flow":
                count += _flow_count(el)
            el.clear()
    return round(count)


def prepare_run(
    network: str,
    scenario: str,
    seed: int,
    out_dir: Path,
    config: SimulationConfig,
    routes: list[str] | None = None,
    demand_scale: float = 1.0,
) -> PreparedRun:
    """``demand_scale`` multiplies the bundled demand (RL training varies it)."""
    parse_scenario(scenario)  # fail on a bad scenario before touching any file
    source = resolve_network(network, routes)
    model = load_network(source.net_file)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    route_files = list(source.route_files)
    if source.bundled is not None:
        spec = replace(bundled_demand(model, source.bundled), scale=demand_scale)
        base = generate_trips(spec, seed)
        base_count = len(base)
    else:
        spec = generic_demand(model)
        base = []
        base_count = count_route_vehicles(route_files)
    emv = emergency_trips(spec, base_count, seed)
    schedule = build_schedule(model, scenario, seed, config.horizon, emv)
    trips = base + schedule.emergency_vehicles
    if source.begin:
        trips = [replace(t, depart=t.depart + int(source.begin)) for t in trips]
    generated = out_dir / "demand.rou.xml"
    write_routes(generated, trips)
    route_files.append(generated)
    schedule.write(out_dir / "events.json")
    return PreparedRun(source, model, schedule, route_files, out_dir, config)
