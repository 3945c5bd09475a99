"""The live view's routes over anything that holds a run as the server's ``Session`` does:
registered beside /mcp by the MCP server, and served alone for ``lalight run --view``."""

from __future__ import annotations

from collections.abc import Awaitable, Callable
from typing import Protocol, TypeVar

from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, Response

from . import live_view
from .errors import UserError
from .http_transport import VIEW
from .live_run import LiveRun

T = TypeVar("T")
Handler = Callable[[Request], Awaitable[Response]]


class RunHolder(Protocol):
    """Serialized access to the current run (``Session``, ``WatchedRun``)."""

    async def call(self, fn: Callable[..., T], *args: object) -> T: ...
    def current(self) -> LiveRun: ...


def view_handlers(holder: RunHolder) -> dict[str, Handler]:
    """Each view path and its GET handler."""

    async def run_json(read: Callable[[LiveRun], object]) -> Response:
        try:
            return JSONResponse(await holder.call(lambda: read(holder.current())))
        except UserError as exc:
            return JSONResponse({"error": str(exc)}, status_code=503)

    async def page(_: Request) -> Response:
        return HTMLResponse(live_view.page())

    async def network(_: Request) -> Response:
        return await run_json(live_view.network_geometry)

    async def state(_: Request) -> Response:
        return await run_json(live_view.view_state)

    async def junction(request: Request) -> Response:
        # the junction's detail: render_junction's picture, drawn by the same renderer
        name = request.query_params.get("name", "")
        try:
            picture = await holder.call(lambda: holder.current().render_junction(name))
        except UserError as exc:
            return JSONResponse({"error": str(exc)}, status_code=404)
        return Response(picture.png, media_type="image/png", headers={"Cache-Control": "no-store"})

    return {
        VIEW: page,
        f"{VIEW}/network": network,
        f"{VIEW}/state": state,
        f"{VIEW}/junction": junction,
    }
