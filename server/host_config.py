"""Ready-to-paste MCP host configurations with this installation's absolute paths."""

from __future__ import annotations

import json
import shlex
import shutil
import sys
from pathlib import Path

HOSTS = ("claude-desktop", "cursor", "vscode", "claude-code")


def lalight_command() -> str:
    """The installed ``lalight`` script next to this interpreter, else on PATH."""
    beside = Path(sys.executable).with_name("lalight")
    if beside.exists():
        return str(beside)
    found = shutil.which("lalight")
    if found is None:
        raise ValueError("the lalight command is not installed: run pip install -e . first")
    return found


def host_config(host: str, serve_args: list[str]) -> str:
    cmd = lalight_command()
    args = ["serve", *serve_args]
    if host in ("claude-desktop", "cursor"):
        return json.dumps({"mcpServers": {"lalight": {"command": cmd, "args": args}}}, indent=2)
    if host == "vscode":
        entry = {"type": "stdio", "command": cmd, "args": args}
        return json.dumps({"servers": {"lalight": entry}}, indent=2)
    if host == "claude-code":
        return shlex.join(["claude", "mcp", "add", "lalight", "--", cmd, *args])
    raise ValueError(f"unknown host {host!r}; valid: {', '.join(HOSTS)}")
