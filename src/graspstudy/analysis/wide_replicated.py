"""The wider grid taken apart over replicates: each arm (a model on a kernel, chosen by nested
selection over its own grid and bandwidths) judged by its honest validation scores at the
initial labels, and the arms compared pairwise over replicates, the independent unit."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd

from ..base.io import read_json
from .replicates import paired_over_replicates
from .summary import with_holm

# what each comparison is judged on: the honest estimates, and the selection's optimism
# (its own inner score minus the honest one), larger for a larger search
MEASURES = {
    "error": "honest validation error",
    "log_loss": "honest validation log loss",
    "optimism": "optimism (honest minus selected error)",
}
ALPHA = 0.05


def arm_of(path) -> tuple[str, int, str]:
    """(object, replicate, arm) of ``<results>/OBJECT/wide_replicated/REPLICATE/ARM.json``."""
    path = Path(path)
    try:
        return path.parents[2].name, int(path.parent.name), path.stem
    except (IndexError, ValueError):
        raise ValueError(f"{path}: not OBJECT/wide_replicated/REPLICATE/ARM.json") from None


def arm_table(paths, arms: dict) -> pd.DataFrame:
    """One row per object, replicate and arm: its honest scores over the outer realizations,
    its selection's own score and optimism, and each fold's choice."""
    rows = []
    for path in paths:
        obj, replicate, arm = arm_of(path)
        if arm not in arms:
            raise ValueError(f"{path}: arm {arm!r} is not among {', '.join(arms)}")
        document = read_json(path, ("nested", "mean_error", "selection_score"))
        rows.append(
            {
                "object": obj,
                "replicate": replicate,
                "arm": arm,
                "model": arms[arm]["model"],
                "kernel": arms[arm].get("kernel", "joint"),
                "grid_points": grid_points(arms[arm]),
                "error": document["mean_error"],
                "log_loss": document["mean_log_loss"],
                "brier": document["mean_brier"],
                "selected_error": document["selection_score"],
                "optimism": document["mean_error"] - document["selection_score"],
                "choices": json.dumps(document["nested"], sort_keys=True),
            }
        )
    if not rows:
        raise ValueError("no arm selections to tabulate")
    return pd.DataFrame(rows).sort_values(["object", "arm", "replicate"], ignore_index=True)


def grid_points(arm: dict) -> int:
    """The points an arm's selection searches: its axes' product times its bandwidths."""
    count = len(arm["bandwidth_scale"])
    for axis in ("epsilon", "n_neighbors", "unlabeled_weight"):
        count *= len(arm.get(axis, [None]))
    return count


def arm_comparisons(table: pd.DataFrame, comparisons) -> pd.DataFrame:
    """Each comparison (arm, baseline arm) on each measure, paired over the replicates both
    ran: the mean difference with its 95 % t interval (n - 1 df), the paired t p-value, Holm's
    correction over every row of the object, and the verdict that correction gives: ``lower``
    or ``higher`` (the arm's measure than the baseline's) where the Holm p is below 0.05,
    else ``no difference shown``."""
    rows = []
    for obj, of_object in table.groupby("object", sort=True):
        wide = {m: of_object.pivot(index="replicate", columns="arm", values=m) for m in MEASURES}
        for arm, baseline in comparisons:
            for measure, label in MEASURES.items():
                pair = wide[measure][[arm, baseline]].dropna()
                if len(pair) < 2:
                    raise ValueError(f"{obj}: {arm} and {baseline} share {len(pair)} replicates")
                test = paired_over_replicates(pair[arm], pair[baseline])
                rows.append({"object": obj, "arm": arm, "baseline": baseline,
                             "measure": measure, "label": label, **test})  # fmt: skip
    tests = pd.DataFrame(rows)
    tests = with_holm(tests, family=tests["object"])
    significant = tests["p_holm_vs_baseline"] < ALPHA
    tests["verdict"] = "no difference shown"
    tests.loc[significant & (tests["diff"] < 0), "verdict"] = "lower"
    tests.loc[significant & (tests["diff"] > 0), "verdict"] = "higher"
    return tests


def wide_replicated_markdown(tests: pd.DataFrame, table: pd.DataFrame, title: str) -> str:
    """The comparisons as a page: a table per object, then each arm's search and scores."""
    lines = [f"# {title}", ""]
    lines.append(
        "Each arm is a model on a kernel, chosen by nested selection (each outer fold chosen "
        "inside the other folds, over the arm's grid at every bandwidth multiplier) and judged "
        "on the outer folds at the initial labels. The unit is the replicate (its own labeled, "
        "unlabeled and test sets, folds and initial sets); each difference is the arm minus "
        "its baseline with a paired t interval over the replicates; the verdict is Holm's "
        f"correction over every row of the object at {ALPHA}."
    )
    for obj, rows in tests.groupby("object", sort=True):
        lines += ["", f"## {obj}", ""]
        lines.append(
            "| arm | baseline | measure | difference [95 % t] | Holm p | lower in | verdict |"
        )
        lines.append("|---|---|---|---|---|---|---|")
        for row in rows.itertuples():
            lines.append(
                f"| {row.arm} | {row.baseline} | {row.label} | {row.diff:+.3f} "
                f"[{row.ci_low:+.3f}, {row.ci_high:+.3f}] | {row.p_holm_vs_baseline:.3g} | "
                f"{row.lower_in} of {row.replicates} | {row.verdict} |"
            )
        arms = table[table["object"] == obj].groupby("arm", sort=False)
        lines += ["", "| arm | model | kernel | grid points | honest error | honest log loss | "
                  "optimism |", "|---|---|---|---|---|---|---|"]  # fmt: skip
        for arm, of_arm in arms:
            first = of_arm.iloc[0]
            lines.append(
                f"| {arm} | {first['model']} | {first['kernel']} | {first['grid_points']} | "
                f"{of_arm['error'].mean():.3f} | {of_arm['log_loss'].mean():.3f} | "
                f"{of_arm['optimism'].mean():+.3f} |"
            )
    return "\n".join(lines) + "\n"
