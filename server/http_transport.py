"""Streamable HTTP transport: loopback by default, bearer token required elsewhere,
DNS-rebinding protection always on."""

from __future__ import annotations

import hmac
import ipaddress
import os
from pathlib import Path

import uvicorn
from mcp.server.mcpserver import MCPServer
from mcp.server.transport_security import TransportSecuritySettings
from starlette.responses import JSONResponse
from starlette.types import ASGIApp, Receive, Scope, Send

TOKEN_ENV = "LALIGHT_TOKEN"


class BearerAuth:
    """Rejects every HTTP request that lacks ``Authorization: Bearer <token>`` with 401."""

    def __init__(self, app: ASGIApp, token: str):
        self.app = app
        self.expected = f"Bearer {token}".encode()

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] == "http":
            given = dict(scope["headers"]).get(b"authorization", b"")
            if not hmac.compare_digest(given, self.expected):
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
            raise ValueError(f"token file not found: {path}")
        token = path.read_text().strip()
        if not token:
            raise ValueError(f"token file {path} is empty")
        return token
    return os.environ.get(TOKEN_ENV) or None


def http_app(
    server: MCPServer, host: str, port: int, token: str | None, extra_hosts: tuple[str, ...] = ()
) -> ASGIApp:
    """The Streamable HTTP app. DNS-rebinding protection admits only requests whose Host is
    loopback, the bound address, or one of ``extra_hosts`` (the names remote clients use)."""
    if not is_loopback(host) and not token:
        raise ValueError(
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
        streamable_http_path="/mcp", transport_security=security, host=host
    )
    return BearerAuth(app, token) if token else app


def serve_http(
    server: MCPServer, host: str, port: int, token: str | None, extra_hosts: tuple[str, ...] = ()
) -> None:
    app = http_app(server, host, port, token, extra_hosts)
    uvicorn.run(app, host=host, port=port, log_level="warning")
