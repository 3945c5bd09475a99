"""A benchmark's JSON record says when and from which commit it was measured."""

from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

from benchmarks.result_file import report

from .conftest import ROOT


def test_records_are_stamped_with_date_and_commit(tmp_path: Path, capsys) -> None:
    head = subprocess.run(
        ["git", "rev-parse", "HEAD"], cwd=ROOT, capture_output=True, text=True, check=True
    ).stdout.strip()
    assert report({"att": 1.5}, str(tmp_path / "one.json")) == 0
    one = json.loads((tmp_path / "one.json").read_text())
    assert json.loads(capsys.readouterr().out) == one
    assert one["att"] == 1.5 and one["recorded"]["commit"] == head
    assert re.fullmatch(r"\d{4}-\d{2}-\d{2}", one["recorded"]["date"])
    assert isinstance(one["recorded"]["uncommitted_changes"], bool)
    report([{"run": 1}, {"run": 2}], str(tmp_path / "several.json"))
    several = json.loads((tmp_path / "several.json").read_text())
    assert [r["recorded"]["commit"] for r in several] == [head, head]
