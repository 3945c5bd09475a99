"""The client's own error for a caller's mistake. The client reaches the server only
through MCP and imports nothing of it, so it cannot share ``sumo_runtime.errors``; the
command line reports both as one line with exit status 2."""

from __future__ import annotations


class ClientInputError(ValueError):
    """What the caller gave the client is wrong (an LLM backend, a key, a trace file): the
    message names it and what is valid."""
