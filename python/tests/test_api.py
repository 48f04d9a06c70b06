"""Pane, StrikeReport, Fragments and Shards: shapes, units and agreement
with the engine's JSON."""

from __future__ import annotations

import copy
import json

import numpy as np
import pytest

import splitter_glass as sg


@pytest.fixture(scope="module")
def broken() -> sg.Pane:
    pane = sg.Pane(width=1.2, height=0.9, thickness=0.008, glass="annealed")
    report = pane.strike(0.5, 0.4, 30.0, seed=3)
    assert report.broke
    return pane


def test_a_strike_reports_what_it_did() -> None:
    pane = sg.Pane()
    intact = pane.strike(0.7, 0.7, 2.0, seed=1)
    assert (intact.hit, intact.fragment, intact.broke, intact.radials) == ("glass", 0, False, 0)
    assert intact.limit is not None and intact.energy == pytest.approx(2.0 - intact.limit)
    broke = pane.strike(0.7, 0.7, 40.0, seed=2)
    assert broke.broke and broke.radials >= 2 and broke.energy > 0 and not broke.missed
    assert (broke.x, broke.y, broke.velocity, broke.seed) == (0.7, 0.7, 40.0, 2)
    assert pane.strikes == [intact, broke]
    pane.knock_out_loose()
    hole = pane.strike(0.7, 0.7, 40.0, seed=3)
    assert (hole.hit, hole.fragment, hole.missed, hole.limit, hole.energy) == ("hole", None, True, None, None)
    assert "hit='hole'" in repr(hole)


def test_fragments_match_the_json_document(broken: sg.Pane) -> None:
    doc = json.loads(broken.to_json())
    f = broken.fragments()
    assert len(f) == len(doc["fragments"]) > 10
    assert f.ids.dtype == np.uint32 and f.areas.dtype == np.float64 and f.loose.dtype == np.bool_
    assert f.outer_points.shape[1] == 2 and f.outer_offsets.dtype == np.int64
    assert f.outer_offsets.shape == (len(f) + 1,) and f.fragment_hole_offsets.shape == (len(f) + 1,)
    for i, piece in enumerate(doc["fragments"]):
        assert f.ids[i] == piece["id"]
        assert f.areas[i] == piece["area"]  # exact: the same f64
        assert f.frame_contact[i] == piece["frame_contact"]
        assert f.loose[i] == piece["loose"]
        assert f.outer(i).tolist() == piece["outer"]
        assert [h.tolist() for h in f.holes(i)] == piece["holes"]
        assert f.cracks(i).tolist() == piece["cracks"]
    assert f.outer(-1).tolist() == doc["fragments"][-1]["outer"]
    assert f.areas.sum() == pytest.approx(1.2 * 0.9, abs=1e-12)
    assert broken.cracks().tolist() == doc["cracks"]
    with pytest.raises(IndexError):
        f.outer(len(f))


def test_holes_are_listed_per_fragment() -> None:
    pane = sg.Pane(glass="laminated")
    pane.strike(0.7, 0.7, 35.0, seed=13)  # a punch: a hole in the fragment around it
    doc = json.loads(pane.to_json())
    f = pane.fragments()
    with_holes = [i for i, piece in enumerate(doc["fragments"]) if piece["holes"]]
    assert with_holes, "a punch leaves a hole"
    counts = np.diff(f.fragment_hole_offsets)
    assert [int(c) for c in counts] == [len(p["holes"]) for p in doc["fragments"]]
    assert f.hole_offsets[-1] == len(f.hole_points)
    fallen = pane.fallen()
    assert [int(i) for i in fallen.ids] == [p["id"] for p in doc["fallen"]]


def test_shards_are_the_fragments_as_solids(broken: sg.Pane) -> None:
    f = broken.fragments()
    s = broken.shards()
    n = len(s)
    assert n == len(f) and (s.ids == f.ids).all() and (s.loose == f.loose).all()
    assert s.positions.dtype == np.float32 and s.positions.shape[1] == 3
    assert s.normals.shape == s.positions.shape and s.uvs.shape == (len(s.positions), 2)
    assert s.indices.dtype == np.uint32 and s.vertex_offsets.dtype == np.uint32
    assert s.vertex_offsets.shape == (n + 1,) and s.vertex_offsets[-1] == len(s.positions)
    assert s.index_offsets[-1] == len(s.indices) and (s.index_offsets % 3 == 0).all()
    assert np.allclose(np.linalg.norm(s.normals, axis=1), 1.0, atol=1e-6)
    assert s.mass.sum() == pytest.approx(2500.0 * 1.2 * 0.9 * 0.008, rel=1e-12)
    assert s.area.tolist() == f.areas.tolist()
    assert s.center.shape == (n, 3) and s.inertia.shape == (n, 6)
    assert (s.inertia[:, :3] > 0).all(), "principal entries are positive"
    for i in range(n):
        vertices, triangles = s.mesh(i)
        v0, v1 = s.vertex_offsets[i], s.vertex_offsets[i + 1]
        assert len(vertices) == v1 - v0 and triangles.shape[1] == 3
        assert triangles.max() < len(vertices)
        # The slab's z spans the thickness; its centre lies inside its outline.
        assert vertices[:, 2].min() == pytest.approx(-0.004) and vertices[:, 2].max() == pytest.approx(0.004)
        lo, hi = vertices[:, :2].min(axis=0), vertices[:, :2].max(axis=0)
        assert (lo - 1e-6 <= s.center[i, :2]).all() and (s.center[i, :2] <= hi + 1e-6).all()


def test_shards_of_the_fallen() -> None:
    pane = sg.Pane()
    pane.strike(0.7, 0.7, 40.0, seed=3)
    loose = int(pane.fragments().loose.sum())
    ids = pane.knock_out_loose()
    assert len(ids) == loose > 0 and ids.dtype == np.uint32
    fallen = pane.shards(fallen=True)
    assert fallen.ids.tolist() == ids.tolist() and fallen.loose.all()
    assert not pane.fragments().loose.any()


def test_copies_are_independent() -> None:
    pane = sg.Pane()
    pane.strike(0.7, 0.7, 25.0, seed=1)
    for twin in (pane.copy(), copy.copy(pane), copy.deepcopy(pane)):
        assert twin.fingerprint() == pane.fingerprint()
        twin.strike(0.2, 0.2, 30.0, seed=9)
        assert twin.fingerprint() != pane.fingerprint()
    assert len(pane.strikes) == 1


def test_the_pane_describes_itself() -> None:
    pane = sg.Pane(2.0, 1.0, 0.01, "Tempered")
    assert (pane.width, pane.height, pane.thickness, pane.glass) == (2.0, 1.0, 0.01, "tempered")
    assert "glass='tempered'" in repr(pane) and len(pane.fingerprint()) == 16
    assert pane.to_glb()[:4] == b"glTF"
    assert sg.__version__ == sg._native.ENGINE_VERSION


def test_the_same_case_gives_the_same_fracture() -> None:
    a, b = sg.Pane(), sg.Pane()
    for pane in (a, b):
        pane.strike(0.6, 0.8, 33.0, seed=42)
    assert a.to_json() == b.to_json() and a.fingerprint() == b.fingerprint()
    c = sg.Pane()
    c.strike(0.6, 0.8, 33.0, seed=43)
    assert c.fingerprint() != a.fingerprint()


def test_the_one_mesh_recipe_of_the_bulk_shards_doc(broken: sg.Pane) -> None:
    s = broken.shards()
    first = np.repeat(s.vertex_offsets[:-1], np.diff(s.index_offsets))
    triangles = (s.indices + first).reshape(-1, 3)
    assert triangles.max() < len(s.positions)
    for i in (0, len(s) // 2, len(s) - 1):
        vertices, local = s.mesh(i)
        t0, t1 = s.index_offsets[i] // 3, s.index_offsets[i + 1] // 3
        assert (s.positions[triangles[t0:t1]] == vertices[local]).all()
