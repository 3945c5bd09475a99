from __future__ import annotations

import json
from pathlib import Path

import pytest

from server.host_config import host_config, lalight_command


def test_host_configs_point_at_this_installation() -> None:
    cmd = lalight_command()
    assert Path(cmd).exists()
    desktop = json.loads(host_config("claude-desktop", ["--network", "shanghai"]))
    assert desktop["mcpServers"]["lalight"] == {
        "command": cmd,
        "args": ["serve", "--network", "shanghai"],
    }
    vscode = json.loads(host_config("vscode", []))
    assert vscode["servers"]["lalight"]["type"] == "stdio"
    assert host_config("claude-code", []).startswith("claude mcp add lalight -- ")
    with pytest.raises(ValueError, match="valid: claude-desktop"):
        host_config("emacs", [])


def test_mcp_config_makes_every_path_absolute_and_checks_the_arguments(tmp_path: Path) -> None:
    """A relative --network passed through failed when the host started the server from /;
    a missing network or an unknown option gave a configuration that could not start."""
    from .test_cli_errors import _cli, _one_error

    (tmp_path / "cfg").mkdir()
    net = tmp_path / "cfg" / "mine.net.xml"
    from sumo_runtime.scenarios import BUNDLED

    net.write_bytes(BUNDLED["four_way"].net_file.read_bytes())
    routes = tmp_path / "cfg" / "mine.rou.xml"
    edges = "E1 -E3"  # four_way: a through route
    routes.write_text(
        f'<routes><vehicle id="v" depart="0"><route edges="{edges}"/></vehicle></routes>'
    )
    args = ["mcp-config", "--", "--network", "cfg/mine.net.xml", "--routes=cfg/mine.rou.xml",
            "--out", "served"]  # fmt: skip
    proc = _cli(*args, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr
    served = json.loads(proc.stdout)["mcpServers"]["lalight"]["args"]
    assert served == ["serve", "--network", str(net), f"--routes={routes}", "--out",
                      str(tmp_path / "served")]  # fmt: skip
    assert json.loads(_cli("mcp-config").stdout)["mcpServers"]["lalight"]["args"] == [
        "serve", "--network", "four_way"]  # fmt: skip
    _one_error(_cli("mcp-config", "--", "--network", "nosuch.sumocfg", cwd=tmp_path),
               f"configuration file not found: {tmp_path / 'nosuch.sumocfg'}")  # fmt: skip
    _one_error(_cli("mcp-config", "--", "--bogus", "1"),
               "the serve arguments: unrecognized arguments: --bogus 1")  # fmt: skip
