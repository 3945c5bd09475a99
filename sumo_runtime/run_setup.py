"""Everything a run needs before SUMO starts: network, demand, event schedule, files."""

from __future__ import annotations

import contextlib
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, replace
from pathlib import Path

from .demand import EMERGENCY_TYPE, Trip, emergency_trips, generate_trips, write_routes
from .errors import InputError
from .events import EventSchedule, build_schedule, needs_driven_edges, parse_scenario
from .network_model import NetworkModel
from .route_demand import check_routes, driven_edges, pick_emergency, read_vehicles
from .run_spec import RunSpec
from .scenarios import bundled_demand
from .simulation import Simulation
from .sources import NetworkSource, resolve_network

# every file a run, the agent or its report writes into an output folder
RUN_OUTPUTS = (
    "summary.json",
    "trace.jsonl",
    "tripinfo.xml",
    "events.json",
    "demand.rou.xml",
    "detectors.add.xml",
    "sumo.log",
    "server.log",  # the stderr of lalight agent's own server
    "phase_timeline.png",
    "queues.png",
    "emergency_passages.png",
)
SERVER_FOLDER = "sim"  # where lalight agent's own server writes its simulation's files


@dataclass
class PreparedRun:
    source: NetworkSource
    network: NetworkModel
    schedule: EventSchedule
    route_files: list[Path]
    out_dir: Path
    spec: RunSpec

    def simulation(self, gui: bool = False) -> Simulation:
        """The run's simulation, in libsumo or (``gui``) in sumo-gui over TraCI."""
        return Simulation(
            self.network,
            self.schedule,
            self.spec,
            self.route_files,
            self.out_dir,
            self.source.additional_files,
            self.source.begin,
            gui,
        )


def output_folder(text: str, flag: str = "--out") -> Path:
    """``text`` as a folder that exists and can be written (created if need be); ValueError
    says what is wrong with it."""
    if not text.strip():
        raise InputError(f"{flag} must name a folder, got {text!r}")
    path = Path(text)
    if path.exists() and not path.is_dir():
        raise InputError(f"{flag} {path} is a file, not a folder")
    blocker = next((p for p in path.parents if p.exists() and not p.is_dir()), None)
    if blocker is not None:
        raise InputError(f"{flag} {path} lies under {blocker}, which is a file, not a folder")
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()  # the one check that also holds for root
    except OSError as exc:
        raise InputError(f"{flag} {path} is not a writable folder: {exc.strerror or exc}") from None
    return path


def check_inputs(folder: Path, inputs: Iterable[Path] = ()) -> dict[Path, Path]:
    """What a run writes into ``folder`` (resolved path -> path); ValueError when one of
    ``inputs`` is such a file: the run would delete or overwrite what it reads."""
    folder = Path(folder)
    ours = {
        (base / name).resolve(): base / name
        for base in (folder, folder / SERVER_FOLDER)
        for name in RUN_OUTPUTS
    }
    for f in inputs:
        if Path(f).resolve() in ours:
            raise InputError(
                f"{f} is an output of a run into {folder}, which a new run there replaces: "
                "copy it elsewhere or choose another --out"
            )
    return ours


def clear_outputs(folder: Path, inputs: Iterable[Path] = ()) -> None:
    """Remove what an earlier run wrote into ``folder`` (and its ``sim`` folder), so a rerun,
    even one that fails, never leaves an old summary beside new events. ValueError when one of
    ``inputs`` is such a file: the run would delete or overwrite what it reads. Not for a
    folder a simulation is running in (SUMO still writes its files)."""
    ours = check_inputs(folder, inputs)
    for path in ours.values():
        path.unlink(missing_ok=True)
    with contextlib.suppress(OSError):  # kept when it holds files of its own
        (Path(folder) / SERVER_FOLDER).rmdir()


def check_run(spec: RunSpec) -> NetworkModel:
    """The spec's network, once it and its own demand are known to be usable: what
    ``prepare_run`` would refuse (a network, a route file, a scenario) refused here, before
    an output folder is touched. Writes nothing."""
    parse_scenario(spec.scenario)
    source = resolve_network(spec.network, list(spec.routes))
    model = source.model(spec.phases, spec.timing)
    if source.bundled is None:
        check_routes(list(source.route_files), model, source.additional_files)
    return model


def prepare_run(
    spec: RunSpec, out_dir: Path, demand_scale: float = 1.0, network: NetworkModel | None = None
) -> PreparedRun:
    """``demand_scale`` multiplies the bundled demand (RL training varies it); ``network``:
    the spec's network already parsed (``NetworkSource.model``), else it is parsed here."""
    seed = spec.seed
    source = resolve_network(spec.network, list(spec.routes))
    model = network or source.model(spec.phases, spec.timing)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    own_routes = list(source.route_files)
    driven = None
    defined: dict[str, dict[str, str]] = {}
    if source.bundled is not None:
        demand = replace(bundled_demand(model, source.bundled), scale=demand_scale)
        base = generate_trips(demand, seed)
        emv = emergency_trips(demand, len(base), seed)
    else:
        defined = check_routes(own_routes, model, source.additional_files)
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
        if needs_driven_edges(spec.scenario):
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
        write_routes(generated, [], defined)
        route_files = [generated, *own_routes]
    schedule.write(out_dir / "events.json")
    return PreparedRun(source, model, schedule, route_files, out_dir, spec)
