"""How a benchmark script hands back its result: JSON on stdout, and in ``--out`` if given,
stamped with when and from which commit it was measured."""

from __future__ import annotations

import json
import subprocess
from datetime import UTC, datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _git(*args: str) -> str:
    try:
        done = subprocess.run(
            ["git", *args], cwd=ROOT, capture_output=True, text=True, timeout=10, check=True
        )
    except (OSError, subprocess.SubprocessError):
        return ""
    return done.stdout.strip()


def recorded() -> dict[str, object]:
    """When and from what a figure was measured: the UTC date, the commit, and whether the
    checkout had uncommitted changes to tracked files (then the commit alone does not
    reproduce it)."""
    return {
        "date": datetime.now(UTC).strftime("%Y-%m-%d"),
        "commit": _git("rev-parse", "HEAD") or "unknown (not a git checkout)",
        "uncommitted_changes": bool(_git("status", "--porcelain", "--untracked-files=no")),
    }


def stamped(result: object) -> object:
    """``result`` with its ``recorded`` stamp: a JSON object gets one, and so does each
    object of a list of them (a record of several runs)."""
    if isinstance(result, dict):
        return {**result, "recorded": recorded()}
    if isinstance(result, list):
        return [stamped(item) if isinstance(item, dict) else item for item in result]
    return result


def report(result: object, out: str | None) -> int:
    """Print ``result`` as JSON, stamped, and write it to ``out`` when set; the script's exit
    status."""
    text = json.dumps(stamped(result), indent=1)
    print(text)
    if out:
        Path(out).write_text(text)
    return 0
