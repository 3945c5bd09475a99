"""LLM backends through their official SDKs, behind one small interface.

Messages are kept in a neutral form (role user / assistant / tool) and converted to each
provider's format here; MCP tool schemas become OpenAI functions or Anthropic tools.

Each reply also counts what its request cost: the characters of the tools, system prompt and
messages as sent (in JSON, in the order providers cache them: tools, system, messages), how
many of them begin the same as one of the backend's recent requests (what a provider's prompt
cache could serve: OpenAI caches such prefixes by itself, Anthropic from the breakpoints set
here after the system prompt and after the last turn) and the provider's own count of cached
input tokens.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Awaitable
from dataclasses import dataclass, field
from typing import Any, Protocol, TypeVar

from .errors import ClientInputError

DEFAULT_TIMEOUT = 30.0
DEFAULT_RETRIES = 2
CHECK_S = 10.0  # s the check before a run gives the endpoint
RECENT_REQUESTS = 8  # earlier requests a new one's cacheable prefix is looked for in


@dataclass(frozen=True)
class ToolSpec:
    name: str
    description: str
    input_schema: dict[str, Any]


@dataclass(frozen=True)
class ToolCall:
    id: str
    name: str
    arguments: dict[str, Any]
    raw_arguments: str = ""  # as the model sent it, when it was not valid JSON


@dataclass
class Message:
    role: str  # user | assistant | tool
    content: str = ""
    tool_calls: list[ToolCall] = field(default_factory=list)
    tool_call_id: str = ""
    images: list[str] = field(default_factory=list)  # base64 PNGs shown with a user turn


@dataclass(frozen=True)
class RequestSize:
    chars: int  # tools, system prompt and messages as sent, in JSON
    cacheable_chars: int  # of those, the prefix shared with a recent request


@dataclass(frozen=True)
class LLMReply:
    text: str
    tool_calls: list[ToolCall]
    tokens_in: int
    tokens_out: int
    latency: float
    request: RequestSize = RequestSize(0, 0)
    tokens_cached: int = 0  # input tokens the provider says it served from its cache

    @property
    def response_chars(self) -> int:
        calls = (c.name + (c.raw_arguments or json.dumps(c.arguments)) for c in self.tool_calls)
        return len(self.text) + sum(map(len, calls))


def common_prefix(a: str, b: str) -> int:
    """The length of the longest common prefix of ``a`` and ``b`` (by halving: each
    comparison of slices runs in C)."""
    low, high = 0, min(len(a), len(b))
    while low < high:
        mid = (low + high + 1) // 2
        if a[:mid] == b[:mid]:
            low = mid
        else:
            high = mid - 1
    return low


class RequestMeter:
    """Sizes requests in cache order, finds the prefix each shares with a recent one, and
    keeps the totals of every request sent (one given up on at a deadline included)."""

    def __init__(self) -> None:
        self.recent: list[str] = []
        self.requests = self.chars = self.cacheable_chars = 0

    def measure(self, *parts: Any) -> RequestSize:
        text = "".join(json.dumps(p, separators=(",", ":")) for p in parts if p)
        shared = max((common_prefix(text, earlier) for earlier in self.recent), default=0)
        self.recent = [*self.recent[-(RECENT_REQUESTS - 1) :], text]
        self.requests += 1
        self.chars += len(text)
        self.cacheable_chars += shared
        return RequestSize(len(text), shared)


class LLMFailure(Exception):
    """The LLM service gave no answer to one request (unreachable, an error status, a
    timeout, a reply its SDK could not read): that decision falls back. The message is the
    SDK's error, by its class name."""


class LLMBackend(Protocol):
    label: str
    meter: RequestMeter

    async def complete(
        self, system: str, messages: list[Message], tools: list[ToolSpec] | None
    ) -> LLMReply: ...

    async def check(self) -> None:
        """ValueError, naming what to set, when a run could not reach the model at all."""


def _parse_arguments(raw: str | None) -> tuple[dict[str, Any], str]:
    try:
        value = json.loads(raw or "{}")
    except json.JSONDecodeError:
        return {}, raw or ""
    return (value, "") if isinstance(value, dict) else ({}, raw or "")


T = TypeVar("T")


async def timed(call: Awaitable[T]) -> tuple[T, float]:
    """The call's result and its latency in seconds."""
    started = time.perf_counter()
    result = await call
    return result, time.perf_counter() - started


class OpenAIBackend:
    """Any OpenAI-compatible chat-completions endpoint: OpenAI, vLLM, Ollama, llama.cpp
    server, LM Studio. Retries with exponential backoff are the SDK's (``max_retries``)."""

    def __init__(
        self,
        model: str,
        base_url: str | None = None,
        api_key: str | None = None,
        timeout: float = DEFAULT_TIMEOUT,
        retries: int = DEFAULT_RETRIES,
        temperature: float = 0.0,
    ):
        from openai import AsyncOpenAI

        self.model = model
        self.label = f"openai:{model}"
        self.temperature = temperature
        self.client = AsyncOpenAI(
            base_url=base_url or os.environ.get("OPENAI_BASE_URL"),
            # local servers (vLLM, Ollama, llama.cpp) accept any key
            api_key=api_key or os.environ.get("OPENAI_API_KEY") or "not-needed",
            timeout=timeout,
            max_retries=retries,
        )
        self.meter = RequestMeter()

    async def check(self) -> None:
        """ValueError when the endpoint cannot be reached, refuses the key, or lists models
        without this one (an endpoint that lists none, or has no list, is taken at its word)."""
        import openai

        where = str(self.client.base_url)
        try:
            listed = await self.client.with_options(max_retries=0, timeout=CHECK_S).models.list()
        except openai.APIConnectionError as exc:
            raise ClientInputError(
                f"cannot reach the LLM endpoint {where} ({exc}); start it, or give its address "
                "with --base-url or $OPENAI_BASE_URL (--llm rule needs none)"
            ) from None
        except openai.AuthenticationError:
            raise ClientInputError(
                f"the LLM endpoint {where} refused the API key: set $OPENAI_API_KEY"
            ) from None
        except openai.APIStatusError:
            return  # no model list there: the first request will tell
        ids = [m.id for m in listed.data]
        if ids and self.model not in ids:
            raise ClientInputError(
                f"the LLM endpoint {where} has no model {self.model!r}; it has: "
                f"{', '.join(ids[:10])}"
            )

    @staticmethod
    def convert(system: str, messages: list[Message]) -> list[dict[str, Any]]:
        out: list[dict[str, Any]] = [{"role": "system", "content": system}]
        for m in messages:
            if m.role == "tool":
                out.append({"role": "tool", "tool_call_id": m.tool_call_id, "content": m.content})
            elif m.role == "assistant" and m.tool_calls:
                out.append(
                    {
                        "role": "assistant",
                        "content": m.content or None,
                        "tool_calls": [
                            {
                                "id": c.id,
                                "type": "function",
                                "function": {
                                    "name": c.name,
                                    "arguments": c.raw_arguments or json.dumps(c.arguments),
                                },
                            }
                            for c in m.tool_calls
                        ],
                    }
                )
            elif m.images:  # OpenAI-compatible image input: data URLs beside the text
                parts: list[dict[str, Any]] = [{"type": "text", "text": m.content}]
                parts += [
                    {"type": "image_url", "image_url": {"url": f"data:image/png;base64,{b64}"}}
                    for b64 in m.images
                ]
                out.append({"role": m.role, "content": parts})
            else:
                out.append({"role": m.role, "content": m.content})
        return out

    @staticmethod
    def tool_format(tools: list[ToolSpec]) -> list[dict[str, Any]]:
        return [
            {
                "type": "function",
                "function": {
                    "name": t.name,
                    "description": t.description,
                    "parameters": t.input_schema,
                },
            }
            for t in tools
        ]

    async def complete(
        self, system: str, messages: list[Message], tools: list[ToolSpec] | None
    ) -> LLMReply:
        kwargs: dict[str, Any] = {
            "model": self.model,
            "messages": self.convert(system, messages),
            "temperature": self.temperature,
        }
        if tools:
            kwargs["tools"] = self.tool_format(tools)
        size = self.meter.measure(kwargs.get("tools"), kwargs["messages"])
        import openai

        try:
            response, latency = await timed(self.client.chat.completions.create(**kwargs))
        except openai.APIError as exc:
            raise LLMFailure(f"{type(exc).__name__}: {exc}") from exc
        choice = response.choices[0].message
        calls = []
        for c in choice.tool_calls or []:
            args, raw = _parse_arguments(c.function.arguments)
            calls.append(ToolCall(c.id, c.function.name, args, raw))
        usage = response.usage
        details = getattr(usage, "prompt_tokens_details", None)
        return LLMReply(
            text=choice.content or "",
            tool_calls=calls,
            tokens_in=usage.prompt_tokens if usage else 0,
            tokens_out=usage.completion_tokens if usage else 0,
            latency=latency,
            request=size,
            tokens_cached=(getattr(details, "cached_tokens", None) or 0) if details else 0,
        )


EPHEMERAL = {"type": "ephemeral"}


def with_breakpoint(messages: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Anthropic messages with a cache breakpoint on the last block of the last turn."""
    if not messages or not messages[-1]["content"]:
        return messages  # an empty text block cannot carry one
    last = messages[-1]
    content = last["content"]
    blocks = [{"type": "text", "text": content}] if isinstance(content, str) else list(content)
    blocks[-1] = {**blocks[-1], "cache_control": EPHEMERAL}
    return [*messages[:-1], {**last, "content": blocks}]


class AnthropicBackend:
    """Anthropic's Messages API with native tool use."""

    def __init__(
        self,
        model: str,
        api_key: str | None = None,
        base_url: str | None = None,
        timeout: float = DEFAULT_TIMEOUT,
        retries: int = DEFAULT_RETRIES,
        max_tokens: int = 1024,
    ):
        from anthropic import AsyncAnthropic

        self.model = model
        self.label = f"anthropic:{model}"
        self.max_tokens = max_tokens
        self.client = AsyncAnthropic(
            api_key=api_key or os.environ.get("ANTHROPIC_API_KEY"),
            base_url=base_url or os.environ.get("ANTHROPIC_BASE_URL"),
            timeout=timeout,
            max_retries=retries,
        )
        self.meter = RequestMeter()

    async def check(self) -> None:
        """ValueError when there is no key, the API cannot be reached, refuses the key or
        has no such model."""
        import anthropic

        where = str(self.client.base_url)
        if not (self.client.api_key or self.client.auth_token):
            raise ClientInputError(
                "no Anthropic API key: set $ANTHROPIC_API_KEY (--llm rule needs none)"
            )
        try:
            client = self.client.with_options(max_retries=0, timeout=CHECK_S)
            await client.models.retrieve(self.model)
        except anthropic.APIConnectionError as exc:
            raise ClientInputError(f"cannot reach the Anthropic API at {where} ({exc})") from None
        except anthropic.AuthenticationError:
            raise ClientInputError(f"{where} refused the API key: set $ANTHROPIC_API_KEY") from None
        except anthropic.NotFoundError:
            raise ClientInputError(f"{where} has no model {self.model!r}") from None
        except anthropic.APIStatusError:
            return  # no model lookup there: the first request will tell

    @staticmethod
    def convert(messages: list[Message]) -> list[dict[str, Any]]:
        out: list[dict[str, Any]] = []
        for m in messages:
            if m.role == "tool":
                block = {"type": "tool_result", "tool_use_id": m.tool_call_id, "content": m.content}
                # consecutive tool results travel in one user turn
                if out and out[-1]["role"] == "user" and isinstance(out[-1]["content"], list):
                    out[-1]["content"].append(block)
                else:
                    out.append({"role": "user", "content": [block]})
            elif m.role == "assistant" and m.tool_calls:
                content: list[dict[str, Any]] = []
                if m.content:
                    content.append({"type": "text", "text": m.content})
                content += [
                    {"type": "tool_use", "id": c.id, "name": c.name, "input": c.arguments}
                    for c in m.tool_calls
                ]
                out.append({"role": "assistant", "content": content})
            elif m.images:  # Anthropic image blocks beside the text
                blocks: list[dict[str, Any]] = [{"type": "text", "text": m.content}]
                blocks += [
                    {
                        "type": "image",
                        "source": {"type": "base64", "media_type": "image/png", "data": b64},
                    }
                    for b64 in m.images
                ]
                out.append({"role": m.role, "content": blocks})
            else:
                out.append({"role": m.role, "content": m.content})
        return out

    @staticmethod
    def tool_format(tools: list[ToolSpec]) -> list[dict[str, Any]]:
        return [
            {"name": t.name, "description": t.description, "input_schema": t.input_schema}
            for t in tools
        ]

    async def complete(
        self, system: str, messages: list[Message], tools: list[ToolSpec] | None
    ) -> LLMReply:
        kwargs: dict[str, Any] = {
            "model": self.model,
            # cache breakpoints after the fixed prefix (tools, then the system prompt) and
            # after the last turn, which the dialogue's next request begins with
            "system": [{"type": "text", "text": system, "cache_control": EPHEMERAL}],
            "messages": with_breakpoint(self.convert(messages)),
            "max_tokens": self.max_tokens,
        }
        if tools:
            kwargs["tools"] = self.tool_format(tools)
        size = self.meter.measure(kwargs.get("tools"), kwargs["system"], kwargs["messages"])
        import anthropic

        try:
            response, latency = await timed(self.client.messages.create(**kwargs))
        except anthropic.APIError as exc:
            raise LLMFailure(f"{type(exc).__name__}: {exc}") from exc
        text = "".join(b.text for b in response.content if b.type == "text")
        calls = [
            ToolCall(b.id, b.name, dict(b.input)) for b in response.content if b.type == "tool_use"
        ]
        usage = response.usage
        cached = getattr(usage, "cache_read_input_tokens", None) or 0
        written = getattr(usage, "cache_creation_input_tokens", None) or 0
        return LLMReply(
            text=text,
            tool_calls=calls,
            # Anthropic's input_tokens leaves out what was read from or written to the cache
            tokens_in=usage.input_tokens + cached + written,
            tokens_out=usage.output_tokens,
            latency=latency,
            request=size,
            tokens_cached=cached,
        )


LLM_HELP = "rule, openai:MODEL or anthropic:MODEL"


def make_backend(
    spec: str, base_url: str | None = None, timeout: float = DEFAULT_TIMEOUT
) -> LLMBackend | None:
    """``None`` for the rule-based reasoner; else the backend named by ``spec``."""
    if spec == "rule":
        return None
    provider, _, model = spec.partition(":")
    if not model:
        raise ClientInputError(f"LLM {spec!r} names no model; valid: {LLM_HELP}")
    if provider == "openai":
        return OpenAIBackend(model, base_url=base_url, timeout=timeout)
    if provider == "anthropic":
        return AnthropicBackend(model, base_url=base_url, timeout=timeout)
    raise ClientInputError(f"unknown LLM provider {provider!r}; valid: {LLM_HELP}")
