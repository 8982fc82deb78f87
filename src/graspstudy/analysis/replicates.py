"""Independent replicates of the offline study, and the headline tests paired over them.

A replicate draws its own balanced labeled set, unlabeled set and test set from the
object's hypotheses (``study.dataset.choose_dataset`` with its own seed), its own folds and
initial sets, and selects its own hyperparameters. Its realizations share that one
dataset, so the replicate, not the realization, is the independent unit: each replicate
contributes one number per curve and step (the mean over its realizations), and the
comparisons are paired over replicates.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import ttest_rel

from ..base.io import read_table
from ..base.names import CHECKPOINTS
from .summary import CURVE_COLUMNS, mean_difference_interval, tested_at_initial_step, with_holm

METRICS = ("test_error", "test_balanced_error")  # on each replicate's natural test set
METHOD = "paired t-test over replicates (two-sided), t interval; Holm over the table"
KEYS = ["object", "model", "strategy", "step"]


def replicate_of(path) -> tuple[str, int]:
    """(object, replicate) of a curve file: ``results/{object}/curves/*.parquet`` is
    replicate 0 (the main study), ``results/{object}/replicates/{k}/curves/*.parquet``
    replicate k."""
    parts = Path(path).parts
    if len(parts) >= 5 and parts[-4] == "replicates":
        return parts[-5], int(parts[-3])
    if len(parts) >= 3 and parts[-2] == "curves":
        return parts[-3], 0
    raise ValueError(f"{path}: not a curve file of results/{{object}}[/replicates/{{k}}]/curves")


def read_replicate_curves(paths) -> pd.DataFrame:
    """Curve tables with their object and replicate."""
    tables = []
    for path in paths:
        obj, replicate = replicate_of(path)
        tables.append(read_table(path, CURVE_COLUMNS).assign(object=obj, replicate=replicate))
    return pd.concat(tables, ignore_index=True)


def replicate_means(curves: pd.DataFrame, metrics=METRICS) -> pd.DataFrame:
    """Each replicate's mean over its realizations of ``metrics``, per object, model,
    strategy and step."""
    metrics = [m for m in metrics if m in curves.columns]
    means = curves.groupby(["replicate", *KEYS], sort=True)[metrics].mean()
    return means.reset_index()


def comparisons(models, strategies, baseline_model="klr", baseline_strategy="random"):
    """The headline pairs ((model, strategy) against (model, strategy)): every other model
    against the baseline model with the same strategy, every other strategy against the
    baseline strategy with the same model."""
    pairs = []
    for strategy in strategies:
        for model in models:
            if model != baseline_model and baseline_model in models:
                pairs.append(((model, strategy), (baseline_model, strategy)))
    for model in models:
        for strategy in strategies:
            if strategy != baseline_strategy and baseline_strategy in strategies:
                pairs.append(((model, strategy), (model, baseline_strategy)))
    return pairs


def paired_over_replicates(a, b) -> dict:
    """The paired t-test of ``a`` against ``b`` (one value per replicate): the mean
    difference a - b with its 95 % t interval and its percentile-bootstrap interval, the
    two-sided p-value, and in how many replicates a is lower."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    difference = a - b
    mean = float(difference.mean())
    if np.ptp(difference) == 0:  # no spread: the t statistic is undefined
        low = high = mean
        p = 1.0 if mean == 0 else np.nan
    else:
        test = ttest_rel(a, b)
        interval = test.confidence_interval(0.95)
        low, high, p = float(interval.low), float(interval.high), float(test.pvalue)
    _, boot_low, boot_high = mean_difference_interval(a, b)
    return {
        "replicates": len(a),
        "mean": round(float(a.mean()), 6),
        "baseline_mean": round(float(b.mean()), 6),
        "diff": round(mean, 6),
        "ci_low": round(low, 6),
        "ci_high": round(high, 6),
        "boot_low": round(boot_low, 6),
        "boot_high": round(boot_high, 6),
        "p_vs_baseline": p,
        "lower_in": int((difference < 0).sum()),
    }


def replicate_pairs(means: pd.DataFrame, steps=CHECKPOINTS, metrics=METRICS):
    """Each headline comparison at ``steps`` added samples, per object and metric (of
    ``metrics``), over the replicates that have both curves (two at least): (its keys:
    object, metric, model, strategy, baseline_model, baseline_strategy, added; the pair, a
    table of the two curves' means indexed by replicate)."""
    metrics = [m for m in metrics if m in means.columns]
    for obj, table in means.groupby("object", sort=True):
        curves = sorted(set(zip(table["model"], table["strategy"])))
        models = sorted({m for m, _ in curves})
        strategies = sorted({s for _, s in curves})
        for metric in metrics:
            wide = table.pivot_table(
                index=["step", "replicate"], columns=["model", "strategy"], values=metric
            )
            for this, other in comparisons(models, strategies):
                if this not in wide.columns or other not in wide.columns:
                    continue
                for step in steps:
                    if step not in wide.index.get_level_values("step"):
                        continue
                    if step == 0 and not tested_at_initial_step(this[1], other[1], strategies):
                        continue
                    pair = wide.xs(step, level="step")[[this, other]].dropna()
                    if len(pair) < 2:
                        continue
                    keys = {
                        "object": obj,
                        "metric": metric,
                        "model": this[0],
                        "strategy": this[1],
                        "baseline_model": other[0],
                        "baseline_strategy": other[1],
                        "added": step,
                    }
                    yield keys, pair.set_axis(["value", "baseline"], axis=1)


def replicate_tests(means: pd.DataFrame, steps=CHECKPOINTS, metrics=METRICS) -> pd.DataFrame:
    """The headline comparisons at ``steps`` added samples, per object and metric (of
    ``metrics``), paired over the replicates that have both curves; ``p_holm_vs_baseline``
    is Holm's correction over every test of the table (one family)."""
    rows = [
        {**keys, **paired_over_replicates(pair["value"], pair["baseline"])}
        for keys, pair in replicate_pairs(means, steps, metrics)
    ]
    if not rows:
        raise ValueError("no comparison has two replicates with both curves")
    table = with_holm(pd.DataFrame(rows))
    table["method"] = METHOD
    return table


def _t_band(values) -> tuple[float, float]:
    """(mean, half-width of its 95 % t interval) of one value per replicate."""
    from scipy.stats import t

    values = np.asarray(values, dtype=float)
    if len(values) < 2:
        return float(values.mean()), 0.0
    half = t.ppf(0.975, len(values) - 1) * values.std(ddof=1) / np.sqrt(len(values))
    return float(values.mean()), float(half)


def replicate_bands(means: pd.DataFrame, metric: str = "test_error") -> pd.DataFrame:
    """The replicates figure's curves: per object and step, the mean over replicates of
    ``metric`` with the half-width of its 95 % t interval, for every curve (``model``,
    ``strategy``) and every headline difference (``model`` - ``baseline_model``, ...)."""
    rows = []
    for (obj, step), table in means.groupby(["object", "step"], sort=True):
        wide = table.pivot_table(index="replicate", columns=["model", "strategy"], values=metric)
        curves = list(wide.columns)
        models = sorted({m for m, _ in curves})
        strategies = sorted({s for _, s in curves})
        bands = [(this, (None, None), wide[this].dropna()) for this in curves]
        for this, other in comparisons(models, strategies):
            pair = wide[[this, other]].dropna()
            bands.append((this, other, pair[this] - pair[other]))
        for this, other, values in bands:
            mean, half = _t_band(values)
            rows.append(
                {
                    "object": obj,
                    "step": step,
                    "model": this[0],
                    "strategy": this[1],
                    "baseline_model": other[0],
                    "baseline_strategy": other[1],
                    "mean": mean,
                    "half_width": half,
                }
            )
    return pd.DataFrame(rows)
