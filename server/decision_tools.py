"""Decision support and evaluation tools: a conventional controller's opinion, the phases
that can be chosen, and the paper's checks of a decision before and after it is made."""

from __future__ import annotations

from typing import Annotated, Literal

from mcp.server.mcpserver import Context
from mcp.types import CallToolResult
from pydantic import Field

from advisors import ADVISORS

from . import decision_models as dm
from .live_run import LiveRun
from .toolkit import READ, WRITE, Explanation, J, JunctionId, PhaseId, Toolset, call_run, doc

TOOLS = Toolset()
AdvisorName = Literal[tuple(ADVISORS)]  # the registry's names, in its order


@TOOLS.tool(
    READ,
    doc(
        "Ask a conventional controller which phase it would choose now, with its rationale. "
        "Advisors: unitsa (default; the universal RL controller, keep or next phase), "
        "max_pressure, webster, sotl, fixed_time, intellilight, presslight, attendlight. Use it "
        "as a second opinion in normal traffic; check it against the situation in unusual "
        "events.",
        f"{J}; advisor (optional).",
        "phase_id and rationale.",
        'unitsa suggests P2: "UniTSA moves on to P2 (p=0.83)"',
    ),
)
async def get_auxiliary_decision(
    ctx: Context, junction_id: JunctionId, advisor: AdvisorName | None = None
) -> Annotated[CallToolResult, dm.AuxiliaryDecision]:
    # advisors keep per-junction timers, but consulting one changes nothing in the simulation
    return await call_run(ctx, LiveRun.get_auxiliary_decision, junction_id, advisor)


@TOOLS.tool(
    READ,
    doc(
        "The phases that can be chosen now: movements served, which of them are blocked, "
        "whether every served movement is blocked, and the earliest time its green can start "
        "(minimum green and yellow included).",
        J,
        "list of phase_id, movements, blocked_movements, fully_blocked, earliest_green, current.",
        "P1 (E1-s + E3-s) from t=120 CURRENT; P2 (E1-l + E3-l) from t=123 ALL BLOCKED",
    ),
)
async def get_available_actions(
    ctx: Context, junction_id: JunctionId
) -> Annotated[CallToolResult, dm.AvailableActions]:
    return await call_run(ctx, LiveRun.get_available_actions, junction_id)


@TOOLS.tool(
    READ,
    doc(
        "Check a decision before executing it: it must be JSON of the form "
        '{"phase_id": "P<n>", "explanation": "..."}, name an existing phase of this junction, '
        "and not give green only to blocked movements. Returns the exact problems to fix.",
        f"{J}; decision (str): your raw decision text or JSON.",
        "feasible (bool), phase_id, problems, warnings.",
        'decision \'{"phase_id": "P5", "explanation": "..."}\' -> not feasible: junction J has '
        "no phase 'P5'; valid: P1, P2, P3, P4",
    ),
)
async def evaluate_action_feasibility(
    ctx: Context,
    junction_id: JunctionId,
    decision: Annotated[str, Field(max_length=8000, description="raw decision text/JSON")],
) -> Annotated[CallToolResult, dm.Feasibility]:
    return await call_run(ctx, LiveRun.evaluate_action_feasibility, junction_id, decision)


@TOOLS.tool(
    WRITE,
    doc(
        "Record the reasoning behind a decision in the decision log and get back the facts "
        "that support or contradict it (what the phase serves, emergency vehicles, blocked "
        "movements, failed sensors, queues versus the alternatives).",
        f'{J}; phase_id (str, e.g. "P2"); explanation (str).',
        "serves, supporting facts, contradicting facts.",
        "P3 serves E2-s, E4-s. For: serves emergency vehicle emv3 on E4-s. Against: none.",
    ),
)
async def justify_decision_logic(
    ctx: Context, junction_id: JunctionId, phase_id: PhaseId, explanation: Explanation
) -> Annotated[CallToolResult, dm.Justification]:
    return await call_run(
        ctx, LiveRun.justify_decision_logic, junction_id, str(phase_id), explanation
    )
