"""The wider grid: its axes past the paper's edges, lambda, the bandwidth multiplier, the
choice over multipliers and its ties."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers import random_grasps, smooth_labels

from graspstudy import SSKLR, ProjectedGram, bandwidths
from graspstudy.analysis.summary import edge_gap, grid_edges
from graspstudy.learn.soft_labels import soft_labels
from graspstudy.study.selection import (
    PAPER_EPSILONS,
    PAPER_NEIGHBORS,
    WIDE_GRID,
    best_over_bandwidths,
    chosen_params,
    wide_grid,
)

SCHEMA = Path(__file__).parents[2] / "workflow" / "schemas" / "config.schema.yaml"


def test_the_wider_grid_reaches_past_both_paper_edges():
    klr = {row["epsilon"] for row in wide_grid(False)}
    assert min(klr) < min(PAPER_EPSILONS) / 5 and max(klr) > max(PAPER_EPSILONS) * 5
    ssklr = wide_grid(True)
    neighbors = {row["n_neighbors"] for row in ssklr}
    assert min(neighbors) <= 5 < 100 <= max(neighbors)
    assert min(neighbors) < min(PAPER_NEIGHBORS) and max(neighbors) > max(PAPER_NEIGHBORS)
    weights = {row["unlabeled_weight"] for row in ssklr}
    assert min(weights) < 1 < max(weights)  # lambda = 1, the paper's, inside
    assert max(row["epsilon"] for row in ssklr) > max(PAPER_EPSILONS) * 5
    assert len(ssklr) == len(neighbors) * len(weights) * len(WIDE_GRID["ssklr"]["epsilon"])
    # epsilon fastest and from large to small: each fit warm-starts from the one before
    first = [row["epsilon"] for row in ssklr[: len(WIDE_GRID["ssklr"]["epsilon"])]]
    assert first == sorted(first, reverse=True)
    assert wide_grid(False, {"epsilon": [1e-3, 1.0]}) == [{"epsilon": 1.0}, {"epsilon": 1e-3}]


def test_the_config_schema_defaults_are_the_library_grid():
    schema = yaml.safe_load(SCHEMA.read_text())
    block = schema["properties"]["study"]["properties"]["wide_grid"]["properties"]
    assert tuple(block["bandwidth_scale"]["default"]) == WIDE_GRID["bandwidth_scale"]
    for model in ("klr", "ssklr"):
        for axis, values in WIDE_GRID[model].items():
            assert tuple(block[model]["properties"][axis]["default"]) == values, (model, axis)


def test_lambda_weighs_the_soft_mass_and_one_is_the_paper():
    rng = np.random.default_rng(3)
    K_ul, y = rng.random((30, 6)), np.array([1, -1, 1, -1, 1, 1])
    paper = soft_labels(K_ul, y, 4)
    assert np.array_equal(soft_labels(K_ul, y, 4, unlabeled_weight=1.0), paper)
    for weight in (0.1, 3.0):
        joint = soft_labels(K_ul, y, 4, unlabeled_weight=weight)
        assert joint.sum() == pytest.approx(1.0)
        ratio = paper[:6].sum() / paper[6:].sum()  # labeled over soft mass
        assert joint[:6].sum() / joint[6:].sum() == pytest.approx(ratio / weight)
        # the same grasps get soft labels, each with the same share of the soft mass
        np.testing.assert_allclose(joint[6:] / joint[6:].sum(), paper[6:] / paper[6:].sum())


def test_ssklr_at_lambda_one_is_the_paper_model_and_lambda_changes_the_fit():
    X = random_grasps(160, 5)
    y_all = smooth_labels(X)
    labeled, unlabeled = np.arange(20), np.arange(20, 160)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    y = y_all[labeled]
    if len(set(y)) < 2:
        y[:2] = [1, -1]
    paper = SSKLR(n_neighbors=5).fit_indices(gram, labeled, y, unlabeled)
    same = SSKLR(n_neighbors=5, unlabeled_weight=1.0).fit_indices(gram, labeled, y, unlabeled)
    assert np.array_equal(paper.alpha_, same.alpha_)
    light = SSKLR(n_neighbors=5, unlabeled_weight=0.1).fit_indices(gram, labeled, y, unlabeled)
    assert not np.allclose(light.alpha_, paper.alpha_)
    with pytest.raises(ValueError, match="unlabeled_weight must be positive"):
        SSKLR(unlabeled_weight=0).fit_indices(gram, labeled, y, unlabeled)


def test_a_gram_at_a_bandwidth_multiplier_scales_both_bandwidths():
    X = random_grasps(60, 2)
    base = ProjectedGram.of_hypotheses(X)
    wide = ProjectedGram.of_hypotheses(X, bandwidth_scale=2.0)
    assert wide.sigma_s == pytest.approx(2 * base.sigma_s)
    assert wide.sigma_r == pytest.approx(2 * base.sigma_r)
    assert np.array_equal(ProjectedGram.of_hypotheses(X, bandwidth_scale=1.0).points, base.points)
    with pytest.raises(ValueError, match="bandwidth_scale must be positive"):
        ProjectedGram.of_hypotheses(X, bandwidth_scale=0)


def _rows(errors, epsilons=(10.0, 1.0, 0.1)):
    return [{"epsilon": e, "mean_error": m, "std_error": 0.0} for e, m in zip(epsilons, errors)]


def test_the_choice_over_multipliers_and_its_ties():
    best, rows = best_over_bandwidths({0.5: _rows([0.3, 0.31, 0.4]), 1.0: _rows([0.35, 0.2, 0.3])})
    assert best == {"bandwidth_scale": 1.0, "epsilon": 1.0}
    assert len(rows) == 6 and rows[0]["bandwidth_scale"] == 1.0  # the paper's first
    # a plateau: the smallest epsilon that reaches the minimum
    best, _ = best_over_bandwidths({1.0: _rows([0.2, 0.2, 0.3])})
    assert best["epsilon"] == 1.0
    # equal everywhere: multiplier 1 (the paper's bandwidths) before the others
    best, _ = best_over_bandwidths({2.0: _rows([0.2, 0.2, 0.2]), 1.0: _rows([0.2, 0.2, 0.2])})
    assert best == {"bandwidth_scale": 1.0, "epsilon": 0.1}
    with pytest.raises(ValueError, match="no wider-grid selection"):
        best_over_bandwidths({})


def test_the_edge_flag_on_the_wider_grid():
    _, rows = best_over_bandwidths({0.5: _rows([0.3, 0.3, 0.3]), 1.0: _rows([0.3, 0.2, 0.3]),
                                    2.0: _rows([0.3, 0.3, 0.3])})  # fmt: skip
    assert grid_edges({"bandwidth_scale": 1.0, "epsilon": 1.0}, rows) == ""
    assert grid_edges({"bandwidth_scale": 2.0, "epsilon": 10.0}, rows) == (
        "bandwidth_scale=high; epsilon=high"
    )


def test_the_curves_take_the_choice_of_either_grid():
    assert chosen_params({"paper": {"epsilon": 0.01}}) == {"epsilon": 0.01}
    wide = {"wide": {"bandwidth_scale": 2.0, "epsilon": 10.0, "n_neighbors": 3}}
    assert chosen_params(wide) == {"epsilon": 10.0, "n_neighbors": 3}
    with pytest.raises(ValueError, match="x.json: no 'paper' or 'wide' choice"):
        chosen_params({"model": "klr"}, "x.json")


def test_the_edge_gap_says_how_much_an_edge_decides():
    # epsilon 10 (an edge) errs 0.30 with std 0.04 over 16 realizations (standard error
    # 0.01); the best inner point (epsilon 1) 0.32: the edge leads by 2 standard errors
    rows = [
        {"epsilon": 10.0, "mean_error": 0.30, "std_error": 0.04},
        {"epsilon": 1.0, "mean_error": 0.32, "std_error": 0.04},
        {"epsilon": 0.1, "mean_error": 0.35, "std_error": 0.04},
    ]
    assert edge_gap({"epsilon": 10.0}, rows, 16) == pytest.approx(2.0)
    assert edge_gap({"epsilon": 1.0}, rows, 16) == 0.0  # inside: no edge to decide
    assert np.isnan(edge_gap({"epsilon": 10.0}, rows, None))  # no count, no standard error


def test_the_landscape_figure_profiles_each_axis():
    from graspstudy.plots.grid_profile import profile

    grid = [
        {"bandwidth_scale": b, "epsilon": e, "mean_error": m, "std_error": 0.04}
        for b, e, m in ((1.0, 1.0, 0.3), (1.0, 0.1, 0.25), (0.5, 1.0, 0.2), (0.5, 0.1, 0.4))
    ]
    values, best, se = profile(grid, "epsilon", 16)
    assert values.tolist() == [0.1, 1.0] and best.tolist() == [0.25, 0.2]
    assert se.tolist() == [0.01, 0.01]
    assert len(profile(grid, "n_neighbors", 16)[0]) == 0  # KLR has no K


def _nested_part(scale, inner, params, errors):
    folds = [0, 0, 1, 1]
    return {
        "model": "klr",
        "bandwidth_scale": scale,
        "nested": {"0": params[0], "1": params[1]},
        "inner": {"0": inner[0], "1": inner[1]},
        "outer": {"fold": folds, "error": errors, "log_loss": errors, "brier": errors},
    }


def test_the_nested_choice_over_bandwidths_judges_each_fold_by_its_own_winner():
    from graspstudy.study.selection import nested_over_bandwidths

    paper = _nested_part(1.0, [0.30, 0.20], [{"epsilon": 1}, {"epsilon": 2}], [0.4, 0.4, 0.1, 0.3])
    wider = _nested_part(0.5, [0.25, 0.20], [{"epsilon": 3}, {"epsilon": 4}], [0.2, 0.0, 0.9, 0.9])
    merged = nested_over_bandwidths([wider, paper])
    # fold 0 goes to 0.5 (inner 0.25 < 0.30), fold 1 ties and goes to the paper's bandwidths
    assert merged["nested"] == {
        "0": {"bandwidth_scale": 0.5, "epsilon": 3},
        "1": {"bandwidth_scale": 1.0, "epsilon": 2},
    }
    # judged on the winners' outer folds only: 0.2, 0.0 (fold 0 at 0.5), 0.1, 0.3 (fold 1 at 1)
    assert merged["mean_error"] == pytest.approx(0.15)
    assert merged["selection_score"] == pytest.approx(0.225)
    assert merged["outer_realizations"] == 4


def test_nested_selection_on_the_wider_grid_keeps_what_the_merge_over_bandwidths_needs():
    from graspstudy.study.object_data import StudyData
    from graspstudy.study.offline import run_selection

    X = random_grasps(260, 8)
    y_all = smooth_labels(X)
    labeled = np.r_[np.flatnonzero(y_all == 1)[:24], np.flatnonzero(y_all == -1)[:24]]
    rest = np.setdiff1d(np.arange(len(X)), labeled)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    data = StudyData(gram, labeled, y_all[labeled], rest[:150], rest[150:], y_all[rest[150:]])
    protocol = {"folds": 3, "train_sets": 2, "initial": 4}
    axes = {"epsilon": [1.0, 1e-2]}
    part = run_selection(data, "klr", protocol, 1, nested=True, wide=axes, bandwidth_scale=1.0)
    assert part["bandwidth_scale"] == 1.0 and sorted(part["inner"]) == ["0", "1", "2"]
    assert len(part["outer"]["error"]) == 3 * 2 and set(part["outer"]["fold"]) == {0, 1, 2}
    plain = run_selection(data, "klr", protocol, 1, nested=True)  # the paper's grid
    assert set(plain) == {"model", "nested", "mean_error", "std_error"}
