"""The network supervisor in real time against a slow fake LLM (not a test).

``python -m benchmarks.network_realtime [--network N] [--scenario emv+rbi] [--seed 1]
[--horizon 3600] [--delay 1.5] [--pace 1] [--out DIR]``: the run (summary.json, trace.jsonl)
goes to DIR, the figures to stdout and DIR/realtime.json.

Runs ``lalight agent --mode network --pace P`` (a process of its own) against the
fake OpenAI-compatible endpoint answering every request after ``--delay`` s, and reports
what issue 28 asks of it: wall time against simulated time, the share of decisions that fell
back, LLM requests and request characters per simulated hour, and the cacheable share.

The fake model is a scripted supervisor, so only the cost and the pacing are measured, not
decision quality: for the first light its situation names with an emergency vehicle it
looks closer (one ``get_junction_situation`` call), then it asks for the phase that frees
each emergency vehicle within 8 s of its light (not one whose ETA is unknown: it barely
moves or its exit is full), held until the vehicle has left, unless its holds already hold
that light for it; every other light it leaves to the autopilot.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from benchmarks.result_file import report
from client_examples.decision_trace import read_trace
from sumo_runtime.run_summary import RunSummary
from testkit.fake_llm import FakeLLM, reply_text, reply_tools

EMERGENCY = re.compile(
    r"^(?P<light>\S+): EMERGENCY (?P<vehicle>\S+) for \S+ (?P<m>\d+) m[^(]*\((?P<phase>P\d+)"
    r"[^)]*\)(?:, (?:ETA (?P<eta>\d+) s|(?P<unknown>ETA unknown)))?",
    re.MULTILINE,
)
HELD = re.compile(r"(\S+) P\d+ until (\S+?)(?:,|$)")  # "your holds: J P1 until v, ..."
SERVE_WITHIN_S = 8


def supervisor(delay: float):
    """The scripted supervisor's answers, each after ``delay`` s."""

    def respond(body: dict[str, Any]) -> tuple[dict[str, Any], float]:
        messages = body["messages"]
        task = next(m["content"] for m in messages if m["role"] == "user")
        if messages[-1]["role"] == "user" and messages[-1]["content"].startswith("Not feasible"):
            return reply_text(""), delay  # leave those lights to the autopilot
        held = set(HELD.findall(task.partition("your holds: ")[2]))
        lights = [e for e in EMERGENCY.finditer(task) if (e["light"], e["vehicle"]) not in held]
        looked = any(m["role"] == "tool" for m in messages)
        if lights and not looked:
            light = lights[0]["light"]
            return reply_tools(("get_junction_situation", {"junction_id": light})), delay
        lines = []
        for e in lights:
            eta = e["eta"]
            if eta is None or int(eta) > SERVE_WITHIN_S:  # "ETA unknown": no green moves it
                continue
            lines.append(
                json.dumps(
                    {
                        "junction_id": e["light"],
                        "phase_id": e["phase"],
                        "until_left": e["vehicle"],
                        "explanation": f"{e['vehicle']} is {e['m']} m away: {e['phase']} frees it",
                    }
                )
            )
        return reply_text("\n".join(dict.fromkeys(lines))), delay

    return respond


def reasons(run: Path) -> dict[str, int]:
    """The fallbacks of the run's trace, by the start of their reason."""
    records = read_trace(run / "trace.jsonl")
    return dict(Counter(r["fallback_reason"][:40] for r in records if r["fallback"]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--network", default="../shared/networks/ingolstadt21/ingolstadt21.sumocfg")
    parser.add_argument("--scenario", default="emv+rbi")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--horizon", type=float, default=3600.0)
    parser.add_argument("--delay", type=float, default=1.5, help="s before each answer")
    parser.add_argument("--pace", type=float, default=1.0, help="simulated s per wall s")
    parser.add_argument("--out", default="runs/network_realtime")
    args = parser.parse_args()
    with FakeLLM(supervisor(args.delay)) as fake:
        command = [
            sys.executable, "-m", "lalight.cli", "agent", "--mode", "network",
            "--network", args.network, "--scenario", args.scenario, "--seed", str(args.seed),
            "--horizon", repr(args.horizon), "--llm", "openai:scripted-supervisor",
            "--base-url", fake.base_url, "--pace", repr(args.pace), "--out", args.out,
        ]  # fmt: skip
        subprocess.run(command, check=True, env={**os.environ, "OPENAI_API_KEY": "fake"})
        sent = len(fake.requests)
    summary = RunSummary.read(Path(args.out) / "summary.json")
    a = summary.agent
    assert a is not None
    rates = a.rates(summary.horizon)
    report(
        {
            "network": summary.network,
            "scenario": summary.scenario,
            "seed": summary.seed,
            "simulated_s": summary.horizon,
            "delay_s": args.delay,
            "pace": args.pace,
            "wall_per_simulated": a.wall_per_simulated,
            "decisions": a.decisions,
            "fallbacks": a.fallbacks,
            "fallback_share": round(a.fallbacks / a.decisions, 4) if a.decisions else 0.0,
            "fallback_reasons": reasons(Path(args.out)),
            "llm_requests": a.llm_calls,
            "requests_the_endpoint_received": sent,
            **rates,
            "att": summary.metrics.att,
            "aewt": summary.metrics.aewt,
        },
        str(Path(args.out) / "realtime.json"),
    )


if __name__ == "__main__":
    main()
