"""A thread of its own for each simulation that shares a process with others.

SUMO's results depend on where its objects lie in memory: cologne1, static program, seed 2,
gives ATT 54.978 s in a fresh process and 55.48 s in some later simulations of the same
process (its internal-junction code orders objects by their addresses). glibc gives every
thread a malloc arena of its own, and an arena that no simulation has used lays SUMO's objects
out as a fresh process does: twelve simulations in a row, each on a new thread, repeated the
fresh-process figures exactly, where the same runs on one thread did not.

So a server runs every SUMO call of one simulation on that simulation's own thread, and keeps
the thread (idle) after the run: a thread that ends hands its arena, with the old run's
leftovers, to the next thread.
"""

from __future__ import annotations

import asyncio
import ctypes
import ctypes.util
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

T = TypeVar("T")
M_ARENA_MAX = -8  # mallopt's parameter number (glibc's malloc.h)
ARENAS = 4096  # glibc's default is 8 per core, after which threads share arenas


def _glibc() -> ctypes.CDLL | None:
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name) if name else None
    except OSError:
        return None
    return libc if libc is not None and hasattr(libc, "mallopt") else None


_LIBC = _glibc()
if _LIBC is not None:
    _LIBC.mallopt(M_ARENA_MAX, ARENAS)


class SimulationThread:
    """Runs callables one at a time on one thread that lives as long as the process."""

    def __init__(self) -> None:
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="sumo")

    def run(self, fn: Callable[[], T]) -> T:
        """``fn()`` on the thread, waiting for it here."""
        return self._pool.submit(fn).result()

    async def run_async(self, fn: Callable[[], T]) -> T:
        """``fn()`` on the thread, awaited from an asyncio event loop."""
        return await asyncio.wrap_future(self._pool.submit(fn))


def release_memory() -> None:
    """Give the memory a finished run freed back to the system (its thread and arena stay)."""
    if _LIBC is not None and hasattr(_LIBC, "malloc_trim"):
        _LIBC.malloc_trim(0)
