"""The LA-Light MCP server: the paper's toolkit plus control tools over one SUMO run.

Wiring only: the tools live by category in ``perception_tools``, ``decision_tools`` and
``control_tools``, each beside its description; the resources and the prompt are here.
"""

from __future__ import annotations

import json
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from importlib.metadata import version

from mcp.shared.exceptions import MCPError
from mcp.types import INVALID_PARAMS

from sumo_runtime.run_spec import RunSpec

from . import control_tools, decision_tools, perception_tools
from .errors import UserError
from .live_run import LiveRun
from .prompt import system_prompt
from .session import Session
from .settings import ServerSettings
from .tool_server import ToolServer
from .toolkit import MAX_ID
from .view_routes import view_handlers

# in the order clients list them
TOOLSETS = (
    control_tools.SESSION,
    perception_tools.TOOLS,
    decision_tools.TOOLS,
    control_tools.CONTROL,
)


def instructions(autopilot: str) -> str:
    return (
        "You control traffic signals in a SUMO simulation. Read a junction with the "
        "perception tools, consult get_auxiliary_decision, check your choice with "
        "evaluate_action_feasibility, apply it with set_phase, explain it with "
        "justify_decision_logic, then step. The prompt 'la_light' holds the full method. "
        "On a big map, get_network_situation lists the junctions that need you. "
        f"A junction you do not set_phase before a step is driven by the autopilot "
        f"({autopilot}) during that step. Tools answer in compact text; detail=true adds "
        "the structured JSON (schemas: resource lalight://schemas)."
    )


def build_server(
    spec: RunSpec,
    settings: ServerSettings | None = None,
    session: Session | None = None,
    log_level: str = "INFO",
) -> ToolServer:
    """The server over ``session`` (a new one over ``spec`` unless given)."""
    session = session or Session(spec, settings)

    @asynccontextmanager
    async def lifespan(_: ToolServer) -> AsyncIterator[Session]:
        # the tools reach the session through the request's lifespan context
        await session.call(session.load)
        try:
            yield session
        finally:
            await session.call(session.close)

    server = ToolServer(
        name="lalight",
        title="LA-Light traffic-signal control",
        instructions=instructions(session.settings.autopilot),
        version=version("lalight-mcp"),
        lifespan=lifespan,
        log_level=log_level,
    )
    for tools in TOOLSETS:
        tools.register(server)
    _add_resources(server, session)
    _add_prompt(server, session)
    _add_view(server, session)
    return server


def _scenario_json(run: LiveRun) -> str:
    junctions = {
        run.names.name[jid]: {
            "sumo_id": jid,
            "layout": run.get_intersection_layout(jid).model_dump(mode="json")["movements"],
            "phases": run.get_signal_phase_structure(jid).phases,
        }
        for jid in run.network.junctions
    }
    return json.dumps(
        {"scenario": run.describe().model_dump(mode="json"), "junctions": junctions}, indent=1
    )


def _add_resources(server: ToolServer, session: Session) -> None:
    # static resources get no request context, so these read the session they close over
    @server.resource(
        "lalight://scenario",
        mime_type="application/json",
        description="The loaded network, scenario and every junction's layout",
    )
    async def scenario_resource() -> str:
        return await session.call(lambda: _scenario_json(session.current()))

    schemas = json.dumps({n: s for t in TOOLSETS for n, s in t.output_schemas().items()})

    @server.resource(
        "lalight://schemas",
        mime_type="application/json",
        description="JSON schema of each tool's structured result (sent with detail=true)",
    )
    async def output_schemas() -> str:
        return schemas

    @server.resource(
        "lalight://decision-log",
        mime_type="application/x-ndjson",
        description="Every decision so far: time, junction, source, phase, reason",
    )
    async def decision_log() -> str:
        return await session.call(lambda: session.current().log.text())


def _add_prompt(server: ToolServer, session: Session) -> None:
    server.expect_prompt("la_light", {"junction_id"})

    @server.prompt(
        name="la_light",
        title="LA-Light system prompt",
        description="The paper's LA-Light prompt: task, tools, observations, "
        "attention points and output format, for one junction",
    )
    async def la_light(junction_id: str = "") -> str:
        # a protocol error (not an exception the SDK logs with its traceback) for a bad id
        if len(junction_id) > MAX_ID:
            raise MCPError(INVALID_PARAMS, f"junction_id is longer than {MAX_ID} characters")

        def work() -> str:
            run = session.current()
            jid = junction_id or next(iter(run.network.junctions))
            return system_prompt(
                run.get_signal_phase_structure(jid),
                run.get_intersection_layout(jid),
                run.autopilot_name,
            )

        try:
            return await session.call(work)
        except UserError as exc:
            raise MCPError(INVALID_PARAMS, str(exc)) from None


def _add_view(server: ToolServer, session: Session) -> None:
    """The live web view, served beside /mcp over HTTP (stdio has no pages)."""
    for path, handler in view_handlers(session).items():
        server.custom_route(path, methods=["GET"])(handler)
