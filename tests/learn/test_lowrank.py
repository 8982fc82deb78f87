"""The explicit low-rank option: a Nyström factor and the (SS)KLR problem in its features."""

import numpy as np
import pytest
from helpers import paddle_like_hypotheses

from graspstudy import (
    KLR,
    SSKLR,
    LowRankGram,
    ProjectedGram,
    bandwidths,
    learning_curve,
    make_realizations,
    standardize_positions,
)


@pytest.fixture(scope="module")
def paddle():
    X, y = paddle_like_hypotheses(900, seed=0)
    X = standardize_positions(X)
    rng = np.random.default_rng(0)
    labeled = np.r_[
        rng.choice(np.flatnonzero(y == 1), 15, replace=False),
        rng.choice(np.flatnonzero(y == -1), 15, replace=False),
    ]
    return X, y, labeled, np.setdiff1d(np.arange(len(X)), labeled), bandwidths(X)


def test_at_full_rank_the_factor_is_the_projected_gram_and_the_fit_exact(paddle):
    X, y, labeled, unlabeled, (sigma_s, sigma_r) = paddle
    points = X[:300]
    exact = ProjectedGram.compute(points, sigma_s, sigma_r, head_size=None)
    factor = LowRankGram.compute(points, sigma_s, sigma_r, rank=300)
    np.testing.assert_allclose(factor.features @ factor.features.T, exact.matrix, atol=1e-9)
    assert factor.trace_error < 1e-8
    l, u = labeled[labeled < 300], np.setdiff1d(np.arange(300), labeled)
    a = SSKLR(1e-3, 10, sigma_s=sigma_s, sigma_r=sigma_r).fit_indices(exact, l, y[l], u)
    b = SSKLR(1e-3, 10, sigma_s=sigma_s, sigma_r=sigma_r).fit_indices(factor, l, y[l], u)
    assert abs(a.objective_ - b.objective_) <= 1e-9 * max(1, abs(a.objective_))
    everything = np.arange(300)
    np.testing.assert_allclose(a.predict_proba(everything), b.predict_proba(everything), atol=1e-8)


def test_low_rank_converges_to_the_exact_solution_as_its_error_shrinks(paddle):
    X, y, labeled, unlabeled, (sigma_s, sigma_r) = paddle
    exact = SSKLR(1e-3, 30, sigma_s=sigma_s, sigma_r=sigma_r).fit(
        X[labeled], y[labeled], X[unlabeled]
    )
    p = exact.predict_proba(X)[:, 1]
    errors, changes = [], []
    for rank in (50, 150, 400):
        model = SSKLR(1e-3, 30, sigma_s=sigma_s, sigma_r=sigma_r, rank=rank).fit(
            X[labeled], y[labeled], X[unlabeled]
        )
        assert model.gram_.rank <= rank and model.duality_gap_ <= 1e-12 * max(
            1, abs(model.objective_)
        )
        assert set(model.gram_.landmarks) <= set(range(len(labeled), len(X)))  # unlabeled
        errors.append(model.gram_.trace_error / len(X))
        changes.append(np.abs(model.predict_proba(X)[:, 1] - p).max())
    assert errors[0] > errors[1] > errors[2]
    assert changes[0] > changes[2] and changes[2] < 0.03


def test_low_rank_curves_warm_start_and_stay_deterministic(paddle):
    X, y, labeled, unlabeled, (sigma_s, sigma_r) = paddle
    gram = LowRankGram.compute(X, sigma_s, sigma_r, rank=120, candidates=unlabeled)
    realization = make_realizations(y[labeled], 3, 1, 6, seed=0)[0]

    def curve(warm):
        return learning_curve(
            SSKLR(1e-3, 10, sigma_s=sigma_s, sigma_r=sigma_r),
            gram,
            labeled,
            y[labeled],
            realization,
            "uncertainty",
            n_added=4,
            unlabeled=unlabeled,
            warm_start=warm,
        )

    warm, cold = curve(True), curve(False)
    assert list(warm["queried"]) == list(cold["queried"])
    np.testing.assert_allclose(warm["error"], cold["error"])
    assert warm.equals(curve(True))


def test_low_rank_arguments_are_checked(paddle):
    X, y, labeled, unlabeled, (sigma_s, sigma_r) = paddle
    with pytest.raises(ValueError, match="rank must be a positive integer"):
        KLR(rank=0).fit(X[labeled], y[labeled])
    with pytest.raises(ValueError, match="solver='newton'"):
        KLR(rank=10, solver="clarabel").fit(X[labeled], y[labeled])
    gram = ProjectedGram.compute(X[:100], sigma_s, sigma_r)
    with pytest.raises(ValueError, match="pass a LowRankGram"):
        KLR(rank=10, sigma_s=sigma_s, sigma_r=sigma_r).fit_indices(
            gram, np.arange(10), np.r_[np.ones(5), -np.ones(5)]
        )
