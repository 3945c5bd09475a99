"""LA-Light MCP: the command line that ties the runtime, advisors, server and agent together."""

from importlib.metadata import version

__version__ = version("lalight-mcp")
