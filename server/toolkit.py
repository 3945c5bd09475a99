"""What the tool modules share: a tool set that keeps each description beside its tool, the
call into the run with its error mapping, the structured result, annotations, and the
paper's tool-prompt format. The argument types are ``tool_arguments``."""

from __future__ import annotations

import base64
from collections.abc import Awaitable, Callable
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar

from mcp.server.mcpserver import Context
from mcp.server.mcpserver.exceptions import ToolError
from mcp.server.streamable_http import MCP_SESSION_ID_HEADER
from mcp.types import CallToolResult, ImageContent, TextContent, ToolAnnotations
from pydantic import BaseModel

from sumo_runtime.simulation import SimulationError

from .client_labels import UNNAMED
from .errors import UserError
from .session import Session
from .tool_arguments import Detail, JunctionId
from .tool_server import ToolServer

Tool = TypeVar("Tool", bound=Callable[..., Awaitable[CallToolResult]])


class Output(Protocol):
    """A tool's pydantic output model, which renders itself compactly for the LLM."""

    def to_text(self) -> str: ...

    def model_dump(self, *, mode: str) -> dict[str, Any]: ...


# the destructive and idempotent hints mean nothing for a read-only tool (MCP spec): not sent
READ = ToolAnnotations(read_only_hint=True, open_world_hint=False)
WRITE = ToolAnnotations(
    read_only_hint=False, destructive_hint=False, idempotent_hint=False, open_world_hint=False
)
SET = ToolAnnotations(
    read_only_hint=False, destructive_hint=False, idempotent_hint=True, open_world_hint=False
)
RESET = ToolAnnotations(
    read_only_hint=False, destructive_hint=True, idempotent_hint=False, open_world_hint=False
)


def doc(description: str, inputs: str, output: str, example: str) -> str:
    """A tool description in the paper's tool-prompt format."""
    return f"Description: {description}\nInput: {inputs}\nOutput: {output}\nExample: {example}"


@dataclass(frozen=True)
class _Entry:
    fn: Callable[..., Awaitable[CallToolResult]]
    annotations: ToolAnnotations
    output: type[BaseModel]
    description: str


class Toolset:
    """The tools of one category, registered in the order they are defined; a tool's name
    is its function's name."""

    def __init__(self) -> None:
        self._entries: list[_Entry] = []

    def tool(
        self, annotations: ToolAnnotations, output: type[BaseModel], description: str
    ) -> Callable[[Tool], Tool]:
        """A tool whose result is ``output`` (sent as text; as structure too with detail)."""

        def add(fn: Tool) -> Tool:
            self._entries.append(_Entry(fn, annotations, output, description))
            return fn

        return add

    def run_tool(
        self,
        annotations: ToolAnnotations,
        output: type[BaseModel],
        description: str,
        method: Callable[..., BaseModel],
        junction: bool = False,
    ) -> None:
        """A tool that only calls ``method`` of the run, and takes its name: with no argument
        but ``detail``, or with a ``junction_id`` too."""
        if junction:

            async def tool(
                ctx: Context, junction_id: JunctionId, detail: Detail = False
            ) -> CallToolResult:
                return await call_run(ctx, method, junction_id, detail=detail)
        else:

            async def tool(ctx: Context, detail: Detail = False) -> CallToolResult:  # type: ignore[misc]
                return await call_run(ctx, method, detail=detail)

        tool.__name__ = tool.__qualname__ = method.__name__
        self.tool(annotations, output, description)(tool)

    def junction_tool(self, *args: Any) -> None:
        """``run_tool`` with a junction_id."""
        self.run_tool(*args, junction=True)

    def register(self, server: ToolServer) -> None:
        for e in self._entries:
            server.add_checked_tool(e.fn, description=e.description, annotations=e.annotations)

    def output_schemas(self) -> dict[str, dict[str, Any]]:
        """Tool name -> JSON schema of its structured result (the lalight://schemas resource:
        listed once there instead of in every tools/list)."""
        return {
            e.fn.__name__: e.output.model_json_schema(mode="serialization") for e in self._entries
        }


def session_of(ctx: Context) -> Session:
    """The server's session, which the lifespan hands to every request."""
    return ctx.request_context.lifespan_context


def client_name(ctx: Context) -> str:
    """The client's label: the name it gave in its ``initialize``, numbered when another
    session gave the same one (for the decision log and the replies)."""
    params = ctx.session.client_params
    name = params.client_info.name if params is not None else UNNAMED
    session_id = (ctx.headers or {}).get(MCP_SESSION_ID_HEADER)
    return session_of(ctx).clients.label(session_id, name)


async def call_run(
    ctx: Context,
    method: Callable[..., Output],
    *args: Any,
    detail: bool = False,
) -> CallToolResult:
    """``method`` of the current run with ``args``, serialized by the session on the run's
    own thread."""
    session = session_of(ctx)

    def work() -> Output:
        return method(session.current(), *args)

    return await answer(session.call(work), detail)


async def answer(pending: Awaitable[Output], detail: bool = False) -> CallToolResult:
    """The compact text rendering, with the structured result too when ``detail`` is asked
    for; a caller's mistake as a ToolError."""
    try:
        model = await pending
    except UserError as exc:
        raise ToolError(str(exc)) from None
    except SimulationError as exc:
        raise ToolError(f"simulation error: {exc}") from None
    content: list[TextContent | ImageContent] = [TextContent(type="text", text=model.to_text())]
    png = getattr(model, "png", None)
    if png:  # a picture goes first, its text is the caption
        data = base64.b64encode(png).decode()
        content.insert(0, ImageContent(type="image", data=data, mime_type="image/png"))
    return CallToolResult(
        content=content,
        structured_content=model.model_dump(mode="json") if detail else None,
    )
