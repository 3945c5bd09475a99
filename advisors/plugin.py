"""A controller of one's own: ``--controller package.module:Name`` under ``lalight run`` and
``bench``.

``Name`` is a class (or any callable) that the run calls once per junction, with no
arguments, for an object of the advisor interface (``advisors.base.Advisor``): a ``name``, a
``decide(obs: JunctionObservation) -> Decision`` called every decision interval, and a
``reset()``. Its requests go through the same safety interlock as every advisor's. The module
is imported by name, so it must be importable where the runs execute (installed, or on
``PYTHONPATH``: ``bench`` runs each run in a process of its own)."""

from __future__ import annotations

import importlib
from collections.abc import Callable

from sumo_runtime.errors import InputError

from .base import Advisor

SEP = ":"


def is_plugin(name: str) -> bool:
    return SEP in name


def plugin_factory(name: str) -> Callable[[], Advisor]:
    """The factory ``name`` ("module:attribute") names, once one advisor it makes has the
    advisor interface; ValueError saying what is wrong otherwise."""
    module_name, _, attribute = name.partition(SEP)
    shown = f"--controller {name}"
    if not module_name or not attribute:
        raise InputError(f"{shown}: give a module and a name in it, e.g. mypkg.signals:MyAdvisor")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise InputError(
            f"{shown}: cannot import {module_name!r} ({exc}); install it or put it on PYTHONPATH"
        ) from None
    factory = getattr(module, attribute, None)
    if not callable(factory):
        raise InputError(f"{shown}: {module_name} has no class or function {attribute!r}")
    try:
        made = factory()
    except Exception as exc:  # the user's code: whatever it raised, said in one line
        raise InputError(f"{shown}: {attribute}() failed: {type(exc).__name__}: {exc}") from None
    missing = [m for m in ("decide", "reset") if not callable(getattr(made, m, None))]
    if missing or not isinstance(getattr(made, "name", None), str):
        lacking = ", ".join([*(f"{m}()" for m in missing), *(["name"] if not missing else [])])
        raise InputError(
            f"{shown}: what {attribute}() makes lacks {lacking}: an advisor has a name, "
            "decide(obs) -> Decision and reset() (advisors.base.Advisor)"
        )
    return factory
