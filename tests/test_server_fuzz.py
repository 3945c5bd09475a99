from __future__ import annotations

import random
from pathlib import Path

import anyio
import pytest
from mcp import Client
from mcp.shared.exceptions import MCPError
from mcp.types import INVALID_PARAMS

from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .server_helpers import JUNCTION_TOOLS, MonitoredServer

GARBAGE = [
    None,
    "",
    "J",
    "J ",
    "j",
    "P1",
    "💥" * 50,
    "x" * 10_000,
    -1,
    0,
    3,
    2**63,
    1e308,
    float("nan"),
    [],
    {},
    {"a": 1},
    True,
    "'; DROP TABLE",
    "../../etc/passwd",
    "\x00",
]


def random_value(rng: random.Random):
    return rng.choice(
        GARBAGE
        + [
            rng.randint(-(10**9), 10**9),
            rng.random() * 1e6,
            "".join(chr(rng.randint(32, 0x2FFF)) for _ in range(20)),
        ]
    )


def random_call(rng: random.Random) -> tuple[str, dict]:
    kind = rng.random()
    if kind < 0.05:
        return rng.choice(["nope", "", "step ", "get_metrics2"]), {}
    if kind < 0.15:
        return "step", {"seconds": rng.choice([-5, 0, 1, 10**9, "ten", 2.5, None, 4000])}
    if kind < 0.2:
        return "load_scenario", {
            "network": random_value(rng),
            "scenario": random_value(rng),
            "horizon": random_value(rng),
        }
    if kind < 0.25:
        return rng.choice(["get_metrics", "list_junctions"]), {"junk": random_value(rng)}
    name = rng.choice(JUNCTION_TOOLS)
    args = {"junction_id": rng.choice(["J", "J", random_value(rng)])}
    if rng.random() < 0.1:
        args.pop("junction_id")
    if name in ("set_phase", "justify_decision_logic"):
        args["phase_id"] = rng.choice(["P1", "P4", 2, "P0", "P99", -3, random_value(rng)])
    if name == "justify_decision_logic":
        args["explanation"] = rng.choice(["because", random_value(rng)])
    if name == "evaluate_action_feasibility":
        args["decision"] = rng.choice(
            [
                '{"phase_id": "P2", "explanation": "x"}',
                '{"phase_id": ',
                "{}",
                "[1,2]",
                '{"phase_id": {"nested": 1}, "explanation": 5}',
                random_value(rng),
            ]
        )
    if name == "get_auxiliary_decision":
        args["advisor"] = rng.choice(["sotl", "webster", "oracle", None, random_value(rng)])
    return name, args


def random_prompt_args(rng: random.Random) -> dict:
    args = {}
    if rng.random() < 0.8:
        args["junction_id"] = rng.choice(["J", str(random_value(rng))])
    if rng.random() < 0.2:
        args[rng.choice(["extra", "junction", ""])] = str(random_value(rng))
    return args


async def _fire(c: Client, batch: list, answered: dict[str, int]) -> None:
    for name, args in batch:
        with anyio.fail_after(60):  # a hang fails the test
            r = await c.call_tool(name, args)
        answered["error" if r.is_error else "ok"] += 1
        if r.is_error:  # one line that says what was wrong: never the bare sanitized text
            # an unexpected exception turns into, nor a dump
            message = r.content[0].text
            assert message.strip() != f"Error executing tool {name}"
            assert "\n" not in message and "pydantic" not in message, message


async def _stepper(c: Client) -> None:
    for _ in range(20):
        r = await c.call_tool("step", {"detail": True, "seconds": 30})
        assert not r.is_error, r.content[0].text


async def _run_to(c: Client, horizon: float) -> None:
    while True:
        t = await c.call_tool("get_phase_id", {"detail": True, "junction_id": "J"})
        if t.is_error:
            break
        now = t.structured_content["time"]
        if now >= horizon:
            break
        r = await c.call_tool("step", {"detail": True, "seconds": int(min(600, horizon - now))})
        assert not r.is_error, r.content[0].text


@pytest.mark.slow
def test_fuzzed_calls_are_all_answered_and_safe(tmp_path: Path) -> None:
    horizon = 1800
    srv = MonitoredServer(
        RunSpec(scenario="emv+rbi+so", horizon=horizon), ServerSettings(out_dir=tmp_path)
    )
    rng = random.Random(2024)
    calls = [random_call(rng) for _ in range(2400)]
    prompt_calls = [
        (rng.choice(["la_light", "la_light", "nope", ""]), random_prompt_args(rng))
        for _ in range(100)
    ]
    answered = {"ok": 0, "error": 0}

    async def go():
        async with Client(srv.server) as c:
            async with anyio.create_task_group() as tg:
                tg.start_soon(_stepper, c)
                for k in range(4):  # concurrent callers, interleaving with the steps
                    tg.start_soon(_fire, c, calls[k::4], answered)
            for name, args in prompt_calls:  # a prompt mistake is invalid params, not -32603
                try:
                    await c.get_prompt(name, args)
                except MCPError as exc:
                    assert exc.error.code == INVALID_PARAMS, exc.error
                    assert "\n" not in exc.error.message and "pydantic" not in exc.error.message
            await _run_to(c, horizon)  # the simulation still runs to its horizon afterwards
            return (await c.call_tool("get_metrics", {"detail": True})).structured_content

    final = anyio.run(go)
    assert answered["ok"] + answered["error"] == len(calls) >= 2000
    assert answered["ok"] > 200 and answered["error"] > 200
    assert final["final"] is True and final["vehicles"] > 500
    assert srv.monitors and all(m.observations >= horizon for m in srv.monitors.values())
    assert srv.violations == []
