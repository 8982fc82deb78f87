"""Across objects: each object's difference over its replicates, pooled by random effects."""

import numpy as np
import pandas as pd
import pytest
from scipy.stats import t

from graspstudy.analysis.across_objects import (
    POOLED,
    object_effects,
    objects_table,
    pool,
    pooled_sentences,
)


def _means(effects, replicates=4, seed=0):
    """Replicate means of KLR and SSKLR (random and uncertainty sampling) on one object per
    entry of ``effects``: SSKLR's balanced error above KLR's by that object's effect, plus
    replicate noise."""
    rng = np.random.default_rng(seed)
    rows = []
    for number, effect in enumerate(effects):
        for replicate in range(replicates):
            level = rng.uniform(0.2, 0.4)
            noise = rng.normal(0, 0.01)
            for model, shift in (("klr", 0.0), ("ssklr", effect + noise)):
                for strategy, active in (("random", 0.0), ("uncertainty", -0.02)):
                    for step in (0, 10, 25, 50):
                        error = level + shift + (active if step else 0.0)
                        rows.append(
                            {
                                "object": f"object{number}",
                                "replicate": replicate,
                                "model": model,
                                "strategy": strategy,
                                "step": step,
                                "test_balanced_error": error,
                                "test_auc": 1 - error,
                            }
                        )
    return pd.DataFrame(rows)


def test_each_object_is_its_mean_difference_over_replicates():
    means = _means([0.05, 0.02])
    effects = object_effects(means, {"object1": "pybullet_random"})
    row = effects[
        (effects["object"] == "object0")
        & (effects["metric"] == "test_balanced_error")
        & (effects["comparison"] == "ssklr - klr (random)")
        & (effects["added"] == 10)
    ]
    one = means[
        (means["object"] == "object0") & (means["step"] == 10) & (means["strategy"] == "random")
    ]
    difference = (
        one[one["model"] == "ssklr"]["test_balanced_error"].to_numpy()
        - one[one["model"] == "klr"]["test_balanced_error"].to_numpy()
    )
    se = difference.std(ddof=1) / np.sqrt(len(difference))
    assert row["diff"].item() == pytest.approx(difference.mean(), abs=1e-6)
    assert row["se"].item() == pytest.approx(se, rel=1e-3)  # from the 6-decimal interval
    assert row["ci_high"].item() == pytest.approx(
        difference.mean() + t.ppf(0.975, 3) * se, abs=1e-6
    )
    assert set(effects["group"]) == {"library", "pybullet_random"}
    # uncertainty and random sampling start from the same models: not compared at 0 added
    active = effects[effects["comparison"].str.startswith("uncertainty")]
    assert 0 not in set(active["added"])
    assert active[active["metric"] == "test_balanced_error"]["diff"].round(6).eq(-0.02).all()


def test_pooled_estimate_is_the_random_effects_mean():
    same = pd.DataFrame({"diff": [0.03, 0.03, 0.03], "se": [0.01, 0.01, 0.01]})
    row = pool(same)
    assert row["diff"] == pytest.approx(0.03)
    assert row["tau2"] == pytest.approx(0.0)
    assert row["i2"] == 0.0
    # far apart beyond their standard errors: heterogeneous, I^2 = (Q - df) / Q
    spread = pd.DataFrame({"diff": [-0.1, 0.0, 0.1, 0.2], "se": [0.01] * 4})
    row = pool(spread)
    weights = 1 / spread["se"] ** 2
    fixed = (weights * spread["diff"]).sum() / weights.sum()
    q = (weights * (spread["diff"] - fixed) ** 2).sum()
    assert row["q"] == pytest.approx(q)
    assert row["i2"] == pytest.approx((q - 3) / q)
    assert row["tau2"] > 0.005
    # equal standard errors: the random-effects mean is the plain mean, its interval wider
    # than the fixed effect's
    assert row["diff"] == pytest.approx(0.05)
    assert row["ci_high"] - row["ci_low"] > 2 * 1.96 * 0.01 / 2


def test_objects_without_spread_are_left_out_of_the_pool():
    row = pool(pd.DataFrame({"diff": [0.01, 0.02, 0.0], "se": [0.01, 0.02, 0.0]}))
    assert row["n"] == 2 and row["zero_variance"] == 1


def test_table_pools_each_group_and_all_of_them():
    means = _means([0.05, 0.04, 0.06, 0.0])
    groups = {"object2": "pybullet_random", "object3": "pybullet_random"}
    table = objects_table(object_effects(means, groups))
    pooled = table[
        (table["object"] == POOLED)
        & (table["metric"] == "test_balanced_error")
        & (table["comparison"] == "ssklr - klr (random)")
        & (table["added"] == 10)
    ]
    assert dict(zip(pooled["group"], pooled["n"])) == {"library": 2, "pybullet_random": 2, "all": 4}
    lines = pooled_sentences(table)
    assert any(line.startswith("across 4 objects, ssklr - klr (random)") for line in lines)
    assert all("I^2" in line for line in lines)
