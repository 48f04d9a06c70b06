"""Throughput of the Python package on this machine (figures for
docs/python.md and docs/dataset-cluster.md).

    target/venv/bin/python python/bench/throughput.py [--repeats 5] [--ray]

Prints one JSON line per measurement. Every figure is the median of
``--repeats`` runs; runs that are compared (1 and 2 workers) alternate, so
that load from elsewhere on the machine falls on both alike.

- ``engine``: fractures per second on one core, single thread, for the
  README's case (default pane, centre, 20 m/s) and for the cases of
  examples/dataset/small.toml; per wall second and per CPU second of the
  thread (the CPU figure does not move when other programs share the core).
- ``batch``: ``splitter_glass.batch`` with 1 and 2 worker threads on the
  small.toml cases, and the speed-up.
- ``part``: one dataset part (50 cases, rows and Parquet bytes included),
  cases per CPU second: what one Ray worker does.
- ``ray`` (with ``--ray``): the whole small.toml dataset on a local Ray
  cluster with 1 and 2 workers (cluster start-up excluded), and the speed-up.
- ``control``: a pure-Python loop in 1 and 2 processes, interleaved with
  the above: the speed-up this machine can give at all right now (2 on
  free cores; less when other programs keep them busy).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import splitter_glass as sg
from splitter_glass import dataset
from splitter_glass.dataset import part

REPO = Path(__file__).resolve().parents[2]
SMALL = REPO / "examples" / "dataset" / "small.toml"


def emit(**fields: object) -> None:
    print(json.dumps(fields, sort_keys=True), flush=True)


def timed(run) -> tuple:  # type: ignore[no-untyped-def]
    wall, cpu = time.perf_counter(), time.thread_time()
    run()
    return time.perf_counter() - wall, time.thread_time() - cpu


def engine(cases: list, label: str, repeats: int) -> None:
    walls, cpus = [], []
    for _ in range(repeats):
        wall, cpu = timed(lambda: [sg.run_case(c) for c in cases])
        walls.append(wall)
        cpus.append(cpu)
    emit(
        figure="engine",
        cases=label,
        count=len(cases),
        fractures_per_wall_second=round(len(cases) / statistics.median(walls), 1),
        fractures_per_cpu_second=round(len(cases) / statistics.median(cpus), 1),
        runs=[round(len(cases) / w, 1) for w in walls],
    )


def batch(cases: list, repeats: int) -> None:
    times = {1: [], 2: []}
    for _ in range(repeats):
        for workers in (1, 2):
            start = time.perf_counter()
            sg.batch(cases, workers=workers, progress=False)
            times[workers].append(time.perf_counter() - start)
    one, two = statistics.median(times[1]), statistics.median(times[2])
    ratios = [a / b for a, b in zip(times[1], times[2])]
    emit(
        figure="batch",
        count=len(cases),
        cases_per_second_1=round(len(cases) / one, 1),
        cases_per_second_2=round(len(cases) / two, 1),
        speedup=round(one / two, 2),
        speedups=[round(r, 2) for r in ratios],
    )


def one_part(spec: dataset.Spec, repeats: int) -> None:
    cpus, sizes = [], []
    for _ in range(repeats):
        for index in range(spec.parts):
            wall, cpu = timed(lambda: sizes.append(len(part.make(spec.to_json(), index).data)))
            cpus.append(cpu)
    total = sum(cpus) / repeats
    emit(
        figure="part",
        cases=spec.cases,
        cases_per_cpu_second=round(spec.cases / total, 1),
        bytes_per_case=round(sum(sizes) / repeats / spec.cases),
    )


def ray(repeats: int) -> None:
    seconds = {1: [], 2: []}
    per_cpu = []
    for _ in range(repeats):
        for workers in (1, 2):
            with tempfile.TemporaryDirectory() as out:
                done = subprocess.run(
                    [sys.executable, "-m", "splitter_glass.dataset", "--spec", str(SMALL), "--out", out,
                     "--workers", str(workers), "--quiet"],
                    check=True, capture_output=True, text=True,
                )
                summary = json.loads(done.stdout)
                seconds[workers].append(summary["seconds"])
                per_cpu.append(summary["cases_per_worker_cpu_second"])
    one, two = statistics.median(seconds[1]), statistics.median(seconds[2])
    emit(
        figure="ray",
        cases=500,
        seconds_1=round(one, 2),
        seconds_2=round(two, 2),
        cases_per_second_1=round(500 / one, 1),
        cases_per_second_2=round(500 / two, 1),
        speedup=round(one / two, 2),
        speedups=[round(a / b, 2) for a, b in zip(seconds[1], seconds[2])],
        cases_per_worker_cpu_second=statistics.median(per_cpu),
    )


def _spin(n: int) -> int:
    x = 0
    for i in range(n):
        x += i
    return x


def control(repeats: int) -> None:
    import multiprocessing

    n = 10_000_000
    times = {1: [], 2: []}
    for _ in range(repeats):
        for k in (1, 2):
            start = time.perf_counter()
            with multiprocessing.Pool(k) as pool:
                pool.map(_spin, [n] * k)
            times[k].append((time.perf_counter() - start) / k)
    ratios = [a / b for a, b in zip(times[1], times[2])]
    emit(figure="control", speedup=round(statistics.median(ratios), 2), speedups=[round(r, 2) for r in ratios])


def load() -> str:
    """The load average over the last minute, and the cores."""
    import os

    return f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--ray", action="store_true", help="also the Ray dataset runs (slow)")
    args = parser.parse_args()
    emit(figure="load", before=load())
    spec = dataset.load(SMALL)
    cases = [dataset.case(spec, i) for i in range(spec.cases)]
    readme = [sg.Case(strikes=[(0.7, 0.7, 20.0)], seed=i) for i in range(200)]
    engine(readme, "default pane, centre, 20 m/s, seeds 0..199", args.repeats)
    engine(cases, "examples/dataset/small.toml", args.repeats)
    batch(cases, args.repeats)
    one_part(spec, max(1, args.repeats // 2))
    if args.ray:
        ray(args.repeats)
    control(args.repeats)
    emit(figure="load", after=load())


if __name__ == "__main__":
    main()
