"""Datasets: the spec, the cases, the rows, and the Ray runs (same parts
with 1 or 2 workers; a deleted part comes back the same)."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Dict

import pytest

pa = pytest.importorskip("pyarrow")
pq = pytest.importorskip("pyarrow.parquet")
pytest.importorskip("ray")

import splitter_glass as sg  # noqa: E402
from splitter_glass import dataset  # noqa: E402
from dataset_runs import hashes, run  # noqa: E402
from splitter_glass.dataset import part  # noqa: E402

SMALL = Path(__file__).resolve().parents[2] / "examples" / "dataset" / "small.toml"




def test_the_example_spec_has_about_500_cases() -> None:
    spec = dataset.load(SMALL)
    assert spec.cases == 500 and spec.parts == 10 and spec.part_size == 50
    glass = {dataset.case(spec, i).glass for i in range(spec.cases)}
    assert glass == {"annealed", "laminated", "tempered"}


def test_cases_depend_on_the_master_seed_and_index_only() -> None:
    spec = dataset.load(SMALL)
    forwards = [dataset.case(spec, i) for i in range(60)]
    backwards = [dataset.case(spec, i) for i in reversed(range(60))][::-1]
    assert forwards == backwards
    assert len({c.seed for c in forwards}) == 60
    other = dataset.parse({**spec.to_json(), "master_seed": spec.master_seed + 1})
    assert dataset.case(other, 0) != forwards[0]
    # The documented derivation, spelled out.
    digest = hashlib.blake2b(
        b"splitter-glass/case" + (2026).to_bytes(8, "little") + (7).to_bytes(8, "little"), digest_size=8
    ).digest()
    assert dataset.case_seed(2026, 7) == int.from_bytes(digest, "little") == forwards[7].seed


def test_drawn_values_keep_to_their_distributions() -> None:
    spec = dataset.load(SMALL)
    for i in range(300):
        c = dataset.case(spec, i)
        assert 0.4 <= c.width <= 1.6 and c.thickness in (0.004, 0.006, 0.008, 0.010)
        assert round(c.width / c.height, 12) in (1.0, 0.75, 1.5, 0.5)
        assert 1 <= len(c.strikes) <= 3
        for x, y, v in c.strikes:
            assert 0.05 * c.width <= x <= 0.95 * c.width and 0.02 * c.height <= y <= 0.98 * c.height
            assert 8.0 <= v <= 60.0


@pytest.mark.parametrize(
    "change,message",
    [
        ({"cases": 0}, "cases must be at least 1"),
        ({"part_size": "ten"}, "part_size must be an integer"),
        ({"colour": 1}, "unknown key(s) colour"),
        ({"pane": {"width": {"uniform": [2.0, 1.0]}}}, "lo <= hi"),
        ({"pane": {"width": -1}}, "pane.width must be more than 0"),
        ({"pane": {"width": 1, "height": 1, "aspect": 1}}, "either height or aspect"),
        ({"pane": {"glass": {"choice": ["float"]}}}, "unknown glass 'float'"),
        ({"strikes": {"x": {"uniform": [0.0, 1.5]}}}, "fraction of the pane's side"),
        ({"strikes": {"y": {"normal": [0.5, 0.1]}}}, "needs clip"),
        ({"strikes": {"count": {"uniform": [1, 3]}}}, "whole number"),
        ({"strikes": {"velocity": {"log_uniform": [0.0, 10.0]}}}, "more than 0"),
        ({"strikes": {"velocity": {"choice": [10, 20], "weights": [0, 0]}}}, "not all 0"),
    ],
)
def test_bad_specs_say_what_is_wrong(change: dict, message: str) -> None:
    base = {"cases": 10, "part_size": 5, "master_seed": 1}
    with pytest.raises(dataset.SpecError) as error:
        dataset.parse({**base, **change})
    assert message in str(error.value)


def test_rows_hold_the_parameters_and_the_fracture() -> None:
    spec = dataset.parse({**dataset.load(SMALL).to_json(), "cases": 8, "part_size": 4, "glb": True})
    made = part.make(spec.to_json(), 1)
    table = pq.read_table(pa.BufferReader(made.data))
    assert table.num_rows == 4 and table.column("case").to_pylist() == [4, 5, 6, 7]
    for row in table.to_pylist():
        case = dataset.case(spec, row["case"])
        pane = sg.run_case(case)
        doc = json.loads(pane.to_json())
        assert (row["seed"], row["width"], row["height"], row["glass"]) == (
            case.seed, case.width, case.height, case.glass
        )
        assert [(s["x"], s["y"], s["velocity"]) for s in row["strikes"]] == list(case.strikes)
        assert [s["hit"] for s in row["strikes"]] == [s["hit"] for s in doc["strikes"]]
        assert [[a, b, c, d] for (a, b), (c, d) in doc["cracks"]] == row["cracks"]
        for key in ("fragments", "fallen"):
            assert len(row[key]) == len(doc[key])
            for got, want in zip(row[key], doc[key]):
                assert got["id"] == want["id"] and got["area"] == want["area"]
                assert got["loose"] == want["loose"] and got["frame_contact"] == want["frame_contact"]
                assert got["outer"] == want["outer"] and got["holes"] == want["holes"]
                assert got["cracks"] == [[a, b, c, d] for (a, b), (c, d) in want["cracks"]]
        assert row["fragment_count"] == len(doc["fragments"])
        assert row["glb"] == pane.to_glb()
    assert made.data == part.make(spec.to_json(), 1).data, "a part is the same bytes every time"


def test_two_workers_make_the_one_worker_dataset_and_a_deleted_part_comes_back(tmp_path: Path) -> None:
    one, two = tmp_path / "one", tmp_path / "two"
    first = run(SMALL, one, "--workers", "1")
    assert first.returncode == 0, first.stderr
    second = run(SMALL, two, "--workers", "2")
    assert second.returncode == 0, second.stderr
    summary = json.loads(second.stdout)
    assert (summary["cases"], summary["made"], summary["workers"]) == (500, 10, 2)
    assert "500/500 cases" in second.stderr, "progress is shown"

    assert len(hashes(one)) == 10
    assert hashes(one) == hashes(two), "part by part by hash"
    for name, digest in hashes(two).items():
        assert hashlib.sha256((two / name).read_bytes()).hexdigest() == digest
    assert (one / "_manifest.json").read_bytes() == (two / "_manifest.json").read_bytes()
    manifest = json.loads((two / "_manifest.json").read_text())
    assert manifest["complete"] and manifest["totals"]["cases"] == 500
    assert pq.read_table(two).column("case").to_pylist() == list(range(500)), "the folder reads as one table"

    gone = two / "part-00003.parquet"
    before = gone.read_bytes()
    gone.unlink()
    third = run(SMALL, two, "--workers", "2")
    assert third.returncode == 0, third.stderr
    summary = json.loads(third.stdout)
    assert (summary["made"], summary["kept"], summary["cases_made"]) == (1, 9, 50)
    assert gone.read_bytes() == before
    assert hashes(two) == hashes(one)

    nothing = run(SMALL, two)
    assert nothing.returncode == 0 and json.loads(nothing.stdout)["made"] == 0

    # Workers writing into a shared folder themselves: the same files.
    shared = tmp_path / "shared"
    fourth = run(SMALL, shared, "--workers", "2", "--shared")
    assert fourth.returncode == 0, fourth.stderr
    assert (shared / "_manifest.json").read_bytes() == (one / "_manifest.json").read_bytes()
    assert all((shared / n).read_bytes() == (one / n).read_bytes() for n in hashes(one))


def test_a_folder_of_another_spec_is_refused(tmp_path: Path) -> None:
    spec = tmp_path / "tiny.json"
    spec.write_text(json.dumps({"cases": 3, "part_size": 2, "master_seed": 5}))
    out = tmp_path / "out"
    assert run(spec, out, "--workers", "1").returncode == 0
    assert len(hashes(out)) == 2
    spec.write_text(json.dumps({"cases": 3, "part_size": 2, "master_seed": 6}))
    refused = run(spec, out)
    assert refused.returncode == 2 and "holds a dataset of another spec" in refused.stderr
    bad = tmp_path / "bad.toml"
    bad.write_text("cases = 'many'\n")
    failed = run(bad, tmp_path / "bad")
    assert failed.returncode == 2 and failed.stderr.strip().endswith("cases must be an integer, got 'many'")


def test_a_case_the_engine_rejects_is_named(tmp_path: Path) -> None:
    spec = tmp_path / "fast.json"
    spec.write_text(json.dumps({"cases": 4, "part_size": 2, "strikes": {"velocity": 5000}}))
    failed = run(spec, tmp_path / "out", "--workers", "1")
    assert failed.returncode == 2
    assert "case 0" in failed.stderr and "velocity = 5000 is out of range" in failed.stderr
