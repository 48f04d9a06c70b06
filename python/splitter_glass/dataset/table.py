"""One part of a dataset as an Arrow table, and its Parquet bytes.

One row per case: its parameters (``case``, ``seed``, ``width``,
``height``, ``thickness``, ``glass``, and ``shape`` when the spec gives
shapes: a spec without them keeps the columns, and so the bytes, its
parts had before shapes existed), its ``strikes`` with what each did,
the fracture (``cracks``, ``fragments`` in place and ``fallen`` ones, each
a list of structs whose rings are lists of ``[x, y]``), counts and, when
asked, the case's ``glb`` bytes.
Metres, m², m/s; pane frame (x right, y up from the lower-left corner).
"""

from __future__ import annotations

import io
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, Sequence

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from .._native import Fragments, Pane
from ..batch import Case

POINT = pa.list_(pa.float64(), 2)
RING = pa.list_(POINT)
FRAGMENT = pa.struct(
    [
        ("id", pa.uint32()),
        ("area", pa.float64()),
        ("frame_contact", pa.float64()),
        ("loose", pa.bool_()),
        ("outer", RING),
        ("holes", pa.list_(RING)),
        ("cracks", pa.list_(pa.list_(pa.float64(), 4))),
    ]
)
STRIKE = pa.struct(
    [
        ("x", pa.float64()),
        ("y", pa.float64()),
        ("velocity", pa.float64()),
        ("seed", pa.uint64()),
        ("hit", pa.string()),
        ("fragment", pa.uint32()),
        ("broke", pa.bool_()),
        ("limit", pa.float64()),
    ]
)
SCHEMA = pa.schema(
    [
        ("case", pa.int64()),
        ("seed", pa.uint64()),
        ("width", pa.float64()),
        ("height", pa.float64()),
        ("thickness", pa.float64()),
        ("glass", pa.string()),
        ("strikes", pa.list_(STRIKE)),
        ("cracks", pa.list_(pa.list_(pa.float64(), 4))),
        ("fragments", pa.list_(FRAGMENT)),
        ("fallen", pa.list_(FRAGMENT)),
        ("fragment_count", pa.uint32()),
        ("loose_count", pa.uint32()),
        ("glb", pa.binary()),
    ]
)
#: The rows of a spec that gives ``pane.shape``: the preset's name after
#: ``glass``.
SHAPED_SCHEMA = SCHEMA.insert(SCHEMA.get_field_index("glass") + 1, pa.field("shape", pa.string()))


def _offsets(parts: Sequence[np.ndarray]) -> np.ndarray:
    """Concatenates offset arrays (each starting at 0) into one, int32."""
    out = [np.zeros(1, dtype=np.int64)]
    base = 0
    for offsets in parts:
        out.append(offsets[1:] + base)
        base += int(offsets[-1])
    joined = np.concatenate(out)
    if base > np.iinfo(np.int32).max:
        raise ValueError("a part holds too many points for one Arrow list: lower part_size")
    return joined.astype(np.int32)


def _lengths_to_offsets(lengths: Sequence[int]) -> np.ndarray:
    return np.concatenate([[0], np.cumsum(lengths, dtype=np.int64)]).astype(np.int32)


def _points(arrays: Sequence[np.ndarray], width: int) -> pa.Array:
    flat = np.concatenate([a.reshape(-1) for a in arrays]) if arrays else np.zeros(0)
    return pa.FixedSizeListArray.from_arrays(pa.array(flat, pa.float64()), width)


def _fragments(sets: Sequence[Fragments]) -> pa.Array:
    """A ``list<FRAGMENT>`` array: one list per case."""
    rings = pa.ListArray.from_arrays(
        _offsets([f.outer_offsets for f in sets]), _points([f.outer_points for f in sets], 2)
    )
    hole_rings = pa.ListArray.from_arrays(
        _offsets([f.hole_offsets for f in sets]), _points([f.hole_points for f in sets], 2)
    )
    holes = pa.ListArray.from_arrays(_offsets([f.fragment_hole_offsets for f in sets]), hole_rings)
    cracks = pa.ListArray.from_arrays(
        _offsets([f.crack_offsets for f in sets]), _points([f.crack_segments for f in sets], 4)
    )

    def column(name: str, kind: pa.DataType) -> pa.Array:
        values = [getattr(f, name) for f in sets]
        return pa.array(np.concatenate(values) if values else [], kind)

    pieces = pa.StructArray.from_arrays(
        [
            column("ids", pa.uint32()),
            column("areas", pa.float64()),
            column("frame_contact", pa.float64()),
            column("loose", pa.bool_()),
            rings,
            holes,
            cracks,
        ],
        fields=list(FRAGMENT),
    )
    return pa.ListArray.from_arrays(_lengths_to_offsets([len(f) for f in sets]), pieces)


@dataclass(frozen=True)
class Row:
    """What one case's row needs, taken from its pane at once so that the
    pane (several times larger: it keeps triangles and the arrangement)
    can go before the part is done."""

    index: int
    case: Case
    width: float
    height: float
    thickness: float
    glass: str
    strikes: List[Dict[str, Any]]
    cracks: np.ndarray
    fragments: Fragments
    fallen: Fragments
    glb: Optional[bytes]

    @staticmethod
    def of(index: int, case: Case, pane: Pane, glb: bool) -> "Row":
        strikes = [
            {
                "x": s.x,
                "y": s.y,
                "velocity": s.velocity,
                "seed": s.seed,
                "hit": s.hit,
                "fragment": s.fragment,
                "broke": s.broke,
                "limit": s.limit,
            }
            for s in pane.strikes
        ]
        return Row(
            index=index,
            case=case,
            # The case's box (what Pane and the CLI's --width/--height take):
            # a preset's glass may be smaller (pane.width), a rectangle's is it.
            width=case.width,
            height=case.height,
            thickness=pane.thickness,
            glass=pane.glass,
            strikes=strikes,
            cracks=pane.cracks(),
            fragments=pane.fragments(),
            fallen=pane.fallen(),
            glb=pane.to_glb() if glb else None,
        )

    @property
    def broke(self) -> bool:
        return any(s["broke"] for s in self.strikes)


def table(rows: Sequence[Row], shape: bool = False) -> pa.Table:
    """The Arrow table of ``rows``, in that order; ``shape``: with the
    ``shape`` column (``SHAPED_SCHEMA``)."""
    cracks = [r.cracks for r in rows]
    in_place = [r.fragments for r in rows]
    columns = [
        pa.array([r.index for r in rows], pa.int64()),
        pa.array([r.case.seed for r in rows], pa.uint64()),
        pa.array([r.width for r in rows], pa.float64()),
        pa.array([r.height for r in rows], pa.float64()),
        pa.array([r.thickness for r in rows], pa.float64()),
        pa.array([r.glass for r in rows], pa.string()),
        pa.array([r.strikes for r in rows], pa.list_(STRIKE)),
        pa.ListArray.from_arrays(_lengths_to_offsets([len(c) for c in cracks]), _points(cracks, 4)),
        _fragments(in_place),
        _fragments([r.fallen for r in rows]),
        pa.array([len(f) for f in in_place], pa.uint32()),
        pa.array([int(f.loose.sum()) for f in in_place], pa.uint32()),
        pa.array([r.glb for r in rows], pa.binary()),
    ]
    if not shape:
        return pa.Table.from_arrays(columns, schema=SCHEMA)
    columns.insert(SHAPED_SCHEMA.get_field_index("shape"), pa.array([r.case.shape for r in rows], pa.string()))
    return pa.Table.from_arrays(columns, schema=SHAPED_SCHEMA)


#: Columns with min/max statistics (for filters such as ``glass ==
#: "tempered"``); the geometry has none: computing them cost more than
#: compressing it.
STATISTICS = ["case", "seed", "width", "height", "thickness", "glass", "fragment_count", "loose_count"]
#: Dictionary-encoded columns (a few distinct strings); plain elsewhere.
DICTIONARY = ["glass", "strikes.list.element.hit"]
#: The same, for a table with the ``shape`` column.
SHAPED_STATISTICS = STATISTICS + ["shape"]
SHAPED_DICTIONARY = DICTIONARY + ["shape"]


def parquet_bytes(data: pa.Table, metadata: Dict[str, Any]) -> bytes:
    """The Parquet file of ``data``: zstd, one row group, ``metadata`` in the
    file's key-value metadata. The same table gives the same bytes.

    On the 500 cases of examples/dataset/small.toml, plain encoding with
    statistics on the parameters only writes 2.7 times as fast as pyarrow's
    defaults (dictionary attempts and statistics on every column) and 25 %
    smaller; byte-stream-split floats came out twice as large.
    """
    shaped = "shape" in data.column_names
    data = data.replace_schema_metadata({k: str(v) for k, v in metadata.items()})
    sink = io.BytesIO()
    pq.write_table(
        data,
        sink,
        compression="zstd",
        row_group_size=max(1, data.num_rows),
        use_dictionary=SHAPED_DICTIONARY if shaped else DICTIONARY,
        write_statistics=SHAPED_STATISTICS if shaped else STATISTICS,
    )
    return sink.getvalue()
