"""LA-Light MCP: the command line that ties the runtime, advisors, server and agent together."""

__version__ = "0.1.0"
