"""Type stubs of the engine's classes (``splitter_glass._native``).

Units: metres, m/s, kg; the pane frame has x right and y up from the
pane's lower-left corner and z through the thickness (+z the front).
"""

from typing import List, Literal, Optional, Sequence, Tuple, final

import numpy as np
import numpy.typing as npt

__all__ = ["ENGINE_VERSION", "Fragments", "Pane", "Shards", "StrikeReport"]

ENGINE_VERSION: str

_Glass = Literal["annealed", "tempered", "laminated"]
_Shape = Literal["rectangle", "circle", "ellipse", "arch", "rounded", "car"]

@final
class StrikeReport:
    """What one strike did (read-only)."""

    @property
    def x(self) -> float: ...
    @property
    def y(self) -> float: ...
    @property
    def velocity(self) -> float: ...
    @property
    def seed(self) -> int: ...
    @property
    def hit(self) -> Literal["glass", "loose", "hole"]:
        """Held glass (it may have broken), a loose piece in place (knocked
        out) or a hole (a miss)."""
    @property
    def fragment(self) -> Optional[int]:
        """The id of the fragment struck; None for a hole."""
    @property
    def broke(self) -> bool: ...
    @property
    def missed(self) -> bool: ...
    @property
    def radials(self) -> int:
        """Radial cracks planned (0 when it did not break)."""
    @property
    def limit(self) -> Optional[float]:
        """The velocity to exceed there, m/s; None unless it hit held glass."""
    @property
    def energy(self) -> Optional[float]:
        """velocity - limit, m/s; None unless it hit held glass."""

@final
class Fragments:
    """Pieces of a pane as numpy arrays, one entry per fragment; ragged
    rings flat with offsets (fragment i's outer ring is
    ``outer_points[outer_offsets[i]:outer_offsets[i + 1]]``). Outer rings
    counter-clockwise, holes clockwise, not closed."""

    @property
    def ids(self) -> npt.NDArray[np.uint32]: ...
    @property
    def areas(self) -> npt.NDArray[np.float64]:
        """m², (n,)."""
    @property
    def frame_contact(self) -> npt.NDArray[np.float64]:
        """Length of each outline on the frame, m, (n,)."""
    @property
    def loose(self) -> npt.NDArray[np.bool_]:
        """True where the frame does not hold the piece, (n,)."""
    @property
    def outer_points(self) -> npt.NDArray[np.float64]:
        """(P, 2)."""
    @property
    def outer_offsets(self) -> npt.NDArray[np.int64]:
        """(n + 1,)."""
    @property
    def hole_points(self) -> npt.NDArray[np.float64]:
        """(Q, 2)."""
    @property
    def hole_offsets(self) -> npt.NDArray[np.int64]:
        """Hole j starts at point hole_offsets[j], (h + 1,)."""
    @property
    def fragment_hole_offsets(self) -> npt.NDArray[np.int64]:
        """Fragment i's holes are fragment_hole_offsets[i] to [i + 1], (n + 1,)."""
    @property
    def crack_segments(self) -> npt.NDArray[np.float64]:
        """Cracks inside fragments that do not cut them apart, (K, 2, 2)."""
    @property
    def crack_offsets(self) -> npt.NDArray[np.int64]:
        """(n + 1,)."""
    def __len__(self) -> int: ...
    def outer(self, index: int) -> npt.NDArray[np.float64]:
        """Fragment ``index``'s outer ring, (k, 2), a view."""
    def holes(self, index: int) -> List[npt.NDArray[np.float64]]:
        """Fragment ``index``'s holes, views of (k, 2)."""
    def cracks(self, index: int) -> npt.NDArray[np.float64]:
        """Fragment ``index``'s inner cracks, (k, 2, 2), a view."""

@final
class Shards:
    """Every shard in bulk arrays (docs/bulk-shards.md): shard i owns
    vertices ``vertex_offsets[i]:vertex_offsets[i + 1]`` and indices
    ``index_offsets[i]:index_offsets[i + 1]``, counted from its own first
    vertex."""

    @property
    def positions(self) -> npt.NDArray[np.float32]:
        """(V, 3), metres."""
    @property
    def normals(self) -> npt.NDArray[np.float32]:
        """(V, 3), unit, outward."""
    @property
    def uvs(self) -> npt.NDArray[np.float32]:
        """(V, 2)."""
    @property
    def indices(self) -> npt.NDArray[np.uint32]:
        """(I,), three per triangle, counter-clockwise seen from outside."""
    @property
    def vertex_offsets(self) -> npt.NDArray[np.uint32]:
        """(n + 1,)."""
    @property
    def index_offsets(self) -> npt.NDArray[np.uint32]:
        """(n + 1,)."""
    @property
    def ids(self) -> npt.NDArray[np.uint32]: ...
    @property
    def loose(self) -> npt.NDArray[np.bool_]: ...
    @property
    def area(self) -> npt.NDArray[np.float64]:
        """m², (n,)."""
    @property
    def mass(self) -> npt.NDArray[np.float64]:
        """kg, (n,)."""
    @property
    def center(self) -> npt.NDArray[np.float64]:
        """Centre of mass, m, (n, 3)."""
    @property
    def inertia(self) -> npt.NDArray[np.float64]:
        """About the centre of mass, kg·m², (n, 6): Ixx Iyy Izz Ixy Ixz Iyz."""
    @property
    def convex_points(self) -> npt.NDArray[np.float32]:
        """Corners of every convex part, x y, m, (P, 2): each part a
        counter-clockwise ring in the pane's plane, a convex prism through
        the thickness."""
    @property
    def convex_point_offsets(self) -> npt.NDArray[np.uint32]:
        """Part j's corners start at ``convex_point_offsets[j]``, (parts + 1,)."""
    @property
    def convex_part_offsets(self) -> npt.NDArray[np.uint32]:
        """Shard i's parts start at ``convex_part_offsets[i]``, (n + 1,)."""
    def __len__(self) -> int: ...
    def mesh(self, index: int) -> Tuple[npt.NDArray[np.float32], npt.NDArray[np.uint32]]:
        """Shard ``index``: vertices (k, 3) and triangles (t, 3), views."""
    def convex_parts(self, index: int) -> List[npt.NDArray[np.float32]]:
        """Shard ``index``'s convex parts: corner rings (k, 2), views."""

@final
class Pane:
    """A glass pane and every strike it took (one thread at a time)."""

    def __new__(
        cls,
        width: Optional[float] = None,
        height: Optional[float] = None,
        thickness: float = 0.006,
        glass: _Glass | str = "annealed",
        outline: Optional[_Shape | str | Sequence[Sequence[float]] | npt.NDArray[np.float64]] = None,
    ) -> "Pane":
        """Sides 0.01-100 m (at most 100:1, default 1.4 m), thickness up to
        0.1 m. outline: a preset shape in the width x height box, or the
        polygon as [x, y] points in metres (its bounding box is the pane's:
        leave width and height out). ValueError on a bad size, glass, shape
        or polygon, TypeError on a value of the wrong type."""
    def strike(self, x: float, y: float, velocity: float, seed: Optional[int] = None) -> StrikeReport:
        """Strike at (x, y) m with velocity m/s (0-2000), seed 0 to 2**64 - 1
        (default 0), the GIL released. ValueError on NaN, out of range or
        off the pane (the pane is unchanged then)."""
    @property
    def strikes(self) -> List[StrikeReport]: ...
    @property
    def width(self) -> float: ...
    @property
    def height(self) -> float: ...
    @property
    def outline(self) -> Optional[npt.NDArray[np.float64]]:
        """The outline's vertices (N, 2), counter-clockwise; None for a rectangle."""
    def contains(self, x: float, y: float) -> bool:
        """True when (x, y), metres, lies on the glass, its rim included
        (the engine's exact test that a strike must pass)."""
    @property
    def thickness(self) -> float: ...
    @property
    def glass(self) -> _Glass: ...
    def fragments(self) -> Fragments:
        """The pieces still in place, held or loose."""
    def fallen(self) -> Fragments:
        """The pieces knocked out, in the order they fell."""
    def cracks(self) -> npt.NDArray[np.float64]:
        """Every crack segment once, (C, 2, 2)."""
    def shards(self, fallen: bool = False) -> Shards:
        """The pieces in place (or the fallen ones) as solids, in bulk."""
    def knock_out_loose(self) -> npt.NDArray[np.uint32]:
        """Knocks every loose piece in place out; their ids."""
    def to_json(self) -> bytes:
        """The CLI's splitter.fracture/1 JSON bytes."""
    def to_glb(self) -> bytes:
        """glTF 2.0 binary, one node and mesh per fragment in place."""
    def fingerprint(self) -> str:
        """The engine's bit-exact fingerprint, 16 hex digits."""
    def copy(self) -> "Pane": ...
    def __copy__(self) -> "Pane": ...
    def __deepcopy__(self, memo: object) -> "Pane": ...
