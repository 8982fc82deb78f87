"""Replicates: the replicate, not the realization, is the unit the headline tests pair over."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from scipy.stats import t, ttest_rel

from graspstudy.analysis.replicates import (
    comparisons,
    paired_over_replicates,
    replicate_bands,
    replicate_means,
    replicate_of,
    replicate_tests,
)


def test_replicate_of_reads_the_layout():
    assert replicate_of(Path("results/paddle/curves/klr_random.parquet")) == ("paddle", 0)
    assert replicate_of(Path("results/paddle/replicates/7/curves/klr_random.parquet")) == (
        "paddle",
        7,
    )
    with pytest.raises(ValueError, match="not a curve file"):
        replicate_of(Path("results/paddle/selection/klr.json"))


def test_paired_over_replicates_is_the_paired_t_test():
    rng = np.random.default_rng(1)
    a = rng.normal(0.3, 0.05, 6)
    b = a + rng.normal(0.04, 0.02, 6)
    row = paired_over_replicates(a, b)
    difference = a - b
    half = t.ppf(0.975, 5) * difference.std(ddof=1) / np.sqrt(6)
    assert row["diff"] == pytest.approx(difference.mean(), abs=1e-6)
    assert row["ci_low"] == pytest.approx(difference.mean() - half, abs=1e-6)
    assert row["ci_high"] == pytest.approx(difference.mean() + half, abs=1e-6)
    assert row["p_vs_baseline"] == pytest.approx(ttest_rel(a, b).pvalue)
    assert row["lower_in"] == int((difference < 0).sum())
    assert row["boot_low"] <= row["diff"] <= row["boot_high"]
    assert row["replicates"] == 6


def test_identical_curves_do_not_differ():
    a = np.array([0.2, 0.3, 0.25])
    row = paired_over_replicates(a, a)
    assert row["p_vs_baseline"] == 1.0
    assert row["diff"] == row["ci_low"] == row["ci_high"] == 0.0


def _curves(replicates=5, realizations=4, steps=(0, 10), effect=0.05, seed=0):
    """Replicates that differ a lot from one another; SSKLR worse than KLR by ``effect``
    in each, active better than random by as much; realizations add noise."""
    rng = np.random.default_rng(seed)
    rows = []
    for replicate in range(replicates):
        level = rng.uniform(0.1, 0.4)
        for model, model_shift in (("klr", 0.0), ("ssklr", effect)):
            for strategy, strategy_shift in (("random", 0.0), ("uncertainty", -effect)):
                for realization in range(realizations):
                    for step in steps:
                        error = level + model_shift + strategy_shift + rng.normal(0, 0.005)
                        rows.append(
                            {
                                "object": "paddle",
                                "replicate": replicate,
                                "model": model,
                                "strategy": strategy,
                                "realization": realization,
                                "step": step,
                                "test_error": error,
                                "test_balanced_error": error + 0.1,
                            }
                        )
    return pd.DataFrame(rows)


def test_replicate_means_average_the_realizations():
    curves = _curves()
    means = replicate_means(curves)
    assert len(means) == 5 * 2 * 2 * 2  # replicates x models x strategies x steps
    one = curves[
        (curves["replicate"] == 3)
        & (curves["model"] == "ssklr")
        & (curves["strategy"] == "random")
        & (curves["step"] == 10)
    ]
    row = means[
        (means["replicate"] == 3)
        & (means["model"] == "ssklr")
        & (means["strategy"] == "random")
        & (means["step"] == 10)
    ]
    assert row["test_error"].item() == pytest.approx(one["test_error"].mean())


def test_replicate_tests_find_the_effect_paired_over_replicates():
    table = replicate_tests(replicate_means(_curves()), steps=(0, 10))
    # ssklr - klr per strategy at step 10 and once (random) at the initial step, which the
    # strategies share; uncertainty - random per model at step 10 only; 2 metrics
    assert len(table) == (2 + 1 + 2) * 2
    assert set(table.loc[table["added"] == 0, "strategy"]) == {"random"}
    assert set(table.loc[table["strategy"] != table["baseline_strategy"], "added"]) == {10}
    assert (table["replicates"] == 5).all()  # not 5 x 4 realizations
    ssklr = table[(table["model"] == "ssklr") & (table["baseline_model"] == "klr")]
    assert ssklr["diff"].to_numpy() == pytest.approx(0.05, abs=0.01)
    assert (ssklr["lower_in"] == 0).all()
    active = table[table["strategy"] != table["baseline_strategy"]]
    assert len(active) == 4
    assert (active["diff"] < 0).all() and (active["lower_in"] == 5).all()
    # the replicates' spread cancels in the pairs: the effect is clear after Holm
    assert (table["p_holm_vs_baseline"] >= table["p_vs_baseline"]).all()
    assert (table["p_holm_vs_baseline"] < 0.01).all()
    assert table["method"].str.contains("paired t-test over replicates").all()


def test_replicate_tests_need_two_replicates():
    with pytest.raises(ValueError, match="two replicates"):
        replicate_tests(replicate_means(_curves(replicates=1)))


def test_comparisons_are_the_headline_pairs():
    pairs = comparisons(["klr", "ssklr"], ["random", "uncertainty"])
    assert set(pairs) == {
        (("ssklr", "random"), ("klr", "random")),
        (("ssklr", "uncertainty"), ("klr", "uncertainty")),
        (("klr", "uncertainty"), ("klr", "random")),
        (("ssklr", "uncertainty"), ("ssklr", "random")),
    }


def test_replicate_bands_cover_curves_and_differences():
    means = replicate_means(_curves())
    bands = replicate_bands(means)
    curves = bands[bands["baseline_model"].isna()]
    differences = bands[bands["baseline_model"].notna()]
    assert len(curves) == 4 * 2 and len(differences) == 4 * 2
    ssklr = differences[(differences["model"] == "ssklr") & (differences["strategy"] == "random")]
    assert ssklr["mean"].to_numpy() == pytest.approx(0.05, abs=0.01)
    assert (ssklr["half_width"] > 0).all()
