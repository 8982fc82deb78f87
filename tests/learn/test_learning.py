import numpy as np
import pytest
from helpers import random_grasps, smooth_labels

from graspstudy import KLR, SSKLR, ProjectedGram, bandwidths, joint_kernel, soft_labels
from graspstudy.learn import solvers


def _problem(l, u, seed=0):
    X = random_grasps(l + u, seed)
    y = smooth_labels(X)
    order = np.r_[np.flatnonzero(y == 1)[: l // 2], np.flatnonzero(y == -1)[: l - l // 2]]
    rest = np.setdiff1d(np.arange(l + u), order)
    return X[order], y[order], X[rest]


def test_soft_joint_sums_to_one_and_puts_kernel_mass_on_neighbours():
    rng = np.random.default_rng(0)
    K_ul = rng.uniform(0.1, 0.9, size=(40, 6))
    y = np.array([1, 1, 1, -1, -1, -1])
    joint = soft_labels(K_ul, y, n_neighbors=5)
    assert joint.shape == (46, 2)
    assert joint.sum() == pytest.approx(1.0)
    Z = 6 + np.sort(K_ul, axis=0)[-5:].sum()
    np.testing.assert_allclose(joint[np.arange(6), (y == 1).astype(int)], 1 / Z)
    # each labeled point spreads over exactly its 5 nearest unlabeled points
    for k in range(6):
        nearest = np.argsort(-K_ul[:, k])[:5]
        column = int(y[k] == 1)
        assert (joint[6 + nearest, column] > 0).all()
    assert (joint[6:] > 0).any(axis=1).sum() <= 30


def test_soft_labels_break_ties_by_lower_index():
    K_ul = np.full((10, 1), 0.5)
    joint = soft_labels(K_ul, np.array([1]), n_neighbors=3)
    assert np.flatnonzero(joint[1:, 1]).tolist() == [0, 1, 2]


def test_a_point_in_several_neighbourhoods_collects_from_all():
    K_ul = np.array([[0.9, 0.8], [0.1, 0.2]])
    joint = soft_labels(K_ul, np.array([1, -1]), n_neighbors=1)
    Z = 2 + 0.9 + 0.8
    np.testing.assert_allclose(joint[2], [0.8 / Z, 0.9 / Z])
    np.testing.assert_allclose(joint[3], [0, 0])


def test_ssklr_without_unlabeled_points_equals_klr():
    X, y, _ = _problem(30, 0)
    sigma_s, sigma_r = bandwidths(X)
    klr = KLR(1e-3, sigma_s, sigma_r).fit(X, y)
    with pytest.warns(UserWarning, match="n_neighbors=20 exceeds the 0 unlabeled"):
        ssklr = SSKLR(1e-3, 20, sigma_s, sigma_r).fit(X, y, np.empty((0, 7)))
    test = random_grasps(50, 99)
    assert ssklr.objective_ == pytest.approx(klr.objective_, abs=1e-12)
    np.testing.assert_allclose(ssklr.alpha_, klr.alpha_, atol=1e-9)
    np.testing.assert_allclose(ssklr.predict_proba(test), klr.predict_proba(test), atol=1e-10)


def test_gradient_of_R_matches_finite_differences():
    X, y, U = _problem(12, 30, seed=1)
    rows = np.vstack([X, U])
    sigma_s, sigma_r = bandwidths(rows)
    K = ProjectedGram.compute(rows, sigma_s, sigma_r).matrix
    c = soft_labels(joint_kernel(U, X, sigma_s, sigma_r), y, 10) @ [-1, 1]
    epsilon = 1e-2
    rng = np.random.default_rng(2)
    alpha = rng.normal(size=len(c))

    def R(a):
        s = K @ a
        return solvers.objective(c, s, a @ s, epsilon)

    analytic = K @ solvers.gradient_residual(c, K @ alpha, alpha, epsilon)
    h = 1e-6
    numeric = np.array([(R(alpha + h * e) - R(alpha - h * e)) / (2 * h) for e in np.eye(len(c))])
    np.testing.assert_allclose(analytic, numeric, rtol=1e-5, atol=1e-8)


@pytest.mark.parametrize(
    "l, u, epsilon, n_neighbors",
    [
        (40, 0, 1e-2, 0),
        (20, 180, 1e-3, 30),
        (60, 440, 1e-4, 50),
        (10, 490, 1e-3, 10),
    ],
)
def test_newton_and_clarabel_agree(l, u, epsilon, n_neighbors):
    X, y, U = _problem(l, u, seed=l + u)
    sigma_s, sigma_r = bandwidths(np.vstack([X, U]))
    test = random_grasps(200, 7)
    models = {}
    for solver in ("newton", "clarabel"):
        model = SSKLR(epsilon, n_neighbors, sigma_s, sigma_r, solver=solver)
        models[solver] = model.fit(X, y, U)
    R_newton, R_clarabel = models["newton"].objective_, models["clarabel"].objective_
    assert abs(R_newton - R_clarabel) <= 1e-6 * max(1.0, abs(R_newton))
    assert models["newton"].duality_gap_ <= 1e-9 * max(1.0, abs(R_newton))
    for points in (X, U if len(U) else X, test):
        np.testing.assert_allclose(
            models["newton"].predict_proba(points),
            models["clarabel"].predict_proba(points),
            atol=1e-4,
        )


def test_preconditioned_newton_matches_the_direct_solve(monkeypatch):
    X, y, U = _problem(40, 1400, seed=3)
    rows = np.vstack([X, U])
    sigma_s, sigma_r = bandwidths(rows)
    gram = ProjectedGram.compute(rows, sigma_s, sigma_r)
    labeled, unlabeled = np.arange(40), np.arange(40, len(rows))
    fits = {}
    for direct_size in (10**6, 100):  # direct Cholesky, then conjugate gradients
        monkeypatch.setattr(solvers, "DIRECT_SIZE", direct_size)
        fits[direct_size] = SSKLR(1e-4, 30).fit_indices(gram, labeled, y, unlabeled)
    a, b = fits.values()
    assert a.objective_ == pytest.approx(b.objective_, rel=1e-10)
    np.testing.assert_allclose(a.predict_proba(unlabeled), b.predict_proba(unlabeled), atol=1e-7)


def test_fit_on_a_gram_equals_fit_on_rows_and_warm_start_is_exact():
    X, y, U = _problem(20, 200, seed=4)
    rows = np.vstack([X, U])
    sigma_s, sigma_r = bandwidths(rows)
    on_rows = SSKLR(1e-3, 20, sigma_s, sigma_r).fit(X, y, U)
    gram = ProjectedGram.compute(rows, sigma_s, sigma_r)
    labeled, unlabeled = np.arange(20), np.arange(20, 220)
    on_gram = SSKLR(1e-3, 20).fit_indices(gram, labeled, y, unlabeled)
    assert on_gram.objective_ == pytest.approx(on_rows.objective_, rel=1e-10)
    np.testing.assert_allclose(on_gram.predict_proba(labeled), on_rows.predict_proba(X), atol=1e-8)
    smaller = SSKLR(1e-3, 20).fit_indices(gram, labeled[:-2], y[:-2], unlabeled)
    warm = SSKLR(1e-3, 20).fit_indices(gram, labeled, y, unlabeled, warm_start=smaller)
    assert warm.objective_ == pytest.approx(on_gram.objective_, rel=1e-10)


def test_model_learns_a_smooth_rule():
    X, y, U = _problem(60, 400, seed=5)
    model = SSKLR(1e-3, 30).fit(X, y, U)
    test = random_grasps(400, 11)
    accuracy = np.mean(model.predict(test) == smooth_labels(test))
    assert accuracy > 0.7
    proba = model.predict_proba(test)
    np.testing.assert_allclose(proba.sum(axis=1), 1)
    np.testing.assert_array_equal(model.classes_, [-1, 1])
    np.testing.assert_array_equal(
        model.predict(test), np.where(model.decision_function(test) > 0, 1, -1)
    )


def test_deterministic():
    X, y, U = _problem(20, 100, seed=6)
    a = SSKLR(1e-3, 10).fit(X, y, U)
    b = SSKLR(1e-3, 10).fit(X, y, U)
    np.testing.assert_array_equal(a.alpha_, b.alpha_)


def test_self_training_adds_confident_pseudo_labels_and_still_learns():
    from graspstudy import SelfTrainingKLR

    X, y, U = _problem(20, 300, seed=8)
    rows = np.vstack([X, U])
    gram = ProjectedGram.compute(rows, *bandwidths(rows))
    labeled, unlabeled = np.arange(20), np.arange(20, 320)
    model = SelfTrainingKLR(1e-3, rounds=3, per_round=5).fit_indices(gram, labeled, y, unlabeled)
    assert model.pseudo_labeled_ == 30  # 3 rounds x 5 per class
    assert len(model.train_indices_) == 50
    truth = smooth_labels(U)
    assert np.mean(model.predict(unlabeled) == truth) > 0.6


def _consistent_R(K, joint_rows, alpha, epsilon):
    """Eq. (3) with the marginal of p_j, written out: sum_i m_i [t_i s_i - log 2cosh s_i]
    - epsilon alpha' K alpha, t_i = (p_j(+1) - p_j(-1)) / m_i."""
    s = K @ alpha
    mass = joint_rows.sum(axis=1)
    held = mass > 0
    target = (joint_rows[held, 1] - joint_rows[held, 0]) / mass[held]
    fit = mass[held] @ (target * s[held] - np.logaddexp(s[held], -s[held]))
    return fit - epsilon * alpha @ s


def test_consistent_marginal_optimizes_the_weighted_soft_label_likelihood():
    X, y, U = _problem(12, 60, seed=5)
    rows = np.vstack([X, U])
    sigma_s, sigma_r = bandwidths(rows)
    gram = ProjectedGram.compute(rows, sigma_s, sigma_r)
    labeled, unlabeled = np.arange(12), np.arange(12, 72)
    models = {
        solver: SSKLR(1e-2, 5, marginal="consistent", solver=solver).fit_indices(
            gram, labeled, y, unlabeled
        )
        for solver in ("newton", "clarabel")
    }
    model = models["newton"]
    K = gram.block(model.train_indices_)
    joint = model.soft_joint_  # labeled rows first; the training rows are unlabeled first
    joint_rows = np.vstack([joint[12:], joint[:12]])
    R = _consistent_R(K, joint_rows, model.alpha_, 1e-2)
    assert model.objective_ == pytest.approx(R, rel=1e-12)
    # grasps without a soft label carry no mass: their alpha is zero at the optimum
    np.testing.assert_allclose(model.alpha_[joint_rows.sum(axis=1) == 0], 0, atol=1e-12)
    # the certified optimum: Clarabel on the same problem, no direction ascends
    assert models["clarabel"].objective_ == pytest.approx(R, rel=1e-6)
    rng = np.random.default_rng(0)
    for _ in range(5):
        d = rng.normal(size=len(model.alpha_))
        assert _consistent_R(K, joint_rows, model.alpha_ + 1e-4 * d, 1e-2) < R
    # and it differs from the paper's reading, which puts 1/n on every grasp
    paper = SSKLR(1e-2, 5).fit_indices(gram, labeled, y, unlabeled)
    assert np.abs(paper.predict_proba(unlabeled) - model.predict_proba(unlabeled)).max() > 1e-3


def test_consistent_marginal_in_lockstep_and_at_low_rank_solves_the_same_problem():
    from graspstudy.learn.lockstep import SharedUnlabeled, fit_many

    X, y, U = _problem(10, 400, seed=6)
    rows = np.vstack([X, U])
    sigma_s, sigma_r = bandwidths(rows)
    gram = ProjectedGram.compute(rows, sigma_s, sigma_r)
    labeled, unlabeled = np.arange(10), np.arange(10, 410)
    alone = SSKLR(1e-3, 30, marginal="consistent").fit_indices(gram, labeled, y, unlabeled)
    shared = SharedUnlabeled(gram, unlabeled, labeled)
    (together,) = fit_many([SSKLR(1e-3, 30, marginal="consistent")], shared, [(labeled, y)])
    assert together.objective_ == pytest.approx(alone.objective_, rel=1e-10)
    low = SSKLR(1e-3, 30, sigma_s, sigma_r, marginal="consistent", rank=410).fit(X, y, U)
    assert low.objective_ == pytest.approx(alone.objective_, rel=1e-6)


def test_summed_likelihood_is_the_mean_form_at_epsilon_over_l():
    X, y, U = _problem(20, 100, seed=7)
    test = random_grasps(50, 8)
    summed = KLR(1e-2, likelihood="sum").fit(X, y)
    mean = KLR(1e-2 / 20).fit(X, y)
    np.testing.assert_allclose(summed.predict_proba(test), mean.predict_proba(test), atol=1e-8)
    # objective_ is eq. (1)'s own value: l times the mean form's at epsilon / l
    assert summed.objective_ == pytest.approx(20 * mean.objective_, rel=1e-9)
    semi = SSKLR(1e-2, 10, likelihood="sum").fit(X, y, U)
    semi_mean = SSKLR(1e-2 / 20, 10).fit(X, y, U)
    np.testing.assert_allclose(semi.predict_proba(test), semi_mean.predict_proba(test), atol=1e-8)
    # eq. (1) as printed regularizes less than the mean form at the same epsilon
    assert (
        np.abs(summed.decision_function(test)).mean()
        > np.abs(KLR(1e-2).fit(X, y).decision_function(test)).mean()
    )


@pytest.mark.parametrize("option, value", [("marginal", "uniform"), ("likelihood", "total")])
def test_an_unknown_reading_is_named(option, value):
    X, y, U = _problem(10, 20)
    with pytest.raises(ValueError, match=f"{option} must be one of"):
        SSKLR(**{option: value}).fit(X, y, U)


def test_clarabel_retries_a_stalled_solve_at_a_smaller_scale(monkeypatch):
    import warnings

    from cvxpy.error import SolverError

    from graspstudy.learn import solvers

    rng = np.random.default_rng(3)
    X = rng.normal(size=(30, 2))
    K = np.exp(-((X[:, None] - X[None]) ** 2).sum(-1))
    c = rng.choice([-1.0, 1.0], 30) / 30
    reference = solvers.solve_clarabel(K, c, 1e-2)
    solve, scales = solvers.ClarabelProblem.solve, []

    def stalls_at_full_scale(self, c_scaled, epsilon, weights=None):
        scales.append(1e-2 / epsilon)
        if len(scales) == 1:
            raise SolverError("InsufficientProgress")
        return solve(self, c_scaled, epsilon, weights)

    monkeypatch.setattr(solvers.ClarabelProblem, "solve", stalls_at_full_scale)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        retried = solvers.solve_clarabel(K, c, 1e-2)
    assert scales == pytest.approx([1.0, 10.0])
    assert any("trying R / 10" in str(w.message) for w in caught)
    # R / 10 has the same maximizer; the objective reported is R's
    assert retried.objective == pytest.approx(reference.objective, rel=1e-6)
    assert np.abs(retried.s - reference.s).max() < 1e-4  # within the solver check's |dp|
