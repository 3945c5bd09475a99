"""The live view in a real headless browser: the distribution's Chromium, driven by
Playwright, against a running ``python -m server --transport http``. The page must load with
no console error, list every junction, and follow two ``step`` calls to the MCP tools' own
answers. A screenshot is kept in ``runs/test-artifacts/`` (``$LALIGHT_TEST_ARTIFACTS``)."""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Callable, Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Any, TypeVar

import anyio
import httpx2
import pytest
from mcp import Client
from mcp.client.streamable_http import streamable_http_client

from .conftest import GRID_AND_CITY, ROOT
from .server_helpers import start_http_server

pytestmark = pytest.mark.slow
T = TypeVar("T")
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
# as on a closed network: no background connections, no sandbox (root), no GPU
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
ARTIFACTS = Path(os.environ.get("LALIGHT_TEST_ARTIFACTS", ROOT / "runs" / "test-artifacts"))
WAIT_MS = 30_000


@pytest.fixture(params=GRID_AND_CITY)
def served(request) -> Iterator[tuple[str, int]]:
    network, lights = request.param
    proc, url = start_http_server("--network", network, "--scenario", "emv", "--horizon", "900")
    yield url, lights
    proc.terminate()
    proc.wait(timeout=20)


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).is_file():
        pytest.fail(
            f"no Chromium at {CHROMIUM}: run `bash tests/system_packages.sh` "
            "(apt-get install chromium xvfb), as .ci/run does"
        )
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        chromium = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


@pytest.fixture
def page(browser):
    """A tab of its own per test (closed before its server stops)."""
    tab = browser.new_page(viewport={"width": 1400, "height": 900})
    tab.errors = []  # console errors and uncaught exceptions, as the page met them
    tab.on("console", lambda m: m.type == "error" and tab.errors.append(m.text))
    tab.on("pageerror", lambda e: tab.errors.append(str(e)))
    yield tab
    tab.close()


def mcp(url: str, work: Callable[[Client], Any]) -> Any:
    """``work`` over a fresh MCP session, in a thread of its own (Playwright's sync API holds
    this thread's event loop)."""

    async def go() -> Any:
        http = httpx2.AsyncClient(timeout=120)
        async with http, Client(streamable_http_client(url, http_client=http)) as client:
            return await work(client)

    with ThreadPoolExecutor(1) as pool:
        return pool.submit(anyio.run, go).result()


def text(result) -> str:
    assert not result.is_error, result.content[0].text
    return result.content[0].text


def shown_time(tab) -> str:
    return tab.inner_text("#clock")


def phase_shown(tab, junction: str) -> str:
    row = tab.query_selector(f"#junctions tr[data-junction='{junction}']")
    return row.query_selector_all("td")[1].inner_text().split()[0]


def test_the_page_follows_the_simulation_in_a_real_browser(served, page) -> None:
    served, lights = served

    async def junctions(c: Client) -> list[str]:
        listing = await c.call_tool("list_junctions", {"detail": True})
        return [j["junction_id"] for j in listing.structured_content["junctions"]]

    names = mcp(served, junctions)
    assert len(names) == lights
    chosen = names[0]
    base = served.removesuffix("/mcp")
    page.goto(f"{base}/view?select={chosen}")
    rows = "#junctions tr[data-junction]"
    page.wait_for_function(f"document.querySelectorAll('{rows}').length === {len(names)}")
    assert [r.get_attribute("data-junction") for r in page.query_selector_all(rows)] == names
    assert shown_time(page) == "t = 0 s"
    assert page.inner_text("#hint") == "waiting for a client to step the run"
    assert phase_shown(page, chosen) == "P1"

    async def two_steps(c: Client) -> tuple[str, str]:
        for phase, why in (("P2", "browser test: switch to P2"), ("P2", "browser test: keep P2")):
            text(await c.call_tool("set_phase", {"junction_id": chosen, "phase_id": phase}))
            await c.call_tool(
                "justify_decision_logic",
                {"junction_id": chosen, "phase_id": phase, "explanation": why},
            )
            text(await c.call_tool("step", {"seconds": 30}))
        phase = await c.call_tool("get_phase_id", {"junction_id": chosen, "detail": True})
        uri = f"lalight://decision-log?junction={chosen}"  # the newest of every light fill it
        log = (await c.read_resource(uri)).contents[0].text
        newest = [json.loads(line) for line in log.splitlines() if chosen in line][-1]
        return phase.structured_content["phase_id"], newest["explanation"]

    phase, explanation = mcp(served, two_steps)
    page.wait_for_function(
        "document.querySelector('#clock').textContent === 't = 60 s'", timeout=WAIT_MS
    )
    assert phase == "P2" and phase_shown(page, chosen) == phase
    assert page.inner_text("#hint") == ""
    newest_row = page.query_selector("#decisions tr")
    assert newest_row is not None and explanation in newest_row.inner_text()
    assert page.inner_text("#jtitle").startswith(f"{chosen} (")
    # the junction's picture of t = 60 s, from the render_junction renderer
    page.wait_for_function(
        "(p => Number(p.dataset.time) === 60 && p.complete && p.naturalWidth > 0)"
        "(document.getElementById('picture'))",
        timeout=WAIT_MS,
    )
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    shot = ARTIFACTS / f"live_view_{lights}_lights.png"
    page.screenshot(path=str(shot))
    assert shot.stat().st_size > 10_000
    assert page.errors == []


def test_a_select_that_names_no_junction_leaves_the_page_working(served, page) -> None:
    """``?select=__proto__`` once picked the object prototype as the selected junction and
    broke the page; a name that is no junction now selects none."""
    served, lights = served
    base = served.removesuffix("/mcp")
    page.goto(f"{base}/view?select=__proto__")
    rows = "#junctions tr[data-junction]"
    page.wait_for_function(f"document.querySelectorAll('{rows}').length === {lights}")
    assert page.inner_text("#jtitle") == "Click a junction"
    assert shown_time(page) == "t = 0 s" and page.errors == []
