"""Learnability: an object is learnable where the protocol's balanced labeled set can be
drawn at the study's size, judged at the lower ends of the held share's interval."""

import pandas as pd
import pytest

from graspstudy.analysis.learnability import learnability_markdown, learnability_row


def _labels(held, failed):
    outcomes = (
        ["held"] * held + ["dropped"] * (failed // 2) + ["no_contact"] * (failed - failed // 2)
    )
    return pd.DataFrame({"success": [o == "held" for o in outcomes], "outcome": outcomes})


def test_the_share_is_judged_at_its_interval_for_the_study_size():
    descriptors, hypotheses = pd.DataFrame(index=range(150)), pd.DataFrame(index=range(400))
    # 24 of 400 held (6 %): 120 expected of 2000, but the interval's lower end (3.9 %) gives 78
    row = learnability_row(
        "a",
        "pybullet_random",
        descriptors,
        hypotheses,
        _labels(24, 376),
        per_class=100,
        target=2000,
    )
    assert row["held_share"] == pytest.approx(0.06) and row["expected_held"] == pytest.approx(120)
    assert row["held_share_low"] < 0.05 < row["held_share_high"]
    assert not row["learnable"]
    assert (row["held"], row["dropped"], row["no_contact"], row["slipped"]) == (24, 188, 188, 0)
    row = learnability_row("b", "library", descriptors, hypotheses, _labels(60, 340), 100, 2000)
    assert row["learnable"] and row["descriptors"] == 150 and row["study_hypotheses"] == 2000
    # too easy is not learnable either: the failures run short
    assert not learnability_row(
        "c", "library", descriptors, hypotheses, _labels(390, 10), 100, 2000
    )["learnable"]


def test_the_page_counts_the_learnable_objects():
    descriptors, hypotheses = pd.DataFrame(index=range(10)), pd.DataFrame(index=range(400))
    table = pd.DataFrame(
        [
            learnability_row(n, "g", descriptors, hypotheses, _labels(h, 400 - h), 100, 2000)
            for n, h in (("a", 10), ("b", 80), ("c", 120))
        ]
    )
    page = learnability_markdown(table, "survey")
    assert "2 of 3 objects learnable" in page and "| c | 10 | 400 | 120 |" in page
