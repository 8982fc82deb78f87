"""When to stop asking the robot: stabilizing predictions (Bloodgood and Vijay-Shanker 2009).

After every round the current model labels a fixed stop set of unlabeled grasps; learning
stops once Cohen's kappa between the labels of successive models has stayed at least
``threshold`` for ``window`` rounds in a row. Nothing here needs a test label.
"""

from __future__ import annotations

import numpy as np

from .metrics import cohen_kappa


def agreement(previous, labels) -> float:
    """Cohen's kappa between two labelings of the stop set; 1 where they are identical
    (scikit-learn's kappa is NaN when both give one and the same class only)."""
    previous, labels = np.asarray(previous), np.asarray(labels)
    if np.array_equal(previous, labels):
        return 1.0
    return cohen_kappa(previous, labels)


def stop_round(kappas, threshold=0.99, window=3) -> int | None:
    """The round at which the rule stops, given the kappa of each round with the one before
    (``kappas[i]``: round i + 1 against round i; NaN where undefined): the first round after
    ``window`` kappas in a row of at least ``threshold``; None if it never stops."""
    _check(threshold, window)
    run = 0
    for i, kappa in enumerate(np.asarray(kappas, dtype=float)):
        run = run + 1 if kappa >= threshold else 0
        if run == window:
            return i + 1
    return None


def _check(threshold, window):
    if not 0 < threshold <= 1:
        raise ValueError(f"threshold must be in (0, 1], got {threshold}")
    if not (isinstance(window, (int, np.integer)) and window >= 1):
        raise ValueError(f"window must be a positive integer, got {window!r}")


class StabilizingPredictions:
    """``update(labels)`` after each round (the model's -1/+1 labels of the stop set);
    it returns True from the round on which the rule says stop (``stopped_at``: that
    round, counting the first update as round 0)."""

    def __init__(self, threshold=0.99, window=3):
        _check(threshold, window)
        self.threshold, self.window = threshold, window
        self.previous, self.kappas, self.stopped_at = None, [], None

    def update(self, labels) -> bool:
        labels = np.asarray(labels)
        if self.previous is not None:
            self.kappas.append(agreement(self.previous, labels))
        self.previous = labels
        if self.stopped_at is None:
            self.stopped_at = stop_round(self.kappas, self.threshold, self.window)
        return self.stopped_at is not None
