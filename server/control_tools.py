"""Control and session tools: the junctions and scenario of the run, setting phases,
stepping the simulation and its metrics."""

from __future__ import annotations

import contextlib
import threading
from collections.abc import Callable
from typing import Annotated

import anyio
import anyio.from_thread
from anyio.streams.memory import MemoryObjectReceiveStream, MemoryObjectSendStream
from mcp.server.mcpserver import Context
from mcp.server.mcpserver.exceptions import ToolError
from mcp.types import CallToolResult
from pydantic import Field

from . import control_models as cm
from .live_run import MAX_STEP, LiveRun
from .toolkit import (
    READ,
    RESET,
    SET,
    WRITE,
    Explanation,
    J,
    JunctionId,
    PhaseId,
    Toolset,
    answer,
    call_run,
    doc,
    session_of,
)

PROGRESS_BUFFER = 16  # reports waiting for a slow client; more are dropped
PROGRESS_TIMEOUT = 2.0  # s a progress report may take before it is given up

# two sets, so that clients list the session tools first and control last, as always
SESSION = Toolset()
CONTROL = Toolset()


@SESSION.tool(
    READ,
    doc(
        "List the signalised junctions of the loaded network with their approaches and phases.",
        "none.",
        "network, scenario, simulation time and, per junction, its id, approaches and phase ids.",
        '{"junctions": [{"junction_id": "J", "approaches": 4, "phases": ["P1","P2","P3","P4"]}]}',
    ),
)
async def list_junctions(ctx: Context) -> Annotated[CallToolResult, cm.JunctionList]:
    return await call_run(ctx, LiveRun.list_junctions)


@SESSION.tool(
    RESET,
    doc(
        "Start a new simulation, discarding the current one. Networks: three_way, four_way, "
        "shanghai (synthetic 18-junction grid), or the network the server was started with.",
        "network (str), scenario (str: normal, emv, rbi, so or a combination like emv+so), "
        "seed (int), horizon (seconds).",
        "what was loaded and how many events are scheduled.",
        '{"network": "four_way", "scenario": "emv", "seed": 1, "horizon": 3600}',
    ),
)
async def load_scenario(
    ctx: Context,
    network: Annotated[str, Field(min_length=1, max_length=500)] = "four_way",
    scenario: Annotated[str, Field(min_length=1, max_length=40)] = "normal",
    seed: Annotated[int, Field(ge=0, le=2**31 - 1)] = 1,
    horizon: Annotated[float, Field(ge=1, le=86400)] = 3600.0,
) -> Annotated[CallToolResult, cm.ScenarioLoaded]:
    session = session_of(ctx)
    return await answer(session.call(session.load_scenario, network, scenario, seed, horizon))


@CONTROL.tool(
    SET,
    doc(
        "Request the next green phase. The safety interlock runs the yellow (and all-red) "
        "and enforces minimum green: an early request is deferred, never executed early, and "
        "the reply says when the green starts. Requesting the current phase keeps it.",
        f'{J}; phase_id (str, e.g. "P2"); explanation (str, optional, logged).',
        "status applied | kept | deferred, green_at, reason.",
        "P2 applied (green at t=308): transition started (yellow first)",
    ),
)
async def set_phase(
    ctx: Context, junction_id: JunctionId, phase_id: PhaseId, explanation: Explanation = ""
) -> Annotated[CallToolResult, cm.SetPhaseResult]:
    return await call_run(ctx, LiveRun.set_phase, junction_id, str(phase_id), explanation)


@CONTROL.tool(
    WRITE,
    doc(
        "Advance the simulation. Junctions that got no set_phase in the interval follow the "
        "autopilot advisor. Default: one decision interval (5 s).",
        "seconds (int, 1..3600, optional).",
        "new time, arrivals, running vehicles, events that started or ended, done flag.",
        "t=310 s: +4 arrived, 61 running; events: roadblock rbi0 started",
    ),
)
async def step(
    ctx: Context, seconds: Annotated[int | None, Field(ge=1, le=MAX_STEP)] = None
) -> Annotated[CallToolResult, cm.StepResult]:
    # a few seconds of simulation take milliseconds: only long steps leave the loop thread
    if (seconds or session_of(ctx).spec.interval) <= 60:
        return await call_run(ctx, LiveRun.step, seconds, None)
    # The worker thread holds the session lock while it steps, so it must never wait on
    # the client: it drops progress into a small buffer, and a task here relays it (each
    # report bounded in time, dropped if the client is slow or gone).
    # A request cancelled while it steps (its client gone) ends at the next interval, so the
    # lock is not held for a step nobody waits for.
    send, receive = anyio.create_memory_object_stream[tuple[float, float]](PROGRESS_BUFFER)
    gone = threading.Event()
    outcome: list[CallToolResult | ToolError] = []
    async with anyio.create_task_group() as tg:
        tg.start_soon(_relay_progress, ctx, receive)
        tg.start_soon(_set_when_cancelled, gone)
        try:
            outcome.append(
                await call_run(ctx, LiveRun.step, seconds, _progress(send), gone.is_set, slow=True)
            )
        except ToolError as exc:  # raised below, outside the task group's exception group
            outcome.append(exc)
        finally:
            send.close()
            tg.cancel_scope.cancel()  # progress still queued is of no use once the step is done
    if isinstance(outcome[0], ToolError):
        raise outcome[0]
    return outcome[0]


@CONTROL.tool(
    READ,
    doc(
        "Average travel time (ATT), waiting time (AWT) and the same for emergency vehicles "
        "(AETT, AEWT) so far; final values from SUMO's trip records once the horizon is reached.",
        "none.",
        "att, awt, aett, aewt, vehicles, finished, unfinished, final.",
        "t=600: ATT 85.2 s, AWT 14.1 s, AETT 80.0 s, AEWT 9.0 s over 498 vehicles",
    ),
)
async def get_metrics(ctx: Context) -> Annotated[CallToolResult, cm.MetricsReport]:
    return await call_run(ctx, LiveRun.get_metrics)


def _progress(send: MemoryObjectSendStream[tuple[float, float]]) -> Callable[[float, float], None]:
    """A progress callback for the worker thread that queues a report at most every tenth of
    the way and never blocks (a full buffer drops the report)."""
    last = [0.0]

    def progress(done: float, total: float) -> None:
        if done - last[0] >= total / 10 or done == total:
            last[0] = done
            with contextlib.suppress(anyio.WouldBlock, anyio.BrokenResourceError, RuntimeError):
                anyio.from_thread.run_sync(send.send_nowait, (done, total))

    return progress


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
