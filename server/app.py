"""The LA-Light MCP server: the paper's toolkit plus control tools over one SUMO run."""

from __future__ import annotations

import json
import logging
from collections.abc import AsyncIterator, Awaitable, Callable
from contextlib import asynccontextmanager
from typing import Annotated, Literal

import anyio.from_thread
from mcp.server.mcpserver import Context, MCPServer
from mcp.server.mcpserver.exceptions import ToolError
from mcp.types import CallToolResult, TextContent, ToolAnnotations
from pydantic import BaseModel, Field

from sumo_runtime.run_spec import RunSpec
from sumo_runtime.simulation import SimulationError

from . import models as m
from .live_run import MAX_STEP, LiveRun, UserError
from .prompt import system_prompt
from .session import Session
from .settings import ServerSettings
from .tool_docs import DOCS

log = logging.getLogger("lalight.server")

JunctionId = Annotated[
    str, Field(min_length=1, max_length=200, description="traffic-light id from list_junctions")
]
PhaseId = Annotated[
    Annotated[str, Field(min_length=1, max_length=16)] | Annotated[int, Field(ge=0, le=999)],
    Field(description='phase id "P1".."Pn" (a bare number n means Pn)'),
]
AdvisorName = Literal[
    "unitsa",
    "max_pressure",
    "webster",
    "sotl",
    "fixed_time",
    "intellilight",
    "presslight",
    "attendlight",
]

READ = ToolAnnotations(
    read_only_hint=True, destructive_hint=False, idempotent_hint=True, open_world_hint=False
)
WRITE = ToolAnnotations(
    read_only_hint=False, destructive_hint=False, idempotent_hint=False, open_world_hint=False
)
SET = ToolAnnotations(
    read_only_hint=False, destructive_hint=False, idempotent_hint=True, open_world_hint=False
)
RESET = ToolAnnotations(
    read_only_hint=False, destructive_hint=True, idempotent_hint=False, open_world_hint=False
)


def _result(model: BaseModel) -> CallToolResult:
    text = model.to_text() if hasattr(model, "to_text") else model.model_dump_json()
    return CallToolResult(
        content=[TextContent(type="text", text=text)],
        structured_content=model.model_dump(mode="json"),
    )


def build_server(
    spec: RunSpec,
    settings: ServerSettings | None = None,
    session: Session | None = None,
    log_level: str = "INFO",
) -> MCPServer:
    """The server over ``session`` (a new one over ``spec`` unless given)."""
    session = session or Session(spec, settings)

    @asynccontextmanager
    async def lifespan(_: MCPServer) -> AsyncIterator[Session]:
        await session.call(session.load)
        try:
            yield session
        finally:
            await session.call(session.close)

    server = MCPServer(
        name="lalight",
        title="LA-Light traffic-signal control",
        instructions=(
            "You control traffic signals in a SUMO simulation. Read a junction with the "
            "perception tools, consult get_auxiliary_decision, check your choice with "
            "evaluate_action_feasibility, apply it with set_phase, explain it with "
            "justify_decision_logic, then step. The prompt 'la_light' holds the full method."
        ),
        version="0.1.0",
        lifespan=lifespan,
        log_level=log_level,
    )

    async def on_run(fn: Callable[[LiveRun], BaseModel], slow: bool = False) -> CallToolResult:
        def work() -> BaseModel:
            return fn(session.current())

        try:
            call = session.call if slow else session.call_inline
            return _result(await call(work))
        except UserError as exc:
            raise ToolError(str(exc)) from None
        except SimulationError as exc:
            raise ToolError(f"simulation error: {exc}") from None

    def tool(name: str, annotations: ToolAnnotations):
        return server.tool(name=name, description=DOCS[name], annotations=annotations)

    @tool("list_junctions", READ)
    async def list_junctions() -> Annotated[CallToolResult, m.JunctionList]:
        return await on_run(lambda r: r.list_junctions())

    @tool("load_scenario", RESET)
    async def load_scenario(
        network: Annotated[str, Field(min_length=1, max_length=500)] = "four_way",
        scenario: Annotated[str, Field(min_length=1, max_length=40)] = "normal",
        seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = 1,
        horizon: Annotated[float, Field(ge=1, le=86400)] = 3600.0,
    ) -> Annotated[CallToolResult, m.ScenarioLoaded]:
        allowed = {"three_way", "four_way", "shanghai", spec.network}
        if network not in allowed:
            raise ToolError(
                f"network {network!r} is not available; valid: {', '.join(sorted(allowed))}"
            )
        routes = spec.routes if network == spec.network else ()

        def work() -> BaseModel:
            return session.load(
                network=network, scenario=scenario, seed=seed, horizon=horizon, routes=routes
            ).describe()

        try:
            return _result(await session.call(work))
        except UserError as exc:
            raise ToolError(str(exc)) from None

    @tool("get_intersection_layout", READ)
    async def get_intersection_layout(
        junction_id: JunctionId,
    ) -> Annotated[CallToolResult, m.IntersectionLayout]:
        return await on_run(lambda r: r.layout(junction_id))

    @tool("get_signal_phase_structure", READ)
    async def get_signal_phase_structure(
        junction_id: JunctionId,
    ) -> Annotated[CallToolResult, m.PhaseStructure]:
        return await on_run(lambda r: r.phase_structure(junction_id))

    @tool("get_occupancy", READ)
    async def get_occupancy(junction_id: JunctionId) -> Annotated[CallToolResult, m.Occupancy]:
        return await on_run(lambda r: r.occupancy(junction_id))

    @tool("get_queue_length", READ)
    async def get_queue_length(
        junction_id: JunctionId,
    ) -> Annotated[CallToolResult, m.QueueLength]:
        return await on_run(lambda r: r.queues(junction_id))

    @tool("get_phase_id", READ)
    async def get_phase_id(junction_id: JunctionId) -> Annotated[CallToolResult, m.PhaseState]:
        return await on_run(lambda r: r.phase_state(junction_id))

    @tool("get_junction_situation", READ)
    async def get_junction_situation(
        junction_id: JunctionId,
    ) -> Annotated[CallToolResult, m.JunctionSituation]:
        return await on_run(lambda r: r.situation(junction_id))

    @tool("get_junction_snapshot", READ)
    async def get_junction_snapshot(
        junction_id: JunctionId,
    ) -> Annotated[CallToolResult, m.JunctionSnapshot]:
        return await on_run(lambda r: r.snapshot(junction_id))

    # advisors keep per-junction timers, but consulting one changes nothing in the simulation
    @tool("get_auxiliary_decision", READ)
    async def get_auxiliary_decision(
        junction_id: JunctionId, advisor: AdvisorName | None = None
    ) -> Annotated[CallToolResult, m.AuxiliaryDecision]:
        return await on_run(lambda r: r.auxiliary(junction_id, advisor))

    @tool("get_available_actions", READ)
    async def get_available_actions(
        junction_id: JunctionId,
    ) -> Annotated[CallToolResult, m.AvailableActions]:
        return await on_run(lambda r: r.actions(junction_id))

    @tool("evaluate_action_feasibility", READ)
    async def evaluate_action_feasibility(
        junction_id: JunctionId,
        decision: Annotated[str, Field(max_length=8000, description="raw decision text/JSON")],
    ) -> Annotated[CallToolResult, m.Feasibility]:
        return await on_run(lambda r: r.feasibility(junction_id, decision))

    @tool("justify_decision_logic", WRITE)
    async def justify_decision_logic(
        junction_id: JunctionId,
        phase_id: PhaseId,
        explanation: Annotated[str, Field(max_length=4000)],
    ) -> Annotated[CallToolResult, m.Justification]:
        return await on_run(lambda r: r.justify(junction_id, str(phase_id), explanation))

    @tool("set_phase", SET)
    async def set_phase(
        junction_id: JunctionId,
        phase_id: PhaseId,
        explanation: Annotated[str, Field(max_length=4000)] = "",
    ) -> Annotated[CallToolResult, m.SetPhaseResult]:
        return await on_run(lambda r: r.set_phase(junction_id, str(phase_id), explanation))

    @tool("step", WRITE)
    async def step(
        ctx: Context,
        seconds: Annotated[int | None, Field(ge=1, le=MAX_STEP)] = None,
    ) -> Annotated[CallToolResult, m.StepResult]:
        last = [0.0]

        def progress(done: float, total: float) -> None:
            # long steps report progress, at most every tenth of the way
            if done - last[0] >= total / 10 or done == total:
                last[0] = done
                anyio.from_thread.run(_report, ctx.report_progress, done, total)

        # a few seconds of simulation take milliseconds: only long steps leave the loop thread
        long_step = (seconds or session.spec.interval) > 60
        report = progress if long_step else None  # progress is sent from the worker thread
        return await on_run(lambda r: r.step(seconds, report), slow=long_step)

    @tool("get_metrics", READ)
    async def get_metrics() -> Annotated[CallToolResult, m.MetricsReport]:
        return await on_run(lambda r: r.metrics())

    @server.resource(
        "lalight://scenario",
        mime_type="application/json",
        description="The loaded network, scenario and every junction's layout",
    )
    async def scenario_resource() -> str:
        def work() -> str:
            run = session.current()
            return json.dumps(
                {
                    "scenario": run.describe().model_dump(mode="json"),
                    "junctions": {
                        jid: {
                            "layout": run.layout(jid).model_dump(mode="json")["movements"],
                            "phases": run.phase_structure(jid).phases,
                        }
                        for jid in run.network.junctions
                    },
                },
                indent=1,
            )

        return await session.call(work)

    @server.resource(
        "lalight://decision-log",
        mime_type="application/x-ndjson",
        description="Every decision so far: time, junction, source, phase, reason",
    )
    async def decision_log() -> str:
        return await session.call_inline(lambda: session.current().decision_log_text())

    @server.prompt(
        name="la_light",
        title="LA-Light system prompt",
        description="The paper's LA-Light prompt: task, tools, observations, "
        "attention points and output format, for one junction",
    )
    async def la_light(junction_id: str = "") -> str:
        def work() -> str:
            run = session.current()
            jid = junction_id or next(iter(run.network.junctions))
            return system_prompt(run.phase_structure(jid), run.layout(jid))

        try:
            return await session.call_inline(work)
        except UserError as exc:
            raise ValueError(str(exc)) from None

    return server


async def _report(fn: Callable[..., Awaitable[None]], done: float, total: float) -> None:
    await fn(done, total, f"simulated {done:g} of {total:g} s")
