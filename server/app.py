"""The LA-Light MCP server: the paper's toolkit plus control tools over one SUMO run.

Wiring only: the tools live by category in ``perception_tools``, ``decision_tools`` and
``control_tools``, each beside its description; the resources and the prompts are here.
"""

from __future__ import annotations

import json
from collections.abc import AsyncIterator, Awaitable, Sequence
from contextlib import asynccontextmanager
from importlib.metadata import version
from typing import TypeVar

from mcp.shared.exceptions import MCPError
from mcp.types import INVALID_PARAMS

from advisors.registry import usable_advisor_names
from sumo_runtime.events import parse_scenario
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.sources import network_name

from . import control_tools, decision_tools, perception_tools
from .decision_log import DECISION_LOG_CAP, READ_BYTES, SOURCES
from .errors import UserError
from .live_run import LiveRun
from .prompt import network_prompt, system_prompt
from .session import Session
from .settings import ServerSettings
from .tool_arguments import MAX_ID
from .tool_server import ToolServer
from .toolkit import Toolset
from .view_routes import view_handlers

T = TypeVar("T")
# the scenario resource's junctions, in words (it is read by models: one line, no repeats)
SCENARIO_FORMAT = (
    "junctions: name -> sumo_id; phases: P<n> -> the movements it gives green; movements: "
    "approach edge -> each movement from it as <direction><lanes> (its id: <edge>-<direction>;"
    " s through, l left, r right, t u-turn; p: permissive, green in every phase). The full "
    "layout: get_intersection_layout"
)


def toolsets(advisors: Sequence[str]) -> tuple[Toolset, ...]:
    """The tools in the order clients list them; get_auxiliary_decision offers ``advisors``."""
    return (
        control_tools.SESSION,
        perception_tools.TOOLS,
        decision_tools.advice(advisors),
        decision_tools.TOOLS,
        control_tools.CONTROL,
    )


def instructions(autopilot: str) -> str:
    return (
        "You control traffic signals in a SUMO simulation. Read a junction with the "
        "perception tools, consult get_auxiliary_decision, check your choice with "
        "evaluate_action_feasibility, apply it with set_phase, explain it with "
        "justify_decision_logic, then step. The prompt 'la_light' holds the full method. "
        "On a big map, get_network_situation lists the junctions that need you (prompt "
        "'la_light_network': supervising them all). "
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
    # only the advisors with weights for the served network are offered
    served = session.served
    tools = toolsets(usable_advisor_names(network_name(served.network), served.phases))
    for toolset in tools:
        toolset.register(server)
    _add_resources(server, session, tools)
    _add_prompts(server, session)
    _add_view(server, session)
    return server


def _scenario_json(run: LiveRun) -> str:
    junctions = {}
    for jid, j in run.network.junctions.items():
        movements: dict[str, list[str]] = {}
        for mv in j.movements:
            permissive = "p" if mv.id in j.permissive else ""
            movements.setdefault(mv.edge, []).append(f"{mv.direction}{len(mv.lanes)}{permissive}")
        junctions[run.names.name[jid]] = {
            "sumo_id": jid,
            "phases": {p.label: " ".join(p.movements) for p in j.phases},
            "movements": {edge: " ".join(ms) for edge, ms in movements.items()},
        }
    scenario = run.describe().model_dump(mode="json")
    return json.dumps(
        {"scenario": scenario, "format": SCENARIO_FORMAT, "junctions": junctions},
        separators=(",", ":"),
    )


async def _invalid_params(pending: Awaitable[T]) -> T:
    """``pending``, with a caller's mistake as an invalid-params error (not an exception the
    SDK logs with its traceback)."""
    try:
        return await pending
    except UserError as exc:
        raise MCPError(INVALID_PARAMS, str(exc)) from None


def _add_resources(server: ToolServer, session: Session, tools: Sequence[Toolset]) -> None:
    # static resources get no request context, so these read the session they close over
    @server.resource(
        "lalight://scenario",
        mime_type="application/json",
        description="The loaded scenario, and each junction's SUMO id, phases and movements",
    )
    async def scenario_resource() -> str:
        return await _invalid_params(session.call(lambda: _scenario_json(session.current())))

    schemas = json.dumps({n: s for t in tools for n, s in t.output_schemas().items()})

    @server.resource(
        "lalight://schemas",
        mime_type="application/json",
        description="JSON schema of each tool's structured result (sent with detail=true)",
    )
    async def output_schemas() -> str:
        return schemas

    def log_text(
        junction: str | None, source: str | None, since: str | None, limit: str | None
    ) -> str:
        run = session.current()
        name = None if junction is None else run.name(run.junction(junction))
        return run.log.text(name, source, since, limit)

    fit = f"the newest that fit {READ_BYTES // 1000} KB"
    filters = (
        f"Filters: junction (name or SUMO id), source ({', '.join(SOURCES)}), since (simulation"
        f" s), limit (the newest N, 1 to {DECISION_LOG_CAP}; without it, {fit})"
    )

    @server.resource(
        "lalight://decision-log",
        mime_type="application/x-ndjson",
        description=f"Decisions, {fit}: time, junction, source, phase, reason. "
        "lalight://decision-log{?junction,source,since,limit} filters them",
    )
    async def decision_log() -> str:
        return await _invalid_params(session.call(log_text, None, None, None, None))

    @server.resource(
        "lalight://decision-log{?junction,source,since,limit}",
        mime_type="application/x-ndjson",
        description=f"The decisions so far, newest last. {filters}",
    )
    async def decision_log_query(
        junction: str | None = None,
        source: str | None = None,
        since: str | None = None,
        limit: str | None = None,
    ) -> str:
        # form-filling clients send every field, the empty ones as ""
        given = [value or None for value in (junction, source, since, limit)]
        return await _invalid_params(session.call(log_text, *given))


def _add_prompts(server: ToolServer, session: Session) -> None:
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
                parse_scenario(run.spec.scenario),
            )

        return await _invalid_params(session.call(work))

    server.expect_prompt("la_light_network", set())

    @server.prompt(
        name="la_light_network",
        title="LA-Light prompt for the whole network",
        description="LA-Light for a model supervising every light, the autopilot driving "
        "those it leaves alone: acting on lights in trouble only",
    )
    async def la_light_network() -> str:
        def work() -> str:
            run = session.current()
            names = list(run.names.name.values())
            kinds = parse_scenario(run.spec.scenario)
            return network_prompt(names, run.spec.interlock, run.autopilot_name, kinds)

        return await _invalid_params(session.call(work))


def _add_view(server: ToolServer, session: Session) -> None:
    """The live web view, served beside /mcp over HTTP (stdio has no pages)."""
    for path, handler in view_handlers(session).items():
        server.custom_route(path, methods=["GET"])(handler)
