"""When to stop asking the robot: stabilizing predictions (Bloodgood and Vijay-Shanker 2009).

After every round the current model labels a fixed stop set of unlabeled grasps; learning
stops once Cohen's kappa between the labels of successive models has stayed at least
``threshold`` for ``window`` rounds in a row. Nothing here needs a test label.
"""

from __future__ import annotations

import numpy as np


def agreement(previous, labels) -> float:
    """Cohen's kappa between two labelings of the stop set; 1 where they are identical
    (scikit-learn's kappa is NaN when both give one and the same class only)."""
    from sklearn.metrics import cohen_kappa_score

    previous, labels = np.asarray(previous), np.asarray(labels)
    if np.array_equal(previous, labels):
        return 1.0
    return float(cohen_kappa_score(previous, labels))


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


CURVE_KEYS = ["object", "kernel", "model", "strategy"]


def stopping_rows(curves, threshold=0.99, window=3, metric="test_error"):
    """The rule applied to each learning curve (one realization of one model and strategy,
    evaluated at every round, with ``stop_kappa``): where it stops (``stop_added``,
    ``stop_round``, the last round if it never does: ``stopped`` False), the ``metric``
    there, the best reached within the curve and at its end, and ``oracle_added``: the
    fewest added at which the curve first reached the stop's error (an oracle-informed stop
    with the same error)."""
    import pandas as pd

    rows = []
    keys = [k for k in CURVE_KEYS if k in curves.columns]
    for key, curve in curves.groupby([*keys, "realization"], sort=True):
        curve = curve.sort_values("step")
        kappas = curve["stop_kappa"].to_numpy(dtype=float)
        at = stop_round(kappas[1:], threshold, window)  # kappas[i + 1]: row i + 1 against i
        row = len(curve) - 1 if at is None else at
        errors = curve[metric].to_numpy(dtype=float)
        steps = curve["step"].to_numpy()
        reached = np.flatnonzero(errors <= errors[row])
        rows.append(
            {
                **dict(zip([*keys, "realization"], key)),
                "threshold": threshold,
                "window": window,
                "stopped": at is not None,
                "stop_round": int(curve["round"].iloc[row]),
                "stop_added": int(steps[row]),
                f"{metric}_at_stop": errors[row],
                f"best_{metric}": errors.min(),
                f"final_{metric}": errors[-1],
                "oracle_added": int(steps[reached[0]]),
            }
        )
    return pd.DataFrame(rows)


def stopping_summary(rows, metric="test_error"):
    """Per model and strategy, over realizations (the independent units of one dataset):
    the share that stopped, the mean added at the stop with its 95 % percentile-bootstrap
    interval, the mean error at the stop, its excess over the best error within the curve
    (with its interval) and over the error at the end, and the mean added an oracle-informed
    stop needs for the same error."""
    import pandas as pd

    from .summary import mean_interval

    out = []
    keys = [k for k in CURVE_KEYS if k in rows.columns] + ["threshold", "window"]
    for key, group in rows.groupby(keys, sort=True):
        added = mean_interval(group["stop_added"])
        excess = mean_interval(group[f"{metric}_at_stop"] - group[f"best_{metric}"])
        out.append(
            {
                **dict(zip(keys, key)),
                "realizations": len(group),
                "stopped_share": float(group["stopped"].mean()),
                "stop_added_mean": added[0],
                "stop_added_ci_low": added[1],
                "stop_added_ci_high": added[2],
                "stop_round_mean": float(group["stop_round"].mean()),
                f"{metric}_at_stop_mean": float(group[f"{metric}_at_stop"].mean()),
                f"best_{metric}_mean": float(group[f"best_{metric}"].mean()),
                f"final_{metric}_mean": float(group[f"final_{metric}"].mean()),
                "excess_over_best_mean": excess[0],
                "excess_over_best_ci_low": excess[1],
                "excess_over_best_ci_high": excess[2],
                "excess_over_final_mean": float(
                    (group[f"{metric}_at_stop"] - group[f"final_{metric}"]).mean()
                ),
                "oracle_added_mean": float(group["oracle_added"].mean()),
            }
        )
    return pd.DataFrame(out)
