"""KLR, SSKLR and SelfTrainingKLR as scikit-learn estimators, with the real libraries."""

import pickle

import numpy as np
import pytest
from helpers import random_grasps, smooth_labels
from sklearn.base import clone
from sklearn.model_selection import GridSearchCV, cross_val_score

from graspstudy import KLR, SSKLR, ProjectedGram, SelfTrainingKLR, bandwidths, uncertainty_sampling

MODELS = [
    KLR(epsilon=1e-2),
    SSKLR(epsilon=1e-2, n_neighbors=10),
    SelfTrainingKLR(epsilon=1e-2, rounds=2, per_round=3),
]


def _problem(l=30, u=200, seed=0):
    X = random_grasps(l + u, seed)
    y = smooth_labels(X)
    order = np.r_[np.flatnonzero(y == 1)[: l // 2], np.flatnonzero(y == -1)[: l - l // 2]]
    rest = np.setdiff1d(np.arange(l + u), order)
    return X[order], y[order], X[rest]


@pytest.mark.parametrize("model", MODELS, ids=lambda m: type(m).__name__)
def test_clone_and_set_params_round_trip(model):
    copy = clone(model)
    assert copy is not model and copy.get_params() == model.get_params()
    copy.set_params(epsilon=1e-4)
    assert copy.epsilon == 1e-4 and model.epsilon == 1e-2
    assert not hasattr(copy, "classes_")  # learned in fit, not a class attribute


@pytest.mark.parametrize("model", MODELS, ids=lambda m: type(m).__name__)
def test_fitted_model_pickles_and_predicts_the_same(model):
    X, y, U = _problem(seed=1)
    fitted = clone(model).fit(X, y, U)
    np.testing.assert_array_equal(fitted.classes_, [-1, 1])
    test = random_grasps(50, 5)
    restored = pickle.loads(pickle.dumps(fitted))
    np.testing.assert_array_equal(restored.predict_proba(test), fitted.predict_proba(test))
    # what predicting needs, not the training rows' Gram (n x n)
    assert len(pickle.dumps(fitted)) < 8 * (len(X) + len(U)) ** 2 / 4


def test_grid_search_over_epsilon_in_cross_validation():
    X = random_grasps(90, 2)
    y = smooth_labels(X)
    search = GridSearchCV(KLR(), {"epsilon": [1e-1, 1e-2, 1e-3]}, cv=3)
    scores = cross_val_score(search, X, y, cv=3)
    assert scores.shape == (3,) and (scores > 0.5).all()  # better than chance on a smooth rule
    search.fit(X, y)
    assert search.best_params_["epsilon"] in (1e-1, 1e-2, 1e-3)


def test_missing_labels_mark_the_unlabeled_rows():
    X, y, U = _problem(seed=3)
    rows, partial = np.vstack([X, U]), np.r_[y, np.full(len(U), np.nan)]
    for model in MODELS[1:]:
        a = clone(model).fit(X, y, U)
        b = clone(model).fit(rows, partial)
        assert b.objective_ == a.objective_
        np.testing.assert_array_equal(b.alpha_, a.alpha_)
    # KLR ignores the unlabeled rows, in either form
    klr = KLR(epsilon=1e-2)
    np.testing.assert_array_equal(clone(klr).fit(rows, partial).alpha_, clone(klr).fit(X, y).alpha_)
    np.testing.assert_array_equal(clone(klr).fit(X, y, U).alpha_, clone(klr).fit(X, y).alpha_)


def test_self_training_on_rows_self_trains_as_on_its_gram():
    X, y, U = _problem(l=20, u=300, seed=8)
    on_rows = SelfTrainingKLR(1e-3, rounds=3, per_round=5).fit(X, y, U)
    assert on_rows.pseudo_labeled_ == 30
    rows = np.vstack([X, U])
    gram = ProjectedGram.compute(rows, *bandwidths(rows), head_size=None)
    on_gram = SelfTrainingKLR(1e-3, rounds=3, per_round=5).fit_indices(
        gram, np.arange(20), y, np.arange(20, 320)
    )
    assert on_rows.objective_ == pytest.approx(on_gram.objective_, rel=1e-10)
    np.testing.assert_allclose(
        on_rows.predict_proba(U), on_gram.predict_proba(np.arange(20, 320)), atol=1e-6
    )


def test_one_fit_indices_contract_for_every_model():
    X, y, U = _problem(seed=4)
    rows = np.vstack([X, U])
    gram = ProjectedGram.compute(rows, *bandwidths(rows))
    labeled, unlabeled = np.arange(len(X)), np.arange(len(X), len(rows))
    klr = KLR(1e-2).fit_indices(gram, labeled, y, unlabeled)
    np.testing.assert_array_equal(klr.alpha_, KLR(1e-2).fit_indices(gram, labeled, y).alpha_)
    for model in MODELS[1:]:
        fitted = clone(model).fit_indices(gram, labeled, y, unlabeled)
        assert fitted.predict_proba(unlabeled).shape == (len(U), 2)


def test_more_neighbours_than_unlabeled_grasps_warns_and_clips():
    X, y, U = _problem(l=20, u=8, seed=6)
    with pytest.warns(UserWarning, match="n_neighbors=30 exceeds the 8 unlabeled"):
        clipped = SSKLR(1e-3, 30).fit(X, y, U)
    exact = SSKLR(1e-3, 8).fit(X, y, U)
    np.testing.assert_array_equal(clipped.alpha_, exact.alpha_)


def test_scikit_activeml_uncertainty_sampling_queries_our_grasp():
    from skactiveml.classifier import SklearnClassifier
    from skactiveml.pool import UncertaintySampling

    X, y, U = _problem(l=20, u=300, seed=9)
    ours = SSKLR(1e-3, 20).fit(X, y, U)
    expected = len(X) + uncertainty_sampling(ours, U)
    rows, partial = np.vstack([X, U]), np.r_[y, np.full(len(U), np.nan)]
    clf = SklearnClassifier(SSKLR(1e-3, 20), classes=[-1, 1], include_unlabeled_samples=True)
    query = UncertaintySampling(method="entropy", random_state=0).query(rows, partial, clf)
    assert query.tolist() == [expected]


@pytest.mark.parametrize("model", [KLR, SSKLR, SelfTrainingKLR])
def test_the_docstring_documents_every_parameter_and_fitted_attribute(model):
    import re

    doc = model.__doc__
    parameters = doc.split("Parameters\n    ----------")[1].split("Attributes\n")[0]
    documented = set(re.findall(r"^    (\w+(?:, \w+)*)", parameters, re.M))
    named = {name for line in documented for name in line.split(", ")}
    assert named == set(model().get_params())
    X, y = random_grasps(40, 3), None
    y = smooth_labels(X)
    fitted = model(epsilon=1e-2).fit(X, y, X_unlabeled=random_grasps(30, 4))
    attributes = doc.split("Attributes\n    ----------")[1]
    listed = {n for line in re.findall(r"^    (\w+_(?:, \w+_)*) :", attributes, re.M)
              for n in line.split(", ")}  # fmt: skip
    assert {a for a in vars(fitted) if a.endswith("_") and not a.startswith("_")} <= listed


def test_lambda_on_the_whole_unlabeled_term_goes_to_klr_and_on_the_soft_labels_does_not():
    X, y, U = _problem(seed=5)
    rows = np.vstack([X, U])
    gram = ProjectedGram.compute(rows, *bandwidths(rows))
    labeled, unlabeled = np.arange(len(X)), np.arange(len(X), len(rows))
    klr = KLR(1e-2).fit_indices(gram, labeled, y).predict_proba(unlabeled)[:, 1]

    def ssklr(marginal, weight):
        model = SSKLR(1e-2, n_neighbors=10, marginal=marginal, unlabeled_weight=weight)
        return model.fit_indices(gram, labeled, y, unlabeled).predict_proba(unlabeled)[:, 1]

    np.testing.assert_allclose(ssklr("weighted", 1e-9), klr, atol=1e-6)
    # lambda on the soft labels only: the log-partition still weighs every grasp at 1/n,
    # the unlabeled pulled towards 1/2 and the labeled at 1/n, not 1/l: not KLR
    assert np.abs(ssklr("paper", 1e-9) - klr).max() > 0.05
    np.testing.assert_allclose(ssklr("weighted", 1.0), ssklr("paper", 1.0), atol=1e-10)
