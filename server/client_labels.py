"""A name for each MCP client, as the decision log and replies show it: the name the client
gave in its ``initialize``, with ``#2``, ``#3``... for a second and third HTTP session that
gave the same one (two copies of one host are two clients). A request with no session id
(stdio, where one client has the server to itself) is named by the client's name alone."""

from __future__ import annotations

from collections import Counter, OrderedDict

NAME_CHARS = 80  # of a client's name kept
UNNAMED = "unnamed"
SESSIONS_KEPT = 10_000  # labels remembered, newest first (a session's id is a random string)


class ClientLabels:
    def __init__(self) -> None:
        self._labels: OrderedDict[str, str] = OrderedDict()  # by session id
        self._seen: Counter[str] = Counter()

    def label(self, session_id: str | None, name: str) -> str:
        name = name[:NAME_CHARS] or UNNAMED
        if session_id is None:
            return name
        if session_id not in self._labels:
            self._seen[name] += 1
            count = self._seen[name]
            self._labels[session_id] = name if count == 1 else f"{name}#{count}"
            if len(self._labels) > SESSIONS_KEPT:
                self._labels.popitem(last=False)
        return self._labels[session_id]
