"""Bad input raises ValueError or TypeError with the engine's message and
changes nothing."""

from __future__ import annotations

import math

import numpy as np
import pytest

import splitter_glass as sg


@pytest.mark.parametrize(
    "kwargs,message",
    [
        ({"width": math.nan}, "pane width must be a finite number, got NaN"),
        ({"height": math.inf}, "pane height must be a finite number, got inf"),
        ({"width": 0.0}, "pane width = 0 is out of range: a pane side must be between 0.01 and 100 metres"),
        ({"width": -1.0}, "pane width = -1 is out of range"),
        ({"width": 200.0}, "pane width = 200 is out of range"),
        ({"width": 100.0, "height": 0.5}, "pane aspect ratio = 200 is out of range"),
        ({"thickness": 0.0}, "pane thickness = 0 is out of range"),
        ({"thickness": 0.2}, "pane thickness = 0.2 is out of range"),
        ({"glass": "wired"}, "unknown glass 'wired': expected annealed, tempered or laminated"),
    ],
)
def test_bad_panes_raise_value_error(kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError) as error:
        sg.Pane(**kwargs)
    assert message in str(error.value)


@pytest.mark.parametrize(
    "kwargs",
    [{"width": "1.4"}, {"height": [1.4]}, {"thickness": [0.006]}, {"glass": 3}, {"glass": None}, {"outline": 3}],
)
def test_wrong_types_raise_type_error(kwargs: dict) -> None:
    with pytest.raises(TypeError):
        sg.Pane(**kwargs)


@pytest.mark.parametrize(
    "args,seed,message",
    [
        ((math.nan, 0.7, 20.0), 0, "strike x must be a finite number, got NaN"),
        ((0.7, -math.inf, 20.0), 0, "strike y must be a finite number, got -inf"),
        ((1.5, 0.7, 20.0), 0, "strike at (1.5, 0.7) m is off the pane"),
        ((0.7, -1e-9, 20.0), 0, "is off the pane"),
        ((0.7, 0.7, -1.0), 0, "velocity = -1 is out of range: velocity must be between 0 and 2000 m/s"),
        ((0.7, 0.7, 2000.5), 0, "velocity = 2000.5 is out of range"),
        ((0.7, 0.7, math.nan), 0, "velocity must be a finite number, got NaN"),
        ((0.7, 0.7, 20.0), -1, "seed must be an integer from 0 to 2^64 - 1, got -1"),
        ((0.7, 0.7, 20.0), 2**64, "seed must be an integer from 0 to 2^64 - 1"),
    ],
)
def test_bad_strikes_raise_value_error_and_leave_the_pane_alone(args: tuple, seed: int, message: str) -> None:
    pane = sg.Pane()
    pane.strike(0.7, 0.7, 25.0, seed=1)
    before = pane.to_json()
    with pytest.raises(ValueError) as error:
        pane.strike(*args, seed=seed)
    assert message in str(error.value)
    assert pane.to_json() == before and len(pane.strikes) == 1


@pytest.mark.parametrize(
    "args,seed",
    [(("0.7", 0.7, 20.0), 0), ((0.7, None, 20.0), 0), ((0.7, 0.7, 20.0), 1.5), ((0.7, 0.7, 20.0), "1"),
     ((0.7, 0.7, 20.0), True)],
)
def test_wrong_strike_types_raise_type_error(args: tuple, seed: object) -> None:
    pane = sg.Pane()
    with pytest.raises(TypeError):
        pane.strike(*args, seed=seed)  # type: ignore[arg-type]
    assert pane.strikes == []


def test_numpy_numbers_are_numbers() -> None:
    pane = sg.Pane(np.float64(1.0), np.float32(1.0), np.float64(0.006))
    report = pane.strike(np.float64(0.5), np.float64(0.5), np.float32(30.0), seed=np.uint64(2**63))
    assert report.seed == 2**63 and report.broke


def test_cases_check_their_fields() -> None:
    with pytest.raises(TypeError, match="unknown case field"):
        sg.run_case({"strikes": [], "colour": "green"})
    with pytest.raises(ValueError, match="a strike is"):
        sg.run_case({"strikes": [(0.7, 0.7)]})
    with pytest.raises(ValueError, match="seed must be an integer"):
        sg.run_case({"strikes": [(0.7, 0.7, 20.0)], "seed": -5})
    with pytest.raises(TypeError):
        sg.run_case(42)  # type: ignore[arg-type]
