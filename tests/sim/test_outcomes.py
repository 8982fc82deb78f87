"""The outcome of a trial, classified from synthetic traces: every outcome, each boundary."""

import numpy as np
import pytest

from graspstudy.base.names import OUTCOMES
from graspstudy.sim.outcomes import RESULT_COLUMNS, TrialTrace, classify_outcome, is_grasp

LIMITS = {"max_displacement": 0.03, "max_rotation": 0.5}


def _held(**changes):
    """The trace of a grasp that held: closed on two fingers, completed, barely moved."""
    trace = TrialTrace(
        after_close=frozenset({"f1", "f3"}),
        completed=True,
        at_end=frozenset({"f1", "f3"}),
        displacement=0.004,
        rotation=0.05,
        time_held=2.25,
    )
    for key, value in changes.items():
        setattr(trace, key, value)
    return trace


@pytest.mark.parametrize(
    "trace, outcome",
    [
        (_held(), "held"),
        (_held(at_end=frozenset({"f2", "palm"})), "held"),  # a finger and the palm
        (_held(displacement=0.031), "slipped"),  # moved too far relative to the hand
        (_held(rotation=0.51), "slipped"),  # turned too far
        (_held(at_end=frozenset({"palm"})), "slipped"),  # resting on the palm is not a grasp
        (_held(at_end=frozenset({"f1"})), "slipped"),
        (_held(completed=False), "dropped"),  # lost during lift, shake or hold
        (_held(at_end=frozenset()), "dropped"),  # not touching at the end
        (_held(after_close=frozenset(), at_end=frozenset()), "no_contact"),
        (_held(touching_at_pregrasp=True), "collision_at_pregrasp"),
        (_held(unstable=True), "sim_unstable"),
        (_held(unstable=True, touching_at_pregrasp=True), "sim_unstable"),  # checked first
    ],
)
def test_every_outcome_from_its_trace(trace, outcome):
    row = classify_outcome(trace, **LIMITS)
    assert list(row) == list(RESULT_COLUMNS)
    assert row["outcome"] == outcome and row["success"] == (outcome == "held")


def test_every_outcome_is_reachable():
    cases = [
        _held(),
        _held(rotation=1.0),
        _held(completed=False),
        _held(after_close=frozenset()),
        _held(touching_at_pregrasp=True),
        _held(unstable=True),
    ]
    assert {classify_outcome(t, **LIMITS)["outcome"] for t in cases} == set(OUTCOMES)


def test_result_values_follow_the_outcome():
    held = classify_outcome(_held(), **LIMITS)
    assert (held["displacement"], held["rotation"], held["contact_links"], held["time_held"]) == (
        0.004,
        0.05,
        2,
        2.25,
    )
    dropped = classify_outcome(_held(completed=False, at_end=frozenset({"f1"})), **LIMITS)
    assert np.isnan(dropped["displacement"]) and dropped["contact_links"] == 1
    assert dropped["time_held"] == 2.25
    early = classify_outcome(_held(touching_at_pregrasp=True), **LIMITS)
    assert early["contact_links"] == 0 and early["time_held"] == 0.0


def test_a_grasp_needs_two_links():
    assert is_grasp({"f1", "f2"}) and is_grasp({"f3", "palm"})
    assert not is_grasp({"palm"}) and not is_grasp({"f2"}) and not is_grasp(set())
