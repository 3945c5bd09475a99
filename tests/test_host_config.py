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
