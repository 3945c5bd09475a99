"""The bundled LA-Light agent: the paper's five-step loop over MCP, LLM backends, and the
offline rule-based reasoner (no LLM). It reaches the server only through MCP."""
