"""When to stop asking the robot: stabilizing predictions (Bloodgood and Vijay-Shanker 2009).

After every round the current model labels a fixed stop set of unlabeled grasps; Cohen's
kappa compares the labels of successive models. Their rule (``form="mean"``) stops once the
mean of the last ``window`` kappas is at least ``threshold``; the stricter ``form="all"``
needs each of the last ``window`` kappas at least ``threshold``. Nothing here needs a test
label.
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


FORMS = ("mean", "all")


def stop_round(kappas, threshold=0.99, window=3, form="mean") -> int | None:
    """The round at which the rule stops, given the kappa of each round with the one before
    (``kappas[i]``: round i + 1 against round i; NaN where undefined): the first round at
    which the last ``window`` kappas have a mean of at least ``threshold`` (``form="mean"``,
    the rule as published; a NaN among them keeps it going) or are each at least
    ``threshold`` (``form="all"``); None if it never stops."""
    _check(threshold, window, form)
    kappas = np.asarray(kappas, dtype=float)
    for i in range(window - 1, len(kappas)):
        last = kappas[i - window + 1 : i + 1]
        if (last.mean() if form == "mean" else last.min()) >= threshold:
            return i + 1
    return None


def _check(threshold, window, form="mean"):
    if not 0 < threshold <= 1:
        raise ValueError(f"threshold must be in (0, 1], got {threshold}")
    if not (isinstance(window, (int, np.integer)) and window >= 1):
        raise ValueError(f"window must be a positive integer, got {window!r}")
    if form not in FORMS:
        raise ValueError(f"form must be one of {', '.join(FORMS)}, got {form!r}")


class StabilizingPredictions:
    """``update(labels)`` after each round (the model's -1/+1 labels of the stop set);
    it returns True from the round on which the rule says stop (``stopped_at``: that
    round, counting the first update as round 0)."""

    def __init__(self, threshold=0.99, window=3, form="mean"):
        _check(threshold, window, form)
        self.threshold, self.window, self.form = threshold, window, form
        self.previous, self.kappas, self.stopped_at = None, [], None

    def update(self, labels) -> bool:
        labels = np.asarray(labels)
        if self.previous is not None:
            self.kappas.append(agreement(self.previous, labels))
        self.previous = labels
        if self.stopped_at is None:
            self.stopped_at = stop_round(self.kappas, self.threshold, self.window, self.form)
        return self.stopped_at is not None
