"""The agent's modes, importable without loading the MCP client."""

MODES = ("la-light", "vanilla-llm", "event-triggered", "network")
