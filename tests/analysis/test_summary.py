"""Aggregation: statistics over realizations and the paired tests of the summary."""

import numpy as np
import pandas as pd
import pytest
from scipy.stats import ttest_rel, wilcoxon

from graspstudy.analysis.summary import (
    constant_predictors,
    curve_statistics,
    fold_mean_test,
    grid_edges,
    paired_tests,
    summary_table,
)


def _curves(errors):
    """errors[(model, strategy)] = array (realizations x steps)."""
    rows = []
    for (model, strategy), table in errors.items():
        for realization, curve in enumerate(table):
            for step, error in enumerate(curve):
                rows.append(
                    {
                        "object": "box",
                        "kernel": "geodesic",
                        "model": model,
                        "strategy": strategy,
                        "realization": realization,
                        "fold": realization % 4,
                        "step": step,
                        "n_labeled": 10 + step,
                        "error": error,
                        "perplexity": 1.5,
                    }
                )
    return pd.DataFrame(rows)


def test_paired_tests_pair_by_realization():
    rng = np.random.default_rng(0)
    base = rng.uniform(0.2, 0.5, (12, 11))  # realizations differ a lot from one another
    curves = _curves(
        {
            ("klr", "random"): base,
            ("ssklr", "random"): base - 0.01,
            ("klr", "uncertainty"): base.copy(),
            ("ssklr", "uncertainty"): base + rng.normal(0, 0.01, base.shape),
        }
    )
    tests = paired_tests(curves).set_index(["model", "strategy"])
    # a small but consistent improvement is significant only when paired
    assert tests.loc[("ssklr", "random"), "p_vs_klr@0"] < 0.001
    assert tests.loc[("ssklr", "random"), "p_vs_klr@10"] < 0.001
    assert tests.loc[("klr", "uncertainty"), "p_vs_random@10"] == 1.0  # identical curves
    active = curves.query("model == 'ssklr' and strategy == 'uncertainty' and step == 10")
    expected = wilcoxon(active["error"], base[:, 10]).pvalue
    assert np.isclose(tests.loc[("ssklr", "uncertainty"), "p_vs_klr@10"], expected)
    assert np.isnan(tests.loc[("klr", "random"), "p_vs_klr@10"])  # no test against itself
    # the effect and its interval: a constant shift of -0.01 is its own interval
    row = tests.loc[("ssklr", "random")]
    assert row["diff_vs_klr@10"] == row["ci_low_vs_klr@10"] == row["ci_high_vs_klr@10"] == -0.01
    noisy = tests.loc[("ssklr", "uncertainty")]
    assert noisy["ci_low_vs_klr@10"] < noisy["diff_vs_klr@10"] < noisy["ci_high_vs_klr@10"]
    expected_mean = (active["error"].to_numpy() - base[:, 10]).mean()
    assert np.isclose(noisy["diff_vs_klr@10"], expected_mean, atol=1e-6)  # rounded to 1e-6


def test_holm_corrects_across_every_test_of_the_summary():
    from statsmodels.stats.multitest import multipletests

    rng = np.random.default_rng(2)
    base = rng.uniform(0.2, 0.5, (12, 11))
    curves = _curves(
        {
            ("klr", "random"): base,
            ("ssklr", "random"): base - 0.01 + rng.normal(0, 0.01, base.shape),
            ("klr", "uncertainty"): base + rng.normal(0, 0.02, base.shape),
            ("ssklr", "uncertainty"): base + rng.normal(0, 0.01, base.shape),
        }
    )
    tests = paired_tests(curves)
    raw = tests.filter(regex=r"^p_vs_").to_numpy().ravel()
    held = ~np.isnan(raw)
    holm = tests.filter(regex=r"^p_holm_vs_").to_numpy().ravel()
    np.testing.assert_allclose(holm[held], multipletests(raw[held], method="holm")[1])
    assert (holm[held] >= raw[held]).all() and np.isnan(holm[~held]).all()
    # by hand for the smallest p-value: times the number of tests
    assert holm[held].min() == min(1.0, raw[held].min() * held.sum())


def test_the_new_strategies_are_their_own_holm_family():
    rng = np.random.default_rng(3)
    base = rng.uniform(0.2, 0.5, (12, 11))
    paper = {
        ("klr", "random"): base,
        ("ssklr", "random"): base - 0.01 + rng.normal(0, 0.01, base.shape),
        ("klr", "uncertainty"): base + rng.normal(0, 0.02, base.shape),
    }
    alone = paired_tests(_curves(paper))
    new = {("klr", "density"): base - 0.02 + rng.normal(0, 0.01, base.shape)}
    both = paired_tests(_curves({**paper, **new})).set_index(["model", "strategy"])
    # the paper's tests keep their correction when the extension's curves join
    alone = alone.set_index(["model", "strategy"])
    columns = [c for c in alone.columns if c.startswith("p_holm_vs_")]
    pd.testing.assert_frame_equal(alone[columns], both.loc[alone.index, columns])
    assert both.loc[("klr", "density"), "holm_family"] == "strategies"
    assert set(both.loc[alone.index, "holm_family"]) == {"paper"}


def test_summary_rows_per_curve_with_checkpoints_and_tests():
    rng = np.random.default_rng(1)
    base = rng.uniform(0.2, 0.5, (6, 51))
    base[:, 30:] = 0.05  # every realization reaches 10% error after 30 added samples
    curves = _curves({("klr", "random"): base, ("ssklr", "random"): base - 0.01})
    summary = summary_table(curve_statistics(curves), curves)
    assert len(summary) == 2
    row = summary.set_index("model").loc["klr"]
    assert row["samples_to_10%_error"] == 30
    assert np.isclose(row["error_mean@25"], base[:, 25].mean())
    assert {f"p_vs_klr@{k}" for k in (0, 10, 25, 50)} <= set(summary.columns)
    assert set(summary["tests_paired_over"]) == {"realizations of one dataset"}


def test_checkpoint_curves_have_no_samples_to_reach():
    # a curve evaluated at 0/10/25/50 added only: the first step under 10 % is unknown
    rng = np.random.default_rng(2)
    full = rng.uniform(0.2, 0.5, (4, 51))
    full[:, 30:] = 0.05
    curves = _curves({("klr", "random"): full})
    sparse = curves[curves["step"].isin([0, 10, 25, 50])].assign(model="ssklr")
    stats = curve_statistics(pd.concat([curves, sparse]))
    reach = summary_table(stats).set_index("model")["samples_to_10%_error"]
    assert reach["klr"] == 30 and np.isnan(reach["ssklr"])


def test_the_objects_figure_puts_each_object_in_a_panel(tmp_path):
    from graspstudy.plots.curves import plot_objects

    rng = np.random.default_rng(2)
    curves = pd.concat(
        [
            _curves(
                {
                    ("klr", "random"): rng.uniform(0.1, 0.4, (4, 6)),
                    ("ssklr", "uncertainty"): rng.uniform(0.1, 0.4, (4, 6)),
                }
            ).assign(object=name)
            for name in ("box", "mug", "bowl", "hammer")
        ]
    )
    paths = plot_objects(curve_statistics(curves), tmp_path / "objects.png")
    assert [p.suffix for p in paths] == [".png", ".pdf"]
    assert paths[0].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and paths[0].stat().st_size > 10000


def test_the_fold_is_the_unit_of_the_fold_mean_test():
    rng = np.random.default_rng(4)
    folds = np.repeat([0, 1, 2, 3], 5)
    a, b = rng.normal(0.3, 0.05, 20), rng.normal(0.28, 0.05, 20)
    p, low, high = fold_mean_test(a - b, folds)
    fold_a = pd.Series(a).groupby(folds).mean()
    fold_b = pd.Series(b).groupby(folds).mean()
    assert p == pytest.approx(ttest_rel(fold_a, fold_b).pvalue)  # four units, not twenty
    assert low < (a - b).mean() < high
    assert fold_mean_test(np.zeros(20), folds)[0] == 1.0
    assert np.isnan(fold_mean_test(a - b, np.zeros(20))[0])  # one fold: no test


def test_constant_predictors_score_what_a_constant_scores(tmp_path):
    import json

    folder = tmp_path / "thing"
    folder.mkdir()
    success = [True] * 2 + [False] * 8 + [True, False]  # test: ids 0-9 (20 %); labeled: 10, 11
    pd.DataFrame({"id": range(12), "success": success}).to_parquet(folder / "labels.parquet")
    dataset = {"labeled": [10, 11], "labels": [1, -1], "test": list(range(10))}
    (folder / "dataset.json").write_text(json.dumps(dataset))
    table = constant_predictors([folder / "dataset.json"], [folder / "labels.parquet"], [0, 1])
    assert len(table) == 4 and set(table["step"]) == {0, 1}
    prior = table[table["model"] == "constant_test_prior"].iloc[0]
    training = table[table["model"] == "constant_training_prior"].iloc[0]
    assert prior["share"] == pytest.approx(0.2) and training["share"] == 0.5
    for row in (prior, training):  # both predict failure everywhere (0.5 ties to failure)
        assert row["test_error_mean"] == pytest.approx(0.2)
        assert row["test_balanced_error_mean"] == 0.5 and row["test_auc_mean"] == 0.5
    assert prior["test_brier_mean"] == pytest.approx(0.2 * 0.8)
    assert training["test_log_loss_mean"] == pytest.approx(np.log(2))
    with pytest.raises(ValueError, match="no labels.parquet given for thing"):
        constant_predictors([folder / "dataset.json"], [], [0])


def test_a_choice_at_the_grids_edge_is_flagged():
    grid = [{"n_neighbors": k, "epsilon": e} for k in (10, 20, 50) for e in (1e-2, 1e-3, 1e-4)]
    assert (
        grid_edges({"n_neighbors": 50, "epsilon": 1e-2}, grid) == "epsilon=high; n_neighbors=high"
    )
    assert grid_edges({"n_neighbors": 20, "epsilon": 1e-4}, grid) == "epsilon=low"
    assert grid_edges({"n_neighbors": 20, "epsilon": 1e-3}, grid) == ""
    assert grid_edges({"epsilon": 1e-3}, [{"epsilon": 1e-3}]) == ""  # one value: no edge


def test_the_long_summary_holds_every_stepped_value_once():
    from graspstudy.analysis.summary import summary_long

    wide = pd.DataFrame(
        {
            "object": ["paddle", "paddle"],
            "kernel": ["geodesic", "geodesic"],
            "model": ["klr", "ssklr"],
            "strategy": ["random", "random"],
            "error_mean@0": [0.4, 0.3],
            "error_mean@50": [0.2, 0.25],
            "diff_vs_klr@0": [np.nan, -0.1],
            "samples_to_10%_error": [12.0, np.nan],  # no step: the wide table's alone
        }
    )
    long = summary_long(wide)
    assert list(long.columns) == [
        "object",
        "kernel",
        "model",
        "strategy",
        "quantity",
        "step",
        "value",
    ]
    assert len(long) == 5  # the NaN comparison of KLR with itself is no row
    row = long[(long["model"] == "ssklr") & (long["quantity"] == "diff_vs_klr")]
    assert row["step"].tolist() == [0] and row["value"].tolist() == [-0.1]
    back = long.pivot_table(index="model", columns=["quantity", "step"], values="value")
    assert back.loc["klr", ("error_mean", 50)] == 0.2


def _unlabeled_curves(gap_by_object, folds=4, per_fold=3, seed=0):
    """SSKLR curves at u = 4000 and at a nested 1000 on the same realizations: at 1000 the
    test balanced error is ``gap_by_object[object]`` higher, plus realization noise."""
    rng = np.random.default_rng(seed)
    rows = []
    for obj, gap in gap_by_object.items():
        for realization in range(folds * per_fold):
            for step in (0, 10):
                base = 0.3 + 0.01 * rng.normal()
                for size, shift in ((4000, 0.0), (1000, gap + 0.002 * rng.normal())):
                    rows.append({"object": obj, "model": "ssklr", "strategy": "random",
                                 "unlabeled": size, "realization": realization,
                                 "fold": realization // per_fold, "step": step,
                                 "error": base, "test_balanced_error": base + shift})  # fmt: skip
    return pd.DataFrame(rows)


def test_smaller_unlabeled_sets_are_paired_with_the_full_one_on_the_same_realizations():
    from graspstudy.analysis.summary import unlabeled_size_paired

    table = unlabeled_size_paired(_unlabeled_curves({"a": 0.02, "b": 0.03, "c": 0.04}))
    one = table[(table["object"] == "a") & (table["measure"] == "test_balanced_error")]
    assert set(one["unlabeled"]) == {1000} and set(one["full"]) == {4000}
    # the realization's own noise cancels in the pair: only the small jitter is left
    assert one["diff"].to_numpy() == pytest.approx([0.02, 0.02], abs=0.003)
    assert (one["ci_low"] > 0).all() and (one["n"] == 12).all()
    errors = table[(table["object"] == "a") & (table["measure"] == "error")]
    assert errors["diff"].abs().max() == 0  # the validation error did not move
    pooled = table[(table["object"] == "pooled") & (table["measure"] == "test_balanced_error")]
    assert len(pooled) == 2 and (pooled["n"] == 3).all()
    assert pooled["diff"].to_numpy() == pytest.approx([0.03, 0.03], abs=0.003)
    half = pooled["ci_high"] - pooled["diff"]
    assert half.to_numpy() == pytest.approx(4.302653 * 0.01 / np.sqrt(3), rel=0.2)
