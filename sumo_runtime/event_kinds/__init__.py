"""The registry of event kinds: every module of this package that defines ``KIND`` (an
``EventKind``) is a kind, so a new kind is one module. Listed in their ``order``."""

from __future__ import annotations

import importlib
import pkgutil

from .kind import EventFact, EventKind, EventRuntime, PlanInputs, RunContext


def _discover() -> dict[str, EventKind]:
    found = []
    for info in pkgutil.iter_modules(__path__):
        module = importlib.import_module(f"{__name__}.{info.name}")
        kind = getattr(module, "KIND", None)
        if isinstance(kind, EventKind):
            found.append(kind)
    return {k.name: k for k in sorted(found, key=lambda k: k.order)}


KINDS: dict[str, EventKind] = _discover()

__all__ = ["KINDS", "EventFact", "EventKind", "EventRuntime", "PlanInputs", "RunContext"]
