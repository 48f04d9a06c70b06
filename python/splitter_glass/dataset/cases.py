"""Each case of a dataset from the spec and its index alone.

Case ``i``'s seed is the first 8 bytes (little-endian) of the BLAKE2b hash
of ``b"splitter-glass/case"``, the master seed and ``i`` (8 bytes each,
little-endian). Its parameters are drawn in a fixed order (width, height or
aspect, thickness, glass, strike count, then x, y and velocity of each
strike) from ``random.Random(seed)``, and its ``k``-th strike breaks glass
with seed ``seed + k`` (mod 2**64), as the CLI's ``--seed``: so
``splitter break --seed SEED --width W --height H --thickness T --glass G
--strike x,y,v ...`` remakes any row.
"""

from __future__ import annotations

import hashlib
import random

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
    strikes = []
    for _ in range(spec.count.sample(rng)):
        x = spec.x.sample(rng) * width
        y = spec.y.sample(rng) * height
        strikes.append((x, y, spec.velocity.sample(rng)))
    return Case(
        strikes=tuple(strikes),
        seed=seed,
        width=width,
        height=height,
        thickness=thickness,
        glass=glass,
    )
