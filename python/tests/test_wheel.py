"""The wheel: abi3, stubs included, installs into a fresh virtual
environment that gets numpy and nothing else."""

from __future__ import annotations

import glob
import json
import os
import subprocess
import sys
import venv
import zipfile
from pathlib import Path
from typing import List, Optional

import pytest

CHECK = r"""
import importlib.metadata as md, json, sys
import splitter_glass as sg
pane = sg.Pane(width=1.0, height=0.8)
report = pane.strike(0.5, 0.4, 30.0, seed=4)
f = pane.fragments()
s = pane.shards()
try:
    sg.Pane(width=-1.0)
    raised = None
except ValueError as error:
    raised = str(error)
from splitter_glass import dataset  # specs and cases need no extras
spec = dataset.parse({"cases": 3, "part_size": 2})
assert dataset.case(spec, 2).seed == dataset.case_seed(0, 2)
names = sorted(d.metadata["Name"].lower() for d in md.distributions())
print(json.dumps({
    "version": list(sys.version_info[:2]),
    "broke": report.broke, "fragments": len(f), "shards": len(s), "area": float(f.areas.sum()),
    "raised": raised, "installed": names, "json": len(pane.to_json()),
    "batch": len(sg.batch([{"strikes": [(0.7, 0.7, 20.0)]}] * 3, workers=2)),
    "where": sg.__file__,
}))
"""


def test_the_wheel_is_abi3_with_stubs(wheel: Path) -> None:
    assert "-cp39-abi3-" in wheel.name
    names = set(zipfile.ZipFile(wheel).namelist())
    for needed in (
        "splitter_glass/__init__.py",
        "splitter_glass/_native.pyi",
        "splitter_glass/py.typed",
        "splitter_glass/batch.py",
        "splitter_glass/dataset/__main__.py",
    ):
        assert needed in names
    assert any(n.startswith("splitter_glass/_native.") and n.endswith(".so") for n in names)
    metadata = zipfile.ZipFile(wheel).read(
        next(n for n in names if n.endswith(".dist-info/METADATA"))
    ).decode()
    assert "Requires-Python: >=3.9" in metadata
    required = [line for line in metadata.splitlines() if line.startswith("Requires-Dist:") and "extra" not in line]
    assert required == ["Requires-Dist: numpy>=1.21"]


def install_and_check(wheel: Path, env: Path, python: Path) -> dict:
    subprocess.run(
        [str(python), "-m", "pip", "install", "-q", "--disable-pip-version-check", str(wheel)],
        check=True,
    )
    out = subprocess.run([str(python), "-c", CHECK], check=True, capture_output=True, text=True, cwd=env)
    result = json.loads(out.stdout)
    assert result["where"].startswith(str(env)), "imported from the fresh venv"
    assert result["broke"] and result["fragments"] > 10 and result["shards"] == result["fragments"]
    assert abs(result["area"] - 0.8) < 1e-12
    assert "pane width = -1 is out of range" in result["raised"]
    assert result["batch"] == 3 and result["json"] > 1000
    return result


def oldest_other_python() -> Optional[Path]:
    """The oldest CPython from 3.9 on this machine other than this one
    (pyenv's, or python3.N on the PATH)."""
    found: List[tuple] = []
    home = Path(os.environ.get("PYENV_ROOT", Path.home() / ".pyenv"))
    candidates = glob.glob(str(home / "versions" / "3.*" / "bin" / "python3"))
    candidates += [f"python3.{minor}" for minor in range(9, 20)]
    for candidate in candidates:
        try:
            out = subprocess.run(
                [candidate, "-c", "import sys, venv; print(*sys.version_info[:2], sys.executable)"],
                capture_output=True, text=True, timeout=30,
            )
        except (OSError, subprocess.TimeoutExpired):
            continue
        if out.returncode == 0:
            major, minor, executable = out.stdout.split()
            version = (int(major), int(minor))
            if version >= (3, 9) and version != sys.version_info[:2]:
                found.append((version, executable))
    return Path(min(found)[1]) if found else None


def test_the_abi3_wheel_runs_on_the_oldest_other_cpython_here(wheel: Path, tmp_path: Path) -> None:
    python = oldest_other_python()
    if python is None:
        pytest.skip("no other CPython from 3.9 on this machine")
    env = tmp_path / "env"
    subprocess.run([str(python), "-m", "venv", str(env)], check=True)
    result = install_and_check(wheel, env, env / "bin" / "python")
    assert (3, 9) <= tuple(result["version"]) != sys.version_info[:2]


def test_the_wheel_installs_into_a_fresh_venv_needing_only_numpy(wheel: Path, tmp_path: Path) -> None:
    env = tmp_path / "env"
    venv.create(env, with_pip=True)
    python = env / "bin" / "python"
    result = install_and_check(wheel, env, python)
    extra = set(result["installed"]) - {"numpy", "splitter-glass", "pip", "setuptools", "wheel"}
    assert not extra, f"the wheel pulled in {extra}"
    assert {"numpy", "splitter-glass"} <= set(result["installed"])
