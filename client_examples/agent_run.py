"""Running the agent against a server: connect, pick the loop of the mode (one light at a
time, or the network supervisor), run to the horizon."""

from __future__ import annotations

from collections.abc import Awaitable, Callable
from importlib.metadata import version
from typing import Any

from mcp import Client
from mcp.types import Implementation

from .agent_loop import AgentConfig, LaLightAgent
from .decision_trace import TraceWriter
from .llm_backends import LLMBackend
from .network_supervisor import NetworkSupervisor
from .rule_reasoner import LABEL as RULE_LABEL


async def run_agent(
    target: Any,
    config: AgentConfig,
    backend: LLMBackend | None,
    trace: TraceWriter,
    on_connected: Callable[[Client], Awaitable[None]] | None = None,
) -> tuple[dict[str, Any], LaLightAgent]:
    """Connect to ``target`` (anything ``mcp.Client`` accepts) and run to the horizon."""
    # the server's decision log and live view name the client: the agent and its LLM
    label = backend.label if backend else RULE_LABEL
    info = Implementation(
        name=f"lalight agent, {config.mode}, {label}", version=version("lalight-mcp")
    )
    async with Client(target, client_info=info) as client:
        if on_connected is not None:
            await on_connected(client)
        if config.mode == "network":
            agent: LaLightAgent = NetworkSupervisor(client, config, backend, trace)
        else:
            agent = LaLightAgent(client, config, backend, trace)
        metrics = await agent.run()
        return metrics, agent
