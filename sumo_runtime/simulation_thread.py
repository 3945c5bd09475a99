"""A thread of its own for each simulation that shares a process with others.

SUMO's results depend on where its objects lie in memory: cologne1, static program, seed 2,
gives ATT 54.978 s in a fresh process and 55.48 s in some later simulations of the same
process (its internal-junction code orders objects by their addresses). glibc gives every
thread a malloc arena of its own, and an arena that no simulation has used lays SUMO's objects
out as a fresh process does: twelve simulations in a row, each on a new thread, repeated the
fresh-process figures exactly, where the same runs on one thread did not.

So a server runs every SUMO call of one simulation on that simulation's own thread, and keeps
the thread (idle) after the run: a thread that ends hands its arena, with the old run's
leftovers, to the next thread. Other threads end too (a server's worker threads), so a new
thread is kept for a simulation only when glibc made a new arena for it; one that was handed
a used arena is parked, which takes that arena out of circulation, and another is started.

Parked threads are not kept without bound (``MAX_PARKED``); past them a thread is taken with
the arena it got. How many simulation threads one user keeps is its own bound
(``server.session``).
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
    # glibc: it sets the arena limit and counts arenas
    wanted = ("mallopt", "malloc_info")
    return libc if libc is not None and all(hasattr(libc, f) for f in wanted) else None


_LIBC = _glibc()
if _LIBC is not None:
    _LIBC.mallopt(M_ARENA_MAX, ARENAS)
    _LIBC.open_memstream.restype = ctypes.c_void_p
    _LIBC.open_memstream.argtypes = [
        ctypes.POINTER(ctypes.c_char_p),
        ctypes.POINTER(ctypes.c_size_t),
    ]
    _LIBC.malloc_info.argtypes = [ctypes.c_int, ctypes.c_void_p]
    _LIBC.fclose.argtypes = [ctypes.c_void_p]
    _LIBC.free.argtypes = [ctypes.c_void_p]
_PARKED: list[ThreadPoolExecutor] = []  # threads holding arenas other threads had used
TRIES = 64  # new threads at most before one without a fresh arena is taken
MAX_PARKED = 256  # parked threads kept; past them a thread is taken with the arena it got


def _arena_count() -> int | None:
    """How many malloc arenas glibc has made (``malloc_info``); None off glibc."""
    if _LIBC is None:
        return None
    text, size = ctypes.c_char_p(), ctypes.c_size_t()
    stream = _LIBC.open_memstream(ctypes.byref(text), ctypes.byref(size))
    if not stream:
        return None
    _LIBC.malloc_info(0, stream)
    _LIBC.fclose(stream)
    info = ctypes.string_at(text, size.value)
    _LIBC.free(ctypes.cast(text, ctypes.c_void_p))
    return info.count(b"<heap nr=")


def _allocate() -> None:
    bytearray(1 << 16)  # the thread's first allocation from malloc: glibc gives it an arena


def _fresh_thread() -> ThreadPoolExecutor:
    for _ in range(TRIES if len(_PARKED) < MAX_PARKED else 1):
        before = _arena_count()
        pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="sumo")
        pool.submit(_allocate).result()
        after = _arena_count()
        if before is None or after is None or after > before or len(_PARKED) >= MAX_PARKED:
            return pool
        _PARKED.append(pool)
    return pool


class SimulationThread:
    """Runs callables one at a time on one thread that lives as long as the process and
    allocates from a malloc arena no other thread used before it."""

    def __init__(self) -> None:
        self._pool = _fresh_thread()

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
