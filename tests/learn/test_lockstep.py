"""Fits in lockstep (graspstudy.learn.lockstep) give the answers of fits one at a time."""

import numpy as np
import pytest
from helpers import random_grasps, smooth_labels

from graspstudy import SSKLR, ProjectedGram, bandwidths
from graspstudy.learn import solvers
from graspstudy.learn.lockstep import SharedUnlabeled, fit_many, in_lockstep
from graspstudy.study.curves import learning_curve, learning_curves
from graspstudy.study.dataset import make_realizations
from graspstudy.study.selection import select_model


@pytest.fixture
def problem(monkeypatch):
    """200 unlabeled grasps, a labeled set of 40, a test set of 60; conjugate gradients
    from 100 points on also for fits one at a time, so that they take the same path."""
    monkeypatch.setattr(solvers, "DIRECT_SIZE", 100)
    X = random_grasps(300, seed=3)
    y = smooth_labels(X)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    positives, negatives = np.flatnonzero(y == 1), np.flatnonzero(y == -1)
    labeled = np.sort(np.r_[positives[:20], negatives[:20]])
    rest = np.setdiff1d(np.arange(300), labeled)
    unlabeled, test = rest[:200], rest[200:]
    return gram, y, labeled, unlabeled, test


def test_products_are_the_blocks_of_the_gram(problem):
    gram, y, labeled, unlabeled, test = problem
    shared = SharedUnlabeled(gram, unlabeled, labeled, test)
    rng = np.random.default_rng(0)
    trains = [np.r_[unlabeled, labeled[:5]], np.r_[unlabeled[10:], labeled[[7, 2, 30]]]]
    batch = [(i, rng.normal(size=len(t))) for i, t in enumerate(trains)]
    positions = [shared.positions(t) for t in trains]
    for (i, x), product in zip(batch, shared.products("double", batch, positions)):
        np.testing.assert_allclose(
            product, gram.matrix[np.ix_(trains[i], trains[i])] @ x, atol=1e-12
        )
    with pytest.raises(ValueError, match="is not in the unlabeled set"):
        shared.positions(labeled[:1], within="U")


def test_fits_in_lockstep_equal_fits_one_at_a_time(problem):
    gram, y, labeled, unlabeled, test = problem
    shared = SharedUnlabeled(gram, unlabeled, labeled, test)
    assert in_lockstep(SSKLR(), unlabeled) and not in_lockstep(SSKLR(solver="clarabel"), unlabeled)
    sets = [labeled[:n] for n in (6, 12, 40)]
    params = [
        dict(epsilon=1e-2, n_neighbors=10),
        dict(epsilon=1e-3, n_neighbors=30),
        dict(epsilon=1e-4, n_neighbors=50),
    ]
    alone = [SSKLR(**p).fit_indices(gram, s, y[s], unlabeled) for p, s in zip(params, sets)]
    together = fit_many([SSKLR(**p) for p in params], shared, [(s, y[s]) for s in sets])
    everything = np.r_[labeled, unlabeled, test]
    at = shared.rows_at(everything)
    for a, b, p in zip(alone, together, shared.proba(together)):
        assert b.n_iter_ == a.n_iter_
        np.testing.assert_array_equal(b.soft_joint_, a.soft_joint_)  # the same soft labels
        assert b.objective_ == pytest.approx(a.objective_, rel=1e-12)
        np.testing.assert_allclose(p[at], a.predict_proba(everything)[:, 1], atol=1e-9)
        np.testing.assert_allclose(
            b.predict_proba(everything), a.predict_proba(everything), atol=1e-9
        )


def test_fits_on_their_own_pools_equal_fits_one_at_a_time(problem):
    gram, y, labeled, unlabeled, test = problem
    shared = SharedUnlabeled(gram, unlabeled, labeled, test)
    # on-policy: queried grasps leave the pool and join the labeled set
    trains = [np.r_[labeled[:10], unlabeled[[3, 40]]], np.r_[labeled[10:20], unlabeled[[7]]]]
    pools = [np.setdiff1d(unlabeled, t) for t in trains]
    alone = [SSKLR(1e-3, 20).fit_indices(gram, t, y[t], u) for t, u in zip(trains, pools)]
    together = fit_many(
        [SSKLR(1e-3, 20), SSKLR(1e-3, 20)], shared, [(t, y[t]) for t in trains], unlabeled=pools
    )
    for a, b in zip(alone, together):
        np.testing.assert_array_equal(b.train_indices_, a.train_indices_)
        np.testing.assert_allclose(b.alpha_, a.alpha_, rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(b.predict_proba(test), a.predict_proba(test), atol=1e-9)


def test_curves_in_lockstep_query_the_same_grasps(problem):
    gram, y, labeled, unlabeled, test = problem
    shared = SharedUnlabeled(gram, unlabeled, labeled, test)
    # two realizations (folds) under two strategies: four curves in one lockstep
    realizations = make_realizations(y[labeled], n_folds=2, n_train_sets=1, n_initial=4, seed=1)
    pairs = [(r, s) for r in realizations for s in ("random", "uncertainty")]
    together = learning_curves(
        lambda: SSKLR(1e-3, 20),
        gram,
        labeled,
        y[labeled],
        pairs,
        8,
        5,
        unlabeled,
        test=(test, y[test]),
        shared=shared,
    )
    for (r, strategy), table in zip(pairs, together):
        alone = learning_curve(
            SSKLR(1e-3, 20),
            gram,
            labeled,
            y[labeled],
            r,
            strategy,
            8,
            unlabeled,
            seed=5,
            test=(test, y[test]),
        )
        np.testing.assert_array_equal(table["queried"], alone["queried"])
        np.testing.assert_array_equal(table["error"], alone["error"])
        np.testing.assert_allclose(table["test_perplexity"], alone["test_perplexity"], atol=1e-9)


def test_random_curves_recorded_at_checkpoints_are_those_rows_of_the_full_curves(problem):
    gram, y, labeled, unlabeled, test = problem
    shared = SharedUnlabeled(gram, unlabeled, labeled, test)
    realizations = make_realizations(y[labeled], n_folds=2, n_train_sets=1, n_initial=4, seed=1)
    pairs = [(r, "random") for r in realizations]  # two curves in one lockstep
    args = (gram, labeled, y[labeled], pairs, 8, 5, unlabeled, (test, y[test]))
    full = learning_curves(lambda: SSKLR(1e-3, 20), *args, shared=shared)
    some = learning_curves(lambda: SSKLR(1e-3, 20), *args, record_steps=[0, 5, 8], shared=shared)
    for a, b in zip(full, some):
        a = a[a["step"].isin([0, 5, 8])].reset_index(drop=True)
        np.testing.assert_array_equal(b["queried"], a["queried"])  # the same random grasps
        np.testing.assert_array_equal(b["error"], a["error"])
        # the same optimum, reached from another warm start
        np.testing.assert_allclose(b["test_perplexity"], a["test_perplexity"], atol=1e-6)
    with pytest.raises(ValueError, match="record_steps needs random sampling"):
        learning_curves(
            lambda: SSKLR(1e-3, 20),
            gram,
            labeled,
            y[labeled],
            [(realizations[0], "uncertainty")],
            8,
            5,
            unlabeled,
            record_steps=[0],
            shared=shared,
        )


def test_selection_in_lockstep_chooses_as_one_at_a_time(problem):
    gram, y, labeled, unlabeled, test = problem
    shared = SharedUnlabeled(gram, unlabeled, labeled, test)
    realizations = make_realizations(y[labeled], n_folds=2, n_train_sets=2, n_initial=6, seed=2)
    grid = [dict(n_neighbors=k, epsilon=e) for k in (10, 30) for e in (1e-2, 1e-3)]
    make = lambda **p: SSKLR(**p)  # noqa: E731
    best, table = select_model(make, grid, gram, labeled, y[labeled], realizations, unlabeled)
    best_shared, table_shared = select_model(
        make, grid, gram, labeled, y[labeled], realizations, unlabeled, shared
    )
    assert best_shared == best
    np.testing.assert_array_equal(table_shared["mean_error"], table["mean_error"])
