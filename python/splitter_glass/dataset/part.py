"""One part file: its cases, run one after the other, as Parquet bytes.

This is what each Ray task does; it depends on the spec and the part's
index only, so a part is the same bytes whichever worker makes it. The
task hands the bytes back to the driver (``make``) or, when the output
folder is shared, writes them there itself (``make_and_write``).
"""

from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass
from typing import Any, Dict, Tuple

from .. import _native
from ..batch import run_case
from . import cases, spec
from .storage import Folder


@dataclass(frozen=True)
class Part:
    """A finished part: its Parquet bytes and what it holds."""

    index: int
    first_case: int
    data: bytes
    cases: int
    fragments: int
    loose: int
    broke: int
    #: Seconds of CPU the part took on its worker (not in the manifest:
    #: it varies from run to run).
    cpu_seconds: float = 0.0

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.data).hexdigest()

    def file_name(self) -> str:
        return file_name(self.index)

    def entry(self) -> Dict[str, Any]:
        """The part's record in the manifest."""
        return {
            "index": self.index,
            "file": self.file_name(),
            "first_case": self.first_case,
            "cases": self.cases,
            "bytes": len(self.data),
            "sha256": self.sha256,
            "fragments": self.fragments,
            "loose": self.loose,
            "broke": self.broke,
        }


def file_name(index: int) -> str:
    """The file of part ``index``: ``part-00000.parquet``, …"""
    return f"part-{index:05d}.parquet"


def make(spec_json: Dict[str, Any], index: int) -> Part:
    """Part ``index`` of the spec (given in its normal form, as sent to a
    Ray worker). ``ValueError`` names the case the engine rejected."""
    from . import table  # pyarrow: only where parts are made

    started = time.thread_time()
    s = spec.parse(spec_json)
    rows = []
    for i in s.part_range(index):
        c = cases.case(s, i)
        try:
            pane = run_case(c)
        except ValueError as error:
            raise ValueError(f"case {i} ({c}): {error}") from None
        rows.append(table.Row.of(i, c, pane, glb=s.glb))
        del pane
    data = table.table(rows, shape=s.shape is not None)
    metadata = {
        "splitter_glass.part": index,
        "splitter_glass.first_case": s.part_range(index).start,
        "splitter_glass.spec_sha256": s.sha256(),
        "splitter_glass.engine": _native.ENGINE_VERSION,
    }
    fragments = sum(len(r.fragments) for r in rows)
    loose = sum(int(r.fragments.loose.sum()) for r in rows)
    broke = sum(r.broke for r in rows)
    return Part(
        index=index,
        first_case=s.part_range(index).start,
        data=table.parquet_bytes(data, metadata),
        cases=len(rows),
        fragments=fragments,
        loose=loose,
        broke=broke,
        cpu_seconds=time.thread_time() - started,
    )


def make_and_write(spec_json: Dict[str, Any], index: int, location: str) -> Tuple[Dict[str, Any], float]:
    """Part ``index``, written by this worker into the shared folder at
    ``location``; returns its manifest record and CPU seconds."""
    made = make(spec_json, index)
    Folder(location).write(made.file_name(), made.data)
    return made.entry(), made.cpu_seconds
