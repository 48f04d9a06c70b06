"""Shared fixtures: the repository, the CLI binary, the built wheel."""

from __future__ import annotations

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def pytest_report_header(config):  # type: ignore[no-untyped-def]
    import splitter_glass

    return f"splitter_glass {splitter_glass.__version__} from {Path(splitter_glass.__file__).parent}"


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `splitter` binary (``SPLITTER_CLI``, else the release build,
    built when missing)."""
    given = os.environ.get("SPLITTER_CLI")
    if given:
        return Path(given)
    path = REPO / "target" / "release" / "splitter"
    if not path.exists():
        subprocess.run(
            ["cargo", "build", "--release", "-q", "-p", "splitter-cli"], cwd=REPO, check=True
        )
    return path


@pytest.fixture(scope="session")
def wheel() -> Path:
    """The wheel under test (``SPLITTER_WHEEL``, else the newest in
    target/wheels)."""
    given = os.environ.get("SPLITTER_WHEEL")
    if given:
        return Path(given)
    wheels = sorted((REPO / "target" / "wheels").glob("splitter_glass-*.whl"), key=os.path.getmtime)
    if not wheels:
        pytest.fail("no wheel in target/wheels: run `make wheel` first")
    return wheels[-1]
