"""What a careless user or a hostile client must not be able to do to a server or a sweep."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import anyio
import httpx2
import pytest
from mcp import Client
from mcp.client.streamable_http import streamable_http_client
from mcp.types import Implementation

from benchmarks.soak import initialize

from .conftest import ROOT
from .server_helpers import start_http_server


@pytest.mark.slow
def test_a_client_leaving_a_long_step_does_not_hang_the_server(tmp_path: Path) -> None:
    """A step of 3,000 s with a progress token whose client disconnects mid-step: the
    server once blocked for good, holding the session lock, and ignored SIGINT."""
    out = tmp_path / "out"
    proc, url = start_http_server("--network", "shanghai", "--horizon", "3600", "--out", str(out))

    async def leaver() -> None:
        under_way = anyio.Event()

        async def seen(done: float, total: float | None, message: str | None) -> None:
            under_way.set()

        http = httpx2.AsyncClient(timeout=60)
        async with http, Client(streamable_http_client(url, http_client=http)) as c:

            async def long_step() -> None:
                await c.call_tool("step", {"detail": True, "seconds": 3000}, progress_callback=seen)

            # leave at the first progress report (the whole step takes about 3 s here)
            async with anyio.create_task_group() as tasks:
                tasks.start_soon(long_step)
                with anyio.fail_after(60):
                    await under_way.wait()
                tasks.cancel_scope.cancel()

    async def other() -> float:
        http = httpx2.AsyncClient(timeout=60)
        async with http, Client(streamable_http_client(url, http_client=http)) as c:
            with anyio.fail_after(5):
                r = await c.call_tool("get_phase_id", {"detail": True, "junction_id": "J11"})
            assert not r.is_error
            return r.structured_content["time"]

    try:
        anyio.run(leaver)  # fails if the step never reports progress
        now = anyio.run(other)
        # the abandoned step ended at a decision interval, well short of its 3,000 s
        assert now % 5 == 0 and now < 3000
        proc.send_signal(signal.SIGINT)
        # uvicorn shuts down, then ends by the signal it caught
        assert proc.wait(timeout=15) in (0, -signal.SIGINT)
        # a clean stop: the simulation was closed and SUMO wrote its trip records out
        assert (out / "tripinfo.xml").read_text().rstrip().endswith("</tripinfos>")
    finally:
        if proc.poll() is None:
            proc.kill()


def _bench(out, *extra: str) -> subprocess.Popen:
    argv = [
        sys.executable, "-m", "lalight.cli", "bench", "--networks", "shanghai",
        "--scenarios", "normal", "--controllers", "static,max_pressure", "--seeds", "1,2",
        "--horizon", "3600", "--jobs", "2", "--no-progress", "--out", str(out), *extra,
    ]  # fmt: skip
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.Popen(
        argv, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )


def _children(pid: int) -> set[int]:
    found = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout
    return {int(p) for p in found.split()}


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # a zombie is dead; it only waits for its (new) parent to reap it
    with open(f"/proc/{pid}/stat") as f:
        return f.read().rsplit(")", 1)[1].split()[0] != "Z"


@pytest.mark.slow
def test_a_killed_sweep_takes_its_workers_along_and_its_folder_has_one_writer(tmp_path) -> None:
    out = tmp_path / "sweep"
    first = _bench(out)
    try:
        deadline = time.monotonic() + 60
        while len(list(out.glob("runs/**/worker.log"))) < 2 and time.monotonic() < deadline:
            time.sleep(0.2)
        workers = _children(first.pid)
        assert len(workers) >= 2, "two runs should be under way"

        second = _bench(out)  # the same folder while the first sweep writes into it
        _, err = second.communicate(timeout=120)
        assert second.returncode == 2
        assert f"in use by process {first.pid}" in err and "Traceback" not in err

        first.send_signal(signal.SIGKILL)
        first.wait(timeout=10)
        deadline = time.monotonic() + 10
        while any(_alive(w) for w in workers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not any(_alive(w) for w in workers), "workers outlived their sweep"
    finally:
        if first.poll() is None:
            first.kill()
    # the killed sweep's lock file is stale: a new sweep takes the folder over
    third = _bench(out, "--controllers", "static", "--seeds", "1", "--horizon", "60")
    _, err = third.communicate(timeout=300)
    assert third.returncode == 0, err


def _serve_folders() -> set[str]:
    import tempfile

    from server.session import TEMP_PREFIX

    return {p.name for p in Path(tempfile.gettempdir()).glob(f"{TEMP_PREFIX}*")}


@pytest.mark.slow
def test_reloads_leave_no_temporary_folders_and_the_decision_log_is_capped(
    monkeypatch, tmp_path
) -> None:
    import tempfile

    from server import decision_log
    from server.app import build_server
    from sumo_runtime.run_spec import RunSpec

    monkeypatch.setattr(decision_log, "DECISION_LOG_CAP", 30)
    # a temporary folder of its own: no other test's server (on the other worker) counts
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    before = _serve_folders()
    server = build_server(RunSpec(horizon=600), log_level="WARNING")  # no --out: temp folders

    async def go() -> tuple[list[int], str]:
        held = []
        async with Client(server) as c:
            for seed in range(1, 6):
                r = await c.call_tool(
                    "load_scenario", {"detail": True, "seed": seed, "horizon": 600}
                )
                assert not r.is_error
                held.append(len(_serve_folders() - before))
            bad = await c.call_tool("load_scenario", {"detail": True, "network": "atlantis"})
            assert bad.is_error
            for _ in range(40):
                await c.call_tool(
                    "justify_decision_logic",
                    {"detail": True, "junction_id": "J", "phase_id": "P1", "explanation": "why"},
                )
            log = (await c.read_resource("lalight://decision-log")).contents[0].text
        return held, log

    held, log = anyio.run(go)
    assert held == [1] * 5  # each reload removed the folder of the run it replaced
    assert _serve_folders() == before  # and the server's end removed the last one
    lines = log.splitlines()
    assert json.loads(lines[0]) == {"dropped": 10, "kept": 30, "cap": 30}
    assert len(lines) == 31 and all(json.loads(x)["source"] == "justify" for x in lines[1:])


def test_the_prompt_refuses_an_overlong_or_unknown_junction_in_one_short_error() -> None:
    from mcp.shared.exceptions import MCPError

    from server.app import build_server
    from sumo_runtime.run_spec import RunSpec

    server = build_server(RunSpec(horizon=60), log_level="WARNING")

    async def go() -> list[str]:
        messages = []
        async with Client(server) as c:
            for jid in ("x" * 1_000_000, "nowhere"):
                with pytest.raises(MCPError) as err:
                    await c.get_prompt("la_light", {"junction_id": jid})
                messages.append(str(err.value))
        return messages

    overlong, unknown = anyio.run(go)
    assert "longer than 200 characters" in overlong and len(overlong) < 200
    assert "unknown junction 'nowhere'; valid junction ids: J" in unknown


JSON_RPC_HEADERS = {
    "Accept": "application/json, text/event-stream",
    "Content-Type": "application/json",
}


@pytest.mark.slow
def test_idle_sessions_are_closed_and_slow_bodies_refused() -> None:
    proc, url = start_http_server(
        "--horizon", "60", "--session-idle-timeout", "1", "--request-timeout", "1"
    )
    try:
        opened = initialize(url, "idle")
        session = opened.headers["mcp-session-id"]
        listing = {"jsonrpc": "2.0", "id": 2, "method": "tools/list", "params": {}}
        time.sleep(3)  # idle for longer than its timeout
        again = httpx2.post(
            url, json=listing, headers={**JSON_RPC_HEADERS, "mcp-session-id": session}
        )
        assert again.status_code == 404  # the session is gone

        port = int(url.split(":")[2].split("/")[0])
        with socket.create_connection(("127.0.0.1", port), timeout=10) as slow:
            slow.sendall(
                b"POST /mcp HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                b"Accept: application/json, text/event-stream\r\nContent-Length: 500\r\n\r\n{"
            )  # and never the rest
            answer = slow.recv(200)
        assert answer.startswith(b"HTTP/1.1 408")
    finally:
        proc.send_signal(signal.SIGINT)  # a clean stop removes the server's temporary folder
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()


def test_http_connections_send_without_delay() -> None:
    """Nagle's algorithm with delayed ACKs added about 40 ms to every call (found by the soak)."""
    from server.http_transport import listening_socket

    with listening_socket("127.0.0.1", 0) as sock:
        assert sock.getsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY) != 0


@pytest.mark.slow
def test_sessions_that_only_hold_a_stream_expire_and_new_clients_get_in() -> None:
    import threading

    proc, url = start_http_server(
        "--horizon", "60", "--session-idle-timeout", "1", "--max-sessions", "3"
    )

    ended: list[str] = []

    def hold(session: str) -> None:  # a GET stream kept open, and nothing else
        with httpx2.stream(
            "GET",
            url,
            headers={"Accept": "text/event-stream", "mcp-session-id": session},
            timeout=30,
        ) as stream:
            for _ in stream.iter_bytes():
                pass
        ended.append(session)

    try:
        sessions = [initialize(url, f"holder{k}").headers["mcp-session-id"] for k in range(3)]
        holders = [threading.Thread(target=hold, args=(s,), daemon=True) for s in sessions]
        for t in holders:
            t.start()
        time.sleep(0.3)
        assert initialize(url, "newcomer").status_code == 503  # the limit is reached
        for t in holders:  # each stream ends once its lease runs out
            t.join(timeout=10)
        assert sorted(ended) == sorted(sessions)
        # a client asking again on the expired lease is told no stream is offered (the SDK's
        # client then stops reconnecting), so the session can idle out
        again = {"Accept": "text/event-stream", "mcp-session-id": sessions[0]}
        assert httpx2.get(url, headers=again, timeout=10).status_code == 405
        time.sleep(2.5)  # past the session's idle timeout
        # before: the streams kept their sessions alive and every newcomer got 503 for good
        assert initialize(url, "newcomer").status_code == 200
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()


def test_many_pages_at_once_cost_the_run_one_reading_each_view() -> None:
    """20 pages polling the state and the selected junction's picture used to read the
    simulation 40 times a second between the client's steps; the views are now made once,
    shared, and made again only once the run has moved on and a pause has passed."""
    from starlette.applications import Starlette
    from starlette.routing import Route

    from server.session import Session
    from server.view_routes import SharedViews, view_handlers
    from sumo_runtime.run_spec import RunSpec

    session = Session(RunSpec(network="shanghai", horizon=600))
    session.load()
    readings = []

    class Counted:
        def current(self):
            return session.current()

        async def call(self, fn, *args):
            readings.append(fn)
            return await session.call(fn, *args)

    now = [0.0]
    views = SharedViews(clock=lambda: now[0])
    app = Starlette(routes=[Route(p, h) for p, h in view_handlers(Counted(), views).items()])

    async def pages(count: int) -> list[httpx2.Response]:
        transport = httpx2.ASGITransport(app=app)
        async with httpx2.AsyncClient(transport=transport, base_url="http://view") as http:
            answers: list[httpx2.Response] = []

            async def page() -> None:
                answers.append(await http.get("/view/state"))
                answers.append(await http.get("/view/junction", params={"name": "J00"}))

            async with anyio.create_task_group() as tasks:
                for _ in range(count):
                    tasks.start_soon(page)
            return answers

    try:
        answers = anyio.run(pages, 20)
        assert [a.status_code for a in answers] == [200] * 40
        assert len(readings) == 2  # one state, one picture, for 40 requests
        states = [a.json() for a in answers if a.headers["content-type"] == "application/json"]
        assert len(states) == 20 and all(s == states[0] for s in states)
        session.run.step(60)
        assert len(anyio.run(pages, 3)) == 6 and len(readings) == 2  # moved on, but too soon
        now[0] += 100.0  # well past the pause a state and a picture take
        again = anyio.run(pages, 3)
        assert len(readings) == 4
        assert {a.json()["time"] for a in again if "json" in a.headers["content-type"]} == {60.0}
    finally:
        session.close()


@pytest.mark.parametrize("mode", ["legacy", "2026-07-28"])
def test_two_clients_on_one_junction_are_told_of_the_override_and_logged_apart(
    tmp_path, mode: str
) -> None:
    """Two HTTP clients set J in turn: the second reply names the request it replaced, the
    first client's next step says its request was replaced and by whom, and the decision
    log tells the two apart. With sessions (the initialize handshake) both keep the SDK's
    default name "mcp" and the second session is numbered; stateless requests carry no
    session, so there the clients are told apart by the names they give."""
    proc, url = start_http_server("--network", "four_way", "--out", str(tmp_path / "out"))
    names = ["mcp", "mcp"] if mode == "legacy" else ["mcp", "mcp#2"]

    def client(http: httpx2.AsyncClient, name: str) -> Client:
        info = Implementation(name=name, version="1")
        return Client(streamable_http_client(url, http_client=http), mode=mode, client_info=info)

    async def main() -> None:
        h1, h2 = httpx2.AsyncClient(timeout=60), httpx2.AsyncClient(timeout=60)
        async with h1, h2, client(h1, names[0]) as first, client(h2, names[1]) as second:
            one = await first.call_tool("set_phase", {"junction_id": "J", "phase_id": "P3"})
            assert "replaces" not in one.content[0].text
            two = await second.call_tool(
                "set_phase", {"junction_id": "J", "phase_id": "P1", "detail": True}
            )
            assert two.structured_content["replaced"] == "mcp's P3"
            assert two.content[0].text.endswith("; replaces mcp's P3")
            other = (await second.call_tool("step", {"detail": True})).structured_content
            assert not any("replaced" in e for e in other["new_events"])
            mine = (await first.call_tool("step", {"detail": True})).structured_content
            assert mine["new_events"][0] == "mcp#2 replaced your P3 on J with P1 t=0"
            again = (await first.call_tool("step", {"detail": True})).structured_content
            assert not any("replaced" in e for e in again["new_events"])  # told once
            own = await first.call_tool("set_phase", {"junction_id": "J", "phase_id": "P2"})
            assert "replaces" not in own.content[0].text  # its own request, nobody's undone
            log = (await first.read_resource("lalight://decision-log")).contents[0].text
            clients = [json.loads(line)["client"] for line in log.splitlines()]
            assert [c for c in clients if c] == ["mcp", "mcp#2", "mcp"]

    try:
        anyio.run(main)
    finally:
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=30)


@pytest.mark.slow
def test_an_agent_on_a_finished_run_or_a_server_that_dies_says_so_in_one_line(tmp_path) -> None:
    """An agent against a run already at its horizon ended in "internal error:
    DecisionAborted", and one whose server died in "internal error: ExceptionGroup ... (4
    sub-exceptions)"; each is now one line saying what happened."""
    from .test_cli_errors import _cli

    proc, url = start_http_server("--network", "four_way", "--horizon", "60")

    async def finish() -> None:
        http = httpx2.AsyncClient(timeout=60)
        async with http, Client(streamable_http_client(url, http_client=http)) as c:
            await c.call_tool("step", {"seconds": 60})

    try:
        anyio.run(finish)
        over = _cli("agent", "--url", url, "--out", str(tmp_path / "over"))
    finally:
        proc.kill()
    assert over.returncode == 2 and "Traceback" not in over.stderr
    assert over.stderr.strip().endswith(
        "serves is over (t=60 s, its horizon): call its load_scenario for a new one, or start "
        "another server"
    )
    assert not (tmp_path / "over").exists()

    proc, url = start_http_server("--network", "shanghai", "--horizon", "3600")
    agent = subprocess.Popen(
        [sys.executable, "-m", "lalight.cli", "agent", "--url", url, "--out", str(tmp_path / "a")],
        cwd=ROOT,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 60
    while not (tmp_path / "a").exists() and time.monotonic() < deadline:
        time.sleep(0.2)  # the agent has read the run and started its loop
    time.sleep(2)
    proc.kill()
    said = agent.communicate(timeout=60)[1].strip().splitlines()
    assert agent.returncode == 2, said
    assert said[-1].startswith(f"lalight: error: the MCP server at {url} stopped answering ("), said
    assert not any("internal error" in line for line in said)


def _children(pid: int) -> list[int]:
    """The processes whose parent is ``pid``."""
    found = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            found.append(int(stat.parent.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _workers(pid: int) -> list[int]:
    """The multiprocessing workers ``pid`` started (not its resource tracker)."""
    found = []
    for child in _children(pid):
        try:
            if b"spawn_main" in Path(f"/proc/{child}/cmdline").read_bytes():
                found.append(child)
        except OSError:
            continue
    return found


@pytest.mark.slow
def test_ctrl_c_of_train_and_bench_is_one_line_and_kill_9_leaves_no_worker(tmp_path) -> None:
    """Ctrl-C printed a traceback and left lalight-train-* folders; kill -9 of a training left
    its validation workers running. Ctrl-C now ends the command at once: its workers' long
    hours (two hours each here) are not waited for."""
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    env = {**os.environ, "PYTHONPATH": str(ROOT), "TMPDIR": str(scratch)}

    def start(*args: str) -> subprocess.Popen:
        return subprocess.Popen(
            [sys.executable, "-m", "lalight.cli", *args],
            cwd=ROOT,
            env=env,
            stderr=subprocess.PIPE,
            text=True,
            start_new_session=True,  # a group of its own, as a terminal's Ctrl-C reaches it
            # as from a terminal: a shell's background job (CI's, say) ignores SIGINT, and
            # that disposition is inherited over exec
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )

    def until_workers(proc: subprocess.Popen) -> list[int]:
        deadline = time.monotonic() + 120
        while not _workers(proc.pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.5)  # under way
        assert _workers(proc.pid), "no worker started"
        return _workers(proc.pid)

    # one environment in the process: the workers are the validation hours'
    train = ["train", "--advisor", "intellilight", "--steps", "400", "--eval-every", "200",
             "--jobs", "1", "--horizon", "7200"]  # fmt: skip
    for command in (
        [*train, "--out", str(tmp_path / "weights")],
        ["bench", "--networks", "shanghai", "--controllers", "max_pressure,sotl",
         "--seeds", "1", "--horizon", "7200", "--jobs", "2", "--no-progress",
         "--out", str(tmp_path / "sweep")],
    ):  # fmt: skip
        proc = start(*command)
        workers = until_workers(proc)
        os.killpg(proc.pid, signal.SIGINT)
        interrupted = time.monotonic()
        said = proc.communicate(timeout=120)[1]
        assert time.monotonic() - interrupted < 8, said  # not the hours' end
        assert proc.returncode == 130, said
        assert "Traceback" not in said and said.strip().splitlines()[-1].startswith(
            "lalight: interrupted; the same command"
        ), said
        assert not list(scratch.glob("lalight-train-*"))
        assert not [w for w in workers if _alive(w)]

    proc = start(*train, "--out", str(tmp_path / "killed"))
    workers = until_workers(proc)
    proc.kill()
    proc.wait(timeout=30)
    deadline = time.monotonic() + 30
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(_alive(w) for w in workers)


def test_reloads_keep_a_bounded_number_of_simulation_threads(monkeypatch, caplog) -> None:
    """Each load_scenario started a thread (and a memory arena) for good: 150 reloads, 153
    threads. A server keeps MAX_THREADS of them and reuses the one idle longest after that,
    and says once that reused runs may differ from a fresh process's figures."""
    import threading

    from server import session as session_module
    from server.session import Session
    from sumo_runtime.run_spec import RunSpec

    monkeypatch.setattr(session_module, "MAX_THREADS", 3)
    session = Session(RunSpec(network="four_way", horizon=60))
    before = threading.active_count()
    try:
        for seed in range(1, 9):
            session.load(seed=seed)
            anyio.run(session.call, lambda: session.current().step(30))
        assert threading.active_count() <= before + 3
        said = [r.message for r in caplog.records if "reuses a thread" in r.message]
        assert len(said) == 1 and said[0].startswith("more than 3 runs loaded")
    finally:
        session.close()


def test_failed_loads_never_hand_the_current_runs_thread_to_the_next(monkeypatch) -> None:
    """A load that fails keeps the current run's thread as the current one; once the
    threads were reused, the next load could be handed that very thread and wait on itself
    for good, holding the session's lock."""
    import threading

    from server import session as session_module
    from server.session import Session
    from sumo_runtime.run_spec import RunSpec
    from sumo_runtime.simulation import SimulationError

    monkeypatch.setattr(session_module, "MAX_THREADS", 2)
    session = Session(RunSpec(network="four_way", horizon=60))
    session.load()
    real = session_module.LiveRun

    def refused(*args):
        raise SimulationError("SUMO refused to start")

    monkeypatch.setattr(session_module, "LiveRun", refused)
    for _ in range(3):
        with pytest.raises(session_module.UserError, match="SUMO refused to start"):
            session.load(seed=2)
    monkeypatch.setattr(session_module, "LiveRun", real)
    loaded = threading.Thread(target=session.load, kwargs={"seed": 3}, daemon=True)
    loaded.start()
    loaded.join(timeout=60)
    try:
        assert not loaded.is_alive() and session.current().spec.seed == 3
    finally:
        session.close()


def test_client_labels_never_collide_and_keep_the_sessions_in_use() -> None:
    from server import client_labels
    from server.client_labels import ClientLabels

    labels = ClientLabels()
    assert labels.label("s1", "mcp#2") == "mcp#2"  # a client that named itself so
    assert labels.label("s2", "mcp") == "mcp"
    assert labels.label("s3", "mcp") == "mcp#3"  # not a second "mcp#2"
    assert labels.label(None, "claude") == "claude" and labels.label("s4", "") == "unnamed"
    kept = client_labels.SESSIONS_KEPT
    try:
        client_labels.SESSIONS_KEPT = 3
        labels.label("s1", "mcp#2")  # in use: it stays while older ones are forgotten
        labels.label("s5", "x")
        assert labels.label("s1", "ignored") == "mcp#2"
        assert labels.label("s2", "mcp") == "mcp"  # forgotten, labelled afresh (free again)
    finally:
        client_labels.SESSIONS_KEPT = kept


def test_an_http_server_says_where_its_mcp_endpoint_and_view_are() -> None:
    proc, url = start_http_server("--network", "four_way", "--horizon", "60")
    proc.send_signal(signal.SIGINT)
    said = proc.communicate(timeout=30)[1].decode()
    base = url.removesuffix("/mcp")
    assert f"MCP at {url}; live view at {base}/view" in said, said
