"""Are the models' probabilities right? Calibration against robust success probabilities,
and how stable a nominal label is under execution noise.

``p_success`` (``simulation.robust_success``) is the share of R noisy executions that held:
an unbiased estimate of the grasp's success probability under the noise model, so the
models' probabilities can be scored against it rather than against one 0/1 outcome.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

BINS = 10  # equal-width probability bins of the reliability diagram and the ECE


def brier_to_p(proba, p_success, trials) -> float:
    """Mean squared distance between the predicted and the true success probability,
    sum (q - p)^2 / n, estimated without bias from R-trial shares p~: (q - p~)^2 overstates
    it by p (1 - p) / R on average, and p~ (1 - p~) / (R - 1) is an unbiased estimate of
    that (R = 1: no correction is possible, the raw value is returned)."""
    q, p = np.asarray(proba, float), np.asarray(p_success, float)
    r = np.broadcast_to(np.asarray(trials, float), p.shape)
    raw = (q - p) ** 2
    bias = np.where(r > 1, p * (1 - p) / np.maximum(r - 1, 1), 0.0)
    return float(np.mean(raw - bias))


def bin_of(proba, bins=BINS) -> np.ndarray:
    """Equal-width bin of each probability, 1.0 in the last bin."""
    return np.minimum((np.asarray(proba, float) * bins).astype(int), bins - 1)


def reliability(proba, p_success, bins=BINS) -> pd.DataFrame:
    """The reliability diagram's points: per bin of predicted probability, its count, the
    mean prediction and the mean p_success of its grasps (empty bins left out)."""
    table = pd.DataFrame({"bin": bin_of(proba, bins), "proba": proba, "p_success": p_success})
    grouped = table.groupby("bin")
    out = pd.DataFrame(
        {
            "count": grouped.size(),
            "mean_proba": grouped["proba"].mean(),
            "mean_p_success": grouped["p_success"].mean(),
        }
    ).reset_index()
    out.insert(1, "lower", out["bin"] / bins)
    out.insert(2, "upper", (out["bin"] + 1) / bins)
    return out


def expected_calibration_error(proba, p_success, bins=BINS) -> float:
    """ECE (Guo et al. 2017) against p_success: sum over bins of n_b / n |mean q - mean p|."""
    table = reliability(proba, p_success, bins)
    gap = (table["mean_proba"] - table["mean_p_success"]).abs()
    return float((table["count"] * gap).sum() / table["count"].sum())


def prior_shifted(proba, train_share, target_share) -> np.ndarray:
    """Probabilities learnt under a training prior moved to another (Saerens et al. 2002):
    the odds times the ratio of the target's prior odds to the training set's."""
    q = np.clip(np.asarray(proba, float), 1e-12, 1 - 1e-12)
    a = np.clip(train_share, 1e-12, 1 - 1e-12)
    b = np.clip(target_share, 1e-12, 1 - 1e-12)
    odds = q / (1 - q) * (b / (1 - b)) / (a / (1 - a))
    return odds / (1 + odds)


def scored_predictions(predictions: pd.DataFrame, robust: pd.DataFrame) -> pd.DataFrame:
    """The predictions of the robust test grasps (``role == "test"``), each with its
    ``p_success`` and ``trials``."""
    test = robust[robust["role"] == "test"].set_index("id")
    return predictions.join(test[["p_success", "trials"]], on="id", how="inner")


def calibration_rows(predictions: pd.DataFrame, robust: pd.DataFrame) -> pd.DataFrame:
    """Per model, strategy, step and realization: Brier to p_success, ECE and the mean
    predicted and true probability, on the robust test grasps (``role == "test"``) that
    ``predictions`` (model, strategy, realization, step, id, proba, train_share) covers;
    and the same after moving each prediction from the training set's prior (balanced by the
    protocol) to the test grasps' mean p_success (``prior_shifted``: an oracle bound, the
    true test prior is not known to a robot, on how much of the miscalibration is the
    prior's)."""
    joined = scored_predictions(predictions, robust)
    target = float(robust.loc[robust["role"] == "test", "p_success"].mean())
    rows = []
    keys = ["model", "strategy", "step", "realization"]
    for key, group in joined.groupby(keys, sort=True):
        q, p = group["proba"].to_numpy(float), group["p_success"].to_numpy(float)
        trials = group["trials"].to_numpy()
        shifted = prior_shifted(q, group["train_share"].to_numpy(float), target)
        rows.append(
            dict(
                zip(keys, key),
                grasps=len(group),
                brier_to_p=brier_to_p(q, p, trials),
                ece=expected_calibration_error(q, p),
                mean_proba=float(q.mean()),
                mean_p_success=float(p.mean()),
                train_share=float(group["train_share"].iloc[0]),
                brier_to_p_prior_shifted=brier_to_p(shifted, p, trials),
                ece_prior_shifted=expected_calibration_error(shifted, p),
            )
        )
    return pd.DataFrame(rows)


def reliability_rows(scored: pd.DataFrame) -> pd.DataFrame:
    """The reliability diagrams' points (``reliability``) per model, strategy and step of
    ``scored_predictions``, the realizations pooled."""
    diagrams = []
    for (model, strategy, step), group in scored.groupby(["model", "strategy", "step"]):
        points = reliability(group["proba"].to_numpy(float), group["p_success"].to_numpy(float))
        points.insert(0, "step", step)
        points.insert(0, "strategy", strategy)
        points.insert(0, "model", model)
        diagrams.append(points)
    return pd.concat(diagrams, ignore_index=True)


def label_stability(nominal: pd.DataFrame, robust: pd.DataFrame) -> pd.DataFrame:
    """How often the nominal label disagrees with the majority of the noisy executions:
    per nominal outcome (and all), the grasps, the disagreements (nominal success with
    p_success < 1/2, or nominal failure with p_success > 1/2; R odd leaves no ties), their
    share with its 95 % Wilson interval (the unit: a grasp) and the mean p_success.
    ``nominal``: the labels table (id, success, outcome)."""
    from statsmodels.stats.proportion import proportion_confint

    table = robust.join(nominal.set_index("id")[["success", "outcome"]], on="id")
    success = table["success"].to_numpy(bool)
    p = table["p_success"].to_numpy(float)
    table["disagrees"] = np.where(success, p < 0.5, p > 0.5)
    rows = []
    for outcome, group in [("all", table), *table.groupby("outcome", sort=True)]:
        count = int(group["disagrees"].sum())
        low, high = proportion_confint(count, len(group), alpha=0.05, method="wilson")
        low = max(float(low), 0.0)  # 0 in rounding, not below
        rows.append(
            {
                "outcome": outcome,
                "grasps": len(group),
                "disagreements": count,
                "disagreement": count / len(group),
                "disagreement_low": float(low),
                "disagreement_high": float(high),
                "mean_p_success": float(group["p_success"].mean()),
            }
        )
    return pd.DataFrame(rows)


def label_stability_table(nominal: dict, robust: list) -> pd.DataFrame:
    """:func:`label_stability` of every robust table: ``nominal`` maps an object's name to
    its labels table, ``robust`` lists (object name, robust table) pairs, one per noise
    level. Rows carry the object, the trials and the noise they ran under."""
    rows = []
    for name, table in robust:
        if name not in nominal:
            raise ValueError(f"no labels given for object {name!r}")
        labeled = table[table["role"] == "labeled"]  # every level runs on these
        rows_of = label_stability(nominal[name], labeled)
        noise = table.iloc[0]
        for key in ("noise_scale", "position_sigma", "rotation_sigma", "friction_sigma"):
            rows_of.insert(0, key, noise[key])
        rows_of.insert(0, "trials", int(noise["trials"]))
        rows_of.insert(0, "object", name)
        rows.append(rows_of)
    return pd.concat(rows, ignore_index=True).sort_values(
        ["object", "noise_scale", "outcome"], kind="stable"
    )
