"""Evaluation measures of Sec. V-B, computed from ``predict_proba`` output (columns -1, +1).

The balanced error, the Brier score, the log loss and Cohen's kappa are scikit-learn's,
computed here with the same floating-point operations (tests/learn/test_metrics.py checks
that they are equal to the last bit), and the ROC AUC is scikit-learn's value from the
Mann-Whitney rank sum (equal to 1e-12): a learning curve scores every step of every
realization, and the validation of scikit-learn's public functions costs fifty times the
arithmetic there.
"""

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


def confusion_counts(y_true, y_pred) -> np.ndarray:
    """scikit-learn's ``confusion_matrix(y_true, y_pred)``: counts (int64) over the sorted
    labels present in either, rows the true label."""
    y_true, y_pred = np.asarray(y_true), np.asarray(y_pred)
    labels = np.union1d(y_true, y_pred)
    n = len(labels)
    cells = np.searchsorted(labels, y_true) * n + np.searchsorted(labels, y_pred)
    return np.bincount(cells, minlength=n * n).reshape(n, n).astype(np.int64)


def balanced_error(y_true, proba) -> float:
    """The mean of the error on the successes and the error on the failures: what the
    error is on a set of natural class balance (successes are rare) once each class
    counts equally; 1 - scikit-learn's balanced accuracy."""
    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    predicted = np.where(proba[:, 1] > proba[:, 0], 1, -1)
    C = confusion_counts(y, predicted)
    with np.errstate(divide="ignore", invalid="ignore"):
        per_class = np.diagonal(C) / C.sum(axis=1)
    # a class predicted but absent from y_true has no recall (scikit-learn drops it too)
    return float(1 - np.mean(per_class[~np.isnan(per_class)]))


def brier_score(y_true, proba) -> float:
    """mean (p(success | x) - [y = +1])^2: a proper score, unlike the paper's perplexity
    (which rewards confidence whether it is right or wrong); scikit-learn's
    ``brier_score_loss`` (both classes' squares, halved)."""
    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    p = proba[:, 1]
    if p.max() > 1 or p.min() < 0:
        raise ValueError("proba: success probabilities outside [0, 1]")
    success = (y == 1).astype(float)
    labels = np.stack((1 - success, success), axis=1)
    squares = np.sum((labels - np.stack((1 - p, p), axis=1)) ** 2, axis=1)
    return float(np.average(squares) * 0.5)


def log_loss(y_true, proba) -> float:
    """mean -ln p(y_true | x), the probabilities clipped to [eps, 1 - eps]: scikit-learn's
    ``log_loss(y_true, proba, labels=[-1, 1])``."""
    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    success = (y == 1).astype(float)
    labels = np.stack((1 - success, success), axis=1)
    eps = np.finfo(proba.dtype).eps
    return float(np.average(-np.sum(xlogy(labels, np.clip(proba, eps, 1 - eps)), axis=1)))


def roc_auc(y_true, proba) -> float:
    """The area under the ROC curve of p(success | x): the chance that a random success
    scores above a random failure, ties counting one half (the Mann-Whitney U over the
    product of the class sizes); NaN with one class only. A constant predictor scores 0.5."""
    from scipy.stats import rankdata

    proba = _check_proba(proba)
    y = as_labels(y_true, len(proba), "y_true", both_classes=False)
    positive = y == 1
    n_pos = int(positive.sum())
    n_neg = len(y) - n_pos
    if n_pos == 0 or n_neg == 0:
        return np.nan
    ranks = rankdata(proba[:, 1])
    return float((ranks[positive].sum() - n_pos * (n_pos + 1) / 2) / (n_pos * n_neg))


def cohen_kappa(a, b) -> float:
    """scikit-learn's ``cohen_kappa_score(a, b)``: NaN where it is undefined (both
    labelings give one and the same class only)."""
    confusion = confusion_counts(a, b).astype(np.float64)
    sum0, sum1 = confusion.sum(axis=0), confusion.sum(axis=1)
    expected = np.outer(sum0, sum1) / np.sum(sum0)
    weights = np.ones_like(confusion)
    np.fill_diagonal(weights, 0)
    denominator = np.sum(weights * expected)
    if denominator == 0:
        return np.nan
    return float(1 - np.sum(weights * confusion) / denominator)


def scores(prefix, proba, y) -> dict:
    """The measures of one model on one set (``prefix`` before each name)."""
    return {
        f"{prefix}error": error_rate(y, proba),
        f"{prefix}perplexity": perplexity(proba),
        f"{prefix}cross_entropy_perplexity": cross_entropy_perplexity(y, proba),
        f"{prefix}balanced_error": balanced_error(y, proba),
        f"{prefix}brier": brier_score(y, proba),
        f"{prefix}log_loss": log_loss(y, proba),
        f"{prefix}auc": roc_auc(y, proba),
    }
