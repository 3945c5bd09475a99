"""Worker processes that end with the process that started them, however it ends: a
``kill -9`` of a sweep or a training must not leave simulations running on."""

from __future__ import annotations

import ctypes
import os
import signal
import sys
import threading
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager, suppress
from multiprocessing import resource_tracker

PR_SET_PDEATHSIG = 1  # prctl(2): the signal a process gets when its parent dies


def die_with_parent(parent: int) -> None:
    """A worker's initializer (``parent``: the starting process's id): SIGKILL when the
    parent ends, on Linux; at once if it has ended already."""
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() != parent:  # the parent died before the signal was armed
        os._exit(1)


@contextmanager
def ctrl_c_held_from_children() -> Iterator[None]:
    """Processes started inside this block start with SIGINT blocked, which they keep over
    ``exec``: a terminal's Ctrl-C reaches the whole process group, and the parent, which
    handles it and ends them (``die_with_parent``, or closing them), is the one to answer;
    workers must not each print a traceback. A Ctrl-C that comes meanwhile is raised when the
    block ends, once whatever it started is in the caller's hands to close."""
    # multiprocessing's tracker, started with the first process, unblocks SIGINT after it
    # has started itself: it is started first
    resource_tracker.ensure_running()
    caught: list[int] = []
    main = threading.current_thread() is threading.main_thread()
    # the signal may reach any thread of the process: the handler only takes note of it
    previous = signal.signal(signal.SIGINT, lambda *_: caught.append(1)) if main else None
    held = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, held)
        if main:
            signal.signal(signal.SIGINT, previous)
        if caught:
            raise KeyboardInterrupt


def end_workers(pool: ProcessPoolExecutor) -> None:
    """End ``pool`` now, its workers killed: on an interrupt they ignore Ctrl-C
    (``ctrl_c_held_from_children``), and shutting down would wait for the runs they hold."""
    for process in list((getattr(pool, "_processes", None) or {}).values()):  # CPython's
        with suppress(OSError):
            process.kill()
    pool.shutdown(wait=False, cancel_futures=True)
