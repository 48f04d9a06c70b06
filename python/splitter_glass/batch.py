"""Many cases at once, on every core of this machine.

The engine releases the GIL while it breaks glass, so a pool of threads
runs as many fractures at once as there are cores, with no pickling and no
extra processes. Each case is independent: its result does not depend on
the number of workers or the order they finish in.
"""

from __future__ import annotations

import os
from concurrent.futures import CancelledError, ThreadPoolExecutor, as_completed
from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

from ._native import Pane

#: A strike: ``(x, y, velocity)`` (seed from the case's ``seed``) or
#: ``(x, y, velocity, seed)``; metres from the lower-left corner, m/s.
Strike = Union[Tuple[float, float, float], Tuple[float, float, float, int]]

#: Below this many cases ``batch`` shows no progress bar unless asked.
PROGRESS_FROM = 200

_SEEDS = 1 << 64


@dataclass(frozen=True)
class Case:
    """One pane and the strikes it takes, in order.

    A strike given as ``(x, y, velocity)`` uses seed ``seed + i`` (modulo
    2**64) for the ``i``-th strike of the case, as the CLI's ``--seed``
    does, so ``splitter break --seed S --strike x,y,v ...`` makes the same
    fracture; ``(x, y, velocity, seed)`` gives a strike its own seed.
    """

    strikes: Sequence[Strike] = ()
    seed: int = 0
    width: float = 1.4
    height: float = 1.4
    thickness: float = 0.006
    glass: str = "annealed"
    #: A preset shape in the ``width`` x ``height`` box (``"rectangle"``,
    #: ``"circle"``, ``"ellipse"``, ``"arch"``, ``"rounded"``, ``"car"``),
    #: as ``Pane(outline=...)`` and the CLI's ``--shape`` take it.
    shape: str = "rectangle"

    @staticmethod
    def of(value: Union["Case", Mapping[str, Any]]) -> "Case":
        """A ``Case`` from a ``Case`` or a mapping of its fields."""
        if isinstance(value, Case):
            return value
        if isinstance(value, Mapping):
            unknown = set(value) - set(Case.__dataclass_fields__)
            if unknown:
                raise TypeError(f"unknown case field(s): {', '.join(sorted(map(str, unknown)))}")
            return Case(**value)
        raise TypeError(f"a case must be a Case or a mapping, got {type(value).__name__}")


def run_case(case: Union[Case, Mapping[str, Any]]) -> Pane:
    """The pane of ``case`` after its strikes (``ValueError`` on bad input)."""
    case = Case.of(case)
    pane = Pane(case.width, case.height, case.thickness, case.glass, outline=case.shape)
    base = _seed(case.seed)
    for i, strike in enumerate(case.strikes):
        if len(strike) == 3:
            x, y, velocity = strike
            seed = (base + i) % _SEEDS
        elif len(strike) == 4:
            x, y, velocity, seed = strike
        else:
            raise ValueError(
                f"a strike is (x, y, velocity) or (x, y, velocity, seed), got {len(strike)} numbers"
            )
        pane.strike(x, y, velocity, seed=seed)
    return pane


def _seed(value: Any) -> int:
    """A case's seed: an int from 0 to 2**64 - 1."""
    if isinstance(value, bool) or not hasattr(value, "__index__"):
        raise TypeError(f"seed must be an int, got {type(value).__name__}")
    seed: int = value.__index__()
    if not 0 <= seed < _SEEDS:
        raise ValueError(f"seed must be an integer from 0 to 2^64 - 1, got {seed}")
    return seed


def default_workers() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def batch(
    cases: Iterable[Union[Case, Mapping[str, Any]]],
    workers: Optional[int] = None,
    progress: Optional[bool] = None,
) -> List[Pane]:
    """Runs every case; returns their panes in the order of ``cases``.

    ``workers`` threads (default: the cores this process may use) break
    glass at once. ``progress`` shows a tqdm bar on stderr: ``None`` (the
    default) shows one from ``PROGRESS_FROM`` cases when stderr is a
    terminal and tqdm is installed; ``True`` always (tqdm needed);
    ``False`` never. A bad case stops the batch: the bad case of lowest
    index raises its ``ValueError`` or ``TypeError``, its index in the
    message.
    """
    cases = [Case.of(c) for c in cases]
    if workers is None:
        workers = default_workers()
    if isinstance(workers, bool) or not isinstance(workers, int):
        raise TypeError(f"workers must be an int, got {type(workers).__name__}")
    if workers < 1:
        raise ValueError(f"workers must be at least 1, got {workers}")
    bar = _progress_bar(len(cases), progress)
    results: List[Optional[Pane]] = [None] * len(cases)
    failures: Dict[int, Exception] = {}
    pool = ThreadPoolExecutor(max_workers=workers)
    try:
        futures = {pool.submit(run_case, case): i for i, case in enumerate(cases)}
        for future in as_completed(futures):
            i = futures[future]
            try:
                results[i] = future.result()
            except (ValueError, TypeError) as error:
                # Cases start in order, so the first bad case has run
                # once the cases still queued are cancelled.
                failures[i] = error
                for queued in futures:
                    queued.cancel()
                continue
            except CancelledError:
                continue
            if bar is not None:
                bar.update(1)
    finally:
        # On an error or Ctrl+C, cases not yet started do not run.
        pool.shutdown(wait=True, cancel_futures=True)
        if bar is not None:
            bar.close()
    if failures:
        first = min(failures)
        cause = failures[first]
        raise type(cause)(f"case {first}: {cause}") from cause
    return results  # type: ignore[return-value]


def _progress_bar(total: int, progress: Optional[bool]) -> Any:
    if progress is False:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        if progress:
            raise ImportError("progress=True needs tqdm: pip install 'splitter-glass[progress]'") from None
        return None
    if progress is None:
        if total < PROGRESS_FROM:
            return None
        return tqdm(total=total, unit="case", disable=None)  # None: only on a terminal
    return tqdm(total=total, unit="case")
