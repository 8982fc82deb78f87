"""Which query strategy pays: labels and rounds to reach an error, where queries land, and
where the stopping rule (:mod:`graspstudy.learn.stopping`) stops.

The target of a model is the error its random-sampling curve reaches after all the added
samples (the mean over realizations). Each curve (one realization of one strategy, evaluated
at every round) needs the first number of added labels at which its error is at most that
target; a curve that never reaches it counts as needing one batch more than it was given.
Those counts compare strategies within a model; the models' targets differ, so across
models the ``common_*`` columns count the labels to one target for all of them: KLR's with
random sampling (the paper's baseline).
Strategies are compared paired by realization (the curves of one realization start from
the same initial set): the mean difference with its 95 % percentile-bootstrap interval over
the realizations of one dataset, the Wilcoxon signed-rank p-value and Holm's correction
over the table.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..learn.query import batch_name, batch_strategy
from ..learn.stopping import stop_round
from .summary import KEYS, mean_difference_interval, mean_interval, paired_p_value, with_holm

CURVE_KEYS = KEYS[:3]  # object, kernel, model: the curves of one model
# a query is "far" when its largest kernel value to every labeled grasp is below this (the
# kernel is 1 at the same grasp; uncertainty sampling's far queries sit at 0.001 to 0.14)
FAR_KERNEL = 0.15


def _every_round(curve: pd.DataFrame, added: int) -> bool:
    """Whether the curve is evaluated at every round up to ``added`` labels."""
    return curve["step"].max() == added and len(curve) == curve["round"].max() + 1


def _random_target(model_curves, metric):
    """The mean ``metric`` of a model's random-sampling curves at the last step (None
    without a random curve to the end)."""
    random = model_curves[model_curves["strategy"] == "random"]
    added = int(model_curves["step"].max())
    if not len(random) or random["step"].max() != added or not added:
        return None
    return float(random.loc[random["step"] == added, metric].mean())


def _first_reach(curve, metric, target, size) -> tuple[bool, int]:
    """(whether the curve reaches ``target`` (None: there is none), the labels added when it
    first does; one batch of ``size`` past its end where it never does)."""
    hit = curve.loc[curve[metric] <= target, "step"] if target is not None else curve["step"][:0]
    if len(hit):
        return True, int(hit.iloc[0])
    return False, int(curve["step"].max()) + size


def labels_needed(curves: pd.DataFrame, metric="test_error") -> pd.DataFrame:
    """Per model, strategy and realization: the labels added (``labels``) and rounds
    (``rounds``) until ``metric`` first reaches the model's target (``target``: its random
    curve's mean at the last step), ``reached`` False where it never does, and the same
    against the common target (``common_target``, ``common_reached``, ``common_labels``:
    KLR's random curve's; NaN without KLR); curves evaluated at checkpoints only are left
    out (their first step below the target is unknown)."""
    rows = []
    common = {
        key[:2]: _random_target(group, metric)
        for key, group in curves.groupby(CURVE_KEYS, sort=True)
        if key[2] == "klr"
    }
    for key, model_curves in curves.groupby(CURVE_KEYS, sort=True):
        added = int(model_curves["step"].max())
        target = _random_target(model_curves, metric)
        if target is None:
            continue  # no random curve to the end: no target
        common_target = common.get(key[:2])
        for (strategy, realization), curve in model_curves.groupby(
            ["strategy", "realization"], sort=True
        ):
            curve = curve.sort_values("step")
            if not _every_round(curve, added):
                continue
            size = batch_strategy(strategy)[1]
            reached, labels = _first_reach(curve, metric, target, size)
            common_reached, common_labels = _first_reach(curve, metric, common_target, size)
            rows.append(
                {
                    **dict(zip(CURVE_KEYS, key)),
                    "strategy": strategy,
                    "batch_size": size,
                    "realization": realization,
                    "target": target,
                    "reached": reached,
                    "labels": labels,
                    "rounds": labels // size,
                    "common_target": np.nan if common_target is None else common_target,
                    "common_reached": common_reached,
                    "common_labels": common_labels,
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
    queried = None
    if "queried_kernel" in curves:
        queries = curves[(curves["step"] > 0) & curves["queried_kernel"].notna()]
        far = (queries["queried_kernel"] < FAR_KERNEL).rename("far_query_share")
        grouped = queries.assign(far_query_share=far).groupby(KEYS)
        queried = grouped[["queried_kernel", "pool_kernel"]].median().add_suffix("_median")
        queried["far_query_share"] = grouped["far_query_share"].mean()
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
            row["common_target"] = float(mine["common_target"].iloc[0])
            row["common_reached"] = int(mine["common_reached"].sum())
            row["common_labels_mean"], row["common_labels_ci_low"], row["common_labels_ci_high"] = (
                mean_interval(mine["common_labels"])
            )
            row[f"{metric}_final_mean"] = float(mine[f"{metric}_final"].mean())
            size = row["batch_size"]
            references = [  # (its name in the columns, the strategy, what is compared)
                ("random", "random", ("labels", f"{metric}_final")),
                ("uncertainty", "uncertainty", ("labels", "rounds")),
            ]
            if size > 1:  # batches of the same size: random and top-b
                references += [
                    ("random_batch", batch_name("random", size), ("labels", f"{metric}_final")),
                    ("top_batch", batch_name("uncertainty", size), ("labels", f"{metric}_final")),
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
            if queried is not None and (*key, strategy) in queried.index:
                row.update(queried.loc[(*key, strategy)].astype(float).to_dict())
            rows.append(row)
    table = pd.DataFrame(rows)
    return with_holm(table) if len(table) else table


def stopping_rows(curves, threshold=0.99, window=3, metric="test_error", form="mean"):
    """The rule (of ``form``, :func:`graspstudy.learn.stopping.stop_round`) applied to each
    learning curve (one realization of one model and strategy,
    evaluated at every round, with ``stop_kappa``): where it stops (``stop_added``,
    ``stop_round``, the last round if it never does: ``stopped`` False), the ``metric``
    there, the best reached within the curve and at its end, and ``oracle_added``: the
    fewest added at which the curve first reached the stop's error (an oracle-informed stop
    with the same error)."""
    rows = []
    keys = [k for k in KEYS if k in curves.columns]
    for key, curve in curves.groupby([*keys, "realization"], sort=True):
        curve = curve.sort_values("step")
        kappas = curve["stop_kappa"].to_numpy(dtype=float)
        at = stop_round(kappas[1:], threshold, window, form)  # kappas[i + 1]: row i + 1 vs i
        row = len(curve) - 1 if at is None else at
        errors = curve[metric].to_numpy(dtype=float)
        steps = curve["step"].to_numpy()
        reached = np.flatnonzero(errors <= errors[row])
        rows.append(
            {
                **dict(zip([*keys, "realization"], key)),
                "threshold": threshold,
                "window": window,
                "form": form,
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
    out = []
    keys = [k for k in KEYS if k in rows.columns] + [
        k for k in ("threshold", "window", "form") if k in rows.columns
    ]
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
