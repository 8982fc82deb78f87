"""GP classification on the joint kernel: the kernel is the project's, the model scikit-learn's."""

import numpy as np
import pytest
from helpers import random_grasps, smooth_labels
from sklearn.base import clone

from graspstudy.learn.gaussian_process import GramKernel, JointGaussianProcess, JointKernel
from graspstudy.learn.kernels import ProjectedGram, bandwidths, joint_kernel


@pytest.fixture(scope="module")
def problem():
    X = random_grasps(160, 5)
    return X, smooth_labels(X), ProjectedGram.compute(X, *bandwidths(X))


def test_the_joint_kernel_as_a_scikit_learn_kernel_is_the_projects(problem):
    X, _, gram = problem
    kernel = JointKernel(gram.sigma_s, gram.sigma_r, "geodesic")
    np.testing.assert_array_equal(
        kernel(X[:30], X[5:40]),
        joint_kernel(X[:30], X[5:40], gram.sigma_s, gram.sigma_r, "geodesic"),
    )
    np.testing.assert_allclose(kernel.diag(X[:30]), np.diag(kernel(X[:30])))
    K, gradient = kernel(X[:10], eval_gradient=True)
    assert gradient.shape == (10, 10, 0)  # no hyperparameter is fitted
    on_gram = GramKernel(gram)
    index = np.arange(40, dtype=float)[:, None]
    np.testing.assert_array_equal(on_gram(index), gram.matrix[:40, :40])  # the projected Gram
    assert clone(on_gram) is on_gram  # a fit's clone does not copy the Gram


def test_gp_classification_fits_rows_and_gram_indices_alike(problem):
    X, y, gram = problem
    labeled = np.r_[np.flatnonzero(y == 1)[:15], np.flatnonzero(y == -1)[:15]]
    on_rows = JointGaussianProcess(10.0, gram.sigma_s, gram.sigma_r).fit(X[labeled], y[labeled])
    on_gram = JointGaussianProcess(10.0).fit_indices(gram, labeled, y[labeled])
    rest = np.setdiff1d(np.arange(len(X)), labeled)
    p_rows, p_gram = on_rows.predict_proba(X[rest]), on_gram.predict_proba(rest)
    np.testing.assert_allclose(p_rows.sum(axis=1), 1)
    np.testing.assert_allclose(p_gram.sum(axis=1), 1)
    # the raw and the projected kernel differ by little here: the same predictions nearly
    assert np.mean((p_rows[:, 1] > 0.5) == (p_gram[:, 1] > 0.5)) > 0.9
    majority = max(np.mean(y[rest] == 1), np.mean(y[rest] == -1))
    assert np.mean(on_gram.predict(rest) == y[rest]) > majority + 0.05  # it learns something
    with pytest.raises(ValueError, match="pass integer indices"):
        on_gram.predict_proba(X[rest])
    with pytest.raises(ValueError, match="amplitude must be positive"):
        JointGaussianProcess(0.0).fit_indices(gram, labeled, y[labeled])
