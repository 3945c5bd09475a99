"""One error path for the CLI: a mistake of the caller ends in one ``lalight: error:`` line
and exit 2; an internal error in one line naming a log with its traceback, and exit 1."""

from __future__ import annotations

import argparse
import json
import os
import re
import shlex
import socket
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import anyio
import pytest

from lalight import cli
from lalight.cli import main
from server.host_config import host_config
from server.http_transport import BearerAuth, load_token
from server.local_port import free_port, wait_listening
from sumo_runtime import run_setup
from sumo_runtime.errors import InputError, SimulationError
from sumo_runtime.run_setup import clear_outputs, output_folder, prepare_run
from sumo_runtime.run_spec import RunSpec
from sumo_runtime.scenarios import BUNDLED

from .conftest import ROOT
from .server_helpers import start_http_server

NET = BUNDLED["four_way"].net_file
OWN_DEMAND = '<routes><vehicle id="v0" depart="0"><route edges="{edges}"/></vehicle></routes>'


def _edges() -> str:
    """Two edges of four_way that make a route: one into the junction and one out."""
    from sumo_runtime.network_file import load_network

    model = load_network(NET)
    into = next(e for e, n in model.edge_to.items() if n == "J")
    out = sorted(model.edge_successors[into])[0]  # one a connection leads to
    return f"{into} {out}"


def _route_files(write: Callable[[str, str], str]) -> dict[str, str]:
    """The route files the cases name: malformed, empty of demand, or naming what SUMO would
    mishandle."""
    return {
        "bad_xml": write("bad.rou.xml", "<routes><vehicle"),
        "no_demand": write("vtypes.rou.xml", '<routes><vType id="car"/></routes>'),
        # SUMO would write these ids into tripinfo.xml unescaped
        "amp_id": write(
            "amp.rou.xml", OWN_DEMAND.replace('"v0"', '"a&amp;b"').format(edges=_edges())
        ),
        "quote_type": write(
            "quote.rou.xml",
            '<routes><vType id="c&quot;1"/><vehicle id="v0" type="c&quot;1" depart="0">'
            f'<route edges="{_edges()}"/></vehicle></routes>',
        ),
        # four_way has no U-turn: E3 does not follow -E3
        "dead_end": write(
            "dead_end.rou.xml",
            '<routes><vehicle id="v1" depart="0"><route edges="E1 -E3 E3 -E1"/></vehicle></routes>',
        ),
        "ghost": write(
            "ghost.rou.xml",
            '<routes><vehicle id="v1" depart="0"><route edges="ghost1 ghost2"/></vehicle>'
            '<trip id="t1" depart="1" from="ghostA" to="ghostB"/></routes>',
        ),
        "clashing_vtype": write(
            "clash.rou.xml",
            '<routes><vType id="lalight_car" vClass="bus"/>'
            + OWN_DEMAND.format(edges=_edges()).removeprefix("<routes>"),
        ),
    }


@pytest.fixture
def files(tmp_path: Path) -> dict[str, str]:
    """The inputs the cases name, written into ``tmp_path``."""

    def write(name: str, text: str) -> str:
        (tmp_path / name).write_text(text)
        return str(tmp_path / name)

    def sumocfg(name: str, **values: str) -> str:
        inputs = "".join(f'<{k.replace("_", "-")} value="{v}"/>' for k, v in values.items())
        return write(name, f"<configuration><input>{inputs}</input></configuration>")

    a_file = write("a_file", "not a folder")
    own_out = tmp_path / "own_out"
    own_out.mkdir()
    (own_out / "demand.rou.xml").write_text("<routes/>")
    return {
        "net": str(NET),
        "file": a_file,
        "under_file": f"{a_file}/sub",
        "missing_routes_cfg": sumocfg(
            "m.sumocfg", net_file=str(NET), route_files="nothere.rou.xml"
        ),
        "missing_add_cfg": sumocfg(
            "a.sumocfg",
            net_file=str(NET),
            route_files=write("ok.rou.xml", "<routes/>"),
            additional_files="nothere.add.xml",
        ),
        "bad_begin_cfg": sumocfg("b.sumocfg", net_file=str(NET), begin="soon"),
        **_route_files(write),
        "own_out": str(own_out),
        "own_demand": str(own_out / "demand.rou.xml"),
        "foreign_trace": write("foreign.jsonl", '{"time": 5, "latency": 1}\n'),
        "text_trace": write("text.jsonl", "hello\n"),
        "out": str(tmp_path / "out"),
    }


def _code(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:  # argparse's usage errors
        return int(exc.code or 0)


UNREACHABLE = "http://127.0.0.1:9/mcp"  # the discard port: nothing listens there

# (arguments with {placeholders} from ``files``, what the one error line must contain)
CASES = [
    (["run", "--network", "{missing_routes_cfg}"], "names route file"),
    (["run", "--network", "{missing_add_cfg}"], "names additional file"),
    (["run", "--network", "{bad_begin_cfg}"], "<begin> must be a number of seconds, got 'soon'"),
    (["run", "--network", "{net}", "--routes", "{bad_xml}"], "bad.rou.xml is not readable XML"),
    (["run", "--network", "{net}", "--routes", "{ghost}"], "vehicle 'v1' uses edge 'ghost1'"),
    (
        ["run", "--network", "{net}", "--routes", "{no_demand}"],
        "has no <vehicle>, <trip> or <flow>: a run would measure nothing",
    ),
    (
        [
            "train",
            "--advisor",
            "presslight",
            "--network",
            "{net}",
            "--routes",
            "{no_demand}",
            "--out",
            "{own_out}",
        ],
        "has no <vehicle>, <trip> or <flow>: a run would measure nothing",
    ),  # fmt: skip
    (
        ["run", "--network", "{net}", "--routes", "{dead_end}"],
        "vehicle 'v1' goes from edge '-E3' to edge 'E3', which no connection of",
    ),
    (["run", "--network", "{net}", "--routes", "{clashing_vtype}"], "vType 'lalight_car'"),
    (
        ["run", "--network", "{net}", "--routes", "{amp_id}"],
        "vehicle id 'a&b' holds '&', which SUMO",
    ),
    (["run", "--network", "{net}", "--routes", "{quote_type}"], "vType id 'c\"1' holds '\"'"),
    (
        ["run", "--network", "{net}", "--routes", "{own_demand}", "--out", "{own_out}"],
        "is an output of a run into",
    ),
    (["run", "--network", "four_way", "--out", "{file}"], "is a file, not a folder"),
    (["run", "--network", "four_way", "--out", "{under_file}"], "which is a file, not a folder"),
    # /sys takes no new folders, not even from root (chmod would not stop root)
    (["run", "--network", "four_way", "--out", "/sys/lalight-test"], "not a writable folder"),
    (["run", "--network", "four_way", "--out", ""], "--out must name a folder, got ''"),
    (["run", "--network", "four_way", "--seed=-1"], "seed must be a non-negative integer, got -1"),
    (["bench", "--networks", "four_way", "--out", ""], "--out must name a folder"),
    (["serve", "--port", "99999"], "--port: must be a port number from 1 to 65535, got '99999'"),
    (["serve", "--port", "http"], "--port: must be a port number"),
    (["serve", "--network", "atlantis"], "unknown network 'atlantis'; valid: a bundled network"),
    (["serve", "--out", "{file}"], "is a file, not a folder"),
    (["agent", "--network", "atlantis"], "unknown network 'atlantis'; valid"),
    (["agent", "--network", "four_way", "--scenario", "fog"], "valid: normal, emv, rbi, so"),
    (["agent", "--network", "four_way", "--autopilot", "magic"], "valid: fixed_time, webster"),
    (["agent", "--network", "four_way", "--url", UNREACHABLE], "cannot reach the MCP server"),
    (["agent", "--url", UNREACHABLE], "cannot reach the MCP server"),  # needs no --network
    (["agent"], "--network is needed (or --url, to drive a server's own run)"),
    (["agent", "--network", "four_way", "--url", "localhost:8765"], "--url must be an http://"),
    (["agent", "--network", "four_way", "--mode", "vanilla-llm"], "vanilla-llm needs an LLM"),
    (["agent", "--network", "four_way", "--deadline", "nan"], "deadline must be a finite number"),
    (["agent", "--network", "four_way", "--out", "{file}"], "is a file, not a folder"),
    (["agent", "--network", "four_way", "--realtime"], "pacing (--realtime, --pace) is for"),
    (["agent", "--network", "four_way", "--mode", "network", "--pace", "0"], "pace must be a"),
    (["agent", "--network", "four_way", "--mode", "network", "--pictures", "3"], "not with --mode"),
    (["run", "--network", "four_way", "--controller", "la-light", "--pace", "2"], "--pace is for"),
    (["report", "{foreign_trace}"], "line 1 is not a decision record of lalight agent"),
    (["report", "{text_trace}"], "line 1 is not JSON"),
    (["report", "{foreign_trace}", "--out", "{file}"], "is a file, not a folder"),
    (["report", "{foreign_trace}", "--pictures", "-2"], "--pictures: must be a whole number"),
    (["agent", "--network", "four_way", "--pictures", "x"], "--pictures: must be a whole number"),
    (["train", "--out", "{file}"], "is a file, not a folder"),
]


@pytest.mark.parametrize("args, expected", CASES, ids=[" ".join(a) for a, _ in CASES])
def test_mistake_gives_one_error_line(
    args: list[str],
    expected: str,
    files: dict[str, str],
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.delenv("LALIGHT_LLM", raising=False)
    monkeypatch.delenv("LALIGHT_TOKEN", raising=False)
    argv = [a.format(**files) for a in args]
    if "--out" not in argv:
        argv += ["--out", files["out"]] if argv[0] != "serve" else []
    assert _code(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("lalight: error: "), err
    assert expected in lines[0]


def test_unwritable_folder_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The check itself, where root's writes are not stopped by permissions."""

    def refuse(**_: object) -> None:
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(run_setup.tempfile, "TemporaryFile", refuse)
    with pytest.raises(ValueError, match=r"--out .* is not a writable folder: Permission denied"):
        output_folder(str(tmp_path / "x"))


def test_internal_error_is_one_line_and_a_log(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    def broken(_: object) -> int:
        raise RuntimeError("boom")

    monkeypatch.setitem(cli.COMMANDS, "mcp-config", broken)
    assert main(["mcp-config"]) == 1
    err = capsys.readouterr().err
    match = re.fullmatch(
        r"lalight: internal error: RuntimeError: boom \(traceback in (\S+)\)\n", err
    )
    assert match, err
    log = Path(match.group(1))
    try:
        text = log.read_text()
        assert text.startswith("lalight mcp-config\n")
        assert "Traceback (most recent call last)" in text and "RuntimeError: boom" in text
    finally:
        log.unlink()


def test_errors_inside_exception_groups_are_told_by_their_innermost(
    capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """The MCP SDK and anyio wrap an error in task-group exception groups."""

    def grouped(error: Exception):
        def command(_: object) -> int:
            raise ExceptionGroup("outer", [ExceptionGroup("inner", [error])])

        return command

    monkeypatch.setitem(cli.COMMANDS, "mcp-config", grouped(InputError("bad\n value")))
    assert main(["mcp-config"]) == 2
    assert capsys.readouterr().err == "lalight: error: bad value\n"
    # a bare ValueError (from numpy, say) or a failure of SUMO is no mistake of the caller's
    for error, shown in [
        (KeyError("k"), "KeyError: 'k'"),
        (ValueError("inside numpy"), "ValueError: inside numpy"),
        (SimulationError("SUMO crashed"), "SimulationError: SUMO crashed"),
    ]:
        monkeypatch.setitem(cli.COMMANDS, "mcp-config", grouped(error))
        assert main(["mcp-config"]) == 1
        err = capsys.readouterr().err
        assert err.startswith(f"lalight: internal error: {shown} (traceback in "), err
        Path(err.rsplit("traceback in ", 1)[1].rstrip(")\n")).unlink()


def test_rerun_clears_the_earlier_result(tmp_path: Path) -> None:
    old = {name: tmp_path / name for name in run_setup.RUN_OUTPUTS}
    for path in old.values():
        path.write_text("old")
    (tmp_path / "sim").mkdir()
    (tmp_path / "sim" / "tripinfo.xml").write_text("old")
    (tmp_path / "notes.txt").write_text("mine")
    clear_outputs(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]


def test_own_demand_fed_back_keeps_one_definition_of_each_vtype(tmp_path: Path) -> None:
    first = prepare_run(RunSpec("four_way", horizon=60), tmp_path / "a")
    demand = first.route_files[-1]
    again = prepare_run(RunSpec(str(NET), routes=(str(demand),), horizon=60), tmp_path / "b")
    assert "vType" not in again.route_files[0].read_text()  # all defined in demand.rou.xml


def test_mcp_config_for_claude_code_is_shell_quoted() -> None:
    line = host_config("claude-code", ["--network", "my nets/a b.sumocfg"])
    assert shlex.split(line)[-3:] == ["serve", "--network", "my nets/a b.sumocfg"]


def test_blank_token_is_refused(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("LALIGHT_TOKEN", " ")
    with pytest.raises(ValueError, match="LALIGHT_TOKEN is blank"):
        load_token(None)
    monkeypatch.setenv("LALIGHT_TOKEN", " tok ")
    assert load_token(None) == "tok"


@pytest.mark.parametrize(
    "header, status",
    [
        (b"Bearer tok", 200),
        (b"bearer tok", 200),
        (b"BEARER  tok", 200),
        (b"Bearer nope", 401),
        (b"Basic tok", 401),
        (b"tok", 401),
        (None, 401),
    ],
)
def test_bearer_scheme_is_case_insensitive(header: bytes | None, status: int) -> None:
    async def ok(scope, receive, send) -> None:
        await send({"type": "http.response.start", "status": 200, "headers": []})
        await send({"type": "http.response.body", "body": b""})

    sent: list[dict] = []

    async def send(message: dict) -> None:
        sent.append(message)

    async def receive() -> dict:
        return {"type": "http.request", "body": b""}

    headers = [(b"authorization", header)] if header is not None else []
    scope = {"type": "http", "method": "POST", "path": "/mcp", "headers": headers}
    anyio.run(BearerAuth(ok, "tok"), scope, receive, send)
    assert sent[0]["status"] == status


# --- through a subprocess: SUMO fails to start, servers, reruns -----------------------------


def _cli(*args: str, cwd: Path = ROOT, **env: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "lalight.cli", *args],
        cwd=cwd,
        env={**os.environ, "PYTHONPATH": str(ROOT), **env},
        stdin=subprocess.DEVNULL,
        capture_output=True,
        text=True,
        timeout=180,
    )


def _one_error(proc: subprocess.CompletedProcess, expected: str) -> None:
    """Exit 2 and one lalight error line (SUMO's own "Error:" lines are caught into it)."""
    assert proc.returncode == 2, proc.stderr
    assert "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("lalight: error: "), proc.stderr
    assert expected in lines[0], proc.stderr


def _sumo_refuses(tmp_path: Path) -> Path:
    """A .sumocfg whose files exist and parse, but that SUMO refuses to load."""
    (tmp_path / "r.rou.xml").write_text(OWN_DEMAND.format(edges=_edges()))
    (tmp_path / "stop.add.xml").write_text(
        '<additional><busStop id="b" lane="ghost_0" startPos="0" endPos="10"/></additional>'
    )
    cfg = tmp_path / "refused.sumocfg"
    cfg.write_text(
        f'<configuration><input><net-file value="{NET}"/><route-files value="r.rou.xml"/>'
        '<additional-files value="stop.add.xml"/></input></configuration>'
    )
    return cfg


@pytest.mark.slow
def test_serve_that_cannot_load_says_so_in_one_line(files: dict[str, str], tmp_path: Path) -> None:
    ghost = ["--network", files["net"], "--routes", files["ghost"]]
    for transport in (
        ["--transport", "stdio"],
        ["--transport", "http", "--port", str(free_port())],
    ):
        _one_error(_cli("serve", *ghost, *transport), "vehicle 'v1' uses edge 'ghost1'")
        refused = ["--network", str(_sumo_refuses(tmp_path))]
        _one_error(
            _cli("serve", *refused, *transport), "The lane ghost_0 to use within the busStop"
        )
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = str(taken.getsockname()[1])
        _one_error(_cli("serve", "--transport", "http", "--port", port), "cannot listen on")
    _one_error(
        _cli("serve", "--transport", "http", "--host", "0.0.0.0", LALIGHT_TOKEN=" "),
        "LALIGHT_TOKEN is blank",
    )


@pytest.mark.slow
def test_agent_tells_why_its_server_did_not_start(files: dict[str, str], tmp_path: Path) -> None:
    out = tmp_path / "agent"
    out.mkdir()
    (out / "summary.json").write_text("{}")  # an earlier run's
    # a mistake in the demand is found before the folder is touched
    proc = _cli("agent", "--network", files["net"], "--routes", files["ghost"], "--out", str(out))
    _one_error(proc, "vehicle 'v1' uses edge 'ghost1'")
    assert [p.name for p in out.iterdir()] == ["summary.json"]
    # one only SUMO finds, as it loads the run: the server's own error line
    proc = _cli("agent", "--network", str(_sumo_refuses(tmp_path)), "--out", str(out))
    _one_error(proc, "The lane ghost_0 to use within the busStop")
    assert "lalight serve: error:" in (out / "server.log").read_text()
    assert not (out / "summary.json").exists()


@pytest.mark.slow
def test_failed_rerun_leaves_no_earlier_result(files: dict[str, str], tmp_path: Path) -> None:
    out = tmp_path / "run"
    assert (
        _cli("run", "--network", "four_way", "--horizon", "30", "--out", str(out)).returncode == 0
    )
    assert (out / "summary.json").exists()
    (out / "events.json").write_text("old")
    ghost = _cli("run", "--network", files["net"], "--routes", files["ghost"], "--out", str(out))
    _one_error(ghost, "vehicle 'v1' uses edge 'ghost1'")  # found before the folder is touched
    assert (out / "summary.json").exists() and (out / "events.json").read_text() == "old"
    # one only SUMO finds as it loads the run: the earlier result must not pass for its
    proc = _cli("run", "--network", str(_sumo_refuses(tmp_path)), "--out", str(out))
    _one_error(proc, "The lane ghost_0 to use within the busStop")
    assert not (out / "summary.json").exists()
    assert json.loads((out / "events.json").read_text())  # the new run's, not the old one


@pytest.mark.slow
def test_empty_out_writes_nothing_into_the_current_folder(tmp_path: Path) -> None:
    proc = _cli("run", "--network", "four_way", "--horizon", "30", "--out", "", cwd=tmp_path)
    _one_error(proc, "--out must name a folder")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.slow
def test_agent_without_the_token_of_an_http_server(tmp_path: Path) -> None:
    import httpx2

    port = free_port()
    env = {**os.environ, "PYTHONPATH": str(ROOT), "LALIGHT_TOKEN": "tok"}
    server = subprocess.Popen(
        [sys.executable, "-m", "lalight.cli", "serve", "--transport", "http", "--port", str(port)],
        cwd=ROOT,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    url = f"http://127.0.0.1:{port}/mcp"
    try:
        wait_listening(port, 30)
        headers = {"Accept": "application/json, text/event-stream", "Authorization": "bearer tok"}
        assert httpx2.post(url, json={}, headers=headers).status_code != 401
        env.pop("LALIGHT_TOKEN")
        proc = subprocess.run(
            [
                sys.executable,
                "-m",
                "lalight.cli",
                "agent",
                "--network",
                "four_way",
                "--url",
                url,
                "--out",
                str(tmp_path),
            ],  # fmt: skip
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
            timeout=120,
        )
        _one_error(proc, f"the MCP server at {url} failed")
        assert "set $LALIGHT_TOKEN" in proc.stderr
    finally:
        server.terminate()
        server.wait(timeout=30)


@pytest.mark.slow
def test_agent_at_a_url_names_the_servers_run_and_when_it_joined(tmp_path: Path) -> None:
    import httpx2
    from mcp import Client
    from mcp.client.streamable_http import streamable_http_client

    server, url = start_http_server(
        "--network", "four_way", "--scenario", "rbi", "--seed", "2", "--horizon", "400"
    )
    try:
        out = tmp_path / "asked"
        asked = _cli("agent", "--url", url, "--scenario", "emv", "--seed", "1", "--out", str(out))
        # before: it silently drove the server's run and called it the one asked for
        _one_error(asked, "runs four_way / rbi / 2 / 400 (network / scenario / seed / horizon)")
        assert "--scenario emv" in asked.stderr and not out.exists()

        async def step() -> None:
            http = httpx2.AsyncClient(timeout=60)
            async with http, Client(streamable_http_client(url, http_client=http)) as c:
                await c.call_tool("step", {"seconds": 100})

        anyio.run(step)
        out = tmp_path / "joined"
        proc = _cli("agent", "--url", url, "--network", "four_way", "--out", str(out))
        assert proc.returncode == 0, proc.stderr
        summary = json.loads((out / "summary.json").read_text())
        assert (summary["scenario"], summary["seed"], summary["started_at"]) == ("rbi", 2, 100.0)
        assert "the agent joined at t=100 s" in proc.stdout
    finally:
        server.terminate()
        server.wait(timeout=30)


def test_an_llm_that_cannot_serve_the_run_is_one_error_before_out_is_touched(tmp_path) -> None:
    """No endpoint, or one without the model, ended in a run of fallbacks that exited 0,
    after --out was cleared; now each is one error line and the folder stays as it was."""
    from testkit.fake_llm import FakeLLM, reply_text

    out = tmp_path / "out"
    out.mkdir()
    (out / "summary.json").write_text("{}")  # an earlier run's
    agent = ["agent", "--network", "four_way", "--horizon", "60", "--out", str(out)]
    unreachable = _cli(*agent, "--llm", "openai:gpt-4o-mini", "--base-url", "http://127.0.0.1:9/v1")
    _one_error(unreachable, "cannot reach the LLM endpoint http://127.0.0.1:9/v1/")
    with FakeLLM(lambda body: (reply_text("P1"), 0.0), models=("small",)) as fake:
        unknown = _cli(*agent, "--llm", "openai:large", "--base-url", fake.base_url)
        asked = list(fake.requests)
    _one_error(unknown, "has no model 'large'; it has: small")
    assert asked == []  # no completion was asked for
    assert [p.name for p in out.iterdir()] == ["summary.json"]


def test_a_run_mostly_of_fallbacks_says_so_and_exits_3(tmp_path) -> None:
    """An endpoint that answers every request with an error: the run falls back throughout
    and used to exit 0 under the model's name."""
    from testkit.fake_llm import FakeLLM

    with FakeLLM(lambda body: (None, 0.0)) as fake:
        proc = _cli("agent", "--network", "four_way", "--horizon", "10", "--llm", "openai:m",
                    "--base-url", fake.base_url, "--out", str(tmp_path / "out"))  # fmt: skip
    assert proc.returncode == 3, proc.stderr
    said = proc.stderr.strip().splitlines()[-1]
    assert said.startswith("lalight: warning: openai:m made 0 of ") and "fell back" in said
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["llm_decision_share"] == 0.0 and summary["fallbacks"] == summary["decisions"]


def test_every_commands_help_shows_its_options_defaults() -> None:
    """--help showed no defaults: --seed, --horizon, --controller and --out looked required."""
    from lalight.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    run_help = " ".join(sub.choices["run"].format_help().split())
    for shown in ("--seed SEED default: 1", "(default: 3600.0)", "(default: runs/latest)",
                  "(default: static)"):  # fmt: skip
        assert shown in run_help, run_help
    for name, command in sub.choices.items():
        for action in command._actions:
            default = action.default
            if action.option_strings and default not in (None, False, "", argparse.SUPPRESS):
                assert "default" in (action.help or ""), (name, action.option_strings)
