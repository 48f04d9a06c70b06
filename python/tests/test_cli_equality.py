"""The package gives the CLI's bytes for the same strikes."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import List

import pytest

import splitter_glass as sg

# (CLI arguments, the same case for the package)
CASES = [
    ([], sg.Case(strikes=[(0.7, 0.7, 20.0)])),
    (["--seed", "7", "--velocity", "40", "--at", "0.3,1.1"], sg.Case(strikes=[(0.3, 1.1, 40.0)], seed=7)),
    (
        ["--seed", "12", "--strike", "0.7,0.7,30", "--strike", "0.3,1.1,8", "--strike", "0.7,0.7,10"],
        sg.Case(strikes=[(0.7, 0.7, 30.0), (0.3, 1.1, 8.0), (0.7, 0.7, 10.0)], seed=12),
    ),
    (
        ["--glass", "laminated", "--velocity", "35", "--seed", "13"],
        sg.Case(strikes=[(0.7, 0.7, 35.0)], seed=13, glass="laminated"),
    ),
    (
        ["--glass", "tempered", "--width", "0.5", "--height", "0.4", "--velocity", "100", "--seed", "14",
         "--at", "0.1,0.3"],
        sg.Case(strikes=[(0.1, 0.3, 100.0)], seed=14, width=0.5, height=0.4, glass="tempered"),
    ),
    (
        ["--width", "2", "--height", "1", "--thickness", "0.008", "--velocity", "1", "--seed", "3"],
        sg.Case(strikes=[(1.0, 0.5, 1.0)], seed=3, width=2.0, height=1.0, thickness=0.008),
    ),
    (
        ["--seed", "18446744073709551615", "--strike", "0,0,25", "--strike", "1.4,1.4,25"],
        sg.Case(strikes=[(0.0, 0.0, 25.0), (1.4, 1.4, 25.0)], seed=2**64 - 1),
    ),
]


def cli_bytes(cli: Path, args: List[str], out: Path) -> bytes:
    subprocess.run([str(cli), "break", *args, "-o", str(out)], check=True)
    return out.read_bytes()


@pytest.mark.parametrize("args,case", CASES, ids=lambda v: " ".join(v) if isinstance(v, list) else "")
def test_json_and_glb_bytes_equal_the_clis(cli: Path, tmp_path: Path, args: List[str], case: sg.Case) -> None:
    pane = sg.run_case(case)
    assert pane.to_json() == cli_bytes(cli, args, tmp_path / "out.json")
    assert pane.to_glb() == cli_bytes(cli, args, tmp_path / "out.glb")


def test_the_last_seed_wraps_to_zero_as_in_the_cli(cli: Path, tmp_path: Path) -> None:
    pane = sg.run_case(CASES[-1][1])
    assert [s.seed for s in pane.strikes] == [2**64 - 1, 0]


def test_stdout_json_is_the_file_json_and_a_newline(cli: Path) -> None:
    out = subprocess.run([str(cli), "break", "--seed", "5"], check=True, capture_output=True).stdout
    pane = sg.Pane()
    pane.strike(0.7, 0.7, 20.0, seed=5)
    assert out == pane.to_json() + b"\n"
