"""A name for each MCP client, as the decision log and replies show it: the name the client
gave in its ``initialize``, with ``#2``, ``#3``... for a second and third HTTP session that
gave the same one (two copies of one host are two clients). A request with no session id
(stdio, where one client has the server to itself) is named by the client's name alone."""

from __future__ import annotations

from collections import OrderedDict

NAME_CHARS = 80  # of a client's name kept
UNNAMED = "unnamed"
SESSIONS_KEPT = 10_000  # labels remembered, the least recently used forgotten first


class ClientLabels:
    def __init__(self) -> None:
        self._labels: OrderedDict[str, str] = OrderedDict()  # by session id, last used last

    def label(self, session_id: str | None, name: str) -> str:
        name = name[:NAME_CHARS] or UNNAMED
        if session_id is None:
            return name
        if session_id in self._labels:
            self._labels.move_to_end(session_id)
            return self._labels[session_id]
        taken = set(self._labels.values())
        label, count = name, 1
        while label in taken:  # also past a client that named itself "mcp#2"
            count += 1
            label = f"{name}#{count}"
        self._labels[session_id] = label
        if len(self._labels) > SESSIONS_KEPT:
            self._labels.popitem(last=False)
        return label
