"""Panes of any shape: `Pane(outline=...)` as a preset name or a polygon,
with the CLI's bytes for the same strikes and the engine's errors."""

from __future__ import annotations

import subprocess
from pathlib import Path
from typing import List

import numpy as np
import pytest

import splitter_glass as sg

NOTCHED = [(0.0, 0.0), (1.2, 0.0), (1.2, 1.0), (0.7, 1.0), (0.6, 0.4), (0.5, 1.0), (0.0, 1.0)]


def cli_json(cli: Path, args: List[str], out: Path) -> bytes:
    subprocess.run([str(cli), "break", *args, "-o", str(out)], check=True)
    return out.read_bytes()


@pytest.mark.parametrize("shape", ["circle", "ellipse", "arch", "rounded", "car"])
def test_a_preset_gives_the_clis_bytes(cli: Path, tmp_path: Path, shape: str) -> None:
    pane = sg.Pane(1.2, 1.0, outline=shape)
    pane.strike(0.6, 0.5, 30.0, seed=4)
    args = ["--shape", shape, "--width", "1.2", "--height", "1.0", "--strike", "0.6,0.5,30", "--seed", "4"]
    assert pane.to_json() == cli_json(cli, args, tmp_path / "out.json")
    assert pane.outline is not None and pane.outline.shape[1] == 2


def test_a_polygon_gives_the_clis_bytes_and_its_box(cli: Path, tmp_path: Path) -> None:
    pane = sg.Pane(outline=NOTCHED, glass="laminated")
    assert (pane.width, pane.height) == (1.2, 1.0)
    pane.strike(0.3, 0.5, 35.0, seed=9)
    text = " ".join(f"{x},{y}" for x, y in NOTCHED)
    args = ["--outline", text, "--glass", "laminated", "--strike", "0.3,0.5,35", "--seed", "9"]
    assert pane.to_json() == cli_json(cli, args, tmp_path / "out.json")


def test_an_array_a_list_and_the_clockwise_order_give_one_pane() -> None:
    as_array = sg.Pane(outline=np.array(NOTCHED))
    as_lists = sg.Pane(outline=[list(p) for p in NOTCHED])
    clockwise = sg.Pane(outline=NOTCHED[::-1])
    for pane in (as_array, as_lists, clockwise):
        pane.strike(0.3, 0.5, 30.0, seed=2)
    assert as_array.fingerprint() == as_lists.fingerprint() == clockwise.fingerprint()
    assert as_array.outline is not None
    assert as_array.outline.dtype == np.float64 and as_array.outline.shape == (len(NOTCHED), 2)


def test_a_rectangle_by_name_or_corners_is_the_plain_pane() -> None:
    plain = sg.Pane(1.2, 1.0)
    named = sg.Pane(1.2, 1.0, outline="rectangle")
    corners = sg.Pane(outline=[(0, 0), (1.2, 0), (1.2, 1.0), (0, 1.0)])
    for pane in (plain, named, corners):
        assert pane.outline is None
        pane.strike(0.4, 0.6, 25.0, seed=3)
    assert plain.to_json() == named.to_json() == corners.to_json()


def test_fragments_tile_a_circle() -> None:
    pane = sg.Pane(1.0, 1.0, outline="circle")
    pane.strike(0.5, 0.5, 35.0, seed=1)
    assert pane.outline is not None
    x, y = pane.outline[:, 0], pane.outline[:, 1]
    polygon = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    # The polygon's chords stray at most 0.5 mm from the circle: they cut
    # off at most perimeter x 0.5 mm of its area.
    assert 0.0 < np.pi * 0.25 - polygon < np.pi * 1.0 * 0.0005
    assert abs(float(pane.fragments().areas.sum()) - polygon) < 1e-9


@pytest.mark.parametrize(
    "outline,message",
    [
        ([(0, 0), (1, 0)], "3"),
        ([(0, 0), (1, 0), (1, float("nan"))], "finite"),
        ([(0, 0), (1, 1), (1, 0), (0, 1)], "cross"),
        ([(0, 0), (1, 0), (2, 0)], "area"),
        ("hexagon", "unknown shape"),
    ],
)
def test_a_bad_outline_is_a_value_error_naming_it(outline: object, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        sg.Pane(outline=outline)  # type: ignore[arg-type]


def test_wrong_types_and_sizes_beside_points() -> None:
    with pytest.raises(TypeError, match="outline"):
        sg.Pane(outline=3.5)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        sg.Pane(outline=[(0, 0), (1, "a"), (1, 1)])  # type: ignore[list-item]
    with pytest.raises(ValueError, match="2 columns"):
        sg.Pane(outline=np.zeros((4, 3)))
    with pytest.raises(ValueError, match="bounding box"):
        sg.Pane(2.0, outline=NOTCHED)


def test_a_strike_in_the_box_but_off_the_glass_is_refused() -> None:
    pane = sg.Pane(outline=NOTCHED)
    before = pane.fingerprint()
    with pytest.raises(ValueError):
        pane.strike(0.6, 0.9, 30.0, seed=1)  # in the notch
    assert pane.fingerprint() == before


def test_a_batch_case_takes_a_shape(cli: Path, tmp_path: Path) -> None:
    case = sg.Case(strikes=[(0.6, 0.5, 30.0), (0.3, 0.4, 20.0)], seed=6, width=1.2, height=1.0, shape="arch")
    [pane] = sg.batch([case], workers=1)
    args = ["--shape", "arch", "--width", "1.2", "--height", "1.0", "--seed", "6",
            "--strike", "0.6,0.5,30", "--strike", "0.3,0.4,20"]
    assert pane.to_json() == cli_json(cli, args, tmp_path / "out.json")
