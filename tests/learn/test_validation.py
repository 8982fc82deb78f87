"""Bad input is refused at the boundary with a message that names what is wrong."""

import numpy as np
import pytest
from helpers import random_grasps

from graspstudy import KLR, SSKLR, ProjectedGram, joint_kernel


def _labeled(n=10):
    return random_grasps(n, 1), np.r_[np.ones(n // 2), -np.ones(n - n // 2)].astype(int)


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros((5, 6)), r"got 6 feature\(s\) \(shape \(5, 6\)\); grasp rows have 7: x, y"),
        (np.zeros(7), r"got shape \(7,\)"),
    ],
)
def test_wrong_shape(bad, message):
    with pytest.raises(ValueError, match=message):
        joint_kernel(bad, random_grasps(3), 1.0, 1.0)


def test_non_finite_value_names_the_row():
    X, y = _labeled()
    X[4, 2] = np.nan
    with pytest.raises(ValueError, match="row 4 has a non-finite value"):
        KLR().fit(X, y)
    X[4, 2] = np.inf
    with pytest.raises(ValueError, match="X_unlabeled: row 4"):
        SSKLR().fit(random_grasps(10), y, X)


def test_quaternion_off_unit_norm_names_the_row():
    X, y = _labeled()
    X[7, 3:] *= 1.01
    with pytest.raises(ValueError, match="X: row 7 has a quaternion of norm 1.01"):
        SSKLR().fit(X, y, random_grasps(40))
    X[7, 3:] /= 1.01
    X[7, 3:] *= 1 + 5e-4  # within the 1e-3 tolerance
    SSKLR().fit(X, y, random_grasps(40))


@pytest.mark.parametrize(
    "labels, message",
    [
        ([1, 0, 1, -1, 1, -1, 1, -1, 1, -1], r"3 classes \(-1, 0, 1\); a grasp model needs two"),
        (["yes"] * 10, r"one class only \('yes'\)"),
        ([1] * 10, r"one class only \(1\)"),
        (np.array([1, "no"] * 5, dtype=object), "labels of mixed types do not order"),
        ([1.0, np.inf] * 5, "row 1 has label inf"),
        ([1, -1], "expected 10 labels"),
    ],
)
def test_bad_labels(labels, message):
    X, _ = _labeled()
    with pytest.raises(ValueError, match=message):
        KLR().fit(X, np.array(labels))


def test_bad_hyperparameters():
    X, y = _labeled()
    with pytest.raises(ValueError, match="epsilon must be positive"):
        KLR(epsilon=0).fit(X, y)
    with pytest.raises(ValueError, match="solver must be one of"):
        KLR(solver="cg").fit(X, y)
    with pytest.raises(ValueError, match="n_neighbors"):
        SSKLR(n_neighbors=-1).fit(X, y, random_grasps(5))
    with pytest.raises(ValueError, match="rotation must be one of"):
        joint_kernel(X, X, 1, 1, rotation="euler")
    with pytest.raises(ValueError, match="bandwidths must be positive"):
        joint_kernel(X, X, 0, 1)


def test_bad_indices_into_a_gram():
    X, y = _labeled(20)
    gram = ProjectedGram.compute(X, 1.0, 0.5)
    with pytest.raises(ValueError, match="labeled: index 25 at position 3 is outside 0..19"):
        KLR().fit_indices(gram, [0, 1, 2, 25], [1, -1, 1, -1])
    with pytest.raises(ValueError, match="overlap"):
        SSKLR().fit_indices(gram, [0, 1], [1, -1], [1, 2, 3])
    with pytest.raises(ValueError, match="differs from the Gram"):
        KLR(sigma_s=2.0).fit_indices(gram, [0, 1], [1, -1])
    model = KLR().fit_indices(gram, [0, 1, 2, 3], [1, -1, 1, -1])
    with pytest.raises(ValueError, match="pass integer indices"):
        model.predict_proba(X)
    with pytest.raises(ValueError, match="not fitted"):
        KLR().predict(X)
