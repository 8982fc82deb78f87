"""Density-weighted and batch queries, and the stopping rule, against direct formulas and
scikit-activeml."""

import numpy as np
import pytest

from graspstudy.learn.metrics import binary_entropy
from graspstudy.learn.query import (
    diverse_batch,
    information_density,
    most_uncertain,
    representativeness,
)
from graspstudy.learn.stopping import StabilizingPredictions


def _proba(p):
    p = np.asarray(p, dtype=float)
    return np.column_stack([1 - p, p])


def test_information_density_against_the_direct_formula():
    rng = np.random.default_rng(0)
    K = rng.uniform(0, 1, (30, 50))
    p = rng.uniform(0, 1, 30)
    density = representativeness(K)
    np.testing.assert_allclose(density, [K[i].mean() for i in range(30)])
    for beta in (0.0, 0.5, 1.0, 2.0):
        direct = [
            -(q * np.log2(q) + (1 - q) * np.log2(1 - q)) * d**beta for q, d in zip(p, density)
        ]
        assert information_density(_proba(p), density, beta) == int(np.argmax(direct))
    assert information_density(_proba(p), density, 0.0) == most_uncertain(_proba(p))
    with pytest.raises(ValueError, match="beta"):
        information_density(_proba(p), density, -1)


def test_information_density_picks_what_scikit_activeml_picks():
    from skactiveml.pool import UncertaintySampling
    from sklearn.linear_model import LogisticRegression

    rng = np.random.default_rng(1)
    X = rng.normal(size=(80, 2))
    y = np.full(80, np.nan)
    y[:10] = (X[:10, 0] > 0).astype(float)
    from skactiveml.classifier import SklearnClassifier

    clf = SklearnClassifier(LogisticRegression(), classes=[0, 1]).fit(X, y)
    clf_proba = clf.predict_proba(X[10:])
    density = rng.uniform(0.1, 1.0, 70)
    for beta in (0.5, 1.0, 3.0):
        ours = information_density(clf_proba, density, beta)
        weight = np.concatenate([np.ones(10), density**beta])  # one per sample of X
        theirs = UncertaintySampling(method="entropy").query(
            X, y, clf, fit_clf=False, candidates=np.arange(10, 80), utility_weight=weight
        )
        assert 10 + ours == int(theirs[0])


def _kernel(points):
    d2 = ((points[:, None] - points[None]) ** 2).sum(-1)
    return np.exp(-d2 / 2)


def test_a_diverse_batch_is_distinct_and_of_size_one_the_uncertainty_pick():
    rng = np.random.default_rng(2)
    points = rng.normal(size=(40, 2))
    proba = _proba(rng.uniform(0, 1, 40))
    K = _kernel(points)
    for size in (1, 3, 5, 12):
        batch = diverse_batch(proba, K, size)
        assert len(batch) == size and len(set(batch.tolist())) == size
    assert diverse_batch(proba, K, 1).tolist() == [most_uncertain(proba)]
    with pytest.raises(ValueError, match="size"):
        diverse_batch(proba, K, 0)


def test_a_diverse_batch_is_scikit_activemls_k_center_among_the_uncertain():
    """Ours: the most uncertain, then farthest-first in the kernel's feature space among the
    top candidates. scikit-activeml's k_greedy_center on the kernel's embedding (K = F F^T),
    with the most uncertain as the labeled centre, picks the rest of the same batch."""
    from skactiveml.pool._core_set import k_greedy_center

    rng = np.random.default_rng(3)
    points = rng.normal(size=(60, 2))
    proba = _proba(rng.uniform(0, 1, 60))
    K = _kernel(points)
    size, top = 6, 30
    ours = diverse_batch(proba, K, size, top=top)
    order = np.argsort(-binary_entropy(proba), kind="stable")[:top]
    W, V = np.linalg.eigh(K[np.ix_(order, order)])
    features = V * np.sqrt(np.maximum(W, 0))
    y = np.full(top, np.nan)
    y[0] = 1  # the most uncertain: the first centre
    theirs, _ = k_greedy_center(features, y, batch_size=size - 1, random_state=0)
    assert ours.tolist() == [order[0], *order[theirs].tolist()]


def test_stabilizing_predictions_stop_where_they_must():
    rule = StabilizingPredictions(threshold=0.99, window=3)
    base = np.array([1, -1] * 50)
    flipped = base.copy()
    flipped[:10] *= -1  # kappa 0.8 against base
    sequence = [base, flipped, base, base, base, base, flipped]
    stops = [rule.update(labels) for labels in sequence]
    # kappas: 0.8, 0.8, 1, 1, 1 -> three in a row at or above 0.99 after the sixth model
    assert rule.kappas[:2] == pytest.approx([0.8, 0.8])
    assert stops == [False, False, False, False, False, True, True]
    assert rule.stopped_at == 5  # the round of the sixth update (rounds count from 0)
    # one class only, the same twice: agreement is complete (scikit-learn says NaN)
    same = StabilizingPredictions(window=1)
    same.update(np.ones(5))
    assert same.update(np.ones(5)) and same.kappas == [1.0]


def test_the_stop_round_of_a_kappa_sequence_is_the_rules():
    from graspstudy.learn.stopping import stop_round

    # a NaN (the first row) or a dip restarts the count
    kappas = [np.nan, 0.995, 0.999, 0.9, 1.0, 0.99, 1.0, 0.5]
    assert stop_round(kappas, 0.99, 3) == 7  # kappas 5, 6, 7 (1-based rounds)
    assert stop_round(kappas, 0.99, 4) is None
    assert stop_round(kappas, 0.85, 3) == 4
    with pytest.raises(ValueError, match="window"):
        stop_round(kappas, 0.99, 0)
    # the published rule takes the mean of the last window kappas, the stricter form each one
    dip = [1.0, 0.98, 1.0]
    assert stop_round(dip, 0.99, 3) == 3  # mean 0.993
    assert stop_round(dip, 0.99, 3, form="all") is None
    assert stop_round([np.nan, 1.0, 1.0, 1.0], 0.99, 3) == 4  # a NaN keeps the mean going
    with pytest.raises(ValueError, match="form must be one of mean, all"):
        stop_round(dip, 0.99, 3, form="median")


def test_top_b_uncertainty_picks_what_scikit_activeml_batches():
    from skactiveml.classifier import SklearnClassifier
    from skactiveml.pool import UncertaintySampling
    from sklearn.linear_model import LogisticRegression

    from graspstudy.learn.query import query_positions

    rng = np.random.default_rng(3)
    X = rng.normal(size=(90, 2))
    y = np.full(90, np.nan)
    y[:12] = (X[:12, 0] + X[:12, 1] > 0).astype(float)
    clf = SklearnClassifier(LogisticRegression(), classes=[0, 1]).fit(X, y)
    proba = clf.predict_proba(X[12:])
    ours = query_positions("uncertainty", 5, 78, proba=lambda: proba)
    theirs = UncertaintySampling(method="entropy").query(
        X, y, clf, fit_clf=False, candidates=np.arange(12, 90), batch_size=5
    )
    assert [12 + i for i in ours] == theirs.tolist()
    assert query_positions("uncertainty", 1, 78, proba=lambda: proba) == [most_uncertain(proba)]


def test_the_on_policy_challenger_is_checked_before_any_work():
    from graspstudy.study.onpolicy import DEFAULTS, strategy_order

    assert strategy_order(DEFAULTS) == ("random", "uncertainty")
    assert strategy_order({**DEFAULTS, "challenger": "diverse_b5"})[-1] == "diverse_b5"
    with pytest.raises(ValueError, match="not whole rounds of 4"):
        strategy_order({**DEFAULTS, "challenger": "diverse_b4"})  # 15 queries
    with pytest.raises(ValueError, match="already one of"):
        strategy_order({**DEFAULTS, "challenger": "uncertainty"})
    with pytest.raises(ValueError, match="strategy must be one of"):
        strategy_order({**DEFAULTS, "challenger": "farthest"})
