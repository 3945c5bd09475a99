"""Control and session tools: the junctions and scenario of the run, setting phases,
stepping the simulation and its metrics."""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Callable
from typing import Annotated

import anyio
import anyio.from_thread
import anyio.lowlevel
from anyio.lowlevel import EventLoopToken
from anyio.streams.memory import MemoryObjectReceiveStream, MemoryObjectSendStream
from mcp.server.mcpserver import Context
from mcp.server.mcpserver.exceptions import ToolError
from mcp.types import CallToolResult
from pydantic import Field

from sumo_runtime.events import EVENT_KINDS

from . import control_models as cm
from .autopilot import MAX_HOLD_S
from .live_run import LiveRun
from .stepping import MAX_STEP
from .tool_arguments import WHOLE, Detail, Explanation, JunctionId, PhaseId
from .toolkit import (
    READ,
    RESET,
    SET,
    WRITE,
    Toolset,
    answer,
    call_run,
    client_name,
    doc,
    session_of,
)

PROGRESS_BUFFER = 16  # reports waiting for a slow client; more are dropped
PROGRESS_TIMEOUT = 2.0  # s a progress report may take before it is given up

# two sets, so that clients list the session tools first and control last, as always
SESSION = Toolset()
CONTROL = Toolset()


SESSION.run_tool(
    READ,
    cm.JunctionList,
    doc(
        "The signalised junctions: name (used in replies; the SUMO id is accepted too),"
        " approaches, phases; the autopilot advisor.",
        "none.",
        "network, scenario, time, autopilot, junctions.",
        "J: 4 approaches, phases P1, P2, P3, P4",
    ),
    LiveRun.list_junctions,
)


@SESSION.tool(
    RESET,
    cm.ScenarioLoaded,
    doc(
        "Start a new simulation, discarding the current one. Networks: the served one "
        "(default; by name or path), three_way, four_way, shanghai (synthetic 18-junction grid).",
        f"network, scenario ({', '.join(['normal', *EVENT_KINDS])} or joined: emv+so), seed, "
        "horizon (s; "
        "default: served).",
        "what was loaded, scheduled events.",
        '{"scenario": "emv"}',
    ),
)
async def load_scenario(
    ctx: Context,
    # no length bound in the schema (bytes in every listing): an unknown one's echo is cut
    network: str | None = None,
    scenario: Annotated[str, Field(min_length=1, max_length=40)] = "normal",
    seed: Annotated[int, Field(strict=True, ge=0, le=2**31 - 1), WHOLE] = 1,
    horizon: Annotated[float, Field(strict=True, ge=1, le=86400)] | None = None,
    detail: Detail = False,
) -> CallToolResult:
    session = session_of(ctx)
    return await answer(
        session.call(session.load_scenario, network, scenario, seed, horizon), detail
    )


@CONTROL.tool(
    SET,
    cm.SetPhaseResult,
    doc(
        "Request the next green. The interlock runs yellow, all-red and minimum green; "
        "an early request is deferred (a newer one replaces it). The junction is yours "
        "until the next step ends, or hold_s seconds, or until emergency vehicle "
        "until_left has left it.",
        "junction_id, phase_id, explanation (logged), hold_s, until_left (optional).",
        "applied | kept | deferred, green_at, reason, hold.",
        "P2 applied (green at t=308)",
    ),
)
async def set_phase(
    ctx: Context,
    junction_id: JunctionId,
    phase_id: PhaseId,
    explanation: Explanation = "",
    hold_s: Annotated[Annotated[int, Field(strict=True, ge=1, le=MAX_HOLD_S)] | None, WHOLE] = None,
    until_left: str | None = None,
    detail: Detail = False,
) -> CallToolResult:
    client = client_name(ctx)
    return await call_run(
        ctx,
        LiveRun.set_phase,
        junction_id,
        str(phase_id),
        explanation,
        client,
        hold_s,
        until_left,
        detail=detail,
    )


@CONTROL.tool(
    WRITE,
    cm.StepResult,
    doc(
        "Advance the simulation (default: one decision interval). Junctions not set since the"
        " last step follow the autopilot; the reply says what it did, and lists "
        "roadblocks and emergency vehicles reaching or leaving junctions.",
        "seconds (optional).",
        "time, arrivals, events, autopilot, done.",
        "t=310 s: +4 arrived, 61 running; events: emv1 approaching J",
    ),
)
async def step(
    ctx: Context,
    seconds: Annotated[Annotated[int, Field(strict=True, ge=1, le=MAX_STEP)] | None, WHOLE] = None,
    detail: Detail = False,
) -> CallToolResult:
    client = client_name(ctx)
    # a few seconds of simulation take milliseconds: only long steps report progress
    if (seconds or session_of(ctx).spec.interval) <= 60:
        return await call_run(ctx, LiveRun.step, seconds, None, gone_never, client, detail=detail)
    # The run's thread holds the session lock while it steps, so it must never wait on
    # the client: it drops progress into a small buffer, and a task here relays it (each
    # report bounded in time, dropped if the client is slow or gone).
    # A request cancelled while it steps (its client gone) ends at the next interval, so the
    # lock is not held for a step nobody waits for.
    send, receive = anyio.create_memory_object_stream[tuple[float, float]](PROGRESS_BUFFER)
    loop = anyio.lowlevel.current_token()  # the run's thread reports progress back to it
    gone = threading.Event()
    outcome: list[CallToolResult | ToolError] = []
    async with anyio.create_task_group() as tg:
        tg.start_soon(_relay_progress, ctx, receive)
        tg.start_soon(_set_when_cancelled, gone)
        try:
            outcome.append(
                await call_run(
                    ctx,
                    LiveRun.step,
                    seconds,
                    _progress(send, loop),
                    gone.is_set,
                    client,
                    detail=detail,
                )
            )
        except ToolError as exc:  # raised below, outside the task group's exception group
            outcome.append(exc)
        finally:
            send.close()
            tg.cancel_scope.cancel()  # progress still queued is of no use once the step is done
    if isinstance(outcome[0], ToolError):
        raise outcome[0]
    return outcome[0]


CONTROL.run_tool(
    READ,
    cm.MetricsReport,
    doc(
        "ATT, AWT, AETT, AEWT (emergency vehicles) so far; final from SUMO's trip "
        "records at the horizon.",
        "none.",
        "the metrics, trip counts, stuck vehicles, final.",
        "t=600: ATT 85.2 s, AWT 14.1 s, AETT 80.0 s, AEWT 9.0 s",
    ),
    LiveRun.get_metrics,
)


def _progress(
    send: MemoryObjectSendStream[tuple[float, float]], loop: EventLoopToken
) -> Callable[[float, float], None]:
    """A progress callback for the run's thread that queues a report at most every tenth of
    the way and never blocks (a full buffer drops the report)."""
    last = [0.0]

    def progress(done: float, total: float) -> None:
        if done - last[0] >= total / 10 or done == total:
            last[0] = done
            with contextlib.suppress(anyio.WouldBlock, anyio.BrokenResourceError, RuntimeError):
                anyio.from_thread.run_sync(send.send_nowait, (done, total), token=loop)

    return progress


def gone_never() -> bool:
    return False


async def _set_when_cancelled(event: threading.Event) -> None:
    try:
        await anyio.sleep_forever()
    finally:
        event.set()


async def _relay_progress(
    ctx: Context, receive: MemoryObjectReceiveStream[tuple[float, float]]
) -> None:
    async with receive:
        async for done, total in receive:
            with anyio.move_on_after(PROGRESS_TIMEOUT), contextlib.suppress(Exception):
                await ctx.report_progress(done, total, f"simulated {done:g} of {total:g} s")
