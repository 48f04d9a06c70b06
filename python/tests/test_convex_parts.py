"""Shards' convex parts (for compound colliders): the layout of
docs/bulk-shards.md, each part convex and counter-clockwise, the parts of
a shard tiling it, and the same arrays as the npm package's for the same
strikes."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path
from typing import Iterator, List, Tuple

import numpy as np
import numpy.typing as npt
import pytest

import splitter_glass as sg

# (pane options, strike x y velocity seed): a laminated pane (concave
# pieces, several parts each), an annealed one, a diced tempered one.
CASES = [
    ({"width": 1.0, "height": 1.2, "thickness": 0.0068, "glass": "laminated"}, (0.5, 0.6, 45.0, 40)),
    ({"width": 1.2, "height": 0.9, "thickness": 0.008, "glass": "annealed"}, (0.5, 0.4, 30.0, 3)),
    ({"width": 0.4, "height": 0.3, "thickness": 0.006, "glass": "tempered"}, (0.15, 0.1, 100.0, 30)),
]


def struck(options: dict, strike: Tuple[float, float, float, int]) -> sg.Pane:  # type: ignore[type-arg]
    pane = sg.Pane(**options)
    x, y, velocity, seed = strike
    assert pane.strike(x, y, velocity, seed=seed).broke
    return pane


def parts_of(s: sg.Shards, i: int) -> Iterator[npt.NDArray[np.float64]]:
    """Shard i's parts from the flat arrays, corners (k, 2) as float64."""
    for j in range(s.convex_part_offsets[i], s.convex_part_offsets[i + 1]):
        c0, c1 = s.convex_point_offsets[j], s.convex_point_offsets[j + 1]
        yield s.convex_points[c0:c1].astype(np.float64)


def shoelace(ring: npt.NDArray[np.float64]) -> float:
    x, y = ring[:, 0], ring[:, 1]
    return float(0.5 * (x * np.roll(y, -1) - np.roll(x, -1) * y).sum())


def check_layout(s: sg.Shards) -> None:
    n = len(s)
    assert s.convex_points.dtype == np.float32 and s.convex_points.ndim == 2 and s.convex_points.shape[1] == 2
    assert s.convex_point_offsets.dtype == np.uint32 and s.convex_part_offsets.dtype == np.uint32
    assert s.convex_part_offsets.shape == (n + 1,) and s.convex_part_offsets[0] == 0
    assert s.convex_part_offsets[-1] == len(s.convex_point_offsets) - 1
    assert s.convex_point_offsets[0] == 0 and s.convex_point_offsets[-1] == len(s.convex_points)
    assert (np.diff(s.convex_part_offsets.astype(np.int64)) >= 1).all(), "every shard has a part"
    assert (np.diff(s.convex_point_offsets.astype(np.int64)) >= 3).all(), "every part has 3 corners"


def check_parts(s: sg.Shards) -> int:
    """Every part convex and counter-clockwise, inside its shard, the parts'
    areas summing to the shard's; returns how many shards have several."""
    several = 0
    for i in range(len(s)):
        parts = list(parts_of(s, i))
        several += len(parts) > 1
        vertices, _ = s.mesh(i)
        lo, hi = vertices[:, :2].min(axis=0) - 1e-6, vertices[:, :2].max(axis=0) + 1e-6
        total, perimeter = 0.0, 0.0
        for ring in parts:
            assert ((lo <= ring) & (ring <= hi)).all(), f"shard {i}: a part leaves the shard"
            e1 = np.roll(ring, -1, axis=0) - ring
            e2 = np.roll(e1, -1, axis=0)
            turn = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
            # Exactly convex in f64; the f32 corners may round a straight
            # corner by a few units in the last place of a metre.
            slack = 2.5e-7 * (np.linalg.norm(e1, axis=1) + np.linalg.norm(e2, axis=1))
            assert (turn >= -slack).all(), f"shard {i}: a part is not convex: {ring}"
            area = shoelace(ring)
            # Counter-clockwise (a sliver's f32 corners may round it flat).
            edges = float(np.linalg.norm(e1, axis=1).sum())
            assert area > -1.2e-7 * edges, f"shard {i}: a part is clockwise: {ring}"
            total += area
            perimeter += edges
        # The corners are the exact ones rounded to f32 (each moved by at
        # most 6e-8 m on a pane under 2 m), which moves the area by at most
        # that times the perimeter.
        assert total == pytest.approx(s.area[i], rel=1e-12, abs=1.2e-7 * perimeter), f"shard {i}"
    return several


@pytest.mark.parametrize("options, strike", CASES, ids=[c[0]["glass"] for c in CASES])
def test_parts_are_convex_and_tile_each_shard(options: dict, strike: Tuple[float, float, float, int]) -> None:  # type: ignore[type-arg]
    pane = struck(options, strike)
    s = pane.shards()
    check_layout(s)
    several = check_parts(s)
    if options["glass"] == "laminated":
        assert several > 0, "no concave shard in the laminated case"
    if options["glass"] == "tempered":
        # Dice are convex: one part each, the outline.
        assert several == 0 and len(s.convex_point_offsets) - 1 == len(s)
    pane.knock_out_loose()
    fallen = pane.shards(fallen=True)
    assert len(fallen) > 0
    check_layout(fallen)
    check_parts(fallen)


def test_convex_parts_of_one_shard_are_views_of_the_flat_arrays() -> None:
    s = struck(*CASES[0]).shards()
    for i in (0, len(s) // 2, len(s) - 1, -1):
        views = s.convex_parts(i)
        flat = list(parts_of(s, i % len(s)))
        assert len(views) == len(flat)
        for view, ring in zip(views, flat):
            assert view.dtype == np.float32 and view.shape[1] == 2
            assert (view.astype(np.float64) == ring).all()
            assert np.shares_memory(view, s.convex_points)
    with pytest.raises(IndexError):
        s.convex_parts(len(s))
    with pytest.raises(TypeError):
        s.convex_parts("0")  # type: ignore[arg-type]


def npm_bulk(repo: Path, tmp: Path) -> List[dict]:  # type: ignore[type-arg]
    """The npm package's shards() convex arrays for CASES, from the packed
    tarball installed into `tmp` (skips when it is not built)."""
    version = json.loads((repo / "packages/splitter-glass/package.json").read_text())["version"]
    tarball = repo / "target" / "npm" / f"splitter-glass-{version}.tgz"
    if shutil.which("node") is None or shutil.which("npm") is None or not tarball.exists():
        pytest.skip(f"needs node, npm and the npm package at {tarball} (scripts/npm.sh)")
    (tmp / "package.json").write_text(json.dumps({"name": "user", "private": True, "type": "module"}))
    subprocess.run(
        ["npm", "install", "--no-audit", "--no-fund", "--loglevel=error", str(tarball)], cwd=tmp, check=True
    )
    script = """
import { Pane } from 'splitter-glass';
const out = [];
for (const [options, [x, y, velocity, seed]] of JSON.parse(process.argv[2])) {
  const pane = new Pane(options);
  pane.strike({ x, y, velocity, seed });
  const s = pane.shards();
  out.push({ points: Array.from(s.convexPoints), pointOffsets: Array.from(s.convexPointOffsets),
             partOffsets: Array.from(s.convexPartOffsets) });
  pane.free();
}
process.stdout.write(JSON.stringify(out));
"""
    (tmp / "parts.mjs").write_text(script)
    done = subprocess.run(
        ["node", "parts.mjs", json.dumps(CASES)], cwd=tmp, check=True, capture_output=True, text=True
    )
    result: List[dict] = json.loads(done.stdout)  # type: ignore[type-arg]
    return result


def test_the_same_arrays_as_the_npm_package(repo: Path, tmp_path: Path) -> None:
    for (options, strike), theirs in zip(CASES, npm_bulk(repo, tmp_path)):
        s = struck(options, strike).shards()
        # f32 → JSON double → f32 is exact: equal arrays, bit for bit.
        assert np.array_equal(np.array(theirs["points"], dtype=np.float32), s.convex_points.ravel())
        assert np.array_equal(np.array(theirs["pointOffsets"], dtype=np.uint32), s.convex_point_offsets)
        assert np.array_equal(np.array(theirs["partOffsets"], dtype=np.uint32), s.convex_part_offsets)
