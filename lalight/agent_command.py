"""``lalight agent`` and the agent controllers of ``lalight run`` / ``bench``."""

from __future__ import annotations

import contextlib
import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TextIO

import anyio
from mcp import Client, MCPError, StdioServerParameters
from mcp.client.stdio import stdio_client

from advisors import check_name
from client_examples.agent_loop import (
    MODES,
    AgentConfig,
    DecisionAborted,
    LaLightAgent,
    trace_path,
)
from client_examples.agent_run import run_agent as run_loop
from client_examples.decision_trace import DecisionRecord, TraceWriter
from client_examples.llm_backends import make_backend
from server.cli_serve import SERVE_ERROR, innermost
from server.http_transport import TOKEN_ENV, load_token
from server.settings import AUTOPILOT
from sumo_runtime.errors import InputError
from sumo_runtime.events import parse_scenario
from sumo_runtime.metrics import Metrics
from sumo_runtime.run_setup import SERVER_FOLDER, check_inputs, check_run, clear_outputs
from sumo_runtime.run_spec import RunSpec, finite
from sumo_runtime.run_summary import AgentFigures, RunSummary
from sumo_runtime.sources import resolve_network

from .controllers import check_weights

LLM_ENV = "LALIGHT_LLM"  # e.g. openai:gpt-4o-mini; unset means the rule-based reasoner
SERVER_LOG = "server.log"
START_SECONDS = 60.0  # for our HTTP server to listen (--view)


@dataclass(frozen=True)
class AgentOptions:
    """How the agent runs; what it runs is a ``RunSpec``."""

    mode: str = "la-light"
    llm: str = "rule"
    url: str | None = None  # an MCP server already running; it keeps its own scenario
    # stdio | memory (in this process, still over MCP) | http (a server of ours on a free
    # loopback port, whose live view can be watched)
    transport: str = "stdio"
    deadline: float = 20.0
    concurrency: int = 4
    use_snapshot: bool = True
    base_url: str | None = None
    autopilot: str = AUTOPILOT
    images: bool = False  # attach render_junction's picture to the LLM's task
    pictures: int = 0  # pictures of the most interesting decisions kept in OUT/pictures
    gui: bool = False  # our server's simulation in sumo-gui
    pace: float | None = None  # network mode: simulated s per wall s, not waiting for the LLM

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise InputError(f"unknown mode {self.mode!r}; valid: {', '.join(MODES)}")
        if self.mode == "vanilla-llm" and self.llm == "rule":
            raise InputError(
                f"vanilla-llm needs an LLM: pass --llm or set {LLM_ENV} to openai:MODEL or "
                "anthropic:MODEL (with OPENAI_BASE_URL / OPENAI_API_KEY or ANTHROPIC_API_KEY)"
            )
        if self.url is not None and not self.url.startswith(("http://", "https://")):
            raise InputError(f"--url must be an http:// or https:// URL, got {self.url!r}")
        if self.url is not None and self.transport == "http":
            raise InputError("--view serves a run of its own: it cannot be combined with --url")
        if self.url is not None and self.gui:
            raise InputError("--gui runs a simulation of its own: it cannot be combined with --url")
        check_name(self.autopilot, "autopilot")
        deadline = finite("deadline", self.deadline)
        if deadline <= 0:
            raise InputError(f"deadline must be a positive number of seconds, got {deadline:g}")
        if self.concurrency < 1:
            raise InputError(f"concurrency must be at least 1, got {self.concurrency}")
        if self.pictures < 0:
            raise InputError(f"pictures must be 0 or more, got {self.pictures}")


def default_llm() -> str:
    return os.environ.get(LLM_ENV, "rule")


def _url_target(url: str) -> Any:
    """What a client connects to for the server at ``url``, with $LALIGHT_TOKEN if set."""
    token = load_token(None)
    if not token:
        return url
    import httpx2
    from mcp.client.streamable_http import streamable_http_client

    http = httpx2.AsyncClient(headers={"Authorization": f"Bearer {token}"}, timeout=120)
    return streamable_http_client(url, http_client=http)


def _target(spec: RunSpec, options: AgentOptions, sim_out: Path, errlog: TextIO) -> Any:
    if options.url:
        return _url_target(options.url)
    if options.transport == "memory":
        from server.app import build_server
        from server.settings import ServerSettings

        return build_server(
            spec,
            ServerSettings(autopilot=options.autopilot, out_dir=sim_out, gui=options.gui),
            log_level="WARNING",  # a batch run reports through its summary, not log lines
        )
    server = StdioServerParameters(
        command=sys.executable,
        args=["-m", "server", *_serve_argv(spec, options, sim_out)],
        env=_server_env(),
    )
    return stdio_client(server, errlog=errlog)


def served_run(options: AgentOptions) -> tuple[dict[str, Any], float]:
    """The scenario the server at ``--url`` runs (``lalight://scenario``) and its simulation
    clock now, read over a connection of their own before anything is written."""

    async def read() -> tuple[dict[str, Any], float]:
        async with Client(_url_target(str(options.url))) as client:
            text = (await client.read_resource("lalight://scenario")).contents[0].text
            metrics = await client.call_tool("get_metrics", {"detail": True})
        clock = (metrics.structured_content or {}).get("time")
        scenario = json.loads(text).get("scenario")
        if metrics.is_error or clock is None or not isinstance(scenario, dict):
            raise InputError(
                f"the MCP server at {options.url} did not say which run it serves and how far "
                "along (lalight://scenario, get_metrics): is it an LA-Light server?"
            )
        if (metrics.structured_content or {}).get("final"):
            raise InputError(
                f"the run the MCP server at {options.url} serves is over (t={clock:g} s, its "
                "horizon): call its load_scenario for a new one, or start another server"
            )
        return scenario, float(clock)

    try:
        return anyio.run(read)
    except Exception as exc:
        error = _server_error(exc, options, Path(os.devnull))
        if error is None:
            raise
        raise error from exc


def check_served_run(asked: dict[str, Any], served: dict[str, Any], url: str) -> None:
    """ValueError when the run options given beside ``--url`` (``asked``: option -> value,
    only those given) name another run than the server's: it runs its own."""

    def same(key: str, value: Any) -> bool:
        if key == "scenario":  # emv+so is so+emv
            return parse_scenario(str(served.get(key))) == parse_scenario(str(value))
        return str(served.get(key)) == str(value)

    differ = [f"--{k} {v}" for k, v in asked.items() if not same(k, v)]
    if differ:
        runs = " / ".join(str(served.get(k)) for k in ("network", "scenario", "seed", "horizon"))
        raise InputError(
            f"the MCP server at {url} runs {runs} (network / scenario / seed / horizon), not "
            f"what {', '.join(differ)} asks for; leave those out to drive its run, or start "
            "a server for that run"
        )


class ServerStopped(RuntimeError):
    """Our own MCP server ended under the agent (killed, or out of memory): no mistake of
    the caller's and no bug of the agent's; said in one line with where its output is."""


def _serve_argv(spec: RunSpec, options: AgentOptions, sim_out: Path) -> list[str]:
    gui = ["--gui"] if options.gui else []
    return [*spec.to_argv(), "--autopilot", options.autopilot, "--out", str(sim_out), *gui]


def _server_env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}


@contextlib.contextmanager
def _http_server(
    spec: RunSpec, options: AgentOptions, sim_out: Path, errlog: TextIO
) -> Iterator[str]:
    """Our server over HTTP on a free loopback port for the run; its /mcp URL. The live view
    is printed for the user to open."""
    from server.local_port import free_port, wait_listening

    port = free_port()
    argv = ["-m", "server", "--transport", "http", "--port", str(port)]
    env = {k: v for k, v in _server_env().items() if k != TOKEN_ENV}  # loopback: no token
    proc = subprocess.Popen(
        [sys.executable, *argv, *_serve_argv(spec, options, sim_out)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=errlog,
    )
    try:
        deadline = time.monotonic() + START_SECONDS
        while not wait_listening(port, 0.5):  # a server that stopped is reported at once
            if proc.poll() is not None or time.monotonic() > deadline:
                errlog.flush()
                said = _said_error(Path(errlog.name))
                if said is not None:
                    raise said
                raise ServerStopped(f"the MCP server did not start; its output is in {errlog.name}")
        print(f"live view: http://127.0.0.1:{port}/view", file=sys.stderr, flush=True)
        yield f"http://127.0.0.1:{port}/mcp"
    finally:
        proc.send_signal(signal.SIGTERM)  # a clean stop (uvicorn shuts the lifespan down)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()


def _said_error(server_log: Path) -> ValueError | None:
    """The error line our own server ended with, as the caller's mistake it names."""
    said = [line for line in server_log.read_text().splitlines() if SERVE_ERROR in line]
    return InputError(said[-1].split(SERVE_ERROR, 1)[1]) if said else None


def _server_error(exc: Exception, options: AgentOptions, server_log: Path) -> Exception | None:
    """What ``exc`` from the MCP client means to the user: a server that cannot be reached,
    or the error line our own server ended with; None for anything else."""
    import httpx2

    error = innermost(exc)
    said = str(error).strip() or type(error).__name__
    if options.url and isinstance(error, DecisionAborted):  # a call the loop needs, refused
        return InputError(f"the MCP server at {options.url} refused a call: {said}")
    if options.url and isinstance(error, httpx2.ConnectError):
        return InputError(f"cannot reach the MCP server at {options.url}: {said}")
    if options.url and isinstance(error, httpx2.HTTPError):
        return InputError(f"the MCP server at {options.url} stopped answering ({said})")
    if options.url and isinstance(error, MCPError):
        hint = "" if os.environ.get(TOKEN_ENV) else f"; if it needs a token, set ${TOKEN_ENV}"
        return InputError(f"the MCP server at {options.url} failed: {error}{hint}")
    if options.url or options.transport != "stdio" or not isinstance(error, MCPError):
        return None
    return _said_error(server_log) or ServerStopped(
        f"the MCP server stopped ({error}); its output is in {server_log}"
    )


def _connect_and_run(
    spec: RunSpec, options: AgentOptions, out: Path, *loop_args: Any
) -> tuple[dict[str, Any], LaLightAgent]:
    """``run_loop`` over the target of ``options``; our own stdio server's stderr (its log
    lines, or why it stopped) goes to ``out/server.log``."""
    server_log = out / SERVER_LOG
    try:
        with server_log.open("w") as errlog, contextlib.ExitStack() as stack:
            if options.transport == "http":
                url = stack.enter_context(_http_server(spec, options, out / SERVER_FOLDER, errlog))
                target: Any = url
            else:
                target = _target(spec, options, out / SERVER_FOLDER, errlog)
            try:
                return anyio.run(run_loop, target, *loop_args)
            except Exception as exc:
                error = _server_error(exc, options, server_log)
                if error is None:
                    raise
                raise error from exc
    finally:
        if not server_log.stat().st_size:
            server_log.unlink()  # no server of ours ran: it was in-process or at --url


def agent_figures(
    agent: LaLightAgent, records: list[DecisionRecord], started_at: float = 0.0
) -> AgentFigures:
    """The run's counts; the LLM's from every request sent, one given up on at a deadline
    (whose answer no record holds) included."""
    pacer = getattr(agent, "pacer", None)
    simulated = agent.time - pacer.start_time if pacer is not None else 0.0
    meter = agent.backend.meter if agent.backend is not None else None
    return AgentFigures(
        llm=agent.llm_label,
        decisions=len(records),
        fallbacks=sum(r.fallback for r in records),
        blocked_phase_greens=sum(r.blocked_phase for r in records),
        llm_calls=meter.requests if meter else 0,
        request_chars=meter.chars if meter else 0,
        cacheable_chars=meter.cacheable_chars if meter else 0,
        **{
            name: sum(getattr(r, name) for r in records)
            for name in ("response_chars", "tokens_in", "tokens_out", "tokens_cached")
        },
        pace=pacer.pace if pacer is not None else 0.0,
        wall_per_simulated=round(agent.wall_s / simulated, 4) if simulated else 0.0,
        started_at=started_at,
    )


def run_agent(
    spec: RunSpec, options: AgentOptions, out: Path, started_at: float = 0.0
) -> RunSummary:
    """Run the agent and write summary.json and trace.jsonl (plus the simulation's
    tripinfo.xml and events.json when the server ran here) into ``out``. ``started_at``: the
    server's clock when the agent joined its run (``--url``; 0 for a run of its own)."""
    backend = make_backend(options.llm, base_url=options.base_url, timeout=options.deadline)
    if backend is not None:  # before --out is touched: no key or no endpoint is one error
        anyio.run(backend.check)
    # the agent's settings that the options carry, under the same names
    shared = [f.name for f in dataclasses.fields(AgentConfig) if hasattr(options, f.name)]
    config = AgentConfig(**{name: getattr(options, name) for name in shared})
    inputs = () if options.url else resolve_network(spec.network, list(spec.routes)).files()
    if not options.url:  # our own server's run and autopilot, before --out is touched
        check_inputs(out, inputs)
        check_run(spec)
        check_weights([spec.network], [options.autopilot], spec.phases)
    clear_outputs(out, inputs)
    out.mkdir(parents=True, exist_ok=True)
    trace = TraceWriter(trace_path(out))
    scenario: dict[str, Any] = {}

    async def remember_scenario(client: Client) -> None:
        text = (await client.read_resource("lalight://scenario")).contents[0].text
        scenario.update(json.loads(text)["scenario"])

    started = time.perf_counter()
    metrics, agent = _connect_and_run(spec, options, out, config, backend, trace, remember_scenario)
    wall = round(time.perf_counter() - started, 2)
    records = trace.records
    summary = RunSummary(
        # from the server: with --url it runs its own scenario, not the one asked for here
        network=scenario.get("network", spec.network),
        scenario=scenario.get("scenario", spec.scenario),
        controller=options.mode,
        seed=scenario.get("seed", spec.seed),
        horizon=scenario.get("horizon", spec.horizon),
        metrics=Metrics.from_dict(metrics),
        junctions=len(scenario.get("junctions", [])),
        incidents=scenario.get("events", {}).get("roadblocks", 0),
        sensor_outage_share=scenario.get("sensor_outage_share", 0.0),
        synthetic_network=scenario.get("synthetic_network", False),
        agent=agent_figures(agent, records, started_at),
        spec=None if options.url else spec,
        wall_seconds=wall,
    )
    sim_out = out / SERVER_FOLDER
    if (sim_out / "tripinfo.xml").exists():
        (out / "tripinfo.xml").write_bytes((sim_out / "tripinfo.xml").read_bytes())
        (out / "events.json").write_bytes((sim_out / "events.json").read_bytes())
    if options.pictures:
        agent.pictures.write(out)
    summary.write(out)  # last: a folder without summary.json holds no finished run
    return summary
