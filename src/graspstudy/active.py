"""Query strategies (Sec. III-D): small pure functions ``(model, X_pool) -> index``."""

from __future__ import annotations

import numpy as np

from .metrics import binary_entropy


def uncertainty_sampling(model, X_pool) -> int:
    """The pool position with the largest binary entropy H(p(y|x)); ties by lower position.

    ``X_pool`` is whatever ``model.predict_proba`` takes: grasp rows, or Gram indices.
    """
    if len(X_pool) == 0:
        raise ValueError("X_pool is empty: nothing left to query")
    return most_uncertain(model.predict_proba(X_pool))


def most_uncertain(proba) -> int:
    """The row of ``proba`` (columns for -1, +1) with the largest entropy; ties by lower row."""
    return int(np.argmax(binary_entropy(proba)))


def random_sampling(rng: np.random.Generator, X_pool) -> int:
    """A pool position drawn uniformly with ``rng``."""
    if len(X_pool) == 0:
        raise ValueError("X_pool is empty: nothing left to query")
    return int(rng.integers(len(X_pool)))
