"""``lalight run --view``: a controller's run with the live view served beside it.

The run is the one ``lalight run`` makes (the same simulation, controller and numbers); a
web server in a thread of its own reads it between decision intervals, only when a page
asks, so with no page open the run pays nothing but an idle thread. As in the server
(``Session``), every SUMO call of the run, the page's readings included, runs on the run's
own ``SimulationThread``, one at a time.
"""

from __future__ import annotations

import functools
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TypeVar

import uvicorn
from starlette.applications import Starlette
from starlette.routing import Route

from advisors.base import phase_label
from sumo_runtime.controller_loop import Controller, Pace, check_interval
from sumo_runtime.interlock import RequestStatus
from sumo_runtime.metrics import Metrics
from sumo_runtime.run_setup import PreparedRun
from sumo_runtime.simulation_thread import SimulationThread

from .decision_log import LogEntry
from .http_transport import ViewGuard, listening_socket
from .live_run import LiveRun
from .settings import ServerSettings
from .view_routes import view_handlers

T = TypeVar("T")
HOST = "127.0.0.1"
START_SECONDS = 10.0
LINGER = 2.0  # s the view stays up after the run when a page is open (it polls each second)


class WatchedRun:
    """The run as the view's routes read it: on the run's thread, between decision
    intervals."""

    def __init__(self, run: LiveRun, thread: SimulationThread):
        self.run = run
        self.thread = thread
        self.asked = False  # whether a page has asked for anything

    def current(self) -> LiveRun:
        return self.run

    async def call(self, fn: Callable[..., T], *args: object) -> T:
        self.asked = True
        return await self.thread.run_async(functools.partial(fn, *args))


def record_changes(run: LiveRun, controller: Controller, act: Callable[[], None]) -> None:
    """``act``, then every junction whose phase request changed goes into the run's log, with
    the controller's reason where it gives one."""
    sim = run.sim
    before = {jid: (il.phase, il.pending) for jid, il in sim.interlocks.items()}
    act()
    reasons: dict[str, str] = getattr(controller, "rationale", {})
    for jid, il in sim.interlocks.items():
        phase, pending = before[jid]
        if (il.phase, il.pending) == (phase, pending):
            continue
        if il.pending is not None:
            target, status = il.pending, RequestStatus.DEFERRED
        elif il.phase != phase:
            target, status = il.phase, RequestStatus.APPLIED
        else:  # the controller asked for the current phase: the queued switch is withdrawn
            target, status = il.phase, RequestStatus.KEPT
        entry = LogEntry(
            sim.time, run.names.name[jid], controller.name, phase_label(target), status,
            reasons.get(jid, ""),
        )  # fmt: skip
        run.log.record(entry)


@contextmanager
def _view_server(holder: WatchedRun) -> Iterator[str]:
    """The view on a free loopback port, for as long as the block runs; its address."""
    sock = listening_socket(HOST, 0)
    port = sock.getsockname()[1]
    routes = [Route(path, h, methods=["GET"]) for path, h in view_handlers(holder).items()]
    app = ViewGuard(Starlette(routes=routes), {HOST, "localhost"}, port)
    server = uvicorn.Server(uvicorn.Config(app, log_level="warning", lifespan="off"))

    def serve() -> None:
        with sock:
            server.run(sockets=[sock])

    thread = threading.Thread(target=serve, daemon=True)
    thread.start()
    deadline = time.monotonic() + START_SECONDS
    while not server.started and thread.is_alive() and time.monotonic() < deadline:
        time.sleep(0.02)
    if not server.started:
        server.should_exit = True
        raise RuntimeError("the live view's web server did not start")
    try:
        url = f"http://{HOST}:{port}/view"
        print(f"live view: {url}", file=sys.stderr, flush=True)
        yield url
        if holder.asked:  # a page is open: let it fetch the final state before we go
            time.sleep(LINGER)
    finally:
        # uvicorn notices within 0.1 s and closes the socket: the run need not wait for it
        server.should_exit = True


@contextmanager
def watched(prepared: PreparedRun, gui: bool = False) -> Iterator[WatchedRun]:
    """The run of ``prepared`` with its live view served until the block ends (and 2 s more
    when a page is open, so that it sees the end)."""
    thread = SimulationThread()
    settings = ServerSettings(out_dir=prepared.out_dir, gui=gui)
    run = thread.run(lambda: LiveRun(prepared, settings))
    holder = WatchedRun(run, thread)
    try:
        with _view_server(holder):
            yield holder
    finally:
        thread.run(run.sim.stop)  # after a failure: SUMO stops, nothing is computed


def run_watched(holder: WatchedRun, controller: Controller, pace: float | None = None) -> Metrics:
    """Run ``controller`` to the horizon as ``run_to_horizon`` does, the page reading between
    decision intervals."""
    step = check_interval(controller.interval)
    run, pacer = holder.run, Pace(pace)
    sim = run.sim

    def interval() -> None:  # the page reads between intervals, never inside one
        record_changes(run, controller, lambda: controller.act(sim))
        sim.step(step)

    while not sim.done:
        holder.thread.run(interval)
        pacer.wait(sim.time)
    return holder.thread.run(run.close)
