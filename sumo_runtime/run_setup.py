"""Everything a run needs before SUMO starts: network, demand, event schedule, files."""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

from .demand import EMERGENCY_TYPE, Trip, emergency_trips, generate_trips, write_routes
from .events import EventSchedule, build_schedule, parse_scenario
from .network_model import NetworkModel, load_network
from .route_demand import driven_edges, pick_emergency, read_vehicles
from .run_spec import RunSpec
from .scenarios import bundled_demand
from .simulation import Simulation
from .sources import NetworkSource, resolve_network


@dataclass
class PreparedRun:
    source: NetworkSource
    network: NetworkModel
    schedule: EventSchedule
    route_files: list[Path]
    out_dir: Path
    spec: RunSpec

    def simulation(self, repeatable: bool = True) -> Simulation:
        """``repeatable=False``: see ``Simulation`` (for numbers nobody reports)."""
        return Simulation(
            self.network,
            self.schedule,
            self.spec,
            self.route_files,
            self.out_dir,
            self.source.additional_files,
            self.source.begin,
            repeatable,
        )


def prepare_run(spec: RunSpec, out_dir: Path, demand_scale: float = 1.0) -> PreparedRun:
    """``demand_scale`` multiplies the bundled demand (RL training varies it)."""
    seed = spec.seed
    kinds = parse_scenario(spec.scenario)
    source = resolve_network(spec.network, list(spec.routes))
    model = load_network(source.net_file)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    own_routes = list(source.route_files)
    driven = None
    if source.bundled is not None:
        demand = replace(bundled_demand(model, source.bundled), scale=demand_scale)
        base = generate_trips(demand, seed)
        emv = emergency_trips(demand, len(base), seed)
    else:
        vehicles = read_vehicles(own_routes)
        base = []
        emv = [
            Trip(
                v.id,
                round(v.depart - source.begin),
                v.origin,
                v.destination,
                EMERGENCY_TYPE,
                converted_from=v.vtype,
            )
            for v in pick_emergency(vehicles, source.begin, spec.horizon, seed)
        ]
        if kinds & {"rbi", "so"}:
            driven = driven_edges(source.net_file, own_routes, vehicles)
    schedule = build_schedule(model, spec.scenario, seed, spec.horizon, emv, driven)
    generated = out_dir / "demand.rou.xml"
    if source.bundled is not None:
        trips = base + schedule.emergency_vehicles
        if source.begin:
            trips = [replace(t, depart=t.depart + int(source.begin)) for t in trips]
        write_routes(generated, trips)
        route_files = [*own_routes, generated]
    else:
        # the vTypes only, first; the emergency vehicles are converted when they depart
        write_routes(generated, [])
        route_files = [generated, *own_routes]
    schedule.write(out_dir / "events.json")
    return PreparedRun(source, model, schedule, route_files, out_dir, spec)
