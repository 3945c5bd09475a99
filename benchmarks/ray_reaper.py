"""The local Ray a driver started, ended when the driver dies however it dies (not a test).

``python -m benchmarks.ray_reaper DRIVER_PID RAY_TEMP_DIR`` is started by
``ray_executor.ray_session`` beside the local Ray it starts, in a session of its own. A driver
that leaves normally shuts Ray down, removes the folder and stops this process; one killed
with ``kill -9`` cannot, and Ray's agents and its session folder stayed behind. This process
waits for the driver to end, then kills every process that holds a file under the Ray folder
open (Ray renames its processes, so their command lines do not say whose they are) and removes
the folder.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import sys
import time
from pathlib import Path

POLL_S = 0.5


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


def holders(folder: Path) -> list[int]:
    """The processes with a file under ``folder`` open (or it as their working folder)."""
    prefix = str(folder.resolve())
    found = []
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit() or int(proc.name) == os.getpid():
            continue
        try:
            links = [proc / "cwd", *(proc / "fd").iterdir()]
            if any(os.readlink(link).startswith(prefix) for link in links):
                found.append(int(proc.name))
        except OSError:  # gone, or not ours to read
            continue
    return found


def reap(folder: Path) -> None:
    for _ in range(20):  # a process may start another as it is killed
        pids = holders(folder)
        if not pids:
            break
        for pid in pids:
            with contextlib.suppress(OSError):
                os.kill(pid, signal.SIGKILL)
        time.sleep(0.2)
    shutil.rmtree(folder, ignore_errors=True)


def main(argv: list[str]) -> int:
    driver, folder = int(argv[0]), Path(argv[1])
    while alive(driver):
        time.sleep(POLL_S)
    reap(folder)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
