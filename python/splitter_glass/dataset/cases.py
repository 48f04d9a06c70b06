"""Each case of a dataset from the spec and its index alone.

Case ``i``'s seed is the first 8 bytes (little-endian) of the BLAKE2b hash
of ``b"splitter-glass/case"``, the master seed and ``i`` (8 bytes each,
little-endian). Its parameters are drawn in a fixed order (width, height or
aspect, thickness, glass, shape, strike count, then x, y and velocity of
each strike) from ``random.Random(seed)``, and its ``k``-th strike breaks
glass with seed ``seed + k`` (mod 2**64), as the CLI's ``--seed``: so
``splitter break --seed SEED --width W --height H --thickness T --glass G
[--shape S] --strike x,y,v ...`` remakes any row.

The shape is drawn right after the glass, and only when the spec gives
``pane.shape`` (a constant draws no number either): a spec without it
draws exactly the numbers it drew before shapes existed, so its cases,
seeds and parts are unchanged bit for bit.

On a shaped pane x and y are fractions of the glass's own bounding box
(``Pane.width`` x ``Pane.height`` of the preset in the drawn box, which
starts at the origin: for a circle in a 1.2 x 0.9 m box, the 0.9 m
square around it), so 0.5 is the glass's centre whatever the box. A point
off the glass is pulled straight towards that box's centre, which every
preset holds, onto the glass: ``on_glass`` halves the interval between
the centre (on the glass) and the point (off it) ``PULL_STEPS`` times,
asking the engine's own exact ``Pane.contains`` each time, and takes the
last point found on the glass (within ``2**-PULL_STEPS`` of the segment's
length of the rim, inside it or on it). It draws no number and uses plain
IEEE arithmetic, so it gives the same point on every machine, and the
engine accepts that point by construction. Points on the glass stay
where they are.
"""

from __future__ import annotations

import hashlib
import random

from typing import Tuple

from .._native import Pane
from ..batch import Case
from .spec import Spec

_SALT = b"splitter-glass/case"


def case_seed(master_seed: int, index: int) -> int:
    """The seed of case ``index`` (0 to 2**64 - 1)."""
    digest = hashlib.blake2b(
        _SALT + master_seed.to_bytes(8, "little") + index.to_bytes(8, "little"),
        digest_size=8,
    ).digest()
    return int.from_bytes(digest, "little")


#: Halvings of the centre-to-point segment for a point off a shaped pane.
PULL_STEPS = 48


def on_glass(pane: Pane, x: float, y: float) -> Tuple[float, float]:
    """``(x, y)`` (metres) when it is on ``pane``'s glass; otherwise the
    point on the glass nearest it on the way to the box's centre, found by
    bisection (see the module's docstring). ``ValueError`` when the
    centre itself is off the glass (no preset is)."""
    if pane.contains(x, y):
        return x, y
    cx, cy = 0.5 * pane.width, 0.5 * pane.height
    if not pane.contains(cx, cy):
        raise ValueError(f"the pane's centre ({cx}, {cy}) is off its glass: cannot pull a strike onto it")
    dx, dy = x - cx, y - cy
    inside, outside = 0.0, 1.0
    for _ in range(PULL_STEPS):
        t = 0.5 * (inside + outside)
        if pane.contains(cx + t * dx, cy + t * dy):
            inside = t
        else:
            outside = t
    return cx + inside * dx, cy + inside * dy


def case(spec: Spec, index: int) -> Case:
    """Case ``index`` of ``spec``: its pane and strikes (in metres, m/s)."""
    seed = case_seed(spec.master_seed, index)
    rng = random.Random(seed)
    width = spec.width.sample(rng)
    if spec.height is not None:
        height = spec.height.sample(rng)
    else:
        assert spec.aspect is not None
        height = width / spec.aspect.sample(rng)
    thickness = spec.thickness.sample(rng)
    glass = spec.glass.sample(rng)
    shape = "rectangle" if spec.shape is None else spec.shape.sample(rng)
    # Only a shaped pane moves points: rectangles keep the arithmetic above.
    outline = None
    box_width, box_height = width, height
    if shape != "rectangle":
        try:
            outline = Pane(width, height, thickness, outline=shape)
            box_width, box_height = outline.width, outline.height
        except ValueError:
            pass  # a pane the engine refuses: running the case names it
    strikes = []
    for _ in range(spec.count.sample(rng)):
        x = spec.x.sample(rng) * box_width
        y = spec.y.sample(rng) * box_height
        if outline is not None:
            x, y = on_glass(outline, x, y)
        strikes.append((x, y, spec.velocity.sample(rng)))
    return Case(
        strikes=tuple(strikes),
        seed=seed,
        width=width,
        height=height,
        thickness=thickness,
        glass=glass,
        shape=shape,
    )
