"""Resolving what the user names as a network into files: a bundled name, a .sumocfg,
or a .net.xml plus route files."""

from __future__ import annotations

import hashlib
import xml.etree.ElementTree as ET
from dataclasses import dataclass, replace
from functools import lru_cache
from pathlib import Path

from .conflicts import load_conflicts
from .network_file import load_network
from .network_model import NetworkError, NetworkModel
from .phase_pairs import with_pair_phases
from .scenarios import BUNDLED, TRAINING, BundledNetwork, bundled_names


@dataclass(frozen=True)
class NetworkSource:
    label: str  # network_name of what the user named
    net_file: Path
    route_files: tuple[Path, ...] = ()  # the network's own demand (not for bundled ones)
    additional_files: tuple[Path, ...] = ()
    begin: float = 0.0
    bundled: BundledNetwork | None = None

    def model(self, phases: str = "program", timing: str = "default") -> NetworkModel:
        """The network, parsed, under this source's name; ``phases`` "pairs": with the
        conflict-free phase set (``sumo_runtime.phase_pairs``) instead of the programs'.
        ``timing`` names the run's timing in the model's ``regime``."""
        network = load_network(self.net_file, self.label)
        if phases == "pairs":
            network = with_pair_phases(network, load_conflicts(self.net_file))
        regime = "+".join(x for x in (timing, phases) if x not in ("default", "program"))
        return replace(network, regime=regime)

    def files(self) -> tuple[Path, ...]:
        """Every file the run reads."""
        return (self.net_file, *self.route_files, *self.additional_files)


def network_name(network: str) -> str:
    """The name of the network a user names: a bundled network's own, else the file's name
    without .sumocfg or .net.xml (runs report it; a baseline's weights are kept under it)."""
    name = Path(network).name
    for suffix in (".sumocfg", ".net.xml"):
        if name.endswith(suffix):
            return name[: -len(suffix)]
    return network


def _valid() -> str:
    return f"a bundled network ({', '.join(bundled_names())}), a .sumocfg file, or a .net.xml file"


def resolve_network(network: str, routes: list[str] | None = None) -> NetworkSource:
    routes = routes or []
    if network in BUNDLED or network in TRAINING:
        if routes:
            raise NetworkError(f"--routes is only for a .net.xml network, not for {network!r}")
        spec = BUNDLED.get(network) or TRAINING[network]
        return NetworkSource(network, spec.net_file, bundled=spec)
    path = Path(network)
    if path.suffix == ".sumocfg":
        if routes:
            raise NetworkError("--routes is only for a .net.xml network; a .sumocfg names its own")
        return _from_sumocfg(path)
    if path.name.endswith(".net.xml"):
        if not path.is_file():
            raise NetworkError(f"network file not found: {path}")
        if not routes:
            raise NetworkError(f"{path} needs demand: pass --routes FILE[,FILE...] with it")
        files = tuple(Path(r) for r in routes)
        for f in files:
            if not f.is_file():
                raise NetworkError(f"route file not found: {f}")
        return NetworkSource(network_name(network), path, files)
    raise NetworkError(f"unknown network {network!r}; valid: {_valid()}")


def _from_sumocfg(path: Path) -> NetworkSource:
    if not path.is_file():
        raise NetworkError(f"configuration file not found: {path}")
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as exc:
        raise NetworkError(f"{path} is not readable XML: {exc}") from None

    def values(key: str) -> list[str]:
        out = []
        for el in root.iter(key):
            out.extend(v for v in el.get("value", "").replace(",", " ").split() if v)
        return out

    base = path.parent
    nets = values("net-file")
    if not nets:
        raise NetworkError(f"{path} names no <net-file>")
    begin = values("begin")
    try:
        start = float(begin[0]) if begin else 0.0
    except ValueError:
        raise NetworkError(
            f"{path}: <begin> must be a number of seconds, got {begin[0]!r}"
        ) from None
    source = NetworkSource(
        label=network_name(str(path)),
        net_file=base / nets[0],
        route_files=tuple(base / r for r in values("route-files")),
        additional_files=tuple(base / a for a in values("additional-files")),
        begin=start,
    )
    named = [
        ("network", source.net_file),
        *(("route", f) for f in source.route_files),
        *(("additional", f) for f in source.additional_files),
    ]
    for kind, f in named:
        if not f.is_file():
            raise NetworkError(f"{path} names {kind} file {f}, which does not exist")
    return source


def file_sha256(path: Path) -> str:
    """The file's SHA-256, which records of weights and calibrations keep to name the very
    network file they were made on (computed once per file version)."""
    stat = path.stat()
    return _sha256(str(path.resolve()), stat.st_mtime_ns, stat.st_size)


@lru_cache(maxsize=16)
def _sha256(path: str, mtime_ns: int, size: int) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()
