"""The headline comparisons across objects: per object over its replicates, pooled over the
objects by a random-effects model on the replicates.

Each object contributes one effect per comparison, metric and step: the mean over its
independent replicates of the paired difference (SSKLR - KLR with the same strategy,
uncertainty - random sampling with the same model; each replicate's realizations averaged
first, ``analysis.replicates``), with its 95 % t interval over the replicates. The objects
are pooled on the replicate-level differences themselves, by one model,
``diff = mu + u_object + e`` (statsmodels' ``MixedLM``, REML; the between-object variance
``tau2``, the within-object variance ``sigma2`` pooled over every object), so that an
object's variance is not estimated from its own two or three replicates (inverse-variance
weights on 2 degrees of freedom are erratic, and objects whose replicates agree exactly
would weigh infinitely, or be dropped); ``mu`` gets a t interval on k - 1 degrees of
freedom. Beside it, the unweighted mean over the objects with its t interval on k - 1
degrees of freedom (the object the unit). Whether the objects differ is a permutation test
of the one-way F statistic (the replicates shuffled across objects: exact under the null
that every object's differences come from one distribution, at any replicate count),
never Cochran's Q, whose chi-squared reference needs known variances.
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
from scipy.stats import t

from ..base.names import CHECKPOINTS, POOLED
from .replicates import replicate_tests
from .summary import fold_mean_test

# lower is better for the error, higher for the AUC: the differences keep their sign
METRICS = ("test_balanced_error", "test_auc")
POOLING = (
    "random-effects model on the replicates (statsmodels MixedLM, REML; t interval on k - 1 "
    "df), beside the unweighted mean over objects (t on k - 1 df); heterogeneity: permutation "
    "F test; per object: mean over replicates, t interval"
)
PERMUTATIONS = 9999  # resamples of the heterogeneity test (its p resolves to 1e-4)
# the replicate-level rows the pooling reads (objects_replicates.csv)
REPLICATE_COLUMNS = ("group", "object", "metric", "comparison", "added", "replicate", "diff")
# what objects-forest needs of a run's objects.csv
EFFECT_COLUMNS = (
    "group",
    "object",
    "metric",
    "comparison",
    "added",
    "n",
    "diff",
    "se",
    "ci_low",
    "ci_high",
)


def comparison_name(model, strategy, base_model, base_strategy) -> str:
    """``ssklr - klr (uncertainty)`` or ``uncertainty - random (klr)``."""
    if model != base_model:
        return f"{model} - {base_model} ({strategy})"
    return f"{strategy} - {base_strategy} ({model})"


def object_effects(means: pd.DataFrame, groups: dict, steps=CHECKPOINTS) -> pd.DataFrame:
    """One row per object, metric, comparison and step (of ``steps``) where at least two
    replicates hold both curves: the mean paired difference over replicates with its 95 %
    t interval and p (``replicate_tests``), and its standard error. ``means``: each
    replicate's means (``replicate_means``); ``groups``: each object's group (library, user
    mesh, pybullet_random)."""
    tests = replicate_tests(means, steps, METRICS)
    half = tests["ci_high"] - tests["diff"]
    return pd.DataFrame(
        {
            "group": [groups.get(o, "library") for o in tests["object"]],
            "object": tests["object"],
            "metric": tests["metric"],
            "comparison": [
                comparison_name(*row)
                for row in zip(
                    tests["model"],
                    tests["strategy"],
                    tests["baseline_model"],
                    tests["baseline_strategy"],
                )
            ],
            "added": tests["added"],
            "n": tests["replicates"],
            "diff": tests["diff"],
            # the t interval's half-width over its quantile: the mean's standard error
            "se": half / t.ppf(0.975, tests["replicates"] - 1),
            "ci_low": tests["ci_low"],
            "ci_high": tests["ci_high"],
            "p": tests["p_vs_baseline"],
        }
    )


def replicate_differences(means: pd.DataFrame, groups: dict, steps=CHECKPOINTS) -> pd.DataFrame:
    """The pooling's rows: one per object, metric, comparison, step and replicate, the
    replicate's paired difference (of its realizations' means), for the comparisons that
    :func:`object_effects` makes."""
    from .replicates import replicate_pairs

    rows = []
    for keys, pair in replicate_pairs(means, steps, METRICS):
        comparison = comparison_name(
            keys["model"], keys["strategy"], keys["baseline_model"], keys["baseline_strategy"]
        )
        for replicate, (value, baseline) in pair.iterrows():
            rows.append({
                "group": groups.get(keys["object"], "library"),
                "object": keys["object"],
                "metric": keys["metric"],
                "comparison": comparison,
                "added": keys["added"],
                "replicate": int(replicate),
                "diff": round(float(value - baseline), 6),
            })  # fmt: skip
    return pd.DataFrame(rows, columns=[*REPLICATE_COLUMNS])


def _f_statistic(*samples, axis=-1):
    from scipy.stats import f_oneway

    with np.errstate(divide="ignore", invalid="ignore"), warnings.catch_warnings():
        warnings.simplefilter("ignore")  # no spread within the objects: F is infinite
        return f_oneway(*samples, axis=axis).statistic


def heterogeneity_p(rows: pd.DataFrame, resamples=PERMUTATIONS, seed=0) -> float:
    """The permutation test of whether the objects' differences differ: the one-way F
    statistic of the replicate-level ``rows`` against its distribution over ``resamples``
    shuffles of the replicates across objects (seeded: the same rows give the same p)."""
    from scipy.stats import permutation_test

    samples = [g["diff"].to_numpy(float) for _, g in rows.groupby("object", sort=True)]
    if np.ptp(rows["diff"].to_numpy(float)) == 0:
        return 1.0  # every replicate alike: nothing to tell the objects apart by
    result = permutation_test(
        samples,
        _f_statistic,
        permutation_type="independent",
        vectorized=True,
        n_resamples=resamples,
        alternative="greater",
        random_state=np.random.default_rng(seed),
    )
    return float(result.pvalue)


def _mixed_model(rows: pd.DataFrame):
    """(mu, its standard error, tau^2, sigma^2) of ``diff = mu + u_object + e``: the
    variance components by REML (statsmodels' MixedLM), mu by generalized least squares
    given them (each object's mean weighted by 1 / (tau^2 + sigma^2 / its replicates),
    which stays finite with tau^2 on its boundary, 0, where MixedLM's own standard error
    can blow up); where the model cannot be fitted, the unweighted estimate."""
    from statsmodels.regression.mixed_linear_model import MixedLM

    y = rows["diff"].to_numpy(float)
    by = rows.groupby("object", sort=True)["diff"]
    means, counts = by.mean().to_numpy(float), by.size().to_numpy(float)
    with warnings.catch_warnings():
        # tau^2 on the boundary (0) and tiny samples: statsmodels warns, the fit stands
        warnings.simplefilter("ignore")
        try:
            fit = MixedLM(y, np.ones((len(y), 1)), groups=rows["object"].to_numpy()).fit(reml=True)
            tau2, sigma2 = float(np.asarray(fit.cov_re)[0, 0]), float(fit.scale)
        except (np.linalg.LinAlgError, ValueError):
            tau2 = sigma2 = np.nan
    variance = max(tau2, 0.0) + sigma2 / counts
    if not (np.isfinite(variance).all() and (variance > 0).all()):
        spread = float(means.std(ddof=1))
        return float(means.mean()), spread / np.sqrt(len(means)), spread**2, 0.0
    weights = 1.0 / variance
    mu = float((weights * means).sum() / weights.sum())
    return mu, float(np.sqrt(1.0 / weights.sum())), max(tau2, 0.0), sigma2


def pool(rows: pd.DataFrame, resamples=PERMUTATIONS) -> dict:
    """The estimates over the objects of the replicate-level ``rows`` (one comparison,
    metric and step; :func:`replicate_differences`): the random-effects model's ``diff``
    with its t interval on k - 1 df, ``tau2`` and ``sigma2``; the unweighted mean over
    objects (``mean_unweighted``, t interval on k - 1 df); the heterogeneity test's
    ``p_het``; ``n`` objects, ``replicates`` rows. Every object counts, whatever its
    replicates' spread."""
    means = rows.groupby("object", sort=True)["diff"].mean()
    k = len(means)
    row = {"n": k, "replicates": len(rows)}
    names = ("diff", "ci_low", "ci_high", "se", "tau2", "sigma2", "mean_unweighted",
             "mean_ci_low", "mean_ci_high", "p_het")  # fmt: skip
    if k < 2:
        return {**row, **dict.fromkeys(names, np.nan)}
    quantile = t.ppf(0.975, k - 1)
    mu, se, tau2, sigma2 = _mixed_model(rows)
    _, mean_low, mean_high = fold_mean_test(means.to_numpy(), means.index)  # the object the unit
    return {
        **row,
        "diff": mu,
        "ci_low": mu - quantile * se,
        "ci_high": mu + quantile * se,
        "se": se,
        "tau2": max(0.0, tau2),
        "sigma2": sigma2,
        "mean_unweighted": float(means.mean()),
        "mean_ci_low": mean_low,
        "mean_ci_high": mean_high,
        "p_het": heterogeneity_p(rows, resamples),
    }


def objects_table(effects: pd.DataFrame, differences: pd.DataFrame, resamples=PERMUTATIONS):
    """The per-object ``effects`` and, per group (and over all groups where there are
    several), the pooled rows (``object`` = "pooled") of their replicate-level
    ``differences`` (:func:`pool`)."""
    keys = ["metric", "comparison", "added"]
    pooled = []
    groups = sorted(effects["group"].unique())
    scopes = [(g, differences[differences["group"] == g]) for g in groups]
    if len(groups) > 1:
        scopes.append(("all", differences))
    for group, table in scopes:
        for key, rows in table.groupby(keys, sort=True):
            pooled.append(
                {"group": group, "object": POOLED, **dict(zip(keys, key)), **pool(rows, resamples)}
            )
    table = pd.concat([effects, pd.DataFrame(pooled)], ignore_index=True)
    table["method"] = POOLING
    columns = [
        "group",
        "object",
        *keys,
        "n",
        "replicates",
        "diff",
        "se",
        "ci_low",
        "ci_high",
        "p",
        "tau2",
        "sigma2",
        "mean_unweighted",
        "mean_ci_low",
        "mean_ci_high",
        "p_het",
        "method",
    ]
    return table[[c for c in columns if c in table.columns]]


def pooled_sentences(table: pd.DataFrame, metric="test_balanced_error", steps=(10,)) -> list[str]:
    """The findings' lines: "across N objects, SSKLR minus KLR is ... [interval], ..., the
    objects differ: permutation p ..." for each comparison at ``steps`` added, per group."""
    lines = []
    pooled = table[
        (table["object"] == POOLED) & (table["metric"] == metric) & table["added"].isin(steps)
    ]
    for _, row in pooled.sort_values(["group", "comparison", "added"]).iterrows():
        if not np.isfinite(row["diff"]):
            continue
        group = "" if row["group"] == "all" else f" {row['group']}"
        lines.append(
            f"across {int(row['n'])}{group} objects, {row['comparison']} of the "
            f"{metric.replace('_', ' ')} at {int(row['added'])} added is {row['diff']:+.3f} "
            f"[{row['ci_low']:+.3f}, {row['ci_high']:+.3f}] (random effects on the "
            f"replicates; unweighted mean over objects {row['mean_unweighted']:+.3f} "
            f"[{row['mean_ci_low']:+.3f}, {row['mean_ci_high']:+.3f}]), tau^2 {row['tau2']:.2g}, "
            f"objects differ: permutation p {row['p_het']:.2g}"
        )
    return lines


def objects_markdown(table: pd.DataFrame, sources, metric="test_balanced_error") -> str:
    """A page of ``objects.csv`` (``sources``: the runs it comes from): the pooled estimates
    per group, then every object's differences, for ``metric``."""
    rows = table[table["metric"] == metric]
    pooled = rows[rows["object"] == POOLED].sort_values(["comparison", "added", "group"])
    lines = [
        "# The headline across objects",
        "",
        f"From {', '.join(sources)} (`graspstudy objects-forest`). Each object: the mean over "
        "its independent replicates of the paired difference of the "
        f"{metric.replace('_', ' ')} (below 0: the first is lower), 95 % t interval; pooled: "
        f"{POOLING}. The replicate is the unit within an object, the object across them; the "
        "permutation p is not corrected for the table's many rows.",
        "",
        "## Pooled",
        "",
        "| comparison | added | group | objects | random effects [95 %] | unweighted mean "
        "[95 %] | tau^2 | sigma^2 | objects differ (permutation p) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for _, r in pooled.iterrows():
        if not np.isfinite(r["diff"]):
            continue
        lines.append(
            f"| {r['comparison']} | {int(r['added'])} | {r['group']} | {int(r['n'])} | "
            f"{r['diff']:+.3f} [{r['ci_low']:+.3f}, {r['ci_high']:+.3f}] | "
            f"{r['mean_unweighted']:+.3f} [{r['mean_ci_low']:+.3f}, {r['mean_ci_high']:+.3f}] | "
            f"{r['tau2']:.2g} | {r['sigma2']:.2g} | {r['p_het']:.2g} |"
        )
    objects = rows[rows["object"] != POOLED].sort_values(["comparison", "added", "group", "object"])
    lines += [
        "",
        "## Per object",
        "",
        "| comparison | added | group | object | replicates | difference [95 %] |",
        "|---|---|---|---|---|---|",
    ]
    for _, r in objects.iterrows():
        lines.append(
            f"| {r['comparison']} | {int(r['added'])} | {r['group']} | {r['object']} | "
            f"{int(r['n'])} | {r['diff']:+.3f} [{r['ci_low']:+.3f}, {r['ci_high']:+.3f}] |"
        )
    return "\n".join(lines) + "\n"


HEADLINE = (
    ("error_mean", "validation error"),
    ("test_balanced_error_mean", "test balanced error"),
    ("test_auc_mean", "test AUC"),
)


def headline_markdown(summary: pd.DataFrame, source: str, added=50) -> str:
    """Each object's headline metrics after ``added`` labels (``summary.csv``): the paper's
    validation error beside the balanced error and the AUC on the test set, per model and
    strategy of the main study (replicate 0)."""
    rows = summary[
        summary["strategy"].isin(["random", "uncertainty"])
        & summary["model"].isin(["klr", "ssklr"])
    ]
    if "kernel" in rows.columns:
        rows = rows[rows["kernel"] == "geodesic"]
    header = " | ".join(label for _, label in HEADLINE)
    lines = [
        f"## Each object's headline after {added} added ({source})",
        "",
        "The main study's curves (replicate 0), means over its realizations.",
        "",
        f"| object | model | strategy | {header} |",
        "|---|---|---|---|---|---|",
    ]
    for _, r in rows.sort_values(["object", "model", "strategy"]).iterrows():
        values = " | ".join(f"{r[f'{column}@{added}']:.3f}" for column, _ in HEADLINE)
        lines.append(f"| {r['object']} | {r['model']} | {r['strategy']} | {values} |")
    return "\n".join(lines) + "\n"


SOFT_LABEL_K = 30  # SSKLR's default K: one neighbourhood size for every object


def soft_label_mass(soft_labels: pd.DataFrame, table: pd.DataFrame) -> pd.DataFrame:
    """Per object, what eq. (2)'s soft labels give SSKLR at the initial step with random
    sampling and K = ``SOFT_LABEL_K`` (``soft_labels.csv``, mean over realizations): the
    unlabeled set's size, the soft-label mass over the labeled mass (``mass_ratio``), the
    soft labels' accuracy, beside the object's SSKLR - KLR of the test balanced error at 0
    and 10 added (``objects.csv``)."""
    rows = soft_labels[
        (soft_labels["step"] == 0)
        & (soft_labels["n_neighbors"] == SOFT_LABEL_K)
        & (soft_labels["strategy"] == "random")
    ]
    mass = rows.groupby("object")[["n_unlabeled", "mass_ratio", "accuracy"]].mean()
    effects = table[
        (table["metric"] == "test_balanced_error")
        & (table["comparison"] == comparison_name("ssklr", "random", "klr", "random"))
        & (table["object"] != POOLED)
    ]
    for added in (0, 10):
        mass[f"ssklr_minus_klr_{added}"] = effects[effects["added"] == added].set_index("object")[
            "diff"
        ]
    mass["group"] = effects.drop_duplicates("object").set_index("object")["group"]
    return mass.reset_index()


def soft_label_groups(mass: pd.DataFrame) -> pd.DataFrame:
    """Per group of :func:`soft_label_mass`'s objects, and over all: their count, unlabeled
    sizes, mean mass ratio, soft-label accuracy and SSKLR - KLR at 0 and 10 added, and how
    SSKLR - KLR at 0 goes with the mass ratio (Spearman's rank correlation over objects,
    ``spearman`` and ``spearman_p``; the object is the unit)."""
    from scipy.stats import spearmanr

    rows = []
    for group, members in [*mass.groupby("group"), ("all", mass)]:
        rho, p = spearmanr(members["mass_ratio"], members["ssklr_minus_klr_0"])
        rows.append({
            "group": group,
            "objects": len(members),
            "unlabeled": "/".join(str(int(u)) for u in sorted(members["n_unlabeled"].unique())),
            **members[["mass_ratio", "accuracy", "ssklr_minus_klr_0", "ssklr_minus_klr_10"]].mean(),
            "spearman": rho,
            "spearman_p": p,
        })  # fmt: skip
    return pd.DataFrame(rows)


def soft_label_markdown(mass: pd.DataFrame, sources) -> str:
    """The soft labels' mass and accuracy per group and object, and how SSKLR - KLR at the
    initial step goes with the mass ratio (:func:`soft_label_groups`)."""
    lines = [
        f"## The soft labels' mass against SSKLR - KLR at small l ({', '.join(sources)})",
        "",
        f"Eq. (2)'s soft labels at the initial step (10 labels, random sampling, K = "
        f"{SOFT_LABEL_K}; `soft_labels.csv`, mean over realizations): the soft-label mass over "
        "the labeled mass, the share of soft-labeled grasps given their true label, and the "
        "object's SSKLR - KLR of the test balanced error (`objects.csv`). The unit of the "
        "correlation is the object (Spearman's rank correlation with its p-value).",
        "",
        "| group | objects | unlabeled | mass ratio | soft-label accuracy | SSKLR - KLR at 0 | "
        "at 10 | Spearman (mass ratio, SSKLR - KLR at 0) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, r in soft_label_groups(mass).iterrows():
        lines.append(
            f"| {r['group']} | {r['objects']} | {r['unlabeled']} | {r['mass_ratio']:.1f} | "
            f"{r['accuracy']:.3f} | {r['ssklr_minus_klr_0']:+.3f} | "
            f"{r['ssklr_minus_klr_10']:+.3f} | {r['spearman']:+.2f} (p {r['spearman_p']:.2g}) |"
        )
    lines += ["", "| group | object | unlabeled | mass ratio | soft-label accuracy | "
              "SSKLR - KLR at 0 | at 10 |", "|---|---|---|---|---|---|---|"]  # fmt: skip
    for _, r in mass.sort_values(["group", "object"]).iterrows():
        gaps = f"{r['ssklr_minus_klr_0']:+.3f} | {r['ssklr_minus_klr_10']:+.3f}"
        lines.append(
            f"| {r['group']} | {r['object']} | {int(r['n_unlabeled'])} | {r['mass_ratio']:.1f} | "
            f"{r['accuracy']:.3f} | {gaps} |"
        )
    return "\n".join(lines) + "\n"


def merged_effects(tables, differences, resamples=PERMUTATIONS) -> pd.DataFrame:
    """The across-objects table of several runs' ``objects.csv`` tables and their
    ``objects_replicates.csv`` (``differences``; DataFrames, in the same order): their
    objects' effects (each object in one run only), pooled again per group and over all."""
    effects = pd.concat([t[t["object"] != POOLED] for t in tables], ignore_index=True)
    duplicated = effects.duplicated(["object", "metric", "comparison", "added"])
    if duplicated.any():
        raise ValueError(f"object {effects['object'][duplicated].iloc[0]!r} is in two tables")
    return objects_table(effects, pd.concat(list(differences), ignore_index=True), resamples)


def objects_page(table, runs, summaries=(), soft_labels=(), learnability=(), surveys=()) -> str:
    """The page of an across-objects ``table`` from runs ``runs`` (as the page names them):
    its comparisons, then each run's headline (``summaries``: its summary.csv), the soft
    labels' mass (``soft_labels``: the runs' soft_labels.csv) and each survey's
    learnability (``learnability``: learnability.csv, of survey ``surveys[k]``)."""
    from .learnability import learnability_markdown

    page = objects_markdown(table, runs)
    for summary, name in zip(summaries, runs):
        page += "\n" + headline_markdown(summary, name)
    if soft_labels:
        mass = soft_label_mass(pd.concat(soft_labels), table)
        page += "\n" + soft_label_markdown(mass, runs[: len(soft_labels)])
    for survey, name in zip(learnability, surveys):
        page += "\n" + learnability_markdown(survey, name)
    return page
