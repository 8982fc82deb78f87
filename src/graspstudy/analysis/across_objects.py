"""The headline comparisons across objects: per object over its replicates, pooled over the
objects by a random-effects meta-analysis.

Each object contributes one effect per comparison, metric and step: the mean over its
independent replicates of the paired difference (SSKLR - KLR with the same strategy,
uncertainty - random sampling with the same model; each replicate's realizations averaged
first, ``analysis.replicates``), with its standard error and 95 % t interval over the
replicates. The objects are then pooled with statsmodels' ``combine_effects`` (Paule-Mandel
between-object variance tau^2, inverse-variance weights, a t interval on k - 1 degrees of
freedom), which also gives Cochran's Q and I^2, the share of the spread between objects
that is not sampling error. The independent unit is the replicate within an object, the
object across them.
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
from scipy.stats import chi2, t

from ..base.names import CHECKPOINTS, POOLED
from .replicates import replicate_tests

# lower is better for the error, higher for the AUC: the differences keep their sign
METRICS = ("test_balanced_error", "test_auc")
POOLING = (
    "random effects over objects (statsmodels combine_effects, Paule-Mandel tau^2, "
    "t interval on k - 1 df); per object: mean over replicates, t interval"
)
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


def pool(effects: pd.DataFrame) -> dict:
    """The random-effects estimate over the objects of ``effects`` (one comparison, metric
    and step): estimate, 95 % interval, tau^2, I^2, Q and its p-value, objects pooled.
    Objects whose replicates agree exactly (standard error 0) have no weight to give and
    are left out, counted in ``zero_variance``."""
    from statsmodels.stats.meta_analysis import combine_effects

    usable = effects[effects["se"] > 0]
    k = len(usable)
    row = {"n": k, "zero_variance": int(len(effects) - k)}
    if k < 2:
        return {
            **row,
            "diff": np.nan,
            "ci_low": np.nan,
            "ci_high": np.nan,
            "tau2": np.nan,
            "i2": np.nan,
            "q": np.nan,
            "p_q": np.nan,
        }
    with warnings.catch_warnings():
        # use_t without each object's sample size: the per-object intervals (unused) fall
        # back to the normal; Q = 0 (identical effects) divides by zero in its H^2
        warnings.simplefilter("ignore")
        result = combine_effects(
            usable["diff"].to_numpy(float),
            usable["se"].to_numpy(float) ** 2,
            method_re="iterated",
            use_t=True,
        )
        frame = result.summary_frame()
    pooled = frame.loc["random effect"]
    q, df = float(result.q), k - 1
    return {
        **row,
        "diff": float(pooled["eff"]),
        "ci_low": float(pooled["ci_low"]),
        "ci_high": float(pooled["ci_upp"]),
        "se": float(pooled["sd_eff"]),
        "tau2": float(result.tau2),
        # statsmodels gives (Q - df) / Q, negative where Q < df; I^2 is truncated at 0
        "i2": float(max(0.0, result.i2)),
        "q": q,
        "p_q": float(chi2.sf(q, df)),
    }


def objects_table(effects: pd.DataFrame) -> pd.DataFrame:
    """The per-object effects and, per group (and over all groups where there are
    several), the pooled random-effects rows (``object`` = "pooled")."""
    keys = ["metric", "comparison", "added"]
    pooled = []
    groups = sorted(effects["group"].unique())
    scopes = [(g, effects[effects["group"] == g]) for g in groups]
    if len(groups) > 1:
        scopes.append(("all", effects))
    for group, table in scopes:
        for key, rows in table.groupby(keys, sort=True):
            pooled.append({"group": group, "object": POOLED, **dict(zip(keys, key)), **pool(rows)})
    table = pd.concat([effects, pd.DataFrame(pooled)], ignore_index=True)
    table["method"] = POOLING
    columns = [
        "group",
        "object",
        *keys,
        "n",
        "diff",
        "se",
        "ci_low",
        "ci_high",
        "p",
        "tau2",
        "i2",
        "q",
        "p_q",
        "zero_variance",
        "method",
    ]
    return table[[c for c in columns if c in table.columns]]


def pooled_sentences(table: pd.DataFrame, metric="test_balanced_error", steps=(10,)) -> list[str]:
    """The findings' lines: "across N objects, SSKLR minus KLR is ... [interval], I^2 ..."
    for each comparison at ``steps`` added, per group."""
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
            f"[{row['ci_low']:+.3f}, {row['ci_high']:+.3f}] (random effects), tau^2 "
            f"{row['tau2']:.2g}, I^2 {100 * row['i2']:.0f} % (Q {row['q']:.1f}, p "
            f"{row['p_q']:.2g})"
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
        f"{POOLING}.",
        "",
        "## Pooled",
        "",
        "| comparison | added | group | objects | difference [95 %] | tau^2 | I^2 | Q (p) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for _, r in pooled.iterrows():
        if not np.isfinite(r["diff"]):
            continue
        lines.append(
            f"| {r['comparison']} | {int(r['added'])} | {r['group']} | {int(r['n'])} | "
            f"{r['diff']:+.3f} [{r['ci_low']:+.3f}, {r['ci_high']:+.3f}] | {r['tau2']:.2g} | "
            f"{100 * r['i2']:.0f} % | {r['q']:.1f} ({r['p_q']:.2g}) |"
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


def merged_effects(tables) -> pd.DataFrame:
    """The across-objects table of several runs' ``objects.csv`` tables (DataFrames): their
    objects' effects (each object in one run only), pooled again per group and over all."""
    effects = pd.concat([t[t["object"] != POOLED] for t in tables], ignore_index=True)
    duplicated = effects.duplicated(["object", "metric", "comparison", "added"])
    if duplicated.any():
        raise ValueError(f"object {effects['object'][duplicated].iloc[0]!r} is in two tables")
    return objects_table(effects)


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
