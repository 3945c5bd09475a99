"""Ready-to-paste MCP host configurations with this installation's absolute paths."""

from __future__ import annotations

import json
import shlex
import shutil
import sys
from pathlib import Path

from sumo_runtime.errors import InputError

HOSTS = ("claude-desktop", "cursor", "vscode", "claude-code")
# serve's options that name files: a host starts the server from a folder of its own choosing
PATH_OPTIONS = ("--network", "--routes", "--out", "--token-file")


def lalight_command() -> str:
    """The installed ``lalight`` script next to this interpreter, else on PATH."""
    beside = Path(sys.executable).with_name("lalight")
    if beside.exists():
        return str(beside)
    found = shutil.which("lalight")
    if found is None:
        raise InputError("the lalight command is not installed: run pip install -e . first")
    return found


def absolute_paths(serve_args: list[str], bundled: set[str]) -> list[str]:
    """``serve_args`` with every file an option names made absolute (``--routes``: each of
    its comma-separated files; ``--network``: unless it is a bundled network's name)."""
    out, k = [], 0
    while k < len(serve_args):
        arg = serve_args[k]
        name, eq, value = arg.partition("=")
        if eq and name in PATH_OPTIONS:
            out.append(f"{name}={_absolute(name, value, bundled)}")
        elif arg in PATH_OPTIONS and k + 1 < len(serve_args):
            out += [arg, _absolute(arg, serve_args[k + 1], bundled)]
            k += 1
        else:
            out.append(arg)
        k += 1
    return out


def _absolute(option: str, value: str, bundled: set[str]) -> str:
    if option == "--network" and value in bundled:
        return value
    if option == "--routes":
        return ",".join(str(Path(v).expanduser().resolve()) for v in value.split(",") if v)
    return str(Path(value).expanduser().resolve())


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
    raise InputError(f"unknown host {host!r}; valid: {', '.join(HOSTS)}")
