"""What the dataset tests share: running the dataset command and reading a
manifest's part hashes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Dict


def run(spec: Path, out: Path, *extra: str) -> subprocess.CompletedProcess:
    """``python -m splitter_glass.dataset --spec SPEC --out OUT [extra]``,
    its output captured."""
    return subprocess.run(
        [sys.executable, "-m", "splitter_glass.dataset", "--spec", str(spec), "--out", str(out), *extra],
        capture_output=True,
        text=True,
    )


def hashes(folder: Path) -> Dict[str, str]:
    """Part file name → sha256, from the folder's manifest."""
    manifest = json.loads((folder / "_manifest.json").read_text())
    return {p["file"]: p["sha256"] for p in manifest["part_files"]}
