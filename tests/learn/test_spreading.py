import numpy as np
import pytest
import scipy.sparse
from helpers import random_grasps, smooth_labels
from sklearn.base import clone

from graspstudy import ProjectedGram, bandwidths, joint_kernel
from graspstudy.learn.spreading import JointLabelSpreading


@pytest.fixture(scope="module")
def problem():
    X = random_grasps(500, 11)
    y = smooth_labels(X)
    labeled = np.r_[np.flatnonzero(y == 1)[:15], np.flatnonzero(y == -1)[:15]]
    unlabeled = np.setdiff1d(np.arange(len(X)), labeled)
    return X, y, labeled, unlabeled, ProjectedGram.compute(X, *bandwidths(X))


@pytest.mark.parametrize("k", [None, 10])
def test_fit_on_rows_equals_fit_on_the_gram_and_learns(problem, k):
    X, y, labeled, unlabeled, gram = problem
    on_gram = JointLabelSpreading(n_neighbors=k).fit_indices(gram, labeled, y[labeled], unlabeled)
    on_rows = clone(JointLabelSpreading(n_neighbors=k)).fit(X[labeled], y[labeled], X[unlabeled])
    p = on_gram.predict_proba(unlabeled)
    np.testing.assert_allclose(p, on_rows.predict_proba(X[unlabeled]), atol=1e-12)
    np.testing.assert_allclose(p.sum(axis=1), 1)
    assert np.mean(on_gram.predict(unlabeled) == y[unlabeled]) > 0.6  # chance: 0.5
    assert list(on_gram.classes_) == [-1, 1]


def test_the_knn_graph_keeps_each_grasps_nearest_by_the_joint_kernel(problem):
    X, y, labeled, unlabeled, gram = problem
    model = JointLabelSpreading(n_neighbors=5).fit_indices(gram, labeled, y[labeled], unlabeled)
    order = np.concatenate([labeled, unlabeled])
    rows = gram.points[order]
    graph = model._affinity(order.astype(float)[:, None], order.astype(float)[:, None])
    assert scipy.sparse.issparse(graph) and (graph != graph.T).nnz == 0
    K = joint_kernel(rows, rows, gram.sigma_s, gram.sigma_r)
    nearest = np.argsort(-K[0])[:6]  # itself and its 5 nearest
    np.testing.assert_allclose(graph[0, nearest].toarray().ravel(), K[0, nearest])
    assert (graph.getnnz(axis=1) >= 6).all()


@pytest.mark.parametrize(
    "params, message",
    [({"alpha": 1.0}, "alpha must be in"), ({"n_neighbors": 0}, "n_neighbors must be")],
)
def test_bad_parameters_are_named(problem, params, message):
    X, y, labeled, unlabeled, gram = problem
    with pytest.raises(ValueError, match=message):
        JointLabelSpreading(**params).fit_indices(gram, labeled, y[labeled], unlabeled)
