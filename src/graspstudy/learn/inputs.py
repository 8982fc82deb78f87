"""What the estimators take: grasp rows (an array in the order x, y, z, qw, qx, qy, qz, or a
frame read by its column names) and labels of any two classes, as scikit-learn classifiers
take them, validated the way scikit-learn validates before the study's own row checks.

Inside, the paper's equations use -1/+1: the first class (in sorted order) is -1, the
second +1, so 0/1, False/True, "failure"/"success" and -1/+1 all make the second class the
success whose probability ``predict_proba[:, 1]`` is.
"""

from __future__ import annotations

import numpy as np
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_array

from ..base.grasps import GRASP_COLUMNS, as_grasp_rows

CLASSES = np.array([-1, 1])  # the labels of the paper's equations, whatever the user's


def grasp_rows(X, name="X", min_samples=1) -> np.ndarray:
    """``X`` as validated grasp rows: a frame by its column names; sparse, complex and empty
    input (fewer than ``min_samples`` rows) refused with scikit-learn's messages; then the
    rows' own checks (the bad row named)."""
    if hasattr(X, "columns"):
        return as_grasp_rows(X, name)
    X = check_array(
        X, dtype=None, ensure_all_finite=False, ensure_min_samples=min_samples, input_name=name
    )
    return as_grasp_rows(X, name)


def record_input(estimator, X):
    """What a fit on ``X`` records, as scikit-learn's estimators do: ``n_features_in_`` and,
    for a frame, ``feature_names_in_`` (the grasp columns, in the order the model reads)."""
    estimator.n_features_in_ = len(GRASP_COLUMNS)
    if hasattr(X, "columns"):
        estimator.feature_names_in_ = np.array(GRASP_COLUMNS, dtype=object)
    else:
        estimator.__dict__.pop("feature_names_in_", None)


def missing_labels(y) -> np.ndarray:
    """Where ``y`` has no label: NaN (scikit-activeml's ``MISSING_LABEL``) or None."""
    if y.dtype.kind == "f":
        return np.isnan(y)
    if y.dtype.kind == "O":
        return np.array([v is None or (isinstance(v, float) and v != v) for v in y], bool)
    return np.zeros(len(y), dtype=bool)


def encode_labels(y, n: int, name: str = "y") -> tuple[np.ndarray, np.ndarray]:
    """(the two classes in sorted order, the labels as -1/+1, the second class +1).

    One class only, more than two, or a continuous target is refused with the classes named.
    """
    y = np.asarray(y)
    if y.ndim != 1 or len(y) != n:
        raise ValueError(f"{name}: expected {n} labels, got shape {y.shape}")
    if ((y == 1) | (y == -1)).all() and (y == 1).any() and (y == -1).any():
        return CLASSES.copy(), y.astype(int)  # the study's own labels: no sort needed
    if y.dtype.kind == "f" and not np.isfinite(y).all():
        row = int(np.flatnonzero(~np.isfinite(y))[0])
        raise ValueError(f"{name}: row {row} has label {y[row].tolist()!r}")
    try:
        classes, codes = np.unique(y, return_inverse=True)
    except TypeError as error:  # mixed types that do not order, e.g. 1 and "success"
        raise ValueError(f"{name}: labels of mixed types do not order: {error}") from None
    if len(classes) > 2:
        check_classification_targets(y)  # a continuous target gets scikit-learn's words
    if len(classes) != 2:
        kind = "one class only" if len(classes) < 2 else f"{len(classes)} classes"
        shown = ", ".join(repr(c) for c in classes.tolist()[:5])
        more = ", ..." if len(classes) > 5 else ""
        raise ValueError(f"{name}: {kind} ({shown}{more}); a grasp model needs two")
    return classes, np.where(codes == 1, 1, -1)


def split_labeled(X, y, X_unlabeled):
    """(classes, labeled rows, their labels as -1/+1, unlabeled rows) from rows ``X`` with
    labels ``y``, where a missing label (NaN or None, scikit-activeml's ``MISSING_LABEL``)
    marks an unlabeled row, and ``X_unlabeled``."""
    if y is None:
        raise ValueError("requires y to be passed, but the target y is None")
    X = grasp_rows(X, "X")
    y = np.asarray(y)
    if y.ndim != 1 or len(y) != len(X):
        raise ValueError(f"y: expected {len(X)} labels, got shape {y.shape}")
    missing = missing_labels(y)
    X_u = X[missing]
    if X_unlabeled is not None:
        X_u = np.vstack([X_u, grasp_rows(X_unlabeled, "X_unlabeled", min_samples=0)])
    classes, labels = encode_labels(y[~missing], int((~missing).sum()))
    return classes, X[~missing], labels, X_u
