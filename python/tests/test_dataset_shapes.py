"""Datasets of shaped panes: `pane.shape` in the spec, strike points pulled
onto the glass, the `shape` column, the same parts with 1 or 2 workers; and
specs without shapes drawing, running and writing what they did before."""

from __future__ import annotations

import hashlib
import json
import math
import subprocess
from pathlib import Path
from typing import Dict

import pytest

pa = pytest.importorskip("pyarrow")
pq = pytest.importorskip("pyarrow.parquet")
pytest.importorskip("ray")

import splitter_glass as sg  # noqa: E402
from splitter_glass import dataset  # noqa: E402
from dataset_runs import hashes, run  # noqa: E402
from splitter_glass.dataset import cases, part, table  # noqa: E402

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "dataset"
SMALL = EXAMPLES / "small.toml"
SHAPES = EXAMPLES / "shapes.toml"
PRESETS = ("circle", "ellipse", "arch", "rounded", "car")




def with_pane(spec: dataset.Spec, **pane: object) -> dataset.Spec:
    doc = spec.to_json()
    return dataset.parse({**doc, "pane": {**doc["pane"], **pane}})


def test_a_spec_without_shapes_draws_no_shape_and_has_no_shape_column() -> None:
    spec = dataset.load(SMALL)
    assert spec.shape is None and "shape" not in spec.to_json()["pane"]
    assert all(dataset.case(spec, i).shape == "rectangle" for i in range(50))
    # A constant draws no number: the same cases, shape named or not.
    rectangle = with_pane(spec, shape="rectangle")
    assert [dataset.case(rectangle, i) for i in range(50)] == [dataset.case(spec, i) for i in range(50)]
    assert rectangle.sha256() != spec.sha256(), "the spec's normal form records the shape"
    old = pq.read_table(pa.BufferReader(part.make(spec.to_json(), 0).data))
    assert old.schema.names == table.SCHEMA.names and "shape" not in old.schema.names
    named = pq.read_table(pa.BufferReader(part.make(rectangle.to_json(), 0).data))
    assert named.column("shape").to_pylist() == ["rectangle"] * 50
    assert named.drop_columns(["shape"]).to_pylist() == old.to_pylist(), "the same fractures"


def test_the_shape_is_drawn_after_the_glass_with_one_number() -> None:
    spec = dataset.load(SMALL)
    drawn = with_pane(spec, shape={"choice": list(dataset.SHAPES)})
    seen = set()
    for i in range(200):
        old, new = dataset.case(spec, i), dataset.case(drawn, i)
        seen.add(new.shape)
        # Width, height, thickness and glass come before the shape.
        assert (new.seed, new.width, new.height, new.thickness, new.glass) == (
            old.seed, old.width, old.height, old.thickness, old.glass
        )
    assert seen == set(dataset.SHAPES)
    # The documented order, spelled out for case 3.
    import random

    c = dataset.case(drawn, 3)
    rng = random.Random(c.seed)
    width = drawn.width.sample(rng)
    height = width / drawn.aspect.sample(rng)
    assert (width, height, drawn.thickness.sample(rng), drawn.glass.sample(rng)) == (
        c.width, c.height, c.thickness, c.glass
    )
    assert drawn.shape is not None and drawn.shape.sample(rng) == c.shape
    assert len(c.strikes) == drawn.count.sample(rng)


@pytest.mark.parametrize(
    "shape,message",
    [
        (
            "triangle",
            "pane.shape: unknown shape 'triangle': expected rectangle, circle, ellipse, arch, rounded or car",
        ),
        ({"choice": ["circle", "hexagon"]}, "unknown shape 'hexagon'"),
        ({"choice": ["circle", 3]}, "unknown shape 3"),
        ({"choice": []}, "pane.shape.choice must be a non-empty list"),
        ({"choice": ["circle", "arch"], "weights": [1]}, "pane.shape.weights must be a list of 2 numbers"),
        ({"uniform": [0, 1]}, "pane.shape must be a shape name or { choice = [...] }"),
        (7, "pane.shape must be a shape name"),
    ],
)
def test_bad_shapes_are_spec_errors_naming_the_value(shape: object, message: str) -> None:
    with pytest.raises(dataset.SpecError) as error:
        dataset.parse({"cases": 4, "pane": {"shape": shape}})
    assert message in str(error.value)


def test_shape_names_take_any_case_and_round_trip() -> None:
    spec = dataset.parse({"cases": 4, "pane": {"shape": {"choice": [" Circle", "ARCH"], "weights": [1, 2]}}})
    assert spec.to_json()["pane"]["shape"] == {"choice": ["circle", "arch"], "weights": [1.0, 2.0]}
    assert dataset.parse(spec.to_json()) == spec


@pytest.mark.parametrize("shape", PRESETS + ("rectangle",))
def test_contains_is_the_test_a_strike_must_pass(shape: str) -> None:
    pane = sg.Pane(1.2, 0.9, 0.006, outline=shape)
    verdicts = set()
    for fx in [k / 6 for k in range(-1, 8)]:
        for fy in [k / 6 for k in range(-1, 8)]:
            x, y = fx * 1.2, fy * 0.9
            inside = pane.contains(x, y)
            verdicts.add(inside)
            if inside:
                pane.copy().strike(x, y, 20.0, seed=1)
            else:
                with pytest.raises(ValueError):
                    pane.copy().strike(x, y, 20.0, seed=1)
    assert verdicts == {True, False}
    assert not pane.contains(math.nan, 0.5) and pane.contains(0.6, 0.45)


@pytest.mark.parametrize("shape", PRESETS)
@pytest.mark.parametrize("size", [(1.0, 1.0), (1.6, 0.9), (0.3, 1.2)])
def test_points_off_the_glass_are_pulled_onto_it_and_strike(shape: str, size: tuple) -> None:
    width, height = size
    pane = sg.Pane(width, height, 0.006, outline=shape)
    grid = [k / 8 for k in range(9)]
    moved = 0
    for fx in grid:
        for fy in grid:
            x, y = fx * width, fy * height
            px, py = cases.on_glass(pane, x, y)
            assert pane.contains(px, py)
            if pane.contains(x, y):
                assert (px, py) == (x, y), "points on the glass stay"
                continue
            moved += 1
            cx, cy = pane.width / 2, pane.height / 2  # the glass's box (a polygon's may be a hair smaller)
            # On the segment to the centre, at the rim: a little further out is off the glass.
            cross = (x - cx) * (py - cy) - (y - cy) * (px - cx)
            assert abs(cross) <= 1e-12 * (width + height) ** 2
            assert not pane.contains(cx + (px - cx) * (1 + 1e-9), cy + (py - cy) * (1 + 1e-9))
            assert cases.on_glass(pane, x, y) == (px, py), "the same point every time"
            struck = pane.copy()
            struck.strike(px, py, 20.0, seed=int(fx * 8) * 9 + int(fy * 8))  # never raises
    assert moved >= 4, "every preset leaves the box's corners off the glass"


def test_a_case_on_a_circle_equals_the_batch_of_the_same_parameters() -> None:
    spec = dataset.parse(
        {
            "cases": 12,
            "part_size": 12,
            "master_seed": 9,
            "pane": {"width": {"uniform": [0.6, 1.2]}, "aspect": 1.0, "shape": "circle"},
            "strikes": {"count": 2, "x": {"uniform": [0.0, 1.0]}, "y": {"uniform": [0.0, 1.0]}},
        }
    )
    made = pq.read_table(pa.BufferReader(part.make(spec.to_json(), 0).data)).to_pylist()
    moved = 0
    for row in made:
        c = dataset.case(spec, row["case"])
        assert c.shape == row["shape"] == "circle"
        rng_points = [(s["x"], s["y"]) for s in row["strikes"]]
        assert rng_points == [(x, y) for x, y, _ in c.strikes]
        assert (row["width"], row["height"]) == (c.width, c.height), "the case's box, as --width/--height take it"
        glass = sg.Pane(c.width, c.height, outline="circle")  # its polygon: a hair inside the box
        radius = glass.width / 2
        moved += sum(math.hypot(x - radius, y - glass.height / 2) > 0.999 * radius for x, y in rng_points)
        (pane,) = sg.batch(
            [
                sg.Case(
                    strikes=c.strikes,
                    seed=c.seed,
                    width=c.width,
                    height=c.height,
                    thickness=c.thickness,
                    glass=c.glass,
                    shape="circle",
                )
            ],
            workers=1,
        )
        doc = json.loads(pane.to_json())
        assert doc == json.loads(sg.run_case(c).to_json())
        assert [s["hit"] for s in row["strikes"]] == [s["hit"] for s in doc["strikes"]]
        assert len(row["fragments"]) == len(doc["fragments"]) == row["fragment_count"]
        for got, want in zip(row["fragments"], doc["fragments"]):
            assert got["outer"] == want["outer"] and got["area"] == want["area"]
        assert [[a, b, x, y] for (a, b), (x, y) in doc["cracks"]] == row["cracks"]
    assert moved >= 3, "some strikes were pulled onto the rim"


def test_a_shaped_dataset_is_the_same_with_one_and_two_workers(tmp_path: Path) -> None:
    one, two = tmp_path / "one", tmp_path / "two"
    first = run(SHAPES, one, "--workers", "1")
    assert first.returncode == 0, first.stderr
    second = run(SHAPES, two, "--workers", "2")
    assert second.returncode == 0, second.stderr
    assert json.loads(second.stdout)["workers"] == 2
    assert len(hashes(one)) == 4 and hashes(one) == hashes(two)
    for name, digest in hashes(two).items():
        assert hashlib.sha256((two / name).read_bytes()).hexdigest() == digest
    assert (one / "_manifest.json").read_bytes() == (two / "_manifest.json").read_bytes()
    rows = pq.read_table(two)
    assert rows.schema.names == table.SHAPED_SCHEMA.names
    spec = dataset.load(SHAPES)
    assert rows.column("shape").to_pylist() == [dataset.case(spec, i).shape for i in range(40)]
    assert len(set(rows.column("shape").to_pylist())) >= 5


def test_fractions_are_of_the_glass_box_so_the_middle_is_the_glass_centre() -> None:
    # A circle in a 1.2 x 0.9 m box is 0.9 m across: 0.5 is its centre, and
    # uniform fractions leave only its box's corners (1 - pi/4) off the glass.
    doc = {"cases": 400, "pane": {"width": 1.2, "height": 0.9, "shape": "circle"}}
    middle = dataset.case(dataset.parse(doc), 0)
    glass = sg.Pane(1.2, 0.9, outline="circle")
    assert glass.width < 0.91 and middle.strikes == ((glass.width / 2, glass.height / 2, 20.0),)
    spread = dataset.parse({**doc, "strikes": {"x": {"uniform": [0, 1]}, "y": {"uniform": [0, 1]}}})
    plain = dataset.parse({**doc, "pane": {"width": 1.2, "height": 0.9}, "strikes": spread.to_json()["strikes"]})
    moved = 0
    for i in range(400):
        (x, y, _), (px, py, _) = dataset.case(spread, i).strikes[0], dataset.case(plain, i).strikes[0]
        # The same fractions: of the glass's box on the circle, of the pane on the rectangle.
        fx, fy = px / 1.2 * glass.width, py / 0.9 * glass.height
        if math.hypot(fx - glass.width / 2, fy - glass.height / 2) < 0.99 * glass.width / 2:
            assert math.isclose(x, fx, abs_tol=1e-12) and math.isclose(y, fy, abs_tol=1e-12)
        else:
            moved += not (math.isclose(x, fx, abs_tol=1e-12) and math.isclose(y, fy, abs_tol=1e-12))
    assert 0.15 < moved / 400 < 0.28


def test_the_cli_remakes_shaped_cases_from_their_parameters(cli: Path) -> None:
    spec = dataset.load(SHAPES)
    shapes = set()
    for i in range(14):
        c = dataset.case(spec, i)
        shapes.add(c.shape)
        args = ["--seed", str(c.seed), "--width", repr(c.width), "--height", repr(c.height)]
        args += ["--thickness", repr(c.thickness), "--glass", c.glass, "--shape", c.shape]
        for x, y, v in c.strikes:
            args += ["--strike", f"{x!r},{y!r},{v!r}"]
        out = subprocess.run([str(cli), "break", *args], check=True, capture_output=True).stdout
        assert out == sg.run_case(c).to_json() + b"\n", f"case {i} ({c.shape})"
    assert len(shapes) == len(dataset.SHAPES), "every preset"


@pytest.mark.parametrize(
    "pane, reaches",
    [
        ({"aspect": {"choice": [1.0, 2.0]}}, "pane.aspect reaches 2"),
        ({"width": {"uniform": [0.5, 1.5]}, "height": {"uniform": [0.7, 1.0]}}, "pane.width / pane.height reaches 2.14"),
    ],
)
def test_an_arch_in_a_box_too_flat_for_it_is_a_spec_error(pane: Dict[str, object], reaches: str) -> None:
    with pytest.raises(dataset.SpecError) as error:
        dataset.parse({"cases": 4, "pane": {**pane, "shape": {"choice": ["circle", "arch"]}}})
    assert "pane.shape may draw an arch, which needs width / height below 2" in str(error.value)
    assert reaches in str(error.value)
    # The same box is fine without the arch, or with the arch's weight 0.
    dataset.parse({"cases": 4, "pane": {**pane, "shape": "circle"}})
    dataset.parse({"cases": 4, "pane": {**pane, "shape": {"choice": ["circle", "arch"], "weights": [1, 0]}}})


def test_every_box_an_accepted_arch_spec_draws_holds_the_arch() -> None:
    spec = dataset.parse(
        {"cases": 200, "pane": {"width": {"uniform": [0.5, 1.5]}, "height": {"uniform": [0.76, 1.0]}, "shape": "arch"}}
    )
    for i in range(spec.cases):
        drawn = dataset.case(spec, i)
        assert drawn.width / drawn.height < 2.0
        sg.Pane(width=drawn.width, height=drawn.height, outline="arch")
