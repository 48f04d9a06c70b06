"""Makes a dataset's missing parts on a Ray cluster and writes them.

The driver (this process) decides which parts are missing, keeps up to
``workers`` Ray tasks in flight (one CPU each) and rewrites the manifest
as parts come in (every ``SAVE_EVERY`` seconds, and at the end). By
default parts travel back to the driver through Ray's object store and the
driver writes them (workers need no shared storage); with ``shared`` every
worker writes its own parts into the output folder (a shared file system
or an object store URI), and only their records come back, so the driver
is no bottleneck.
"""

from __future__ import annotations

import logging
import os
import sys
import time
from collections import deque
from dataclasses import dataclass
from typing import Any, Callable, Dict, List, Optional, Union

from .. import _native
from ..batch import default_workers
from . import part as parts
from .manifest import Manifest
from .spec import Spec
from .storage import Folder

#: Seconds between rewrites of the manifest during a run (and once at the
#: end): a part written but not yet recorded is only made again.
SAVE_EVERY = 2.0


@dataclass(frozen=True)
class Summary:
    """What a run did. ``seconds`` counts from the cluster being ready to
    the last part written; ``startup_seconds`` is joining or starting it."""

    cases: int
    parts: int
    made: int
    kept: int
    cases_made: int
    workers: int
    seconds: float
    startup_seconds: float
    #: CPU seconds the workers spent on the parts made.
    worker_cpu_seconds: float = 0.0

    def to_json(self) -> Dict[str, Any]:
        rate = self.cases_made / self.seconds if self.seconds > 0 else 0.0
        per_cpu = self.cases_made / self.worker_cpu_seconds if self.worker_cpu_seconds > 0 else 0.0
        return {
            **self.__dict__,
            "cases_per_second": round(rate, 2),
            "cases_per_worker_cpu_second": round(per_cpu, 2),
        }


class Progress:
    """A tqdm bar on a terminal; otherwise about twenty plain lines."""

    def __init__(self, total: int, done: int, enabled: bool, log: Callable[[str], None]):
        self.total, self.done, self.log = total, done, log
        self.made = 0
        self.bar = None
        self.step = max(1, total // 20)
        self.next = done + self.step
        self.start = time.perf_counter()
        if not enabled:
            self.log = lambda _: None
            return
        if sys.stderr.isatty():
            try:
                from tqdm.auto import tqdm

                self.bar = tqdm(total=total, initial=done, unit="case", desc="dataset")
            except ImportError:
                pass

    def update(self, cases: int) -> None:
        self.done += cases
        self.made += cases
        if self.bar is not None:
            self.bar.update(cases)
        elif self.done >= self.next or self.done == self.total:
            rate = self.made / max(time.perf_counter() - self.start, 1e-9)
            self.log(f"{self.done}/{self.total} cases ({rate:.0f}/s)")
            self.next = self.done + self.step

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _ray() -> Any:
    try:
        import ray
    except ImportError:
        raise ImportError("datasets need Ray: pip install 'splitter-glass[dataset]'") from None
    return ray


def generate(
    spec: Spec,
    out: Union[str, "os.PathLike[str]"],
    address: Optional[str] = None,
    workers: Optional[int] = None,
    shared: bool = False,
    verify: bool = False,
    progress: bool = True,
    log: Callable[[str], None] = lambda line: print(line, file=sys.stderr),
) -> Summary:
    """Makes every part of ``spec`` that ``out`` lacks.

    With ``address`` (or ``RAY_ADDRESS`` in the environment) it joins that
    Ray cluster (``"auto"``: the one this machine belongs to); without, it
    starts a local one of ``workers``
    CPUs (default: this machine's cores), unless Ray is already running in
    this process. ``workers`` also caps the tasks in flight (default: the
    cluster's CPUs). ``out`` is a path or a URI of pyarrow's file systems
    (``s3://…``); with ``shared`` the workers write the parts there
    themselves. Finished parts listed in the manifest are kept when their
    file has its recorded size (``verify``: its recorded SHA-256).
    """
    if workers is not None and workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    folder = Folder(os.fspath(out))
    folder.make()
    manifest = Manifest.load(folder, spec, _native.ENGINE_VERSION)
    kept = manifest.kept(folder, verify)
    manifest.parts = dict(kept)
    missing = [i for i in range(spec.parts) if i not in kept]
    done_cases = sum(e["cases"] for e in kept.values())
    log(
        f"{spec.cases} cases in {spec.parts} parts of {spec.part_size}: "
        f"{len(kept)} kept, {len(missing)} to make"
    )
    if not missing:
        manifest.save(folder)
        return Summary(spec.cases, spec.parts, 0, len(kept), 0, workers or 0, 0.0, 0.0)

    ray = _ray()
    started = time.perf_counter()
    # Inside a Ray job (`ray job submit`, KubeRay's RayJob) Ray names the
    # cluster in RAY_ADDRESS: join it rather than start one.
    address = address or os.environ.get("RAY_ADDRESS") or None
    own_cluster = not ray.is_initialized()
    if own_cluster:
        if address is None:
            ray.init(
                num_cpus=workers or default_workers(),
                include_dashboard=False,
                logging_level=logging.WARNING,
            )
        else:
            ray.init(address=address, logging_level=logging.WARNING)
    try:
        cpus = int(ray.cluster_resources().get("CPU", 1))
        in_flight = workers or cpus
        ready = time.perf_counter()
        log(f"Ray: {cpus} CPUs, {in_flight} tasks at once")
        spec_json = spec.to_json()
        make = ray.remote(num_cpus=1)(parts.make_and_write if shared else parts.make)
        extra = (folder.location,) if shared else ()
        bar = Progress(spec.cases, done_cases, progress, log)
        pending: List[Any] = []
        queue = deque(missing)
        made = cases_made = 0
        cpu_seconds = 0.0
        saved = time.perf_counter()
        try:
            while queue or pending:
                while queue and len(pending) < in_flight:
                    pending.append(make.remote(spec_json, queue.popleft(), *extra))
                finished, pending = ray.wait(pending, num_returns=1)
                for ref in finished:
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayTaskError as error:
                        cause = getattr(error, "cause", None)
                        raise (cause if isinstance(cause, Exception) else error) from None
                    if shared:
                        entry, cpu = result
                    else:
                        folder.write(result.file_name(), result.data)
                        entry, cpu = result.entry(), result.cpu_seconds
                    cpu_seconds += cpu
                    manifest.parts[entry["index"]] = entry
                    if time.perf_counter() - saved > SAVE_EVERY:
                        manifest.save(folder)
                        saved = time.perf_counter()
                    made += 1
                    cases_made += entry["cases"]
                    bar.update(entry["cases"])
        finally:
            # Also on an error or Ctrl+C: record every part written.
            manifest.save(folder)
            bar.close()
            for ref in pending:
                ray.cancel(ref)
        seconds = time.perf_counter() - ready
        return Summary(
            spec.cases,
            spec.parts,
            made,
            len(kept),
            cases_made,
            in_flight,
            seconds,
            ready - started,
            cpu_seconds,
        )
    finally:
        if own_cluster:
            ray.shutdown()
