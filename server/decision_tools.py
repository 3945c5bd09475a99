"""Decision support and evaluation tools: a conventional controller's opinion, the phases
that can be chosen, and the paper's checks of a decision before and after it is made."""

# no ``from __future__ import annotations``: get_auxiliary_decision's advisor type is built
# per server, and read from its signature as defined
from collections.abc import Sequence
from typing import Annotated, Any, Literal

from mcp.server.mcpserver import Context
from mcp.types import CallToolResult
from pydantic import Field

from . import decision_models as dm
from .live_run import LiveRun
from .tool_arguments import Detail, Explanation, JunctionId, PhaseId
from .toolkit import READ, WRITE, Toolset, call_run, client_name, doc


def advice(advisors: Sequence[str]) -> Toolset:
    """get_auxiliary_decision, offering ``advisors`` only (those usable on the served
    network: its schema names none that has no weights for it)."""
    tools = Toolset()

    @tools.tool(
        READ,
        dm.AuxiliaryDecision,
        doc(
            "A conventional controller's choice now and why; by default auto, the one "
            "calibrated best on this network. No advisor sees emergency vehicles, incidents "
            "or failed sensors.",
            "junction_id, advisor (optional).",
            "phase_id, rationale.",
            "unitsa suggests P2: UniTSA moves on to P2 (p=0.83)",
        ),
    )
    async def get_auxiliary_decision(
        ctx: Context,
        junction_id: JunctionId,
        advisor: Literal[tuple(advisors)] | None = None,
        detail: Detail = False,
    ) -> CallToolResult:
        # advisors keep per-junction timers, but consulting one changes nothing in the run
        return await call_run(
            ctx, LiveRun.get_auxiliary_decision, junction_id, advisor, detail=detail
        )

    return tools


TOOLS = Toolset()  # the decision tools after get_auxiliary_decision, as clients list them


TOOLS.junction_tool(
    READ,
    dm.AvailableActions,
    doc(
        "Each phase: movements, blocked ones, whether all are blocked, earliest green "
        "(minimum green and yellow included).",
        "junction_id.",
        "per phase: movements, blocked ones, earliest_green, current.",
        "P1 (E1-s + E3-s) from t=120 CURRENT",
    ),
    LiveRun.get_available_actions,
)


@TOOLS.tool(
    READ,
    dm.Feasibility,
    doc(
        "Check a decision (a phase id, JSON text or object {phase_id, explanation}) before "
        "set_phase: what is wrong, or when its green starts, the queue and emergency "
        "vehicles it leaves on red.",
        "junction_id, decision.",
        "feasible, problems or consequences.",
        "feasible: P3 green at t=308, leaves 6 veh queued on red",
    ),
)
async def evaluate_action_feasibility(
    ctx: Context,
    junction_id: JunctionId,
    # a list arrives when a client sends JSON text that parses to one: reported, not refused
    decision: Annotated[str, Field(max_length=8000)]
    | Annotated[int, Field(strict=True)]
    | dict[str, Any]
    | list[Any],
    detail: Detail = False,
) -> CallToolResult:
    return await call_run(
        ctx, LiveRun.evaluate_action_feasibility, junction_id, decision, detail=detail
    )


@TOOLS.tool(
    WRITE,
    dm.Justification,
    doc(
        "Log why a decision is made; returns the facts for and against it (emergency "
        "vehicles, blocks, failed sensors, queues of other phases).",
        "junction_id, phase_id, explanation.",
        "serves, supporting, contradicting.",
        "P3 serves E2-s, E4-s. For: serves emergency vehicle emv3. Against: none.",
    ),
)
async def justify_decision_logic(
    ctx: Context,
    junction_id: JunctionId,
    phase_id: PhaseId,
    explanation: Explanation,
    detail: Detail = False,
) -> CallToolResult:
    client = client_name(ctx)
    return await call_run(
        ctx, LiveRun.justify_decision_logic, junction_id, str(phase_id), explanation, client,
        detail=detail,
    )  # fmt: skip
