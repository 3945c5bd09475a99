"""The live web view over real HTTP: the page, the network's geometry, the state moving with
the simulation, and the same Host, Origin and token checks as /mcp."""

from __future__ import annotations

import anyio
import httpx2
import pytest
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

from .server_helpers import start_http_server

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def served():
    proc, url = start_http_server("--scenario", "emv+rbi+so", "--horizon", "900")
    yield url.removesuffix("/mcp")
    proc.terminate()
    proc.wait(timeout=20)


def test_the_page_is_plain_html_with_no_outside_resource(served: str) -> None:
    page = httpx2.get(served + "/view")
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    assert "<canvas" in page.text and "/view/state" in page.text
    assert "http://" not in page.text and "https://" not in page.text  # no CDN, no internet


def test_geometry_and_state_follow_the_simulation(served: str) -> None:
    net = httpx2.get(served + "/view/network").json()
    assert net["network"] == "four_way" and set(net["junctions"]) == {"J"}
    assert all(len(shape) >= 2 for shape in net["lanes"].values())
    assert set(net["junctions"]["J"]["incoming"]) <= set(net["lanes"])

    async def drive() -> None:
        http = httpx2.AsyncClient(timeout=60)
        async with http, Client(streamable_http_client(served + "/mcp", http_client=http)) as c:
            await c.call_tool("set_phase", {"junction_id": "J", "phase_id": "P3"})
            await c.call_tool("step", {"seconds": 300})

    before = httpx2.get(served + "/view/state").json()
    anyio.run(drive)
    after = httpx2.get(served + "/view/state").json()
    assert before["time"] < after["time"] == 300 and after["metrics"]["vehicles"] > 0
    j = after["junctions"]["J"]
    assert j["phase"].startswith("P") and set(j["lanes"]) == set(net["junctions"]["J"]["incoming"])
    assert {lane["signal"] for lane in j["lanes"].values()} <= set("GgyrO")
    assert [d["source"] for d in j["decisions"]][:1] == ["set_phase"]  # the timeline


def test_a_reload_is_a_new_run_to_the_page_named_by_a_count(served: str) -> None:
    async def reload() -> None:
        http = httpx2.AsyncClient(timeout=60)
        async with http, Client(streamable_http_client(served + "/mcp", http_client=http)) as c:
            await c.call_tool("load_scenario", {"scenario": "normal", "seed": 2})

    before = httpx2.get(served + "/view/state").json()["run"]
    anyio.run(reload)
    after = httpx2.get(served + "/view/state").json()["run"]
    assert before != after and after.startswith("four_way|normal|2|")
    # before: the run's memory address, which a new run may reuse; now a count of the loads
    assert int(after.rsplit("|", 1)[1]) == int(before.rsplit("|", 1)[1]) + 1


def test_the_view_has_the_host_and_origin_checks_of_mcp(served: str) -> None:
    assert httpx2.get(served + "/view/state", headers={"Host": "evil.example"}).status_code == 421
    cross = httpx2.get(served + "/view/state", headers={"Origin": "http://evil.example"})
    assert cross.status_code == 403


def test_with_a_token_the_view_takes_it_in_the_query(tmp_path) -> None:
    token = tmp_path / "token"
    token.write_text("s3cret token")
    proc, url = start_http_server("--token-file", str(token), "--horizon", "60")
    base = url.removesuffix("/mcp")
    try:
        assert httpx2.get(base + "/view").status_code == 401
        assert httpx2.get(base + "/view?token=wrong").status_code == 401
        assert httpx2.get(base + "/view?token=s3cret%20token").status_code == 200
        assert httpx2.get(base + "/view/state?token=s3cret%20token").json()["time"] == 0
        # the query string is for the view only: /mcp still needs the header
        mcp = httpx2.post(base + "/mcp?token=s3cret%20token", json={})
        assert mcp.status_code == 401
    finally:
        proc.terminate()
        proc.wait(timeout=20)


def test_the_agent_can_serve_its_run_with_a_view_and_gets_the_same_run(tmp_path, capsys) -> None:
    from lalight.cli import main
    from sumo_runtime.run_summary import RunSummary

    args = ["agent", "--network", "four_way", "--scenario", "emv", "--horizon", "120"]
    assert main([*args, "--view", "--out", str(tmp_path / "view")]) == 0
    said = capsys.readouterr().err
    assert "live view: http://127.0.0.1:" in said and "/view" in said
    assert main([*args, "--out", str(tmp_path / "stdio")]) == 0
    viewed = RunSummary.read(tmp_path / "view" / "summary.json")
    plain = RunSummary.read(tmp_path / "stdio" / "summary.json")
    assert viewed.metrics == plain.metrics and viewed.metrics.vehicles > 0
    assert (tmp_path / "view" / "tripinfo.xml").is_file()


def test_a_junctions_detail_is_its_rendered_picture(served: str) -> None:
    picture = httpx2.get(served + "/view/junction", params={"name": "J"})
    assert picture.status_code == 200 and picture.headers["content-type"] == "image/png"
    assert picture.content.startswith(b"\x89PNG") and len(picture.content) <= 100 * 1024
    missing = httpx2.get(served + "/view/junction", params={"name": "nope"})
    assert missing.status_code == 404 and "unknown junction 'nope'" in missing.json()["error"]
    assert "/view/junction?" in httpx2.get(served + "/view").text  # the page shows it on click


def test_lalight_run_view_serves_any_controller_and_changes_no_number(tmp_path) -> None:
    import json
    import subprocess
    import sys
    import time

    from lalight.cli import main

    from .conftest import ROOT

    args = ["run", "--network", "four_way", "--scenario", "emv", "--horizon", "120"]
    args += ["--controller", "max_pressure"]
    viewed = tmp_path / "view"
    proc = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "lalight.cli",
            *args,
            "--view",
            "--pace",
            "40",
            "--out",
            str(viewed),
        ],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    url = proc.stderr.readline().strip().removeprefix("live view: ")
    assert url.startswith("http://127.0.0.1:") and url.endswith("/view")
    assert "<canvas" in httpx2.get(url).text
    assert httpx2.get(url + "/network").json()["junctions"]["J"]["sumo_id"] == "J"
    seen, decisions, final = [], [], None
    while final is None:  # paced: about 3 s of run to look at
        state = httpx2.get(url + "/state").json()
        if state["final"]:  # a page is open: the view stays up for it to see the end
            final = state
        else:
            seen.append(state["time"])
            decisions = state["junctions"]["J"]["decisions"]
            time.sleep(0.2)
    assert proc.wait(timeout=60) == 0, proc.stderr.read()
    assert len(set(seen)) >= 3 and seen == sorted(seen)  # it moved while the page looked
    assert decisions and {d["source"] for d in decisions} == {"max_pressure"}
    assert all(d["phase_id"].startswith("P") and d["explanation"] for d in decisions)
    assert main([*args, "--out", str(tmp_path / "plain")]) == 0
    same = json.loads((tmp_path / "plain" / "summary.json").read_text())
    assert json.loads((viewed / "summary.json").read_text()) == same and same["vehicles"] > 0
    assert final["time"] == 120 and final["metrics"]["att"] == same["att"]


def test_the_view_keeps_the_metrics_it_read_for_a_page_opened_later() -> None:
    """The page charted only what it had seen since it was opened; the server now keeps what
    the view read of the running metrics, and a page starts its charts from there."""
    import anyio
    import httpx2
    from starlette.applications import Starlette
    from starlette.routing import Route

    from server.session import Session
    from server.view_routes import SharedViews, view_handlers
    from sumo_runtime.run_spec import RunSpec

    session = Session(RunSpec(network="four_way", horizon=600))
    session.load()
    now = [0.0]
    views = SharedViews(clock=lambda: now[0])
    app = Starlette(routes=[Route(p, h) for p, h in view_handlers(session, views).items()])

    async def get(path: str) -> dict:
        transport = httpx2.ASGITransport(app=app)
        async with httpx2.AsyncClient(transport=transport, base_url="http://view") as http:
            return (await http.get(path)).json()

    try:
        for _ in range(3):
            anyio.run(get, "/view/state")
            anyio.run(session.call, lambda: session.current().step(60))
            now[0] += 100.0  # past the view's pause
        past = anyio.run(get, "/view/history")
        state = anyio.run(get, "/view/state")
        assert past["run"] == state["run"]
        assert [s["time"] for s in past["samples"]] == [0.0, 60.0, 120.0]
        assert past["samples"][-1]["metrics"]["vehicles"] > 0
        assert anyio.run(get, "/view/history")["samples"][-1]["time"] == 180.0  # the read above
    finally:
        session.close()
