"""Streamable HTTP transport: loopback by default, bearer token required elsewhere,
DNS-rebinding protection always on."""

from __future__ import annotations

import hmac
import ipaddress
import logging
import math
import os
import socket
from collections.abc import Callable, MutableMapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import unquote_to_bytes

import anyio
import uvicorn
from mcp.server.mcpserver import MCPServer
from mcp.server.transport_security import TransportSecuritySettings
from starlette.responses import JSONResponse
from starlette.types import ASGIApp, Receive, Scope, Send

from sumo_runtime.errors import InputError

TOKEN_ENV = "LALIGHT_TOKEN"


VIEW = "/view"  # the live web view's page and data
log = logging.getLogger("lalight.server")


def is_view(scope: Scope) -> bool:
    path = scope.get("path", "")
    return path == VIEW or path.startswith(VIEW + "/")


class BearerAuth:
    """Rejects every HTTP request that lacks ``Authorization: Bearer <token>`` with 401 (the
    scheme's case does not matter, as in RFC 9110). A browser cannot send that header for a
    page, so a GET of the live view may carry the token as ``?token=`` instead."""

    def __init__(self, app: ASGIApp, token: str):
        self.app = app
        self.expected = token.encode()

    def _given(self, scope: Scope) -> tuple[bytes, bytes]:
        scheme, _, given = dict(scope["headers"]).get(b"authorization", b"").partition(b" ")
        if not given and scope.get("method") == "GET" and is_view(scope):
            for pair in scope.get("query_string", b"").split(b"&"):
                key, _, value = pair.partition(b"=")
                if key == b"token":
                    return b"bearer", unquote_to_bytes(value)
        return scheme, given

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http":
            scheme, given = self._given(scope)
            if scheme.lower() != b"bearer" or not hmac.compare_digest(given.strip(), self.expected):
                response = JSONResponse(
                    {"error": "unauthorized: send Authorization: Bearer <token>"},
                    status_code=401,
                    headers={"WWW-Authenticate": "Bearer"},
                )
                await response(scope, receive, send)
                return
        await self.app(scope, receive, send)


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def load_token(token_file: str | None) -> str | None:
    if token_file:
        path = Path(token_file)
        if not path.is_file():
            raise InputError(f"token file not found: {path}")
        token = path.read_text().strip()
        if not token:
            raise InputError(f"token file {path} is empty")
        return token
    token = os.environ.get(TOKEN_ENV)
    if token is not None and not token.strip():
        raise InputError(f"${TOKEN_ENV} is blank: set it to the bearer token, or unset it")
    return token.strip() if token else None


@dataclass(frozen=True)
class HttpLimits:
    """What one client may hold of the server: its session while idle, the time to send a
    request's body, and how many sessions may be open at once."""

    session_idle_timeout: float = 300.0
    request_timeout: float = 30.0
    max_sessions: int = 100

    def __post_init__(self) -> None:
        for name in ("session_idle_timeout", "request_timeout"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InputError(
                    f"--{name.replace('_', '-')} must be a positive number of seconds, got {value}"
                )
        if self.max_sessions < 1:
            raise InputError(f"--max-sessions must be at least 1, got {self.max_sessions}")


def http_app(
    server: MCPServer,
    host: str,
    port: int,
    token: str | None,
    extra_hosts: tuple[str, ...],
    limits: HttpLimits,
) -> ASGIApp:
    """The Streamable HTTP app for ``serve_http`` (which holds the defaults). DNS-rebinding
    protection admits only requests whose Host is loopback, the bound address, or one of
    ``extra_hosts`` (the names remote clients use)."""
    if not is_loopback(host) and not token:
        raise InputError(
            f"binding {host} (not loopback) needs a bearer token: set {TOKEN_ENV} or pass "
            "--token-file FILE"
        )
    bound = () if host in ("0.0.0.0", "::") else (f"[{host}]" if ":" in host else host,)
    hosts = {*bound, *extra_hosts, "127.0.0.1", "localhost", "[::1]"}
    security = TransportSecuritySettings(
        enable_dns_rebinding_protection=True,
        allowed_hosts=[f"{h}:{port}" for h in hosts] + sorted(hosts),
        allowed_origins=[f"http://{h}:{port}" for h in hosts],
    )
    app = server.streamable_http_app(
        streamable_http_path="/mcp",
        transport_security=security,
        host=host,
        session_idle_timeout=limits.session_idle_timeout,
        max_sessions=limits.max_sessions,
    )
    app = StreamLease(app, limits.session_idle_timeout)
    app = ViewGuard(BodyDeadline(app, limits.request_timeout), hosts, port)
    return BearerAuth(app, token) if token else app


class ViewGuard:
    """The DNS-rebinding checks of /mcp for the live view's pages too: a Host that is not
    allowed gets 421, a cross-site Origin 403."""

    def __init__(self, app: ASGIApp, hosts: set[str], port: int):
        self.app = app
        self.hosts = {*hosts, *(f"{h}:{port}" for h in hosts)}
        self.origins = {f"http://{h}:{port}" for h in hosts}

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http" and is_view(scope):
            headers = dict(scope["headers"])
            host = headers.get(b"host", b"").decode(errors="replace")
            origin = headers.get(b"origin", b"").decode(errors="replace")
            problem = None
            if host not in self.hosts:
                problem = (421, f"host {host!r} is not allowed")
            elif origin and origin not in self.origins:
                problem = (403, f"origin {origin!r} is not allowed")
            if problem is not None:
                await JSONResponse({"error": problem[1]}, status_code=problem[0])(
                    scope, receive, send
                )
                return
        await self.app(scope, receive, send)


class StreamLease:
    """Ends a session's open ``GET /mcp`` stream once the session has had no other request in
    flight for ``idle`` seconds. The SDK counts a session idle only while none of its requests
    is in flight, and an open stream is one: without this, 100 clients holding a stream each
    kept every session alive and every new client refused (503) for good. A client still at
    work renews the lease with each request (counted from when it ends, as the SDK counts);
    one that only listens has its stream ended, and a new stream asked for on an expired
    lease gets 405 (which the SDK's client takes as "no stream offered" instead of
    reconnecting), so the SDK ends the session after its own idle timeout."""

    def __init__(self, app: ASGIApp, idle: float):
        self.app, self.idle = app, idle
        self.last: dict[str, float] = {}  # session id -> when its last request ended
        self.busy: dict[str, int] = {}  # session id -> its requests in flight (not streams)
        self.pruned_at = 0.0

    def _expired(self, session: str) -> bool:
        return not self.busy.get(session) and self.last[session] + self.idle <= anyio.current_time()

    def _prune(self) -> None:
        now = anyio.current_time()
        if now - self.pruned_at >= self.idle:  # sessions the SDK has reaped by now
            self.pruned_at = now
            self.last = {s: t for s, t in self.last.items() if now - t < 4 * self.idle}

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope.get("path") != "/mcp":
            await self.app(scope, receive, send)
            return
        self._prune()
        session = dict(scope["headers"]).get(b"mcp-session-id", b"").decode(errors="replace")
        if scope.get("method") != "GET":
            await self._request(session, scope, receive, send)
        elif session not in self.last:  # none, or one the SDK will answer for itself
            await self.app(scope, receive, send)
        elif self._expired(session):
            await send({"type": "http.response.start", "status": 405, "headers": []})
            await send({"type": "http.response.body", "body": b"stream lease expired"})
        else:
            await self._stream(session, scope, receive, send)

    async def _request(self, session: str, scope: Scope, receive: Receive, send: Send) -> None:
        opened: list[str] = []

        async def noting_send(message: MutableMapping[str, Any]) -> None:
            if message["type"] == "http.response.start" and message.get("status", 500) < 400:
                for name, value in message.get("headers", []):
                    if name.lower() == b"mcp-session-id":  # a new session's id
                        opened.append(value.decode(errors="replace"))
            await send(message)

        known = session in self.last
        if known:
            self.busy[session] = self.busy.get(session, 0) + 1
        try:
            await self.app(scope, receive, noting_send)
        finally:
            if known:
                self.busy[session] -= 1
                if not self.busy[session]:
                    del self.busy[session]
            for sid in (session, *opened) if known else opened:
                self.last[sid] = anyio.current_time()
            if scope.get("method") == "DELETE":
                self.last.pop(session, None)

    async def _stream(self, session: str, scope: Scope, receive: Receive, send: Send) -> None:
        started = completed = expired = False

        async def tracked_send(message: MutableMapping[str, Any]) -> None:
            nonlocal started, completed
            started = started or message["type"] == "http.response.start"
            completed = completed or (
                message["type"] == "http.response.body" and not message.get("more_body")
            )
            await send(message)

        with anyio.CancelScope() as lease:

            async def expire() -> None:
                nonlocal expired
                while session in self.last and not self._expired(session):
                    await anyio.sleep(
                        max(0.05, self.last[session] + self.idle - anyio.current_time())
                    )
                expired = True
                lease.cancel()

            async with anyio.create_task_group() as group:
                group.start_soon(expire)
                await self.app(scope, receive, tracked_send)
                group.cancel_scope.cancel()
        if expired and started and not completed:  # the last chunk: the response ends cleanly
            await send({"type": "http.response.body", "body": b"", "more_body": False})
        elif expired and not started:
            await send({"type": "http.response.start", "status": 405, "headers": []})
            await send({"type": "http.response.body", "body": b"stream lease expired"})


class BodyDeadline:
    """Answers 408 to a client that has not sent its whole request body within ``seconds``
    (a slow client must not hold a connection and its buffers open); what the app receives
    after the body, such as the wait for a disconnect on a stream, is not bounded."""

    def __init__(self, app: ASGIApp, seconds: float):
        self.app, self.seconds = app, seconds

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        deadline = anyio.current_time() + self.seconds
        body_done = started = False
        app_scope = anyio.CancelScope()

        async def timed_receive() -> MutableMapping[str, Any]:
            nonlocal body_done
            if body_done:
                return await receive()
            with anyio.move_on_after(max(0.0, deadline - anyio.current_time())):
                message = await receive()
                body_done = message["type"] != "http.request" or not message.get("more_body")
                return message
            app_scope.cancel()  # the app gives up on this request; 408 below
            await anyio.sleep_forever()
            return {"type": "http.disconnect"}  # not reached: the cancellation ends the wait

        async def tracked_send(message: MutableMapping[str, Any]) -> None:
            nonlocal started
            started = started or message["type"] == "http.response.start"
            await send(message)

        with app_scope:
            await self.app(scope, timed_receive, tracked_send)
        if app_scope.cancelled_caught and not started:
            await send({"type": "http.response.start", "status": 408, "headers": []})
            await send({"type": "http.response.body", "body": b"request body too slow"})


class _KeepStartupError:
    """Passes the app through, but keeps an exception of its lifespan's startup (the server
    failing to load its scenario) for ``serve_http`` to raise, where uvicorn would log its
    traceback and exit."""

    def __init__(self, app: ASGIApp, ready: Callable[[], None] = lambda: None):
        self.app = app
        self.ready = ready  # called once the scenario is loaded and requests are served
        self.error: Exception | None = None

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "lifespan":
            await self.app(scope, receive, send)
            return

        async def send_quietly(message: MutableMapping[str, Any]) -> None:
            if message["type"] == "lifespan.startup.failed":
                message = {"type": message["type"], "message": ""}  # the traceback
            await send(message)
            if message["type"] == "lifespan.startup.complete":
                self.ready()

        try:
            await self.app(scope, receive, send_quietly)
        except Exception as exc:
            self.error = exc
            raise


def _not_startup_failed(record: logging.LogRecord) -> bool:
    return record.getMessage() != "Application startup failed. Exiting."


def listening_socket(host: str, port: int) -> socket.socket:
    """A socket bound to ``host:port``; ValueError says why not (in use, no such address)."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    # accepted connections inherit it: without it, Nagle's algorithm and delayed ACKs add
    # about 40 ms to every request and response (measured: 48 ms against 4 ms a call)
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    try:
        sock.bind((host, port))
    except OSError as exc:
        sock.close()
        raise InputError(f"cannot listen on {host} port {port}: {exc.strerror or exc}") from None
    return sock


def serve_http(
    server: MCPServer,
    host: str,
    port: int,
    token: str | None,
    extra_hosts: tuple[str, ...] = (),
    limits: HttpLimits = HttpLimits(),
) -> None:
    """Serve until stopped; raises what made the server fail to start."""
    base = f"http://{f'[{host}]' if ':' in host else host}:{port}"
    view = f"{base}{VIEW}" + ("?token=TOKEN" if token else "")
    app = _KeepStartupError(
        http_app(server, host, port, token, extra_hosts, limits),
        lambda: log.info("MCP at %s/mcp; live view at %s", base, view),
    )
    sock = listening_socket(host, port)
    config = uvicorn.Config(app, host=host, port=port, log_level="warning", lifespan="on")
    # configured by Config: the error is raised below instead
    logging.getLogger("uvicorn.error").addFilter(_not_startup_failed)
    try:
        with sock:
            uvicorn.Server(config).run(sockets=[sock])
    except SystemExit:  # uvicorn's way to stop when the startup failed
        if app.error is None:
            raise
    if app.error is not None:
        raise app.error
