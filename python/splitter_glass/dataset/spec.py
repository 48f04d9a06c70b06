"""The dataset spec: how many cases, and the distributions they are drawn
from (TOML or JSON).

```toml
cases = 500            # how many panes
part_size = 50         # cases per Parquet part file
master_seed = 2026     # every case's parameters and seed derive from it
glb = false            # also store each case's glTF bytes

[pane]
width = { uniform = [0.5, 2.0] }          # metres
aspect = { choice = [1.0, 0.75, 1.5] }    # width / height (or give `height`)
thickness = { choice = [0.004, 0.006, 0.008] }
glass = { choice = ["annealed", "tempered", "laminated"], weights = [6, 1, 3] }
shape = { choice = ["rectangle", "circle", "arch"], weights = [2, 1, 1] }  # optional

[strikes]
count = { integers = [1, 3] }             # strikes per pane, in order
velocity = { log_uniform = [8.0, 60.0] }  # m/s
x = { uniform = [0.05, 0.95] }            # fraction of the width
y = { normal = [0.5, 0.2], clip = [0.0, 1.0] }   # fraction of the height
```

A parameter is a constant or one of the distributions below; every draw
takes a fixed number of numbers from the case's stream, so a case depends
only on the spec and its index.
"""

from __future__ import annotations

import hashlib
import importlib
import json
import math
import random
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Set, Tuple, Union

GLASS_KINDS = ("annealed", "tempered", "laminated")
#: The preset shapes a spec may draw, in the width x height box
#: (``Pane(outline=...)``'s names; every one convex, holding the box's centre).
SHAPES = ("rectangle", "circle", "ellipse", "arch", "rounded", "car")


class SpecError(ValueError):
    """A spec that cannot be used, with what is wrong and where."""


@dataclass(frozen=True)
class Distribution:
    """One parameter: a constant, or drawn from a distribution.

    ``kind`` is ``constant`` (``value``), ``uniform`` (``[lo, hi]``),
    ``log_uniform`` (``[lo, hi]``, both > 0), ``normal`` (``[mean, sd]``,
    optional ``clip = [lo, hi]``, clamped), ``integers`` (``[lo, hi]``,
    both included) or ``choice`` (a list, optional ``weights``).
    """

    kind: str
    args: Tuple[Any, ...]
    clip: Optional[Tuple[float, float]] = None
    weights: Optional[Tuple[float, ...]] = None

    def sample(self, rng: random.Random) -> Any:
        """One value; uses ``rng.random()`` only (its sequence is the same on
        every Python version and platform for the same seed)."""
        kind = self.kind
        if kind == "constant":
            return self.args[0]
        if kind == "uniform":
            lo, hi = self.args
            return lo + (hi - lo) * rng.random()
        if kind == "log_uniform":
            lo, hi = self.args
            return math.exp(math.log(lo) + (math.log(hi) - math.log(lo)) * rng.random())
        if kind == "normal":
            mean, sd = self.args
            u1, u2 = rng.random(), rng.random()
            value = mean + sd * math.sqrt(-2.0 * math.log(1.0 - u1)) * math.cos(2.0 * math.pi * u2)
            if self.clip is not None:
                value = min(max(value, self.clip[0]), self.clip[1])
            return value
        if kind == "integers":
            lo, hi = self.args
            return min(lo + int(rng.random() * (hi - lo + 1)), hi)
        if kind == "choice":
            u = rng.random()
            weights = self.weights or (1,) * len(self.args)
            total = float(sum(weights))
            running = 0.0
            for value, weight in zip(self.args, weights):
                running += weight
                if u * total < running:
                    return value
            return self.args[-1]
        raise AssertionError(kind)

    def bounds(self) -> Tuple[float, float]:
        """The smallest and largest value a numeric parameter can draw
        (``-inf, inf`` for a normal without ``clip``)."""
        if self.kind == "normal":
            return self.clip if self.clip is not None else (-math.inf, math.inf)
        return float(min(self.args)), float(max(self.args))

    def can_draw(self, value: Any) -> bool:
        """Whether ``value`` has a chance: the constant, or a choice of
        weight more than 0."""
        weights = self.weights or (1,) * len(self.args)
        return any(v == value and w > 0 for v, w in zip(self.args, weights))

    def to_json(self) -> Any:
        if self.kind == "constant":
            return self.args[0]
        out: Dict[str, Any] = {self.kind: list(self.args)}
        if self.clip is not None:
            out["clip"] = list(self.clip)
        if self.weights is not None:
            out["weights"] = list(self.weights)
        return out


@dataclass(frozen=True)
class Spec:
    """A whole dataset: ``cases`` cases in parts of ``part_size``."""

    cases: int
    part_size: int
    master_seed: int
    glb: bool
    width: Distribution
    height: Optional[Distribution]
    aspect: Optional[Distribution]
    thickness: Distribution
    glass: Distribution
    count: Distribution
    velocity: Distribution
    x: Distribution
    y: Distribution
    #: ``None`` when the spec gives no ``pane.shape``: rectangles, no
    #: number drawn, no ``shape`` column (datasets of older specs unchanged).
    shape: Optional[Distribution] = None

    @property
    def parts(self) -> int:
        """Number of part files."""
        return -(-self.cases // self.part_size)

    def part_range(self, part: int) -> range:
        """The case indices of part ``part``."""
        first = part * self.part_size
        return range(first, min(first + self.part_size, self.cases))

    def to_json(self) -> Dict[str, Any]:
        """The spec in its normal form (what the manifest records)."""
        pane: Dict[str, Any] = {"width": self.width.to_json()}
        if self.height is not None:
            pane["height"] = self.height.to_json()
        if self.aspect is not None:
            pane["aspect"] = self.aspect.to_json()
        pane["thickness"] = self.thickness.to_json()
        pane["glass"] = self.glass.to_json()
        if self.shape is not None:
            pane["shape"] = self.shape.to_json()
        return {
            "cases": self.cases,
            "part_size": self.part_size,
            "master_seed": self.master_seed,
            "glb": self.glb,
            "pane": pane,
            "strikes": {
                "count": self.count.to_json(),
                "velocity": self.velocity.to_json(),
                "x": self.x.to_json(),
                "y": self.y.to_json(),
            },
        }

    def sha256(self) -> str:
        """Hash of the normal form: a dataset resumes only with its own spec."""
        text = json.dumps(self.to_json(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


def load(path: Union[str, Path]) -> Spec:
    """Reads a ``.toml`` or ``.json`` spec; ``SpecError`` when it is wrong."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as error:
        raise SpecError(f"cannot read spec '{path}': {error.strerror}") from None
    suffix = path.suffix.lower()
    try:
        if suffix == ".toml":
            data = _toml().loads(raw.decode("utf-8"))
        elif suffix == ".json":
            data = json.loads(raw)
        else:
            raise SpecError(f"spec '{path}' must end in .toml or .json")
    except (ValueError, UnicodeDecodeError) as error:
        if isinstance(error, SpecError):
            raise
        raise SpecError(f"spec '{path}' is not valid {suffix[1:].upper()}: {error}") from None
    return parse(data)


def _toml() -> Any:
    try:
        return importlib.import_module("tomllib")  # Python 3.11+
    except ImportError:
        return importlib.import_module("tomli")


def parse(data: Any) -> Spec:
    """A ``Spec`` from the parsed TOML or JSON document."""
    top = _table(data, "the spec", {"cases", "part_size", "master_seed", "glb", "pane", "strikes"})
    pane = _table(
        top.get("pane", {}), "[pane]", {"width", "height", "aspect", "thickness", "glass", "shape"}
    )
    strikes = _table(top.get("strikes", {}), "[strikes]", {"count", "velocity", "x", "y"})
    if "height" in pane and "aspect" in pane:
        raise SpecError("[pane] gives either height or aspect (width / height), not both")
    if "height" not in pane and "aspect" not in pane:
        pane = {**pane, "aspect": 1.0}
    spec = Spec(
        cases=_integer(top.get("cases"), "cases", 1),
        part_size=_integer(top.get("part_size", 100), "part_size", 1),
        master_seed=_integer(top.get("master_seed", 0), "master_seed", 0, 2**64 - 1),
        glb=_boolean(top.get("glb", False), "glb"),
        width=_number(pane.get("width", 1.4), "pane.width", positive=True),
        height=_number(pane["height"], "pane.height", positive=True) if "height" in pane else None,
        aspect=_number(pane["aspect"], "pane.aspect", positive=True) if "aspect" in pane else None,
        thickness=_number(pane.get("thickness", 0.006), "pane.thickness", positive=True),
        glass=_glass(pane.get("glass", "annealed")),
        count=_number(strikes.get("count", 1), "strikes.count", integer=True),
        velocity=_number(strikes.get("velocity", 20.0), "strikes.velocity"),
        x=_number(strikes.get("x", 0.5), "strikes.x", fraction=True),
        y=_number(strikes.get("y", 0.5), "strikes.y", fraction=True),
        shape=_names(pane["shape"], "pane.shape", SHAPES, "shape") if "shape" in pane else None,
    )
    _check_arch_fits(spec)
    return spec


def _check_arch_fits(spec: Spec) -> None:
    """An arch is a rectangle under a semicircle, so it needs a box less
    than twice as wide as it is high; refuse a spec that could draw one in
    a flatter box (the engine would refuse that case half-way through the
    run)."""
    if spec.shape is None or not spec.shape.can_draw("arch"):
        return
    if spec.aspect is not None:
        widest, where = spec.aspect.bounds()[1], "pane.aspect reaches"
    else:
        assert spec.height is not None
        lowest = spec.height.bounds()[0]
        widest = spec.width.bounds()[1] / lowest if lowest > 0 else math.inf
        where = "pane.width / pane.height reaches"
    if widest >= 2.0:
        raise SpecError(
            f"pane.shape may draw an arch, which needs width / height below 2 (its height must "
            f"exceed half its width), but {where} {widest:g}: narrow the pane's proportions or "
            f"leave the arch out of pane.shape"
        )


def _table(value: Any, where: str, keys: Set[str]) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise SpecError(f"{where} must be a table, got {_kind(value)}")
    unknown = sorted(set(value) - keys)
    if unknown:
        raise SpecError(f"{where}: unknown key(s) {', '.join(unknown)}; known: {', '.join(sorted(keys))}")
    return value


def _kind(value: Any) -> str:
    return type(value).__name__


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _integer(value: Any, where: str, low: int, high: Optional[int] = None) -> int:
    if isinstance(value, bool) or not isinstance(value, int):
        raise SpecError(f"{where} must be an integer, got {value!r}")
    if value < low or (high is not None and value > high):
        bound = f"from {low} to {high}" if high is not None else f"at least {low}"
        raise SpecError(f"{where} must be {bound}, got {value}")
    return value


def _boolean(value: Any, where: str) -> bool:
    if not isinstance(value, bool):
        raise SpecError(f"{where} must be true or false, got {value!r}")
    return value


def _numbers(value: Any, where: str, count: int) -> Tuple[float, ...]:
    if not isinstance(value, Sequence) or isinstance(value, str) or len(value) != count:
        raise SpecError(f"{where} must be a list of {count} numbers, got {value!r}")
    if not all(_is_number(v) for v in value):
        raise SpecError(f"{where} must hold finite numbers, got {value!r}")
    return tuple(float(v) for v in value)


def _number(
    value: Any,
    where: str,
    positive: bool = False,
    integer: bool = False,
    fraction: bool = False,
) -> Distribution:
    """A numeric parameter: a number or a distribution table."""
    if _is_number(value):
        d = Distribution("constant", (int(value) if integer else float(value),))
    elif isinstance(value, Mapping):
        kinds = [k for k in ("uniform", "log_uniform", "normal", "integers", "choice") if k in value]
        if len(kinds) != 1:
            raise SpecError(
                f"{where} must be a number or a table with one of uniform, log_uniform, "
                f"normal, integers, choice; got {dict(value)!r}"
            )
        kind = kinds[0]
        allowed = {kind, "clip"} if kind == "normal" else {kind, "weights"} if kind == "choice" else {kind}
        _table(value, where, allowed)
        if kind == "choice":
            options = value["choice"]
            if not isinstance(options, Sequence) or isinstance(options, str) or not options:
                raise SpecError(f"{where}.choice must be a non-empty list, got {options!r}")
            if not all(_is_number(v) for v in options):
                raise SpecError(f"{where}.choice must hold finite numbers, got {options!r}")
            args = tuple(int(v) if integer else float(v) for v in options)
            d = Distribution("choice", args, weights=_weights(value.get("weights"), len(args), where))
        elif kind == "integers":
            bounds = value["integers"]
            whole = isinstance(bounds, Sequence) and not isinstance(bounds, str) and len(bounds) == 2
            if not whole or not all(isinstance(v, int) and not isinstance(v, bool) for v in bounds):
                raise SpecError(f"{where}.integers must be [lo, hi] with integers lo <= hi, got {bounds!r}")
            if bounds[0] > bounds[1]:
                raise SpecError(f"{where}.integers must be [lo, hi] with integers lo <= hi, got {bounds!r}")
            d = Distribution("integers", (bounds[0], bounds[1]))
        else:
            args = _numbers(value[kind], f"{where}.{kind}", 2)
            if kind in ("uniform", "log_uniform") and args[0] > args[1]:
                raise SpecError(f"{where}.{kind} must be [lo, hi] with lo <= hi, got {list(args)}")
            if kind == "log_uniform" and args[0] <= 0:
                raise SpecError(f"{where}.log_uniform bounds must be more than 0, got {list(args)}")
            if kind == "normal" and args[1] < 0:
                raise SpecError(f"{where}.normal sd must be at least 0, got {args[1]}")
            clip = None
            if "clip" in value:
                lo, hi = _numbers(value["clip"], f"{where}.clip", 2)
                if lo > hi:
                    raise SpecError(f"{where}.clip must be [lo, hi] with lo <= hi, got {[lo, hi]}")
                clip = (lo, hi)
            d = Distribution(kind, args, clip=clip)
    else:
        raise SpecError(f"{where} must be a number or a distribution table, got {value!r}")
    if integer and d.kind in ("uniform", "log_uniform", "normal"):
        raise SpecError(f"{where} is a whole number: use a constant, integers or choice")
    _check_range(d, where, positive, integer, fraction)
    return d


def _check_range(d: Distribution, where: str, positive: bool, integer: bool, fraction: bool) -> None:
    """Bounds that every drawn value must keep (the engine checks the rest)."""
    if d.kind == "choice" or d.kind == "constant":
        values: List[float] = list(d.args)
    elif d.kind == "normal":
        if d.clip is None:
            if fraction or positive or integer:
                raise SpecError(f"{where}.normal needs clip = [lo, hi] to keep its values in range")
            return
        values = list(d.clip)
    else:
        values = list(d.args)
    if integer and any(isinstance(v, float) and not v.is_integer() for v in values):
        raise SpecError(f"{where} must be whole numbers, got {values}")
    if integer and min(values) < 0:
        raise SpecError(f"{where} must be at least 0, got {min(values)}")
    if positive and min(values) <= 0:
        raise SpecError(f"{where} must be more than 0, got {min(values)}")
    if fraction and (min(values) < 0 or max(values) > 1):
        raise SpecError(f"{where} is a fraction of the pane's side: it must stay in [0, 1], got {values}")


def _weights(value: Any, count: int, where: str) -> Optional[Tuple[float, ...]]:
    if value is None:
        return None
    weights = _numbers(value, f"{where}.weights", count)
    if min(weights) < 0 or sum(weights) <= 0:
        raise SpecError(f"{where}.weights must be at least 0 and not all 0, got {list(weights)}")
    return weights


def _glass(value: Any) -> Distribution:
    return _names(value, "pane.glass", GLASS_KINDS, "glass")


def _names(value: Any, where: str, known: Tuple[str, ...], what: str) -> Distribution:
    """A named parameter (glass, shape): a name or ``{ choice = [...] }``,
    names in any case, each one of ``known``."""
    if isinstance(value, str):
        options: Sequence[Any] = [value]
        weights = None
        kind = "constant"
    elif isinstance(value, Mapping) and "choice" in value:
        _table(value, where, {"choice", "weights"})
        options = value["choice"]
        if not isinstance(options, Sequence) or isinstance(options, str) or not options:
            raise SpecError(f"{where}.choice must be a non-empty list, got {options!r}")
        weights = _weights(value.get("weights"), len(options), where)
        kind = "choice"
    else:
        raise SpecError(f"{where} must be a {what} name or {{ choice = [...] }}, got {value!r}")
    names = []
    for name in options:
        if not isinstance(name, str) or name.strip().lower() not in known:
            expected = ", ".join(known[:-1]) + " or " + known[-1]
            raise SpecError(f"{where}: unknown {what} {name!r}: expected {expected}")
        names.append(name.strip().lower())
    return Distribution(kind, tuple(names), weights=weights)
