"""A fake OpenAI-compatible chat-completions endpoint for the agent tests.

The only stand-in in the test suite: it replaces an external LLM service. It runs a real
HTTP server on 127.0.0.1 and answers each request with whatever the test's ``respond``
function returns for the request body (a scripted completion), after an optional delay.
"""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

# (completion message, or None for an HTTP 500; seconds to wait before answering)
Responder = Callable[[dict[str, Any]], tuple[dict[str, Any] | None, float]]


def reply_text(text: str) -> dict[str, Any]:
    return {"role": "assistant", "content": text}


def reply_tools(*calls: tuple[str, dict[str, Any]]) -> dict[str, Any]:
    return {
        "role": "assistant",
        "content": None,
        "tool_calls": [
            {
                "id": f"call_{k}_{name}",
                "type": "function",
                "function": {"name": name, "arguments": json.dumps(args)},
            }
            for k, (name, args) in enumerate(calls)
        ],
    }


class FakeLLM:
    """``models``: what its model list (GET /models) names; none, as some local servers."""

    def __init__(self, respond: Responder, models: tuple[str, ...] = ()):
        self.respond = respond
        self.models = models
        self.requests: list[dict[str, Any]] = []
        fake = self

        class Handler(BaseHTTPRequestHandler):
            def do_GET(self) -> None:  # noqa: N802 (the stdlib's name)
                if not self.path.rstrip("/").endswith("/models"):
                    self.send_error(404)
                    return
                listed = [{"id": m, "object": "model", "owned_by": "fake"} for m in fake.models]
                data = json.dumps({"object": "list", "data": listed}).encode()
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            def do_POST(self) -> None:  # noqa: N802 (the stdlib's name)
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                fake.requests.append(body)
                message, delay = fake.respond(body)
                time.sleep(delay)
                if message is None:  # the scripted reply is a server failure
                    self.send_error(500, "scripted failure")
                    return
                payload = {
                    "id": f"chatcmpl-{len(fake.requests)}",
                    "object": "chat.completion",
                    "created": 0,
                    "model": body.get("model", "fake"),
                    "choices": [
                        {
                            "index": 0,
                            "message": message,
                            "finish_reason": "tool_calls" if message.get("tool_calls") else "stop",
                        }
                    ],
                    "usage": {"prompt_tokens": 100, "completion_tokens": 20, "total_tokens": 120},
                }
                data = json.dumps(payload).encode()
                try:
                    self.send_response(200)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client gave up (deadline): nothing to answer

            def log_message(self, *args: object) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def base_url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    def __enter__(self) -> FakeLLM:
        self.thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()


def last(body: dict[str, Any]) -> dict[str, Any]:
    return body["messages"][-1]
