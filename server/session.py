"""The server's hold on its one simulation: serialized, cancellation-safe calls."""

from __future__ import annotations

import functools
import logging
from collections.abc import Callable
from dataclasses import replace
from typing import TypeVar

import anyio
import anyio.to_thread

from .live_run import LiveRun, LoadOptions, UserError, validate_options

T = TypeVar("T")
log = logging.getLogger("lalight.server")


class Session:
    """Owns the current ``LiveRun``. Every call into it runs in a worker thread, one at a
    time, shielded from cancellation so a cancelled request never leaves SUMO half-stepped."""

    def __init__(self, options: LoadOptions):
        self.options = options
        self.run: LiveRun | None = None
        # called with each new run before any tool sees it (tests attach safety monitors)
        self.on_load: list[Callable[[LiveRun], None]] = []
        self._limiter = anyio.CapacityLimiter(1)

    async def call(self, fn: Callable[..., T], *args: object) -> T:
        with anyio.CancelScope(shield=True):
            return await anyio.to_thread.run_sync(
                functools.partial(fn, *args), limiter=self._limiter
            )

    def current(self) -> LiveRun:
        if self.run is None:
            raise UserError("no scenario is loaded; call load_scenario first")
        return self.run

    def load(self, **changes: object) -> LiveRun:
        """Replace the current run (runs in the worker thread via ``call``)."""
        options = replace(self.options, **changes) if changes else self.options
        validate_options(options)  # a bad request leaves the current run untouched
        if self.run is not None:
            self.run.close()
            self.run = None
        self.run = LiveRun(options)
        self.options = options
        for hook in self.on_load:
            hook(self.run)
        log.info("loaded %s/%s seed %s", options.network, options.scenario, options.seed)
        return self.run

    def close(self) -> None:
        if self.run is not None:
            self.run.close()
            self.run = None
