"""The network supervisor's answer: JSON decisions for any number of lights, read from text.

The prompt asks for one JSON object per line; a JSON array of them, or objects among prose,
are read the same way. What is not a decision is named, so that it can be sent back.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

DECISION_FIELDS = '{"junction_id": "<name>", "phase_id": "P<n>", "explanation": "..."}'


@dataclass(frozen=True)
class LightDecision:
    junction_id: str
    phase_id: str
    explanation: str
    hold_s: int | None = None  # how long the light is held (default: the supervisor's)
    until_left: str | None = None  # held until this emergency vehicle has left the light

    def as_decision_text(self) -> str:
        """The single-light decision ``evaluate_action_feasibility`` checks."""
        return json.dumps({"phase_id": self.phase_id, "explanation": self.explanation})


def json_values(text: str) -> list[Any]:
    """Every JSON object or array in ``text``, outermost only, in order."""
    decoder = json.JSONDecoder()
    values, i = [], 0
    while i < len(text):
        if text[i] in "{[":
            try:
                value, end = decoder.raw_decode(text, i)
            except (json.JSONDecodeError, RecursionError):
                i += 1
                continue
            values.append(value)
            i = end
        else:
            i += 1
    return values


def _decision(item: Any) -> LightDecision | str:
    """The decision ``item`` holds, or what is wrong with it."""
    if not isinstance(item, dict):
        return f"{json.dumps(item)[:80]} is not a decision object"
    junction, phase = item.get("junction_id"), item.get("phase_id")
    if not isinstance(junction, str) or not junction:
        return f"{json.dumps(item)[:80]} has no junction_id"
    if not isinstance(phase, str) or not phase:
        return f"{junction}: no phase_id"
    hold, until = item.get("hold_s"), item.get("until_left")
    if hold is not None and (not isinstance(hold, int) or isinstance(hold, bool) or hold < 1):
        return f"{junction}: hold_s must be a whole number of seconds, 1 or more"
    if until is not None and (not isinstance(until, str) or not until):
        return f"{junction}: until_left must name an emergency vehicle"
    explanation = item.get("explanation")
    return LightDecision(
        junction, phase, explanation if isinstance(explanation, str) else "", hold, until
    )


def parse_answer(text: str) -> tuple[list[LightDecision], list[str]]:
    """The decisions in ``text`` and the problems with what is not one. A light decided more
    than once keeps its last decision; no JSON at all is no decision (every light is left to
    the autopilot)."""
    decisions: dict[str, LightDecision] = {}
    problems = []
    for value in json_values(text):
        for item in value if isinstance(value, list) else [value]:
            got = _decision(item)
            if isinstance(got, str):
                problems.append(got)
                continue
            decisions.pop(got.junction_id, None)  # the last one, in its place
            decisions[got.junction_id] = got
    return list(decisions.values()), problems
