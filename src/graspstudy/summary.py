"""Aggregating learning curves over realizations, as the paper's figures and table do."""

from __future__ import annotations

import numpy as np
import pandas as pd

METRICS = ("n_labeled", "error", "perplexity", "cross_entropy_perplexity", "test_error",
           "test_perplexity", "test_cross_entropy_perplexity")
CHECKPOINTS = (0, 10, 25, 50)  # samples added


def curve_statistics(curves: pd.DataFrame) -> pd.DataFrame:
    """Mean and standard deviation of each metric over realizations, per model, strategy
    and step (the curves and one-standard-deviation bands of Fig. 3-7)."""
    metrics = [m for m in METRICS if m in curves.columns]
    grouped = curves.groupby(["object", "model", "strategy", "step"], sort=True)[metrics]
    stats = grouped.agg(["mean", "std"])
    stats.columns = [f"{metric}_{stat}" for metric, stat in stats.columns]
    stats["realizations"] = grouped.size()
    return stats.reset_index()


def samples_to_reach(stats: pd.DataFrame, threshold: float) -> pd.Series:
    """Added samples until the mean validation error first reaches ``threshold`` (NaN if
    never), per object, model and strategy (the paper: 17 active vs 40 random for KLR)."""
    def first(group):
        hit = group.loc[group["error_mean"] <= threshold, "step"]
        return float(hit.iloc[0]) if len(hit) else np.nan

    return stats.groupby(["object", "model", "strategy"]).apply(first, include_groups=False)


def summary_table(stats: pd.DataFrame, threshold: float = 0.10) -> pd.DataFrame:
    """One row per object, model and strategy: metrics after 0, 10, 25 and 50 added samples
    and the samples needed to reach ``threshold`` validation error."""
    rows = []
    reach = samples_to_reach(stats, threshold)
    for key, group in stats.groupby(["object", "model", "strategy"], sort=True):
        row = dict(zip(("object", "model", "strategy"), key))
        indexed = group.set_index("step")
        for added in CHECKPOINTS:
            if added in indexed.index:
                for column in ("error_mean", "error_std", "perplexity_mean",
                               "test_error_mean"):
                    if column in indexed.columns:
                        row[f"{column}@{added}"] = round(float(indexed.loc[added, column]), 6)
        row[f"samples_to_{threshold:.0%}_error"] = reach[key]
        rows.append(row)
    return pd.DataFrame(rows)
