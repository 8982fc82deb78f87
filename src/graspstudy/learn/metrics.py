"""Evaluation measures of Sec. V-B, computed from ``predict_proba`` output (columns -1, +1)."""

from __future__ import annotations

import numpy as np
from scipy.special import xlogy

from ..base.grasps import as_labels


def _check_proba(proba) -> np.ndarray:
    proba = np.asarray(proba, dtype=float)
    if proba.ndim != 2 or proba.shape[1] != 2:
        raise ValueError(f"proba: expected shape (n, 2) (columns for -1, +1), got {proba.shape}")
    if len(proba) == 0:
        raise ValueError("proba: no points to evaluate")
    return proba


def binary_entropy(proba) -> np.ndarray:
    """H(p(y|x)) in bits for each row."""
    proba = _check_proba(proba)
    return -(xlogy(proba, proba).sum(axis=1)) / np.log(2)


def error_rate(y_true, proba) -> float:
    """Fraction of points whose most probable class (ties to -1) is not the label."""
    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    predicted = np.where(proba[:, 1] > proba[:, 0], 1, -1)
    return float(np.mean(predicted != y))


def perplexity(proba) -> float:
    """2 ** mean_x H(p(y|x)) (Sec. V-B): 1 for a certain model, 2 for a coin flip."""
    return float(2 ** binary_entropy(proba).mean())


def cross_entropy_perplexity(y_true, proba) -> float:
    """2 ** mean(-log2 p(y_true | x)): the label-aware perplexity that punishes confident errors."""
    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    p_true = proba[np.arange(len(y)), (y == 1).astype(int)]
    with np.errstate(divide="ignore"):
        return float(2 ** (-np.log2(p_true).mean()))


def balanced_error(y_true, proba) -> float:
    """The mean of the error on the successes and the error on the failures: what the
    error is on a set of natural class balance (successes are rare) once each class
    counts equally; 1 - scikit-learn's balanced accuracy."""
    from sklearn.metrics import balanced_accuracy_score  # here: it takes a second to import

    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    predicted = np.where(proba[:, 1] > proba[:, 0], 1, -1)
    return float(1 - balanced_accuracy_score(y, predicted))


def brier_score(y_true, proba) -> float:
    """mean (p(success | x) - [y = +1])^2: a proper score, unlike the paper's perplexity
    (which rewards confidence whether it is right or wrong)."""
    from sklearn.metrics import brier_score_loss

    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    return float(brier_score_loss(y == 1, proba[:, 1]))
