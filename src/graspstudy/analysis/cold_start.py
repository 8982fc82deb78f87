"""A robot from its first grasp, over seeds: each arm's measures against the executions
from the first grasp, the seed the independent unit (a mean with its 95 % interval over
the seeds: Wilson's for a share of seeds, else t), the executions each arm takes to a
target, and where its stopping rule fires."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

# what a robot user reads, each against the executions
MEASURES = {
    "top1_held": "the top-1 grasp holds (share of seeds)",
    "top_held": "held share of the top-10 grasps",
    "successes": "successes so far",
    "test_balanced_error": "balanced test error",
    "test_auc": "test ROC AUC",
}
TARGET = 0.9  # the top-1 grasp holding 9 times in 10


def t_interval(values) -> tuple[float, float, float]:
    """The mean of ``values`` (NaN dropped) with its 95 % interval over them: Wilson's score
    interval where every value is 0 or 1 (a share of seeds: within [0, 1]), else
    the t interval (n - 1 df); a single value or no spread otherwise: the mean at both ends."""
    values = np.asarray(values, dtype=float)
    values = values[~np.isnan(values)]
    if len(values) == 0:
        return np.nan, np.nan, np.nan
    mean = float(values.mean())
    if np.isin(values, (0.0, 1.0)).all():
        interval = stats.binomtest(int(values.sum()), len(values)).proportion_ci(0.95, "wilson")
        return mean, float(interval.low), float(interval.high)
    if len(values) < 2 or np.ptp(values) == 0:
        return mean, mean, mean
    low, high = stats.t.interval(0.95, len(values) - 1, loc=mean, scale=stats.sem(values))
    return mean, float(low), float(high)


def curves(runs: pd.DataFrame) -> pd.DataFrame:
    """Each object's and arm's measures at each execution over its seeds: ``MEASURE``,
    ``MEASURE_low``, ``MEASURE_high`` and ``seeds_fitted`` (the seeds with a model there;
    the others count as a random pick and a coin, :func:`graspstudy.study.cold_start.run_arm`)."""
    rows = []
    for (obj, arm, execution), group in runs.groupby(["object", "arm", "execution"], sort=True):
        row = {"object": obj, "arm": arm, "execution": execution,
               "seeds": group["seed"].nunique(),
               "seeds_fitted": int(group["fitted"].sum())}  # fmt: skip
        for measure in MEASURES:
            row[measure], row[f"{measure}_low"], row[f"{measure}_high"] = t_interval(group[measure])
        rows.append(row)
    return pd.DataFrame(rows)


def arm_summary(runs: pd.DataFrame, target=TARGET) -> pd.DataFrame:
    """Per object and arm: the executions until a model could be fit (mean over seeds), the
    first execution at which the top-1 grasp holds in at least ``target`` of the seeds (NaN
    if never within the budget), and at the stopping rule's execution of each seed (its
    mean, and each measure there with its t interval; NaN where the rule never fired)."""
    table = curves(runs)
    rows = []
    for (obj, arm), group in runs.groupby(["object", "arm"], sort=True):
        of_arm = table[(table["object"] == obj) & (table["arm"] == arm)]
        reached = of_arm.loc[of_arm["top1_held"] >= target, "execution"]
        first_fit = group[group["fitted"]].groupby("seed")["execution"].min()
        stops = group[group["stopped"]].groupby("seed")["execution"].min()
        at_stop = group.merge(stops.rename("stop"), left_on="seed", right_index=True)
        at_stop = at_stop[at_stop["execution"] == at_stop["stop"]]
        row = {"object": obj, "arm": arm, "seeds": group["seed"].nunique(),
               "executions": int(group["execution"].max()),
               "first_fit": float(first_fit.mean()) if len(first_fit) else np.nan,
               "to_target": float(reached.min()) if len(reached) else np.nan,
               "stopped_seeds": len(stops),
               "stop_execution": float(stops.mean()) if len(stops) else np.nan}  # fmt: skip
        last = group[group["execution"] == group["execution"].max()]
        for measure in MEASURES:
            row[f"{measure}_end"], row[f"{measure}_end_low"], row[f"{measure}_end_high"] = (
                t_interval(last[measure])
            )
            row[f"{measure}_at_stop"] = float(at_stop[measure].mean()) if len(at_stop) else np.nan
        rows.append(row)
    return pd.DataFrame(rows)


def paired_against(runs: pd.DataFrame, baseline: str, measure: str, execution: int) -> pd.DataFrame:
    """Each arm minus ``baseline`` on ``measure`` at ``execution``, paired by seed (the same
    seed draws the same first grasps where the arms explore alike): the paired t-test over
    the seeds (:func:`graspstudy.analysis.replicates.paired_over_replicates`, its mean
    difference with the 95 % t interval) and its p-value Holm-corrected over the arms of
    each object."""
    from .replicates import paired_over_replicates
    from .summary import with_holm

    at = runs[runs["execution"] == execution]
    rows = []
    for obj, group in at.groupby("object", sort=True):
        wide = group.pivot(index="seed", columns="arm", values=measure)
        if baseline not in wide:
            raise ValueError(f"{obj}: no arm {baseline!r} to compare with")
        for arm in wide.columns.drop(baseline):
            pair = wide[[arm, baseline]].dropna()
            test = paired_over_replicates(pair[arm], pair[baseline])
            test["seeds"] = test.pop("replicates")
            rows.append({"object": obj, "arm": arm, "baseline": baseline, "measure": measure,
                         "execution": execution, **test})  # fmt: skip
    return with_holm(pd.DataFrame(rows), family=[r["object"] for r in rows])


def _cell(row, measure, where="end", digits=2) -> str:
    mean = row[f"{measure}_{where}"]
    if np.isnan(mean):
        return "n/a"
    low, high = row[f"{measure}_{where}_low"], row[f"{measure}_{where}_high"]
    return f"{mean:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def cold_start_markdown(summary: pd.DataFrame, tests: pd.DataFrame, title: str) -> str:
    """The arms per object: when a model could first be fit, the executions to the target,
    each measure at the end of the budget with its interval over the seeds, the stopping
    rule's execution; then each arm against the baseline, Holm-corrected per object."""
    lines = [f"# {title}", ""]
    lines.append(
        "Each robot starts from zero labels on the object's pool (every hypothesis but the "
        "test set, at its natural success rate) and executes one grasp at a time; the seed is "
        "the unit (mean and 95 % interval over the seeds: Wilson's for a share of seeds, "
        "else t). `first fit`: the executions "
        "until a model could be fit (a success and a failure seen; the paper's start: 10 of "
        f"each); `to target`: the first execution at which the top-1 grasp holds in {TARGET:.0%}"
        " of the seeds (n/a: not within the budget); `stop`: the mean execution at which the "
        "stopping rule fires (of the seeds where it did)."
    )
    for obj, rows in summary.groupby("object", sort=True):
        end = int(rows["executions"].iloc[0])
        lines += ["", f"## {obj}", "",
                  f"| arm | first fit | to target | top-1 holds at {end} | top-10 held at {end} "
                  f"| successes at {end} | balanced test error | test AUC | stop (seeds) |",
                  "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for _, row in rows.iterrows():
            target = "n/a" if np.isnan(row["to_target"]) else f"{row['to_target']:.0f}"
            stop = ("never" if not row["stopped_seeds"]
                    else f"{row['stop_execution']:.0f} ({row['stopped_seeds']})")  # fmt: skip
            cells = [_cell(row, "top1_held"), _cell(row, "top_held"),
                     _cell(row, "successes", digits=1), _cell(row, "test_balanced_error", digits=3),
                     _cell(row, "test_auc", digits=3)]  # fmt: skip
            lines.append(f"| {row['arm']} | {row['first_fit']:.1f} | {target} | "
                         + " | ".join(cells) + f" | {stop} |")  # fmt: skip
        of_object = tests[tests["object"] == obj]
        if len(of_object):
            lines += ["", "| arm - baseline | measure | at | difference [95 % t] | Holm p |",
                      "|---|---|---|---|---|"]  # fmt: skip
            for row in of_object.itertuples():
                lines.append(
                    f"| {row.arm} - {row.baseline} | {MEASURES[row.measure]} | {row.execution} "
                    f"| {row.diff:+.3f} [{row.ci_low:+.3f}, {row.ci_high:+.3f}] | "
                    f"{row.p_holm_vs_baseline:.3g} |"
                )
    return "\n".join(lines) + "\n"
