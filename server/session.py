"""The server's hold on its one simulation: serialized, cancellation-safe calls."""

from __future__ import annotations

import functools
import logging
import shutil
import tempfile
import xml.etree.ElementTree as ET
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import replace
from pathlib import Path
from typing import TypeVar

import anyio

from advisors import check_advisor
from sumo_runtime.network_model import NetworkError, NetworkModel
from sumo_runtime.run_setup import PreparedRun, prepare_run
from sumo_runtime.run_spec import RunSpec, RunSpecError
from sumo_runtime.scenarios import bundled_names
from sumo_runtime.simulation import SimulationError
from sumo_runtime.simulation_thread import SimulationThread, release_memory
from sumo_runtime.sources import network_name, resolve_network

from .client_labels import ClientLabels
from .control_models import ScenarioLoaded
from .errors import UserError
from .live_run import LiveRun
from .settings import ServerSettings

T = TypeVar("T")
MAX_THREADS = 32  # simulation threads one server keeps (``Session._next_thread``)
TEMP_PREFIX = "lalight-serve-"  # SUMO's outputs when the server was given no --out
log = logging.getLogger("lalight.server")


def check_network(spec: RunSpec, advisors: Iterable[str]) -> NetworkModel:
    """The network of ``spec``, once ``advisors`` are known to run on it; nothing touches the
    running simulation."""
    try:
        network = resolve_network(spec.network, list(spec.routes)).model(spec.phases, spec.timing)
        for name in advisors:
            check_advisor(name, network)
    except (NetworkError, ValueError) as exc:
        raise UserError(str(exc)) from None
    return network


def prepare(spec: RunSpec, settings: ServerSettings) -> PreparedRun:
    """Everything a run needs before SUMO starts; any mistake surfaces here, while the
    current run is still untouched."""
    network = check_network(spec, (settings.autopilot, settings.default_advisor))
    out = settings.out_dir or Path(tempfile.mkdtemp(prefix=TEMP_PREFIX))
    try:
        return prepare_run(spec, out, network=network)
    except (NetworkError, ValueError, OSError, ET.ParseError) as exc:
        if settings.out_dir is None:
            shutil.rmtree(out, ignore_errors=True)
        raise UserError(f"cannot prepare {spec.network}/{spec.scenario}: {exc}") from None


class Session:
    """Owns the current ``LiveRun``. Calls into it run one at a time (an async lock) and are
    shielded from cancellation, so a cancelled request never leaves SUMO half-stepped.

    Every call runs on the current run's own thread (``SimulationThread``: a reloaded
    scenario repeats a fresh process's run), so the event loop keeps serving other requests.
    """

    def __init__(self, spec: RunSpec, settings: ServerSettings | None = None):
        self.served = spec  # what the server was started with; load_scenario may return to it
        self.spec = spec
        self.settings = settings or ServerSettings()
        self.run: LiveRun | None = None
        # called with each new run before any tool sees it (tests attach safety monitors)
        self.on_load: list[Callable[[LiveRun], None]] = []
        self.clients = ClientLabels()  # a name per MCP session, kept over reloads
        self._lock = anyio.Lock()
        self._thread = SimulationThread()  # the current run's
        self._threads: deque[SimulationThread] = deque([self._thread])  # oldest first
        self._reused = False  # whether a load has reused a thread (said once)

    async def call(self, fn: Callable[..., T], *args: object) -> T:
        """``fn(*args)`` on the current run's thread."""
        with anyio.CancelScope(shield=True):
            async with self._lock:
                return await self._thread.run_async(functools.partial(fn, *args))

    def current(self) -> LiveRun:
        if self.run is None:
            raise UserError("no scenario is loaded; call load_scenario first")
        return self.run

    def load_scenario(
        self, network: str | None, scenario: str, seed: int, horizon: float | None
    ) -> ScenarioLoaded:
        """The load_scenario tool: a bundled network or the served one (by its path or its
        name, as runs report it), with a new scenario, seed and horizon; the served network
        and horizon unless others are given (runs on the current run's thread via ``call``)."""
        served = self.served.network
        bundled = bundled_names()
        name = network_name(served)  # it names the served network unless a bundled one has it
        if network is None or (network == name and name not in bundled):
            network = served
        if network not in {*bundled, served}:
            valid = sorted({*bundled, name})
            if served != name:
                valid.append(served)
            shown = network if len(network) <= 60 else network[:60] + "..."
            raise UserError(f"network {shown!r} is not available; valid: {', '.join(valid)}")
        routes = self.served.routes if network == served else ()
        run = self.load(
            network=network,
            routes=routes,
            scenario=scenario,
            seed=seed,
            horizon=self.served.horizon if horizon is None else horizon,
        )
        return run.describe()

    def load(self, **changes: object) -> LiveRun:
        """Replace the current run (runs on the current run's thread via ``call``)."""
        try:
            spec = replace(self.spec, **changes) if changes else self.spec
        except RunSpecError as exc:
            raise UserError(str(exc)) from None
        prepared = prepare(spec, self.settings)  # a bad request leaves the current run as is
        self.close()
        thread = self._next_thread()
        try:
            self.run = thread.run(lambda: LiveRun(prepared, self.settings))
            self._thread = thread
        except SimulationError as exc:
            if self.settings.out_dir is None:
                shutil.rmtree(prepared.out_dir, ignore_errors=True)
            raise UserError(f"{exc}; no scenario is loaded now") from None
        self.spec = spec
        for hook in self.on_load:
            hook(self.run)
        log.info("loaded %s/%s seed %s", spec.network, spec.scenario, spec.seed)
        return self.run

    def _next_thread(self) -> SimulationThread:
        """A thread, and so a memory arena, SUMO has not used (``SimulationThread``); after
        MAX_THREADS of them, the one idle longest: a server reloaded thousands of times must
        not keep thousands of threads and arenas. Runs on a reused arena may differ from a
        fresh process's figures (SUMO orders some objects by address); the log says so."""
        if len(self._threads) < MAX_THREADS:
            thread = SimulationThread()
        else:
            if not self._reused:
                self._reused = True
                log.warning(
                    "more than %d runs loaded: from now on each reuses a thread and memory of "
                    "an earlier one, and its figures may differ from a fresh process's",
                    MAX_THREADS,
                )
            thread = self._threads.popleft()
            if thread is self._thread:  # a failed load left the current run's the oldest
                self._threads.append(thread)
                thread = self._threads.popleft()
        self._threads.append(thread)
        return thread

    def close(self) -> None:
        """End the current run; its outputs go too when they are in a temporary folder."""
        if self.run is not None:
            try:
                self.run.close()
            except SimulationError as exc:  # e.g. sumo-gui was closed: the run is over anyway
                log.warning("the run ended without its final metrics: %s", exc)
            release_memory()
            if self.settings.out_dir is None:
                shutil.rmtree(self.run.prepared.out_dir, ignore_errors=True)
            self.run = None
