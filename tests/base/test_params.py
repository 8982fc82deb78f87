"""Stage parameters: defaults with unknown keys refused, ranges with their units, values
shown short."""

import math

import pytest

from graspstudy.base.params import SHOWN, Range, shown, with_defaults


def test_unknown_keys_are_refused_by_name():
    assert with_defaults({"b": 2}, {"a": 1, "b": 0}, "stage") == {"a": 1, "b": 2}
    with pytest.raises(ValueError, match="unknown stage parameter 'c'; known: a, b"):
        with_defaults({"c": 1}, {"a": 1, "b": 0}, "stage")


def test_a_range_takes_its_values_and_names_the_others_with_its_unit():
    seconds = Range(1e-4, 0.02, "s")
    assert seconds.check(0.01, "timestep") == 0.01 and seconds.check(1e-4, "t") == 1e-4
    for value in (1e-9, 0.5, math.inf, math.nan, True, "0.01", None):
        with pytest.raises(ValueError, match=r"timestep must be a number in \[0.0001, 0.02\] s"):
            seconds.check(value, "timestep")
    count = Range(1, 255, integer=True)
    assert count.check(8, "iterations") == 8
    with pytest.raises(ValueError, match=r"iterations must be an integer in \[1, 255\], got 2.5"):
        count.check(2.5, "iterations")


def test_a_long_value_is_shown_cut():
    text = shown("x" * 100_000)
    assert len(text) <= SHOWN and "..." in text
    assert shown([1, 2]) == "[1, 2]"
