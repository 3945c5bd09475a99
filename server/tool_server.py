"""The MCP server class: the SDK's server, checking every call's arguments first so that a
caller's mistake gets one line naming the argument, the value received and what is valid
(never a pydantic dump, never an internal error, never an argument silently ignored)."""

from __future__ import annotations

import json
from collections.abc import Callable
from typing import Any

from mcp.server.mcpserver import Context, MCPServer
from mcp.server.mcpserver.exceptions import ToolError
from mcp.server.mcpserver.utilities.func_metadata import FuncMetadata, func_metadata
from mcp.shared.exceptions import MCPError
from mcp.types import INVALID_PARAMS, CallToolResult, GetPromptResult
from mcp.types import Tool as MCPTool
from pydantic import ValidationError

SHOWN = 40  # characters of a received value quoted back


def shown(value: Any) -> str:
    try:
        text = json.dumps(value, ensure_ascii=False)
    except (TypeError, ValueError):
        text = repr(value)
    return text if len(text) <= SHOWN else text[:SHOWN] + "..."


def expected(prop: dict[str, Any]) -> str:
    """What a JSON-schema property accepts, in words."""
    if "anyOf" in prop:
        return " or ".join(expected(p) for p in prop["anyOf"])
    if "enum" in prop:
        return "one of " + ", ".join(shown(v) for v in prop["enum"])
    kind = prop.get("type")
    if kind in ("integer", "number"):
        noun = "an integer" if kind == "integer" else "a number"
        low, high = prop.get("minimum"), prop.get("maximum")
        if low is not None and high is not None:
            return f"{noun} from {low:g} to {high:g}"
        if low is not None:
            return f"{noun} >= {low:g}"
        return noun
    if kind == "string":
        low, high = prop.get("minLength", 0), prop.get("maxLength")
        return "a string" + (f" of {low} to {high} characters" if high else "")
    return {
        "boolean": "true or false",
        "null": "null",
        "object": "a JSON object",
        "array": "a JSON array",
    }.get(str(kind), "a valid value")


def compact_schema(schema: Any) -> Any:
    """An input schema without what costs a model tokens and tells it nothing: pydantic's
    titles ("Junction Id" for junction_id), a false default (an optional switch is off) and
    the null of an argument that defaults to it (left out, it is none)."""
    if isinstance(schema, dict):
        if schema.get("default", 0) is None and {"type": "null"} in schema.get("anyOf", ()):
            kinds = [k for k in schema["anyOf"] if k != {"type": "null"}]
            rest = {k: v for k, v in schema.items() if k not in ("anyOf", "default")}
            schema = {**kinds[0], **rest} if len(kinds) == 1 else {**rest, "anyOf": kinds}
        return {
            k: compact_schema(v)
            for k, v in schema.items()
            if not (k == "title" and isinstance(v, str)) and not (k == "default" and v is False)
        }
    if isinstance(schema, list):
        return [compact_schema(v) for v in schema]
    return schema


def argument_problem(
    tool: str, arguments: dict[str, Any], meta: FuncMetadata, schema: dict[str, Any]
) -> str | None:
    """One line saying what is wrong with ``arguments`` for ``tool``, or None. Validated
    as the SDK will (JSON text pre-parsed where a field takes more than a string)."""
    props: dict[str, Any] = schema.get("properties", {})
    valid = ", ".join(props) or "none"
    for name in arguments:
        if name not in props:
            return f"{tool}: unknown argument {name!r}; valid arguments: {valid}"
    try:
        meta.validate_arguments(arguments)
    except ValidationError as exc:
        error = exc.errors()[0]
        name = str(error["loc"][0]) if error["loc"] else "arguments"
        if error["type"] == "missing":
            return f"{tool}: missing required argument {name!r}"
        prop = props.get(name, {})
        what = expected(prop)
        if prop.get("description"):
            what += f" ({prop['description']})"
        return f"{tool}: {name}={shown(error.get('input'))} is not valid; expected {what}"
    return None


class ToolServer(MCPServer):
    """MCPServer with every tool's arguments checked before the SDK sees them, and prompt
    mistakes answered as invalid-params errors."""

    def __init__(self, *args: Any, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self._arguments: dict[str, tuple[FuncMetadata, dict[str, Any]]] = {}
        self._prompt_arguments: dict[str, set[str]] = {}

    def add_checked_tool(self, fn: Callable[..., Any], **kwargs: Any) -> None:
        self.add_tool(fn, **kwargs)
        meta = func_metadata(fn, skip_names=["ctx"])
        self._arguments[fn.__name__] = (meta, meta.arg_model.model_json_schema())

    async def list_tools(self) -> list[MCPTool]:
        return [
            t.model_copy(update={"input_schema": compact_schema(t.input_schema)})
            for t in await super().list_tools()
        ]

    def expect_prompt(self, name: str, arguments: set[str]) -> None:
        self._prompt_arguments[name] = arguments

    async def call_tool(
        self, name: str, arguments: dict[str, Any], context: Context | None = None
    ) -> CallToolResult:
        checked = self._arguments.get(name)
        if checked is None:
            raise ToolError(f"unknown tool {name!r}; valid tools: {', '.join(self._arguments)}")
        problem = argument_problem(name, arguments, *checked)
        if problem is not None:
            raise ToolError(problem)
        return await super().call_tool(name, arguments, context)

    async def get_prompt(
        self, name: str, arguments: dict[str, Any] | None = None, context: Context | None = None
    ) -> GetPromptResult:
        valid = self._prompt_arguments.get(name)
        if valid is None:
            known = ", ".join(self._prompt_arguments)
            raise MCPError(INVALID_PARAMS, f"unknown prompt {name!r}; valid prompts: {known}")
        for arg, value in (arguments or {}).items():
            if arg not in valid:
                raise MCPError(
                    INVALID_PARAMS,
                    f"{name}: unknown argument {arg!r}; valid arguments: {', '.join(valid)}",
                )
            if not isinstance(value, str):
                raise MCPError(INVALID_PARAMS, f"{name}: {arg}={shown(value)} is not a string")
        return await super().get_prompt(name, arguments, context)
