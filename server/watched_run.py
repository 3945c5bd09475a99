"""``lalight run --view``: a controller's run with the live view served beside it.

The run is the one ``lalight run`` makes (the same simulation, controller and numbers); a
web server in a thread of its own reads it between decision intervals, only when a page
asks, so with no page open the run pays nothing but an idle thread.
"""

from __future__ import annotations

import functools
import gc
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TypeVar

import anyio.to_thread
import uvicorn
from starlette.applications import Starlette
from starlette.routing import Route

from sumo_runtime.episode import Controller, Pace, check_interval
from sumo_runtime.metrics import Metrics
from sumo_runtime.run_setup import PreparedRun
from sumo_runtime.simulation import SUMO_LOCK

from .decision_log import LogEntry
from .http_transport import ViewGuard, listening_socket
from .live_run import LiveRun
from .settings import ServerSettings
from .view_routes import view_handlers

T = TypeVar("T")
HOST = "127.0.0.1"
START_SECONDS = 10.0


class WatchedRun:
    """The run as the view's routes read it: one call at a time, between decision intervals."""

    def __init__(self, run: LiveRun):
        self.run = run

    def current(self) -> LiveRun:
        return self.run

    async def call(self, fn: Callable[..., T], *args: object) -> T:
        return await anyio.to_thread.run_sync(self._locked, functools.partial(fn, *args))

    call_inline = call  # the run steps in another thread: even a quick read waits for it

    @staticmethod
    def _locked(fn: Callable[[], T]) -> T:
        with SUMO_LOCK:
            return fn()


def record_changes(run: LiveRun, controller: Controller, act: Callable[[], None]) -> None:
    """``act``, then every junction whose phase request changed goes into the run's log, with
    the controller's reason where it gives one."""
    sim = run.sim
    before = {jid: (il.phase, il.pending) for jid, il in sim.interlocks.items()}
    act()
    reasons: dict[str, str] = getattr(controller, "rationale", {})
    for jid, il in sim.interlocks.items():
        if (il.phase, il.pending) == before[jid]:
            continue
        target = il.phase if il.pending is None else il.pending
        status = "applied" if il.pending is None else "deferred"
        entry = LogEntry(
            sim.time, run.names.name[jid], controller.name, f"P{target + 1}", status,
            reasons.get(jid, ""),
        )  # fmt: skip
        run.log.record(entry)


@contextmanager
def _view_server(holder: WatchedRun, port: int) -> Iterator[str]:
    routes = [Route(path, h, methods=["GET"]) for path, h in view_handlers(holder).items()]
    hosts = {HOST, "localhost"}
    app = ViewGuard(Starlette(routes=routes), hosts, port)
    sock = listening_socket(HOST, port)
    server = uvicorn.Server(uvicorn.Config(app, log_level="warning", lifespan="off"))

    def serve() -> None:
        with sock:
            server.run(sockets=[sock])

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    deadline = time.monotonic() + START_SECONDS
    while not server.started and thread.is_alive() and time.monotonic() < deadline:
        time.sleep(0.02)
    try:
        url = f"http://{HOST}:{port}/view"
        print(f"live view: {url}", file=sys.stderr, flush=True)
        yield url
    finally:
        # uvicorn notices within 0.1 s and closes the socket: the run need not wait for it
        server.should_exit = True


def watch_run(
    prepared: PreparedRun,
    controller: Controller,
    port: int,
    gui: bool = False,
    pace: float | None = None,
) -> Metrics:
    """Run ``controller`` to the horizon as ``run_episode`` does, with the live view on
    ``port``; the page keeps its last state until the command ends."""
    step = check_interval(controller.interval)
    run = LiveRun(prepared, ServerSettings(out_dir=prepared.out_dir, gui=gui))
    holder = WatchedRun(run)
    # the web stack's modules live as long as the process: spare the collector walking them
    # in every full collection of the run (measured: a shanghai hour 3.5% slower without it)
    gc.freeze()
    try:
        with _view_server(holder, port):
            pacer = Pace(pace)
            sim = run.sim
            while not sim.done:
                with SUMO_LOCK:  # the page reads between intervals, never inside one
                    record_changes(run, controller, lambda: controller.act(sim))
                    sim.step(step)
                pacer.wait(sim.time)
            with SUMO_LOCK:
                return run.close()
    finally:
        run.close()
