"""How a benchmark script hands back its result: JSON on stdout, and in ``--out`` if given."""

from __future__ import annotations

import json
from pathlib import Path


def report(result: object, out: str | None) -> int:
    """Print ``result`` as JSON and write it to ``out`` when set; the script's exit status."""
    text = json.dumps(result, indent=1)
    print(text)
    if out:
        Path(out).write_text(text)
    return 0
