"""Which query strategy pays: labels and rounds to reach an error, and where queries land.

The target of a model is the error its random-sampling curve reaches after all the added
samples (the mean over realizations). Each curve (one realization of one strategy, evaluated
at every round) needs the first number of added labels at which its error is at most that
target; a curve that never reaches it counts as needing one batch more than it was given.
Strategies are compared paired by realization (the curves of one realization start from
the same initial set): the mean difference with its 95 % percentile-bootstrap interval over
the realizations of one dataset, the Wilcoxon signed-rank p-value and Holm's correction
over the table.
"""

from __future__ import annotations

import pandas as pd

from .protocol import batch_strategy
from .summary import mean_difference_interval, mean_interval, paired_p_value, with_holm

CURVE_KEYS = ["object", "kernel", "model"]
# a query is "far" when its largest kernel value to every labeled grasp is below this (the
# kernel is 1 at the same grasp; uncertainty sampling's far queries sit at 0.001 to 0.14)
FAR_KERNEL = 0.15


def _every_round(curve: pd.DataFrame, added: int) -> bool:
    """Whether the curve is evaluated at every round up to ``added`` labels."""
    return curve["step"].max() == added and len(curve) == curve["round"].max() + 1


def labels_needed(curves: pd.DataFrame, metric="test_error") -> pd.DataFrame:
    """Per model, strategy and realization: the labels added (``labels``) and rounds
    (``rounds``) until ``metric`` first reaches the model's target (``target``: its random
    curve's mean at the last step), ``reached`` False where it never does; curves evaluated
    at checkpoints only are left out (their first step below the target is unknown)."""
    rows = []
    for key, model_curves in curves.groupby(CURVE_KEYS, sort=True):
        random = model_curves[model_curves["strategy"] == "random"]
        added = int(model_curves["step"].max())
        if not len(random) or random["step"].max() != added or not added:
            continue  # no random curve to the end: no target
        target = float(random.loc[random["step"] == added, metric].mean())
        for (strategy, realization), curve in model_curves.groupby(
            ["strategy", "realization"], sort=True
        ):
            curve = curve.sort_values("step")
            if not _every_round(curve, added):
                continue
            size = batch_strategy(strategy)[1]
            hit = curve.loc[curve[metric] <= target, "step"]
            labels = int(hit.iloc[0]) if len(hit) else int(curve["step"].max()) + size
            rows.append(
                {
                    **dict(zip(CURVE_KEYS, key)),
                    "strategy": strategy,
                    "batch_size": size,
                    "realization": realization,
                    "target": target,
                    "reached": bool(len(hit)),
                    "labels": labels,
                    "rounds": labels // size,
                    f"{metric}_final": float(curve[metric].iloc[-1]),
                }
            )
    return pd.DataFrame(rows)


def strategy_table(curves: pd.DataFrame, metric="test_error") -> pd.DataFrame:
    """One row per model and strategy: the labels and rounds to the model's target (mean and
    interval), how many realizations reached it, the paired differences in labels against
    random and uncertainty sampling (one grasp a round) and in rounds against uncertainty,
    the final error's difference against random, for a batch strategy its labels and final
    error against random and top-b batches of its size (``*_vs_random_batch``,
    ``*_vs_top_batch``), and where the queries land (the median
    largest kernel value of a queried grasp to the training set, the pool's median of it,
    the share of far queries)."""
    needed = labels_needed(curves, metric)
    rows = []
    for key, model_rows in needed.groupby(CURVE_KEYS, sort=True):
        by = {s: g.set_index("realization") for s, g in model_rows.groupby("strategy")}
        for strategy, mine in by.items():
            row = {**dict(zip(CURVE_KEYS, key)), "strategy": strategy}
            row["batch_size"] = int(mine["batch_size"].iloc[0])
            row["target"] = float(mine["target"].iloc[0])
            row["realizations"], row["reached"] = len(mine), int(mine["reached"].sum())
            for column in ("labels", "rounds"):
                row[f"{column}_mean"], row[f"{column}_ci_low"], row[f"{column}_ci_high"] = (
                    mean_interval(mine[column])
                )
            row[f"{metric}_final_mean"] = float(mine[f"{metric}_final"].mean())
            size = row["batch_size"]
            references = [  # (its name in the columns, the strategy, what is compared)
                ("random", "random", ("labels", f"{metric}_final")),
                ("uncertainty", "uncertainty", ("labels", "rounds")),
            ]
            if size > 1:  # batches of the same size: random and top-b
                references += [
                    ("random_batch", f"random_b{size}", ("labels", f"{metric}_final")),
                    ("top_batch", f"uncertainty_b{size}", ("labels", f"{metric}_final")),
                ]
            for label, other, columns in references:
                if other == strategy or other not in by:
                    continue
                pair = pd.merge(
                    mine, by[other], left_index=True, right_index=True, suffixes=("", "_other")
                )
                for column in columns:
                    name = f"{column}_vs_{label}"
                    a, b = pair[column], pair[f"{column}_other"]
                    mean, low, high = mean_difference_interval(a, b)
                    row[f"diff_{name}"], row[f"ci_low_{name}"], row[f"ci_high_{name}"] = (
                        mean,
                        low,
                        high,
                    )
                    row[f"p_vs_{name}"] = paired_p_value(a, b)
            queries = curves[
                (curves["object"] == key[0])
                & (curves["kernel"] == key[1])
                & (curves["model"] == key[2])
                & (curves["strategy"] == strategy)
                & (curves["step"] > 0)
            ]
            if "queried_kernel" in queries and queries["queried_kernel"].notna().any():
                row["queried_kernel_median"] = float(queries["queried_kernel"].median())
                row["pool_kernel_median"] = float(queries["pool_kernel"].median())
                row["far_query_share"] = float((queries["queried_kernel"] < FAR_KERNEL).mean())
            rows.append(row)
    table = pd.DataFrame(rows)
    return with_holm(table) if len(table) else table
