"""The GIL is released while the engine works, and batches give the same
panes whatever the number of workers."""

from __future__ import annotations

import threading
import time

import pytest

import splitter_glass as sg


def test_other_threads_run_while_a_pane_breaks() -> None:
    # A tempered pane dices into ~40 000 pieces: tens of milliseconds in
    # the engine. With the GIL held, no Python line of the main thread could
    # run between the strike's start and end; released, the main thread
    # keeps counting all through it.
    pane = sg.Pane(glass="tempered")
    window = {}

    def strike() -> None:
        window["start"] = time.perf_counter()
        pane.strike(0.7, 0.7, 100.0, seed=1)
        window["end"] = time.perf_counter()

    stamps = []
    worker = threading.Thread(target=strike)
    worker.start()
    while worker.is_alive():
        stamps.append(time.perf_counter())
    worker.join()
    start, end = window["start"], window["end"]
    third = (end - start) / 3
    middle = [t for t in stamps if start + third < t < end - third]
    assert end - start > 0.005, "the strike is long enough to tell"
    assert len(middle) > 100, f"{len(middle)} main-thread steps in the middle third of the strike"


def test_a_pane_in_use_by_another_thread_raises_instead_of_racing() -> None:
    pane = sg.Pane(glass="tempered")
    errors = []

    def strike() -> None:
        pane.strike(0.7, 0.7, 100.0, seed=1)

    worker = threading.Thread(target=strike)
    worker.start()
    while worker.is_alive():
        try:
            # A getter that keeps the GIL: its borrow cannot overlap the
            # worker's taking the pane, only the strike that follows.
            pane.width
        except RuntimeError as error:  # already mutably borrowed
            errors.append(error)
            break
    worker.join()
    assert len(pane.strikes) == 1
    assert errors, "reading a pane while another thread strikes it raises RuntimeError"


CASES = [
    sg.Case(strikes=[(0.2 + 0.05 * (i % 10), 0.3 + 0.04 * (i % 7), 12.0 + 2.5 * (i % 13))], seed=i,
            glass=("annealed", "laminated", "annealed", "tempered")[i % 4], width=0.6 + 0.1 * (i % 5))
    for i in range(40)
]


@pytest.mark.parametrize("workers", [1, 2, 5])
def test_batches_give_every_case_its_own_pane_in_order(workers: int) -> None:
    alone = [sg.run_case(c).fingerprint() for c in CASES]
    together = [p.fingerprint() for p in sg.batch(CASES, workers=workers, progress=False)]
    assert together == alone
    assert len(set(alone)) == len(CASES)


def test_batches_take_mappings_and_name_the_bad_case() -> None:
    good = {"strikes": [(0.5, 0.5, 20.0)], "width": 1.0, "height": 1.0}
    [pane] = sg.batch([good])
    assert pane.width == 1.0 and len(pane.strikes) == 1
    bad = {"strikes": [(5.0, 0.5, 20.0)]}
    with pytest.raises(ValueError, match=r"case 2: strike at \(5, 0.5\) m is off the pane"):
        sg.batch([good, good, bad, good], workers=2)
    with pytest.raises(ValueError, match="workers must be at least 1"):
        sg.batch([good], workers=0)
    with pytest.raises(TypeError, match="workers must be an int"):
        sg.batch([good], workers=1.5)  # type: ignore[arg-type]
    assert sg.batch([]) == []


def test_a_progress_bar_on_request(capsys: pytest.CaptureFixture) -> None:
    pytest.importorskip("tqdm")
    sg.batch(CASES[:6], workers=2, progress=True)
    err = capsys.readouterr().err
    assert "6/6" in err and "case" in err
    sg.batch(CASES[:6], workers=2)  # few cases: no bar unless asked
    assert capsys.readouterr().err == ""


def test_the_bad_case_named_is_the_first_one() -> None:
    good = {"strikes": [(0.7, 0.7, 30.0)]}
    cases = [good] * 5 + [{"strikes": [(9.0, 0.5, 20.0)]}] + [good] * 5 + [{"strikes": [(0.5, 0.5, -1.0)]}]
    for _ in range(5):
        with pytest.raises(ValueError, match=r"^case 5: strike at \(9, 0.5\)"):
            sg.batch(cases, workers=2)
