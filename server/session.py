"""The server's hold on its one simulation: serialized, cancellation-safe calls."""

from __future__ import annotations

import functools
import logging
from collections.abc import Callable
from dataclasses import replace
from typing import TypeVar

import anyio
import anyio.to_thread

from sumo_runtime.run_spec import RunSpec, RunSpecError

from .live_run import LiveRun, UserError, prepare
from .settings import ServerSettings

T = TypeVar("T")
log = logging.getLogger("lalight.server")


class Session:
    """Owns the current ``LiveRun``. Calls into it run one at a time (an async lock) and are
    shielded from cancellation, so a cancelled request never leaves SUMO half-stepped.

    Slow calls (stepping, loading) run in a worker thread so the event loop keeps serving
    other requests; quick reads run inline, which saves a thread hop on every tool call.
    """

    def __init__(self, spec: RunSpec, settings: ServerSettings | None = None):
        self.spec = spec
        self.settings = settings or ServerSettings()
        self.run: LiveRun | None = None
        # called with each new run before any tool sees it (tests attach safety monitors)
        self.on_load: list[Callable[[LiveRun], None]] = []
        self._lock = anyio.Lock()

    async def call(self, fn: Callable[..., T], *args: object) -> T:
        """Run a slow call in a worker thread."""
        with anyio.CancelScope(shield=True):
            async with self._lock:
                return await anyio.to_thread.run_sync(functools.partial(fn, *args))

    async def call_inline(self, fn: Callable[..., T], *args: object) -> T:
        """Run a quick call (microseconds of SUMO work) in the event loop thread."""
        with anyio.CancelScope(shield=True):
            async with self._lock:
                return fn(*args)

    def current(self) -> LiveRun:
        if self.run is None:
            raise UserError("no scenario is loaded; call load_scenario first")
        return self.run

    def load(self, **changes: object) -> LiveRun:
        """Replace the current run (runs in the worker thread via ``call``)."""
        try:
            spec = replace(self.spec, **changes) if changes else self.spec
        except RunSpecError as exc:
            raise UserError(str(exc)) from None
        prepared = prepare(spec, self.settings)  # a bad request leaves the current run as is
        if self.run is not None:
            self.run.close()
            self.run = None
        self.run = LiveRun(spec, self.settings, prepared)
        self.spec = spec
        for hook in self.on_load:
            hook(self.run)
        log.info("loaded %s/%s seed %s", spec.network, spec.scenario, spec.seed)
        return self.run

    def close(self) -> None:
        if self.run is not None:
            self.run.close()
            self.run = None
