"""Aggregating learning curves over realizations, as the paper's figures and table do."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import bootstrap, t, ttest_1samp, wilcoxon
from statsmodels.stats.multitest import multipletests

from ..base.io import read_json, read_table
from ..base.names import CHECKPOINTS, CONSTANT_PREDICTORS, MAIN_KERNEL, SCORE_COLUMNS
from ..learn.query import PAPER_STRATEGIES

METRICS = (
    "n_labeled",
    "error",
    "perplexity",
    "cross_entropy_perplexity",
    "balanced_error",
    "brier",
    "log_loss",
    "auc",
    "train_share",
    "test_error",
    "test_perplexity",
    "test_cross_entropy_perplexity",
    "test_balanced_error",
    "test_brier",
    "test_log_loss",
    "test_auc",
)
SUMMARY_COLUMNS = (  # at each checkpoint
    "error_mean",
    "error_std",
    "perplexity_mean",
    "test_error_mean",
    "test_balanced_error_mean",
    "test_brier_mean",
    "test_cross_entropy_perplexity_mean",
    "test_log_loss_mean",
    "test_auc_mean",
)
KEYS = ["object", "kernel", "model", "strategy"]  # one curve (over realizations) per key


def curve_statistics(curves: pd.DataFrame) -> pd.DataFrame:
    """Mean and standard deviation of each metric over realizations, per object, kernel,
    model, strategy and step (the curves and one-standard-deviation bands of Fig. 3-7)."""
    metrics = [m for m in METRICS if m in curves.columns]
    grouped = curves.groupby([*KEYS, "step"], sort=True)[metrics]
    stats = grouped.agg(["mean", "std"])
    stats.columns = [f"{metric}_{stat}" for metric, stat in stats.columns]
    stats["realizations"] = grouped.size()
    return stats.reset_index()


def constant_predictors(datasets, labels_paths, steps) -> pd.DataFrame:
    """Curve statistics of the constant predictors (``CONSTANT_PREDICTORS``) per object
    (the folder of its ``dataset.json``; its ``labels.parquet`` in ``labels_paths``), scored
    on the test set as the curves are, flat over ``steps``: strategy ``constant``, the main
    kernel, ``{metric}_mean`` columns and a ``share`` (the constant p(success))."""
    from ..learn.metrics import scores

    labels_of = {Path(path).parent.name: path for path in labels_paths}
    rows = []
    for path in datasets:
        obj = Path(path).parent.name
        if obj not in labels_of:
            raise ValueError(f"{path}: no labels.parquet given for {obj}")
        data = read_json(path, ("labels", "test"))
        success = read_table(labels_of[obj], ("id", "success")).set_index("id")["success"]
        y_test = np.where(success.loc[data["test"]].to_numpy(dtype=bool), 1, -1)
        shares = {"labels": np.mean(np.asarray(data["labels"]) == 1), "test": np.mean(y_test == 1)}
        for model, of in CONSTANT_PREDICTORS.items():
            share = float(shares[of])
            proba = np.tile([1 - share, share], (len(y_test), 1))
            values = {f"{k}_mean": v for k, v in scores("test_", proba, y_test).items()}
            key = {"object": obj, "kernel": MAIN_KERNEL, "model": model, "strategy": "constant"}
            rows += [{**key, "step": step, "share": share, **values} for step in steps]
    return pd.DataFrame(rows)


def samples_to_reach(stats: pd.DataFrame, threshold: float) -> pd.Series:
    """Added samples until the mean validation error first reaches ``threshold`` (NaN if
    never, or if the curve is evaluated at the checkpoints only), per curve (the paper:
    17 active vs 40 random for KLR)."""

    def first(group):
        if len(group) != group["step"].max() + 1:  # checkpoints only: the step is unknown
            return np.nan
        hit = group.loc[group["error_mean"] <= threshold, "step"]
        return float(hit.iloc[0]) if len(hit) else np.nan

    return stats.groupby(KEYS).apply(first, include_groups=False)


def paired_p_value(a, b) -> float:
    """Two-sided Wilcoxon signed-rank test of paired samples; 1 when they never differ."""
    difference = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    if not np.any(difference):
        return 1.0
    return float(wilcoxon(a, b).pvalue)


BOOTSTRAP_RESAMPLES = 9999
BOOTSTRAP_SEED = 0  # the intervals are part of the results: the same every run


def mean_difference_interval(a, b, confidence=0.95) -> tuple[float, float, float]:
    """(mean of a - b, and its percentile-bootstrap interval over the pairs)."""
    return mean_interval(np.asarray(a, dtype=float) - np.asarray(b, dtype=float), confidence)


def mean_interval(values, confidence=0.95) -> tuple[float, float, float]:
    """(the mean of ``values``, and its percentile-bootstrap interval over them)."""
    values = np.asarray(values, dtype=float)
    mean = float(values.mean())
    if np.ptp(values) == 0:
        return mean, mean, mean
    result = bootstrap(
        (values,),
        np.mean,
        n_resamples=BOOTSTRAP_RESAMPLES,
        confidence_level=confidence,
        method="percentile",
        rng=np.random.default_rng(BOOTSTRAP_SEED),
    )
    return mean, float(result.confidence_interval.low), float(result.confidence_interval.high)


def fold_mean_test(difference, folds, confidence=0.95) -> tuple[float, float, float]:
    """(p, interval low, high) of the mean of ``difference`` with the fold as the unit:
    the realizations of one fold share their validation set and so are not independent;
    a one-sample t-test and t interval over the per-fold means (p = 1 when they never
    differ, NaN with fewer than two folds)."""
    means = pd.Series(np.asarray(difference, dtype=float)).groupby(np.asarray(folds)).mean()
    if len(means) < 2:
        return np.nan, np.nan, np.nan
    centre = float(means.mean())
    if np.ptp(means) == 0:
        return (1.0 if centre == 0 else 0.0), centre, centre
    half = t.ppf((1 + confidence) / 2, len(means) - 1) * means.std(ddof=1) / np.sqrt(len(means))
    return float(ttest_1samp(means, 0.0).pvalue), centre - half, centre + half


def tested_at_initial_step(strategy, baseline_strategy, strategies) -> bool:
    """Whether a comparison is tested at the initial step, which every strategy shares:
    strategies against each other never (nothing differs), models once (with random
    sampling, or the first strategy without it), not again for each strategy."""
    first = "random" if "random" in strategies else sorted(strategies)[0]
    return strategy == baseline_strategy == first


# the measures the paired tests compare (their columns' infix): the paper's validation error,
# and the headline's threshold-free and class-balanced measures on the test set
TESTED_METRICS = {
    "error": "",
    "test_balanced_error": "test_balanced_error_",
    "test_auc": "test_auc_",
}


def paired_tests(curves: pd.DataFrame, baseline_model="klr", baseline_strategy="random"):
    """Per curve and checkpoint, its validation error (and each of ``TESTED_METRICS``, its
    name in the columns after ``p_``, ``diff_``, ...) against the baseline model's (same
    strategy) and against the baseline strategy's (same model), paired by realization
    (every curve starts from the same realizations; at the initial step, which every
    strategy shares, only the random-sampling rows are tested): the Wilcoxon signed-rank p-value
    (``p_vs_*``), the mean difference (this curve minus the other, ``diff_vs_*``) and its
    95 % bootstrap interval (``ci_low_vs_*``, ``ci_high_vs_*``), and the p-value after
    Holm's correction across every test of its family (``p_holm_vs_*``, ``holm_family``:
    the paper's strategies, or the strategies beyond it).

    The realizations share one labeled set of 200 and its folds: these tests say how
    sure the comparison is on this dataset, not across datasets. Within it, the
    realizations of one fold share its validation set: ``p_folds_vs_*`` and
    ``ci_low_folds_vs_*``/``ci_high_folds_vs_*`` take the fold as the unit
    (:func:`fold_mean_test`), Holm-corrected as the others."""
    folds = curves.drop_duplicates(["object", "realization"]).set_index(["object", "realization"])[
        "fold"
    ]
    rows = {}
    for metric, infix in TESTED_METRICS.items():
        if metric in curves.columns:
            _paired_tests_of(curves, metric, infix, folds, rows, baseline_model, baseline_strategy)
    table = pd.DataFrame(list(rows.values()))
    if table.empty:
        return table
    # the paper's strategies are one family of tests, the strategies beyond it another: the
    # extension does not dilute the paper's comparisons
    table["holm_family"] = np.where(table["strategy"].isin(PAPER_STRATEGIES), "paper", "strategies")
    return with_holm(table, table["holm_family"])


def _paired_tests_of(curves, metric, infix, folds, rows, baseline_model, baseline_strategy):
    """The tests of ``metric`` into ``rows`` (one dict per curve, by its key)."""
    values = curves.pivot_table(
        index=["object", "kernel", "step", "realization"],
        columns=["model", "strategy"],
        values=metric,
    )
    for (obj, kernel), table in values.groupby(level=["object", "kernel"]):
        table = table.dropna(axis=1, how="all")  # the curves of this object and kernel
        strategies = {s for _, s in table.columns}
        for model, strategy in table.columns:
            key = {"object": obj, "kernel": kernel, "model": model, "strategy": strategy}
            row = rows.setdefault(tuple(key.values()), key)
            for added in CHECKPOINTS:
                if added not in table.index.get_level_values("step"):
                    continue
                at = table.xs(added, level="step")
                for name, other in (
                    ("klr", (baseline_model, strategy)),
                    ("random", (model, baseline_strategy)),
                ):
                    if added == 0 and not tested_at_initial_step(strategy, other[1], strategies):
                        continue  # the strategies share the initial step
                    if other != (model, strategy) and other in at.columns:
                        pair = at[[(model, strategy), other]].dropna()
                        if not len(pair):
                            continue
                        a, b = pair.iloc[:, 0], pair.iloc[:, 1]
                        suffix = f"{infix}vs_{name}@{added}"
                        row[f"p_{suffix}"] = paired_p_value(a, b)
                        mean, low, high = mean_difference_interval(a, b)
                        row[f"diff_{suffix}"] = round(mean, 6)
                        row[f"ci_low_{suffix}"] = round(low, 6)
                        row[f"ci_high_{suffix}"] = round(high, 6)
                        fold = folds.loc[obj].loc[pair.index.get_level_values("realization")]
                        p, low, high = fold_mean_test(a.to_numpy() - b.to_numpy(), fold)
                        row[f"p_folds_{suffix}"] = p
                        row[f"ci_low_folds_{suffix}"] = round(low, 6)
                        row[f"ci_high_folds_{suffix}"] = round(high, 6)


def with_holm(table: pd.DataFrame, family=None) -> pd.DataFrame:
    """``p_holm_*`` beside each ``p_*`` column: Holm's step-down correction over all the
    p-values of the table, one family, or of each group of rows with the same ``family``
    (one label per row). Each kind of test (its columns' name before ``_vs_``: the measure,
    and over realizations or over fold means) is corrected apart: they test the same
    differences again."""
    table = table.copy()
    labels = np.zeros(len(table)) if family is None else np.asarray(family)
    kinds = {}
    for column in table.columns:
        if column.startswith("p_") and not column.startswith("p_holm_") and "_vs_" in column:
            kinds.setdefault(column.split("_vs_")[0], []).append(column)
    for columns in kinds.values():
        values = table[columns].to_numpy(dtype=float)
        corrected = np.full(values.shape, np.nan)
        for label in pd.unique(labels):
            rows = labels == label
            block = values[rows]
            present = ~np.isnan(block)
            if present.any():
                out = np.full(block.shape, np.nan)
                out[present] = multipletests(block[present], method="holm")[1]
                corrected[rows] = out
        for j, column in enumerate(columns):
            table[column.replace("p_", "p_holm_", 1)] = corrected[:, j]
    return table


def summary_table(
    stats: pd.DataFrame, curves: pd.DataFrame | None = None, threshold: float = 0.10
) -> pd.DataFrame:
    """One row per curve: metrics after 0, 10, 25 and 50 added samples, the samples needed
    to reach ``threshold`` validation error and, given the ``curves``, the paired tests."""
    rows = []
    reach = samples_to_reach(stats, threshold)
    for key, group in stats.groupby(KEYS, sort=True):
        row = dict(zip(KEYS, key))
        indexed = group.set_index("step")
        for added in CHECKPOINTS:
            if added in indexed.index:
                for column in SUMMARY_COLUMNS:
                    if column in indexed.columns:
                        row[f"{column}@{added}"] = round(float(indexed.loc[added, column]), 6)
        row[f"samples_to_{threshold:.0%}_error"] = reach[key]
        rows.append(row)
    table = pd.DataFrame(rows)
    if curves is not None:
        table = table.merge(paired_tests(curves), on=KEYS, how="left")
        # the realizations share one labeled set: results/replicates.csv pairs datasets
        table["tests_paired_over"] = "realizations of one dataset"
    return table


def unlabeled_size_table(curves: pd.DataFrame) -> pd.DataFrame:
    """Validation error (mean and standard deviation over realizations) after each reached
    checkpoint but the initial step (or the last step, if none is reached), per object,
    model, strategy and unlabeled-set size."""
    reached = [k for k in CHECKPOINTS if k and k in set(curves["step"])] or [
        int(curves["step"].max())
    ]
    at = curves[curves["step"].isin(reached)]
    table = at.groupby(["object", "model", "strategy", "unlabeled", "step"], sort=True)[
        "error"
    ].agg(["mean", "std", "size"])
    return table.rename(
        columns={"mean": "error_mean", "std": "error_std", "size": "realizations"}
    ).reset_index()


# the measures the unlabeled sizes are compared on (each realization's own test set)
UNLABELED_PAIRED = ("test_balanced_error", "test_auc", "error")


def unlabeled_size_paired(curves: pd.DataFrame) -> pd.DataFrame:
    """SSKLR on each smaller unlabeled set against the study's full one, paired: the same
    realizations (labeled sets, folds, test set), the smaller set a nested subset of the
    full one. KLR reads no unlabeled grasp, so this difference is also the difference of
    the differences SSKLR - KLR. Per object, strategy, size and checkpoint, each measure's
    mean difference (smaller minus full) with the fold as the unit (t interval, p); rows
    with ``object`` = pooled: the objects' mean with its t interval on k - 1 df (the object
    the unit), where there are two or more."""
    rows = []
    ssklr = curves[curves["model"] == "ssklr"]
    reached = [k for k in CHECKPOINTS if k in set(ssklr["step"])]
    for (obj, strategy), table in ssklr.groupby(["object", "strategy"], sort=True):
        full = int(table["unlabeled"].max())
        for size in sorted(set(table["unlabeled"]) - {full}):
            for step in reached:
                if step == 0 and strategy != "random":
                    continue  # the strategies share the initial step
                at = table[table["step"] == step]
                small = at[at["unlabeled"] == size].set_index("realization")
                large = at[at["unlabeled"] == full].set_index("realization")
                common = small.index.intersection(large.index)
                for measure in [m for m in UNLABELED_PAIRED if m in at.columns]:
                    d = (small.loc[common, measure] - large.loc[common, measure]).to_numpy()
                    p, low, high = fold_mean_test(d, large.loc[common, "fold"].to_numpy())
                    rows.append({"object": obj, "strategy": strategy, "unlabeled": size,
                                 "full": full, "step": step, "measure": measure,
                                 "n": len(common), "diff": float(d.mean()), "ci_low": low,
                                 "ci_high": high, "p": p})  # fmt: skip
    table = pd.DataFrame(rows)
    pooled = []
    keys = ["strategy", "unlabeled", "step", "measure"]
    for key, group in table.groupby(keys, sort=True) if len(table) else []:
        k = len(group)
        if k < 2:
            continue
        p, low, high = fold_mean_test(group["diff"], group["object"])  # the object the unit
        pooled.append({"object": "pooled", **dict(zip(keys, key)), "full": group["full"].max(),
                       "n": k, "diff": float(group["diff"].mean()), "ci_low": low,
                       "ci_high": high, "p": p})  # fmt: skip
    return pd.concat([table, pd.DataFrame(pooled)], ignore_index=True)


# what every curve table holds (graspstudy.study.curves)
CURVE_COLUMNS = ("model", "strategy", "realization", "step", "error")


def read_curves(paths) -> pd.DataFrame:
    """Curve tables of ``results/{object}/curves/*.parquet``, with their object's name."""
    return pd.concat(
        [
            read_table(path, CURVE_COLUMNS).assign(object=Path(path).parent.parent.name)
            for path in paths
        ],
        ignore_index=True,
    )


SELECTION_COLUMNS = (
    "selected",
    "selection_error",
    "selected_at_edge",
    "nested_selected",
    "nested_selection_error",
    "edge_gap_se",
    "wide_selected",
    "wide_selection_error",
    "wide_selected_at_edge",
    "wide_edge_gap_se",
)


def grid_ends(grid: list[dict]) -> dict:
    """{hyperparameter: (lowest, highest value)} of a selection ``grid``'s rows, for the
    hyperparameters with more than one value (one value has no edge)."""
    names = {name for row in grid for name in row if name not in SCORE_COLUMNS}
    ends = {}
    for name in names:
        values = sorted({row[name] for row in grid if name in row})
        if len(values) > 1:
            ends[name] = (values[0], values[-1])
    return ends


def grid_edges(selected: dict, grid: list[dict], ends: dict | None = None) -> str:
    """The hyperparameters of ``selected`` that sit at an edge of the ``grid`` (its rows:
    one value per hyperparameter each; ``ends``: its :func:`grid_ends`, computed unless
    given), as ``name=low`` or ``name=high`` joined by "; "; "" when none does (a grid with
    one value of a hyperparameter has no edge there)."""
    ends = grid_ends(grid) if ends is None else ends
    edges = []
    for name, value in sorted(selected.items()):
        if name in ends and value in ends[name]:
            edges.append(f"{name}={'low' if value == ends[name][0] else 'high'}")
    return "; ".join(edges)


def edge_gap(selected: dict, grid: list[dict], realizations, score="error") -> float:
    """How much an edge decides a choice at an edge of the ``grid``: the lowest mean
    ``score`` (the one the selection minimised) of the grid points with no hyperparameter at
    an edge, minus the choice's, in standard errors of the choice's mean (its spread over
    ``realizations``); 0 for a choice inside the grid, NaN without inner points or without
    the count. Below about 1 the edge point's lead is within the selection's noise."""
    ends = grid_ends(grid)
    if not grid_edges(selected, grid, ends):
        return 0.0
    chosen = chosen_row(selected, grid)
    inner = [
        row[f"mean_{score}"]
        for row in grid
        if not any(name in row and row[name] in pair for name, pair in ends.items())
    ]
    if not inner or not realizations or not chosen[f"std_{score}"] > 0:
        return float("nan")
    standard_error = chosen[f"std_{score}"] / np.sqrt(realizations)
    return float((min(inner) - chosen[f"mean_{score}"]) / standard_error)


def chosen_row(selected: dict, grid: list[dict]) -> dict:
    """The row of a selection ``grid`` of the ``selected`` hyperparameters."""
    return next(row for row in grid if all(row.get(k) == v for k, v in selected.items()))


def add_selections(summary: pd.DataFrame, paths) -> pd.DataFrame:
    """The summary with each model's selections (``results/{object}/selection/*.json``):
    the paper's choice and its validation error, the nested choices and their honest error,
    the wider grid's choice (``{model}_wide.json``) and its error; a choice's edge gap in
    the score its selection minimised.
    Every kernel's curves use the hyperparameters selected with the main kernel."""
    selection = {}
    for path in paths:
        data = read_json(path, ("model",))
        entry = selection.setdefault((Path(path).parent.parent.name, data["model"]), {})
        for key, prefix in (("paper", ""), ("wide", "wide_")):
            if key in data:
                entry[f"{prefix}selected"] = json.dumps(data[key], sort_keys=True)
                chosen = chosen_row(data[key], data["grid"])
                entry[f"{prefix}selection_error"] = chosen["mean_error"]
                entry[f"{prefix}selected_at_edge"] = grid_edges(data[key], data["grid"])
                entry[f"{prefix}edge_gap_se"] = edge_gap(
                    data[key], data["grid"], data.get("realizations"), data.get("score", "error")
                )
        if "nested" in data:
            entry["nested_selected"] = json.dumps(data["nested"], sort_keys=True)
            entry["nested_selection_error"] = data["mean_error"]
    summary = summary.copy()
    for column in SELECTION_COLUMNS:
        summary[column] = [
            selection.get((o, m), {}).get(column)
            for o, m in zip(summary["object"], summary["model"])
        ]
    return summary


def kernel_table(paths) -> pd.DataFrame:
    """One row per Gram summary (``results/{object}/gram*.json``): object, kernel,
    bandwidths, rank and the negative spectral mass the projection removed."""
    rows = []
    for path in paths:
        summary = read_json(path)
        rows.append(
            {
                "object": Path(path).parent.name,
                "kernel": summary["rotation"],
                **{k: v for k, v in summary.items() if k != "rotation"},
            }
        )
    table = pd.DataFrame(rows)
    if "bandwidth_scale" in table.columns:  # the wider grid's Grams (1: the paper's bandwidths)
        table["bandwidth_scale"] = table["bandwidth_scale"].fillna(1.0)
        return table.sort_values(["object", "kernel", "bandwidth_scale"])
    return table.sort_values(["object", "kernel"])


def stack_objects(tables: dict) -> pd.DataFrame:
    """One table of every object's (``tables``: object name -> table), ``object`` first."""
    table = pd.concat(
        [frame.assign(object=name) for name, frame in tables.items()], ignore_index=True
    )
    table.insert(0, "object", table.pop("object"))
    return table


def summary_long(summary: pd.DataFrame) -> pd.DataFrame:
    """``summary``'s values at the checkpoints as a tidy table: one row per row of the
    summary (its object, kernel, model, strategy), quantity (a column of the summary less its
    ``@step``, e.g. ``diff_test_auc_vs_klr``) and step, beside the wide table."""
    keys = [c for c in ("object", "kernel", "model", "strategy") if c in summary.columns]
    stepped = [c for c in summary.columns if "@" in c]
    long = summary.melt(id_vars=keys, value_vars=stepped, var_name="column")
    long = long.dropna(subset=["value"])
    long[["quantity", "step"]] = long["column"].str.rsplit("@", n=1, expand=True)
    long["step"] = long["step"].astype(int)
    return long[[*keys, "quantity", "step", "value"]].reset_index(drop=True)
