"""The live view's routes over anything that holds a run as the server's ``Session`` does:
registered beside /mcp by the MCP server, and served alone for ``lalight run --view``.

Viewers must never starve the clients that drive the run. Every page polls, so each view (the
state, one junction's picture) is made once and shared by all pages, and made again only once
the run has moved on and a pause has passed that keeps the view's work (reading the run under
its lock, building the JSON or drawing beside it) to ``VIEW_SHARE`` of the wall time. At most
``MAX_VIEW_REQUESTS`` wait at once; more are told to come back."""

from __future__ import annotations

import json
import time
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar

import anyio
import anyio.to_thread
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, Response

from . import view_data
from .errors import UserError
from .http_transport import VIEW
from .live_run import LiveRun

T = TypeVar("T")
Handler = Callable[[Request], Awaitable[Response]]
Version = tuple[int, float, int, bool]
VIEW_SHARE = 0.05  # of the wall time each kind of view may spend being made
MAX_PAUSE_S = 5.0  # a view is never older than this while the run moves (a slow first draw)
MAX_VIEW_REQUESTS = 64  # view requests waiting at once; more are answered 503


class RunHolder(Protocol):
    """Serialized access to the current run (``Session``, ``WatchedRun``)."""

    async def call(self, fn: Callable[..., T], *args: object) -> T: ...
    def current(self) -> LiveRun: ...


def run_version(run: LiveRun) -> Version:
    """What tells one state of the run from the next: the run loaded, its clock, the
    decisions recorded, whether it has ended (read without the run's lock: each is one
    attribute)."""
    log = run.log
    return run.serial, run.sim.time, log.dropped + len(log.entries), run.final is not None


def timed(fn: Callable[[], T]) -> tuple[T, float]:
    """``fn()`` and the seconds it took."""
    started = time.perf_counter()
    value = fn()
    return value, time.perf_counter() - started


@dataclass(frozen=True)
class Made:
    version: Version
    value: Any


class SharedViews:
    """Each view made once and served to every page until the run has moved on and its
    kind's pause has passed: ``cost / share - cost`` (at most MAX_PAUSE_S) after a view of
    that kind that took ``cost`` seconds of work. One view (a kind and a name) is made at a
    time, so pages that ask together wait for the same one; a view of a run nothing has been
    made of waits for its kind's pause, holding only its own lock."""

    def __init__(self, share: float = VIEW_SHARE, clock: Callable[[], float] = time.monotonic):
        self.share, self.clock = share, clock
        self._made: dict[tuple[str, str], Made] = {}
        self._locks: dict[tuple[str, str], tuple[anyio.Lock, int]] = {}  # with their users
        self._next: dict[str, float] = {}  # per kind, when one may be made again
        self.made = 0  # views made (not served from what was made before)

    async def get(
        self,
        kind: str,
        name: str,
        current: Callable[[], LiveRun],
        make: Callable[[LiveRun], Awaitable[tuple[T, float]]],
        lasting: bool = False,
    ) -> T:
        """The view ``kind``/``name`` of the run ``current()`` gives (read again after a
        wait: a scenario may be loaded meanwhile); ``make`` gives it and its seconds of
        work; ``lasting``: it changes only with the run loaded (the network's geometry)."""
        key = (kind, name)
        lock, users = self._locks.get(key, (anyio.Lock(), 0))
        self._locks[key] = (lock, users + 1)
        try:
            async with lock:
                while True:
                    run = current()
                    version = run_version(run)
                    if lasting:
                        version = (version[0], 0.0, 0, False)
                    old = self._made.get(key)
                    same_run = old is not None and old.version[0] == version[0]
                    wait = self._next.get(kind, 0.0) - self.clock()
                    if same_run and (old.version == version or wait > 0):
                        return old.value
                    if wait <= 0:
                        break
                    await anyio.sleep(wait)  # nothing of this run to share yet
                value, cost = await make(run)
                self._next[kind] = self.clock() + min(cost * (1 / self.share - 1), MAX_PAUSE_S)
                if not same_run:  # a new run: the old one's go
                    self._made = {k: m for k, m in self._made.items() if m.version[0] == version[0]}
                self._made[key] = Made(version, value)
                self.made += 1
                return value
        finally:
            lock, users = self._locks[key]
            if users == 1:  # a name nobody asks for any more (a wrong one) keeps no lock
                del self._locks[key]
            else:
                self._locks[key] = (lock, users - 1)


class _ViewHandlers:
    """The view's GET handlers over one run holder; at most MAX_VIEW_REQUESTS wait at once."""

    def __init__(self, holder: RunHolder, views: SharedViews):
        self.holder = holder
        self.views = views
        self.waiting = 0

    async def bounded(self, respond: Callable[[], Awaitable[Response]]) -> Response:
        if self.waiting >= MAX_VIEW_REQUESTS:
            return JSONResponse(
                {"error": f"more than {MAX_VIEW_REQUESTS} view requests at once; retry"},
                status_code=503,
                headers={"Retry-After": "1"},
            )
        self.waiting += 1
        try:
            return await respond()
        finally:
            self.waiting -= 1

    async def made(self, read: Callable[[], Any], build: Callable[[Any], T]) -> tuple[T, float]:
        """``build(read())``: the reading on the run's thread under its lock, the building
        on a worker thread; and the seconds both worked (not those spent waiting)."""
        facts, reading = await self.holder.call(lambda: timed(read))
        value, building = await anyio.to_thread.run_sync(lambda: timed(lambda: build(facts)))
        return value, reading + building

    async def run_json(
        self, kind: str, read: Callable[[LiveRun], Any], build: Callable[[Any], Any], lasting: bool
    ) -> Response:
        def encoded(facts: Any) -> bytes:  # once for every page that is sent it
            return json.dumps(build(facts)).encode()

        def make(run: LiveRun) -> Awaitable[tuple[bytes, float]]:
            return self.made(lambda: read(run), encoded)

        try:
            body = await self.views.get(kind, "", self.holder.current, make, lasting)
            return Response(body, media_type="application/json")
        except UserError as exc:
            return JSONResponse({"error": str(exc)}, status_code=503)

    async def page(self, _: Request) -> Response:
        return HTMLResponse(view_data.page())

    async def network(self, _: Request) -> Response:
        geometry = view_data.network_geometry
        return await self.bounded(
            lambda: self.run_json("network", geometry, lambda g: g, lasting=True)
        )

    async def state(self, _: Request) -> Response:
        facts, build = view_data.state_facts, view_data.state_json
        return await self.bounded(lambda: self.run_json("state", facts, build, lasting=False))

    async def history(self, _: Request) -> Response:
        # what the view has read of the running metrics: small, and never made anew
        async def respond() -> Response:
            try:
                holder = self.holder
                past = await holder.call(lambda: view_data.view_history(holder.current()))
                return JSONResponse(past)
            except UserError as exc:
                return JSONResponse({"error": str(exc)}, status_code=503)

        return await self.bounded(respond)

    async def junction(self, request: Request) -> Response:
        # the junction's detail: render_junction's picture, drawn by the same renderer
        name = request.query_params.get("name", "")

        def make(run: LiveRun) -> Awaitable[tuple[tuple[bytes, float], float]]:
            return self.made(lambda: run.picture_parts(name), lambda p: (p.draw(), p.time))

        async def respond() -> Response:
            try:
                png, at = await self.views.get("junction", name, self.holder.current, make)
            except UserError as exc:
                return JSONResponse({"error": str(exc)}, status_code=404)
            # the simulated second it shows: a shared picture may be older than the state
            headers = {"Cache-Control": "no-store", "X-Time": repr(at)}
            return Response(png, media_type="image/png", headers=headers)

        return await self.bounded(respond)


def view_handlers(holder: RunHolder, views: SharedViews | None = None) -> dict[str, Handler]:
    """Each view path and its GET handler."""
    h = _ViewHandlers(holder, views or SharedViews())
    return {
        VIEW: h.page,
        f"{VIEW}/network": h.network,
        f"{VIEW}/state": h.state,
        f"{VIEW}/history": h.history,
        f"{VIEW}/junction": h.junction,
    }
