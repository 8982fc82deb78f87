import numpy as np
import pandas as pd
import pytest
from helpers import random_grasps, smooth_labels

from graspstudy import KLR, SSKLR, ProjectedGram, bandwidths
from graspstudy.learn.metrics import (
    balanced_error,
    binary_entropy,
    brier_score,
    cross_entropy_perplexity,
    error_rate,
    perplexity,
)
from graspstudy.learn.query import random_sampling, uncertainty_sampling
from graspstudy.study.curves import learning_curve
from graspstudy.study.dataset import make_realizations
from graspstudy.study.selection import paper_grid, select_model, select_model_nested


def _balanced_labels(n=200, seed=0):
    return np.random.default_rng(seed).permutation(np.r_[np.ones(n // 2), -np.ones(n // 2)])


def test_realizations_are_balanced_disjoint_and_deterministic():
    y = _balanced_labels()
    realizations = make_realizations(y, seed=3)
    assert len(realizations) == 20
    validations = {r.fold: r.validation for r in realizations}
    assert sorted(np.concatenate(list(validations.values()))) == list(range(200))
    for r in realizations:
        assert r.fold == r.number // 5
        assert len(r.validation) == 50 and y[r.validation].sum() == 0
        assert len(r.initial) == 10 and y[r.initial].sum() == 0
        assert len(r.pool) == 140
        parts = np.concatenate([r.validation, r.initial, r.pool])
        assert len(np.unique(parts)) == 200
    again = make_realizations(y, seed=3)
    assert all(
        (a.initial == b.initial).all() and (a.pool == b.pool).all()
        for a, b in zip(realizations, again)
    )
    other = make_realizations(y, seed=4)
    assert any((a.initial != b.initial).any() for a, b in zip(realizations, other))


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"n_folds": 3}, "does not divide"),
        ({"n_initial": 7}, "must be even"),
        ({"n_train_sets": 0}, "n_train_sets must be a positive integer"),
    ],
)
def test_bad_protocol_parameters_raise(kwargs, message):
    with pytest.raises(ValueError, match=message):
        make_realizations(_balanced_labels(), **kwargs)


def test_unbalanced_labeled_set_raises():
    with pytest.raises(ValueError, match="balanced"):
        make_realizations(np.r_[np.ones(120), -np.ones(80)])


class _FixedModel:
    def __init__(self, p):
        self.p = np.asarray(p)

    def predict_proba(self, X):
        return np.column_stack([1 - self.p[X], self.p[X]])


def test_uncertainty_sampling_takes_the_maximum_entropy_point_ties_lower():
    model = _FixedModel([0.9, 0.2, 0.55, 0.45, 0.99])
    assert uncertainty_sampling(model, np.arange(5)) == 2
    assert uncertainty_sampling(_FixedModel([0.9, 0.3, 0.7]), np.arange(3)) == 1
    with pytest.raises(ValueError, match="empty"):
        uncertainty_sampling(model, np.arange(0))
    rng = np.random.default_rng(0)
    assert 0 <= random_sampling(rng, np.arange(5)) < 5


def test_metrics():
    proba = np.array([[0.9, 0.1], [0.2, 0.8], [0.5, 0.5], [0.3, 0.7]])
    y = np.array([-1, 1, 1, -1])
    assert error_rate(y, proba) == pytest.approx(0.5)  # the tie counts as -1
    H = binary_entropy(proba)
    assert H[2] == pytest.approx(1.0)
    assert perplexity(proba) == pytest.approx(2 ** H.mean())
    assert perplexity(np.array([[0.5, 0.5]])) == pytest.approx(2.0)
    assert perplexity(np.array([[0.0, 1.0]])) == pytest.approx(1.0)
    expected = 2 ** -np.mean(np.log2([0.9, 0.8, 0.5, 0.3]))
    assert cross_entropy_perplexity(y, proba) == pytest.approx(expected)
    assert cross_entropy_perplexity([1], [[1.0, 0.0]]) == np.inf  # confidently wrong
    # predictions -1, +1, -1 (tie), +1: successes 1 of 2 right, failures 1 of 2 right
    assert balanced_error(y, proba) == pytest.approx(0.5)
    rare = np.array([-1, -1, -1, 1])  # always "failure": error 1/4, balanced error 1/2
    assert error_rate(rare, [[0.9, 0.1]] * 4) == pytest.approx(0.25)
    assert balanced_error(rare, [[0.9, 0.1]] * 4) == pytest.approx(0.5)
    assert brier_score(y, proba) == pytest.approx(np.mean([0.01, 0.04, 0.25, 0.49]))


@pytest.fixture(scope="module")
def study_problem():
    X = random_grasps(700, 21)
    y_all = smooth_labels(X)
    positives, negatives = np.flatnonzero(y_all == 1)[:60], np.flatnonzero(y_all == -1)[:60]
    labeled = np.sort(np.r_[positives, negatives])
    unlabeled = np.setdiff1d(np.arange(len(X)), labeled)[:400]
    sigma_s, sigma_r = bandwidths(X)
    gram = ProjectedGram.compute(X, sigma_s, sigma_r)
    return gram, labeled, y_all[labeled], unlabeled


@pytest.mark.parametrize("strategy", ["uncertainty", "random"])
def test_learning_curve_steps(study_problem, strategy):
    gram, labeled, y, unlabeled = study_problem
    realization = make_realizations(y, n_train_sets=1)[0]
    candidates = labeled[realization.pool]
    entropies = []  # after each fit: the entropy of every initial pool point

    def record(step, model):
        entropies.append(
            dict(zip(candidates.tolist(), binary_entropy(model.predict_proba(candidates))))
        )

    curve = learning_curve(
        SSKLR(1e-3, 10),
        gram,
        labeled,
        y,
        realization,
        strategy,
        n_added=8,
        unlabeled=unlabeled,
        on_step=record,
    )
    assert list(curve["step"]) == list(range(9))
    assert list(curve["n_labeled"]) == list(range(10, 19))
    queried = curve["queried"].to_numpy()
    assert queried[0] == -1 and len(set(queried[1:])) == 8
    assert set(queried[1:]) <= set(candidates)
    assert ((curve["error"] >= 0) & (curve["error"] <= 1)).all()
    assert ((curve["perplexity"] >= 1) & (curve["perplexity"] <= 2)).all()
    if strategy == "uncertainty":
        remaining = set(candidates.tolist())
        for step in range(1, 9):
            before = {k: v for k, v in entropies[step - 1].items() if k in remaining}
            assert queried[step] == max(sorted(before), key=lambda k: before[k])
            remaining.discard(queried[step])


def test_a_random_curve_recorded_at_some_steps_equals_those_rows_of_the_full_one(study_problem):
    from graspstudy.learn.spreading import JointLabelSpreading

    gram, labeled, y, unlabeled = study_problem
    realization = make_realizations(y, n_train_sets=1)[0]
    args = (gram, labeled, y, realization, "random", 6, unlabeled)
    full = learning_curve(JointLabelSpreading(), *args)
    some = learning_curve(JointLabelSpreading(), *args, record_steps=[0, 4, 6])
    pd.testing.assert_frame_equal(
        some.reset_index(drop=True), full[full["step"].isin([0, 4, 6])].reset_index(drop=True)
    )
    with pytest.raises(ValueError, match="record_steps needs random sampling"):
        learning_curve(
            JointLabelSpreading(), *args[:4], "uncertainty", 6, unlabeled, record_steps=[0]
        )


def test_learning_curve_is_deterministic_and_warm_start_exact(study_problem):
    gram, labeled, y, unlabeled = study_problem
    realization = make_realizations(y, n_train_sets=1)[1]

    def run(warm):
        return learning_curve(
            KLR(1e-2), gram, labeled, y, realization, "random", n_added=5, seed=7, warm_start=warm
        )

    a, b, cold = run(True), run(True), run(False)
    assert a.equals(b)
    np.testing.assert_array_equal(a["queried"], cold["queried"])
    np.testing.assert_allclose(a["perplexity"], cold["perplexity"], rtol=1e-8)


def test_model_selection_picks_the_lowest_mean_error(study_problem):
    gram, labeled, y, unlabeled = study_problem
    realizations = make_realizations(y, n_train_sets=2)
    grid = paper_grid(semi_supervised=True)
    assert len(grid) == 12
    best, table = select_model(
        lambda **p: SSKLR(**p), grid[:4], gram, labeled, y, realizations, unlabeled
    )
    assert len(table) == 4
    # the expected choice, computed independently: every grid point fit cold on every
    # realization's initial set, judged on its validation fold
    expected = []
    for params in grid[:4]:
        errors = []
        for r in realizations:
            model = SSKLR(**params).fit_indices(gram, labeled[r.initial], y[r.initial], unlabeled)
            predicted = model.predict(labeled[r.validation])
            errors.append(np.mean(predicted != y[r.validation]))
        expected.append(np.mean(errors))
    np.testing.assert_allclose(table["mean_error"], expected, atol=1e-12)
    assert best == grid[min(range(4), key=lambda i: (expected[i], i))]


def test_nested_selection_never_sees_the_outer_fold(study_problem, monkeypatch):
    gram, labeled, y, unlabeled = study_problem
    outer = {r.fold: set(labeled[r.validation]) for r in make_realizations(y, n_train_sets=1)}
    seen = []
    import graspstudy.study.selection as selection

    original = selection.grid_scores

    def spy(make_model, grid, gram_, labeled_, y_, realizations, *rest):
        seen.extend(
            set(labeled_[np.r_[r.validation, r.initial, r.pool]].tolist()) for r in realizations
        )
        return original(make_model, grid, gram_, labeled_, y_, realizations, *rest)

    monkeypatch.setattr(selection, "grid_scores", spy)
    chosen = select_model_nested(
        lambda **p: KLR(**p), paper_grid(False), gram, labeled, y, n_train_sets=1
    )
    assert sorted(chosen) == [0, 1, 2, 3]
    assert len(seen) == 4 * 3  # each outer fold's three inner realizations, fold by fold
    for k, points in enumerate(seen):
        assert not points & outer[k // 3]
        assert len(points) == 45 * 2  # all of the other three folds, nothing of this one


def test_smaller_unlabeled_sets_are_nested_and_change_nothing_else():
    from graspstudy.study.object_data import StudyData

    data = StudyData(
        gram=None,
        labeled=np.arange(10),
        labels=np.r_[np.ones(5), -np.ones(5)],
        unlabeled=np.arange(100, 400),
        test=np.arange(10, 20),
        test_labels=np.ones(10),
    )
    small, medium = data.with_unlabeled(50, seed=3), data.with_unlabeled(120, seed=3)
    assert len(small.unlabeled) == 50 and set(small.unlabeled) <= set(medium.unlabeled)
    assert set(medium.unlabeled) <= set(data.unlabeled)
    assert small.labeled is data.labeled and small.test is data.test
    with pytest.raises(ValueError, match="outside 1..300"):
        data.with_unlabeled(301, seed=3)


def test_curves_on_clarabel_match_the_fast_solver():
    """`study.solver: clarabel` runs every step on cvxpy/Clarabel: the same curves."""
    from helpers import random_grasps, smooth_labels

    from graspstudy import ProjectedGram, bandwidths
    from graspstudy.study.object_data import StudyData
    from graspstudy.study.offline import run_curves
    from graspstudy.study.solver_check import clarabel_estimate

    X = random_grasps(70, seed=4, spread=0.6)
    y = smooth_labels(X)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    labeled = np.r_[np.flatnonzero(y == 1)[:6], np.flatnonzero(y == -1)[:6]]
    data = StudyData(
        gram,
        labeled,
        y[labeled],
        np.setdiff1d(np.arange(70), labeled)[:40],
        np.zeros(0, dtype=int),
        np.zeros(0, dtype=int),
    )
    protocol = {"folds": 3, "train_sets": 1, "initial": 4, "added": 3}
    params = {"epsilon": 1e-2, "n_neighbors": 5}
    fast, convex = (
        run_curves(data, "ssklr", "uncertainty", params, protocol, 0, [0, 1], solver=solver)
        for solver in ("newton", "clarabel")
    )
    assert fast["queried"].tolist() == convex["queried"].tolist()
    np.testing.assert_allclose(fast["perplexity"], convex["perplexity"], atol=1e-4)
    assert clarabel_estimate(4060, 1) > 40 * 60 > clarabel_estimate(1060, 100)


def test_a_density_curve_queries_the_information_density_pick(study_problem):
    from graspstudy.learn.query import representativeness

    gram, labeled, y, unlabeled = study_problem
    realization = make_realizations(y, n_train_sets=1)[0]
    density = representativeness(gram.block(labeled, unlabeled))
    candidates = labeled[realization.pool]
    scores = []  # after each fit: entropy x density of every initial pool point

    def record(step, model):
        weight = np.maximum(density[realization.pool], 0) ** 2.0
        scores.append(
            dict(zip(candidates.tolist(), binary_entropy(model.predict_proba(candidates)) * weight))
        )

    run = dict(n_added=6, unlabeled=unlabeled)
    curve = learning_curve(
        KLR(1e-3),
        gram,
        labeled,
        y,
        realization,
        "density",
        **run,
        on_step=record,
        density=density,
        beta=2.0,
    )
    queried = curve["queried"].to_numpy()
    remaining = set(candidates.tolist())
    for step in range(1, 7):
        before = {k: v for k, v in scores[step - 1].items() if k in remaining}
        assert queried[step] == max(sorted(before), key=lambda k: before[k])
        remaining.discard(queried[step])
    # beta 0: uncertainty sampling, query for query
    flat = learning_curve(
        KLR(1e-3), gram, labeled, y, realization, "density", **run, density=density, beta=0.0
    )
    plain = learning_curve(KLR(1e-3), gram, labeled, y, realization, "uncertainty", **run)
    assert flat["queried"].tolist() == plain["queried"].tolist()
    with pytest.raises(ValueError, match="one density per labeled grasp"):
        learning_curve(KLR(1e-3), gram, labeled, y, realization, "density", **run)


def test_batch_curves_query_b_distinct_grasps_and_reduce_to_single_queries(study_problem):
    gram, labeled, y, unlabeled = study_problem
    realization = make_realizations(y, n_train_sets=1)[0]
    run = dict(n_added=10, unlabeled=unlabeled, kernel=gram.matrix)
    single = {
        s: learning_curve(KLR(1e-3), gram, labeled, y, realization, s, **run)
        for s in ("random", "uncertainty")
    }
    trained = {}

    def keep(step, model):
        trained[step] = np.sort(model.train_indices_)

    for strategy in ("random", "uncertainty", "diverse"):
        trained.clear()
        batch = learning_curve(
            KLR(1e-3), gram, labeled, y, realization, strategy, **run, batch_size=5, on_step=keep
        )
        assert batch["step"].tolist() == [0, 5, 10] and batch["round"].tolist() == [0, 1, 2]
        assert batch["n_labeled"].tolist() == [10, 15, 20]
        # each round adds 5 new, distinct grasps of the pool
        assert len(trained[10]) == len(set(trained[10].tolist())) == 20
        assert set(trained[5]) < set(trained[10])
        assert set(trained[10]) - set(trained[0]) <= set(labeled[realization.pool].tolist())
    # random batches are random single queries refit every 5: the same rows at those steps
    random5 = learning_curve(
        KLR(1e-3), gram, labeled, y, realization, "random", **run, batch_size=5
    )
    at = single["random"].set_index("step").loc[[0, 5, 10]]
    np.testing.assert_allclose(random5["error"], at["error"])
    # (the same optimum from other warm starts: equal to the solver's tolerance)
    np.testing.assert_allclose(random5["perplexity"], at["perplexity"], rtol=1e-6)
    # size 1: the diverse batch is uncertainty sampling, query for query
    diverse1 = learning_curve(KLR(1e-3), gram, labeled, y, realization, "diverse", **run)
    assert diverse1["queried"].tolist() == single["uncertainty"]["queried"].tolist()
    with pytest.raises(ValueError, match="whole number of batches"):
        learning_curve(KLR(1e-3), gram, labeled, y, realization, "random", **run, batch_size=3)


def test_curves_record_the_queried_kernel_and_the_stop_sets_agreement(study_problem):
    gram, labeled, y, unlabeled = study_problem
    realization = make_realizations(y, n_train_sets=1)[0]
    curve = learning_curve(
        KLR(1e-3),
        gram,
        labeled,
        y,
        realization,
        "uncertainty",
        n_added=4,
        unlabeled=unlabeled,
        kernel=gram.matrix,
        stop=unlabeled,
    )
    # the largest kernel value of each queried grasp to the training set before it
    train = list(labeled[realization.initial])
    for step in range(1, 5):
        queried = int(curve.loc[step, "queried"])
        assert curve.loc[step, "queried_kernel"] == pytest.approx(gram.matrix[queried, train].max())
        train.append(queried)
    assert np.isnan(curve.loc[0, "stop_kappa"]) and np.isnan(curve.loc[0, "queried_kernel"])
    kappas = curve["stop_kappa"].to_numpy()[1:]
    assert ((-1 <= kappas) & (kappas <= 1)).all()


def test_log_loss_selection_passes_over_the_coin_flip_plateau(study_problem):
    # a huge epsilon leaves every probability at 1/2 + tiny: its signs win on 0-1 error
    # here, but its log loss is ln 2 and its Brier score 1/4; a proper score chooses a fit
    gram, labeled, y, unlabeled = study_problem
    realizations = make_realizations(y, n_train_sets=2)
    grid = [{"epsilon": 1e3}, {"epsilon": 1e-2}, {"epsilon": 1e-5}]
    make = lambda **p: KLR(**p)  # noqa: E731
    by_error, table = select_model(make, grid, gram, labeled, y, realizations)
    assert by_error == {"epsilon": 1e3}
    plateau = table.iloc[0]
    assert plateau["mean_log_loss"] == pytest.approx(np.log(2), abs=1e-4)
    assert plateau["mean_brier"] == pytest.approx(0.25, abs=1e-4)
    for score in ("log_loss", "brier"):
        best, _ = select_model(make, grid, gram, labeled, y, realizations, by=score)
        assert best == {"epsilon": 1e-2}
        assert table[f"mean_{score}"].min() < plateau[f"mean_{score}"]
    with pytest.raises(ValueError, match="selection score must be one of"):
        select_model(make, grid, gram, labeled, y, realizations, by="auc")
