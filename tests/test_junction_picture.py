"""The junction picture: geometry helpers and the drawing on hand-made lanes, and the
render_junction tool on a running four_way (image content and a one-line caption)."""

from __future__ import annotations

import base64
from pathlib import Path

import anyio
import pytest
from mcp import Client

from server.app import build_server
from server.junction_picture import (
    EmergencyMark,
    LaneDrawing,
    draw_junction,
    head,
    lane_signal,
    length,
    point_back,
    tail,
)
from server.settings import ServerSettings
from sumo_runtime.run_spec import RunSpec

from .conftest import needs_shared, shared_config

PNG = b"\x89PNG\r\n\x1a\n"
LIMIT = 100 * 1024  # bytes: sized for a vision model


def test_polyline_pieces_measure_along_the_line() -> None:
    bent = ((0.0, 0.0), (0.0, 60.0), (40.0, 60.0))  # 100 m with a corner
    assert length(bent) == 100.0
    assert tail(bent, 30.0) == [(10.0, 60.0), (40.0, 60.0)]
    assert head(bent, 70.0) == [(0.0, 0.0), (0.0, 60.0), (10.0, 60.0)]
    assert point_back(bent, 50.0) == (0.0, 50.0)
    assert point_back(bent, 500.0) == (0.0, 0.0)  # never past the start


def test_a_shared_lane_shows_its_most_permissive_signal() -> None:
    assert lane_signal(["r", "g"]) == "g" and lane_signal(["y", "G", "r"]) == "G"
    assert lane_signal(["r"]) == "r" and lane_signal([]) == "r"


def test_the_drawing_is_a_small_png() -> None:
    lanes = [
        LaneDrawing(((0.0, -100.0), (0.0, -8.0)), True, "G", queue_m=35.0),
        LaneDrawing(((-100.0, 0.0), (-8.0, 0.0)), True, "r", failed=True),
        LaneDrawing(((100.0, 0.0), (8.0, 0.0)), True, "r", queue_m=12.0, blocked=True),
        LaneDrawing(((8.0, 0.0), (100.0, 3.0)), False),
    ]
    emv = [EmergencyMark("emv1", lanes[0].shape, 40.0)]
    png = draw_junction(lanes, emv, "J t=100: P1 green for 12 s")
    assert png.startswith(PNG) and 1_000 < len(png) <= LIMIT


def picture(spec: RunSpec, tmp_path: Path, junction: str | None, until_emergency: bool):
    """render_junction's answer for ``junction`` (None: the first with a long SUMO id)."""
    server = build_server(spec, ServerSettings(out_dir=tmp_path))

    async def go():
        async with Client(server) as c:
            nonlocal junction
            if junction is None:
                listed = await c.call_tool("list_junctions", {"detail": True})
                junction = next(
                    j["junction_id"]
                    for j in listed.structured_content["junctions"]
                    if len(j["sumo_id"]) > 60
                )
            for _ in range(200):
                r = await c.call_tool("render_junction", {"junction_id": junction})
                if not until_emergency or "EMERGENCY" in r.content[-1].text:
                    return r
                await c.call_tool("step", {"seconds": 5})
            raise AssertionError("no emergency vehicle reached the junction")

    return anyio.run(go)


def test_ids_with_dollar_signs_are_drawn_as_written() -> None:
    # SUMO accepts vehicle ids like "$x^$"; read as mathtext they ended the drawing in an error
    lane = LaneDrawing(((0.0, -100.0), (0.0, -8.0)), True, "G")
    png = draw_junction([lane], [EmergencyMark("$x^$", lane.shape, 40.0)], "J: EMERGENCY $x^$")
    assert png.startswith(b"\x89PNG")


def test_render_junction_returns_an_image_and_a_caption(tmp_path: Path) -> None:
    r = picture(RunSpec(scenario="emv+rbi+so", horizon=1800), tmp_path, "J", True)
    assert not r.is_error and [c.type for c in r.content] == ["image", "text"]
    image, caption = r.content
    png = base64.b64decode(image.data)
    assert image.mime_type == "image/png" and png.startswith(PNG) and len(png) <= LIMIT
    assert caption.text.startswith("J t=") and "\n" not in caption.text
    assert "EMERGENCY" in caption.text


@pytest.mark.slow
@needs_shared("ingolstadt21")
def test_a_clustered_real_junction_renders_within_the_size_limit(tmp_path: Path) -> None:
    spec = RunSpec(network=str(shared_config("ingolstadt21")), horizon=120)
    r = picture(spec, tmp_path, None, False)
    assert [c.type for c in r.content] == ["image", "text"], r.content
    png = base64.b64decode(r.content[0].data)
    assert png.startswith(PNG) and len(png) <= LIMIT


def colour_pixels(png: bytes, rgb: tuple[int, int, int], tolerance: int = 40) -> int:
    """How many pixels of the PNG are within ``tolerance`` of ``rgb``."""
    import io

    import numpy as np
    from matplotlib import image

    pixels = (image.imread(io.BytesIO(png))[..., :3] * 255).astype(int)
    return int((np.abs(pixels - np.array(rgb)).max(axis=-1) <= tolerance).sum())


GREEN, RED, BLUE, BLACK = (26, 158, 47), (214, 39, 40), (31, 95, 214), (0, 0, 0)
NORTH = ((0.0, 100.0), (0.0, 8.0))
WEST = ((-100.0, 0.0), (-8.0, 0.0))


def test_pixels_show_green_and_red_signals_emergency_vehicles_and_blocked_lanes() -> None:
    green_only = draw_junction([LaneDrawing(NORTH, True, "G")], [], "t")
    assert colour_pixels(green_only, GREEN) > 0 and colour_pixels(green_only, RED) == 0
    both = draw_junction([LaneDrawing(NORTH, True, "G"), LaneDrawing(WEST, True, "r")], [], "t")
    assert colour_pixels(both, RED) > 0 and colour_pixels(both, GREEN) > 0
    quiet = draw_junction([LaneDrawing(NORTH, True, "r")], [], "t")
    assert colour_pixels(quiet, BLUE) == 0 and colour_pixels(quiet, BLACK, 10) < 30
    busy = draw_junction(
        [LaneDrawing(NORTH, True, "r", blocked=True)], [EmergencyMark("emv1", NORTH, 30.0)], "t"
    )
    assert colour_pixels(busy, BLUE) > 20  # the star and its label
    assert colour_pixels(busy, BLACK, 10) > colour_pixels(quiet, BLACK, 10) + 10  # the x


@pytest.mark.slow
def test_the_agent_keeps_pictures_that_the_report_lists(tmp_path: Path, capsys) -> None:
    from lalight.cli import main

    run = tmp_path / "run"
    argv = ["agent", "--network", "four_way", "--scenario", "emv+rbi", "--horizon", "600"]
    assert main([*argv, "--pictures", "3", "--out", str(run)]) == 0
    kept = sorted((run / "pictures").iterdir())
    assert 1 <= len(kept) <= 3 and all(p.read_bytes().startswith(PNG) for p in kept)
    capsys.readouterr()
    report = tmp_path / "report"
    assert main(["report", str(run / "trace.jsonl"), "--pictures", "2", "--out", str(report)]) == 0
    said = capsys.readouterr().out
    assert "pictures: the" in said and "most interesting decisions" in said
    shown = [line for line in said.splitlines() if line.startswith(f"  {report}")]
    assert 1 <= len(shown) <= 2 and all("(interest" in line for line in shown)
    assert all((report / Path(line.split()[0]).name).is_file() for line in shown)
    # a run without pictures says how to take them
    bare = tmp_path / "bare"
    assert main([*argv[:-2], "--horizon", "30", "--out", str(bare)]) == 0
    assert main(["report", str(bare / "trace.jsonl"), "--pictures", "2"]) == 2
    assert "run lalight agent with --pictures N" in capsys.readouterr().err


def test_report_plots_name_the_busiest_junctions_and_print_no_python_values() -> None:
    """On ingolstadt21 the plots showed the first 6 of 21 junctions by name, silently, and the
    report printed Python dicts."""
    from client_examples.trace_report import _plain, plotted_junctions

    by_junction = {f"L{k}": [{"queue_total": k}] for k in range(1, 22)}
    shown, which = plotted_junctions(by_junction)
    assert shown == ["L16", "L17", "L18", "L19", "L20", "L21"]
    assert which == " (6 busiest of 21 junctions)"
    assert plotted_junctions({"J": [{"queue_total": 0}]}) == (["J"], "")
    assert _plain({"get_occupancy": 3, "step": 2}) == "get_occupancy 3, step 2"
    assert _plain([]) == "none" and _plain(4.5) == "4.5"


def test_a_long_caption_is_wrapped_to_the_pictures_width() -> None:
    from server.junction_picture import CAPTION_CHARS, caption_lines

    caption = "J22 t=600: P3 green 12 s; " + "emv1 approaching from E1 at 80 m, " * 4
    lines = caption_lines(caption).splitlines()
    assert len(lines) > 1 and all(len(line) <= CAPTION_CHARS for line in lines)
    assert " ".join(lines) == " ".join(caption.split())
