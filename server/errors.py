"""The error a caller's mistake raises anywhere in the server (tools turn it into a ToolError)."""

from __future__ import annotations

from sumo_runtime.errors import InputError


class UserError(InputError):
    """A caller mistake; the message names what was wrong and what is valid."""
