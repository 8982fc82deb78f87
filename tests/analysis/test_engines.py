"""The engine-agreement table, confusion and mechanisms on hand-made label pairs."""

import numpy as np
import pandas as pd
import pytest
from sklearn.metrics import cohen_kappa_score

from graspstudy.analysis.engines import (
    disagreement_mechanisms,
    engine_agreement,
    engine_confusion,
    mechanism,
    paired_labels,
    replay_sample,
)

PARAMS = {"lift_time": 0.35, "shake_time": 1.0}
ENGINES = ("sapien", "mujoco")


def _labels(outcomes, quality=None, time_held=None):
    n = len(outcomes)
    return pd.DataFrame(
        {
            "id": np.arange(n),
            "success": [o == "held" for o in outcomes],
            "outcome": outcomes,
            "ferrari_canny": np.zeros(n) if quality is None else quality,
            "time_held": np.full(n, 2.25) if time_held is None else time_held,
        }
    )


def _second(outcomes, **columns):
    table = _labels(outcomes, **columns)
    n = len(outcomes)
    table.insert(1, "role", ["labeled"] * (n // 2) + ["test"] * (n - n // 2))
    table.insert(2, "approach", (["pinch", "top"] * n)[:n])
    table.insert(3, "engine", "mujoco")
    return table


def test_agreement_and_kappa_match_hand_counts():
    first = _labels(["held"] * 6 + ["dropped"] * 4, quality=[0.1] * 5 + [0] * 5)
    second = _second(["held"] * 4 + ["slipped"] * 2 + ["dropped"] * 3 + ["held"])
    pairs = paired_labels(first, second)
    table = engine_agreement(pairs, "box", ENGINES, seed=1)
    row = table[table["split"] == "all"].iloc[0]
    # 4 held by both, 2 by the first only, 1 by the second only, 3 by neither
    assert (row.held_both, row.held_1_only, row.held_2_only) == (4, 2, 1)
    assert row.agreement == pytest.approx(0.7)
    # kappa = (p_o - p_e) / (1 - p_e), p_e = 0.6 * 0.5 + 0.4 * 0.5; as scikit-learn's
    assert row.kappa == pytest.approx((0.7 - 0.5) / 0.5)
    assert row.kappa == pytest.approx(cohen_kappa_score(pairs["success_1"], pairs["success_2"]))
    assert row.kappa_low <= row.kappa <= row.kappa_high
    assert row.agreement_low < 0.7 < row.agreement_high
    assert set(table["split"]) == {"all", "closure", "approach", "role"}
    closure = table[table["split"] == "closure"].set_index("group")["grasps"].to_dict()
    # the first engine touched all ten (held or dropped): five with closure, five without
    assert closure == {"with closure": 5, "without closure": 5}
    assert table["grasps"][table["split"] == "approach"].sum() == 10


def test_one_class_groups_have_no_kappa_and_full_agreement():
    pairs = paired_labels(_labels(["no_contact"] * 4), _second(["no_contact"] * 4))
    row = engine_agreement(pairs, "box", ENGINES).iloc[0]
    assert row.agreement == 1 and np.isnan(row.kappa)
    assert set(pairs["closure"]) == {"no contact"}


def test_a_labeler_of_one_class_gives_no_kappa_however_often_the_other_agrees():
    # the first holds none, the second one of five: kappa would be 0 by construction
    pairs = paired_labels(
        _labels(["dropped"] * 5), _second(["held", "dropped", "dropped", "dropped", "dropped"])
    )
    row = engine_agreement(pairs, "box", ENGINES).iloc[0]
    assert row.agreement == pytest.approx(0.8)
    assert np.isnan(row.kappa) and np.isnan(row.kappa_low) and np.isnan(row.kappa_high)


def test_the_confusion_lists_every_outcome_pair():
    pairs = paired_labels(
        _labels(["held", "held", "dropped"]), _second(["held", "slipped", "dropped"])
    )
    confusion = engine_confusion(pairs, "box")
    assert len(confusion) == 36 and confusion["count"].sum() == 3
    counts = confusion.set_index(["outcome_1", "outcome_2"])["count"]
    assert counts["held", "slipped"] == 1 and counts["slipped", "held"] == 0


def test_mechanisms_follow_the_evidence_in_order():
    first = _labels(["held", "held", "held", "held", "dropped"], quality=[0.2, 0.0, 0.2, 0.2, 0.2])
    second = _second(
        ["no_contact", "dropped", "slipped", "dropped", "held"],
        quality=[0, 0.1, 0.1, 0.1, 0.0],
        time_held=[0, 0.5, 2.25, 0.2, 2.25],
    )
    pairs = paired_labels(first, second)
    kinds = [mechanism(row, ENGINES, PARAMS) for _, row in pairs.iterrows()]
    assert kinds == [
        "mujoco: no_contact",
        "sapien holds without force closure",
        "mujoco: slipped beyond the limits",
        "mujoco: dropped in the lift",
        "mujoco holds without force closure",
    ]
    table = disagreement_mechanisms(pairs, "box", ENGINES, PARAMS)
    assert table["count"].sum() == 5 and table["share"].sum() == pytest.approx(1)
    sample = replay_sample(pairs, per_kind=1)
    assert sorted(sample["id"]) == [0, 4]  # one held by each engine alone


def test_labels_of_grasps_the_first_engine_lacks_are_refused():
    first = _labels(["held", "held"])
    second = _second(["held", "held", "held"])
    with pytest.raises(ValueError, match="grasp 2 of the second engine's labels has no first"):
        paired_labels(first, second)
