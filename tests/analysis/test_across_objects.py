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
    replicate_differences,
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


def _replicates(effects, replicates=3, sigma=0.02, seed=0):
    """Replicate-level differences of one comparison: object i's replicates drawn around
    ``effects[i]`` with spread ``sigma``."""
    rng = np.random.default_rng(seed)
    return pd.DataFrame(
        [
            {"object": f"object{i}", "replicate": r, "diff": effect + rng.normal(0, sigma)}
            for i, effect in enumerate(effects)
            for r in range(replicates)
        ]
    )


def test_pooled_estimate_is_the_random_effects_model_on_the_replicates():
    same = pd.DataFrame({"object": ["a", "a", "b", "b", "c", "c"], "diff": [0.03] * 6})
    row = pool(same, resamples=99)
    assert row["diff"] == pytest.approx(0.03) and row["tau2"] == pytest.approx(0.0)
    assert row["p_het"] == 1.0 and row["n"] == 3 and row["replicates"] == 6
    # balanced replicates: the model's mean is the unweighted mean of the objects' means,
    # and with tau^2 > 0 its interval is the objects' t interval on k - 1 df
    rows = _replicates([-0.1, 0.0, 0.1, 0.2], replicates=3, sigma=0.01)
    row = pool(rows, resamples=99)
    means = rows.groupby("object")["diff"].mean()
    half = t.ppf(0.975, 3) * means.std(ddof=1) / 2
    assert row["diff"] == pytest.approx(means.mean(), abs=1e-9)
    assert row["mean_unweighted"] == pytest.approx(means.mean())
    assert row["mean_ci_high"] - row["mean_unweighted"] == pytest.approx(half)
    assert row["ci_high"] - row["diff"] == pytest.approx(half, rel=1e-3)
    assert row["tau2"] > 0.005 and row["sigma2"] < 0.001
    assert row["p_het"] <= 0.05  # objects far apart beyond their replicates' spread


def test_no_object_is_dropped_for_replicates_that_agree_exactly():
    rows = _replicates([0.01, 0.02, 0.0], replicates=3)
    rows.loc[rows["object"] == "object2", "diff"] = 0.0  # no spread: weighs, not dropped
    row = pool(rows, resamples=99)
    assert row["n"] == 3 and np.isfinite(row["diff"])
    assert row["mean_unweighted"] == pytest.approx(rows.groupby("object")["diff"].mean().mean())


def test_at_three_replicates_the_interval_covers_and_the_test_holds_its_level():
    """Simulated studies of 9 objects with 3 replicates each, where the truth is known: the
    pooled 95 % interval covers the true mean about 95 % of the time whether the objects
    differ or not, and the heterogeneity test rejects at about its 5 % level where they do
    not (and nearly always where they differ by 3 replicate spreads)."""
    rng = np.random.default_rng(1)
    truth, sigma, studies = 0.02, 0.02, 40
    covered, rejected, detected = 0, 0, 0
    for study in range(studies):
        for tau in (0.0, 0.01):
            effects = truth + rng.normal(0, tau, 9)
            row = pool(_replicates(effects, 3, sigma, seed=int(rng.integers(1 << 30))), 99)
            covered += row["ci_low"] <= truth <= row["ci_high"]
            rejected += tau == 0.0 and row["p_het"] <= 0.05
        spread = _replicates(truth + 3 * sigma * np.arange(-4, 5) / 4, 3, sigma, seed=study)
        detected += pool(spread, 99)["p_het"] <= 0.05
    assert 0.89 <= covered / (2 * studies) <= 0.99
    assert rejected / studies <= 0.125  # 5 % expected (binomial sd 3.4 % at 40 studies)
    assert detected / studies >= 0.9


def test_table_pools_each_group_and_all_of_them():
    means = _means([0.05, 0.04, 0.06, 0.0])
    groups = {"object2": "pybullet_random", "object3": "pybullet_random"}
    table = objects_table(
        object_effects(means, groups), replicate_differences(means, groups), resamples=99
    )
    pooled = table[
        (table["object"] == POOLED)
        & (table["metric"] == "test_balanced_error")
        & (table["comparison"] == "ssklr - klr (random)")
        & (table["added"] == 10)
    ]
    assert dict(zip(pooled["group"], pooled["n"])) == {"library": 2, "pybullet_random": 2, "all": 4}
    assert set(pooled["replicates"]) == {8, 16}
    lines = pooled_sentences(table)
    assert any(line.startswith("across 4 objects, ssklr - klr (random)") for line in lines)
    assert all("permutation p" in line for line in lines)
