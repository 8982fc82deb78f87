"""A robot from its first grasp, over seeds: each arm's measures against the executions
from the first grasp, the seed the independent unit (a mean with its 95 % interval over
the seeds: Wilson's for a share of seeds, else t), the executions each arm takes to a
target, and where its stopping rule fires; across objects, each arm against the baseline
pooled as the cross-object summary pools (``analysis.across_objects``: the seed the
replicate within an object, the object the unit across them) and each measure's mean over
the objects."""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy import stats

from ..base.names import POOLED

# what a robot user reads, each against the executions
MEASURES = {
    "top1_held": "the top-1 grasp holds (share of seeds)",
    "top_held": "held share of the top-10 grasps",
    "successes": "successes so far",
    "test_balanced_error": "balanced test error",
    "test_auc": "test ROC AUC",
}
TARGET = 0.9  # the top-1 grasp holding 9 times in 10
COMPARED = ("top1_held", "successes", "test_auc")  # the measures each arm is tested on
# the objects from which the curves are averaged over them: on 2 objects the t interval has
# 1 df, 12.7 standard errors each side, and says nothing
POOLED_FROM = 3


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
    return _t_only(values)


def _t_only(values) -> tuple[float, float, float]:
    """The mean with its 95 % t interval (n - 1 df); one value or no spread: the mean."""
    values = np.asarray(values, dtype=float)
    values = values[~np.isnan(values)]
    if len(values) == 0:
        return np.nan, np.nan, np.nan
    mean = float(values.mean())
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
    """Per object and arm: the executions until a model could be fit (mean over the
    ``fitted_seeds`` that fitted one within the budget), the first execution at which the
    top-1 grasp holds in at least ``target`` of the seeds (NaN if never within the budget),
    and at the stopping rule's execution of each seed (its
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
               "fitted_seeds": len(first_fit),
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

    rows = []
    for obj, arm, pair in _seed_pairs(runs, baseline, measure, execution):
        test = paired_over_replicates(pair[arm], pair[baseline])
        test["seeds"] = test.pop("replicates")
        rows.append({"object": obj, "arm": arm, "baseline": baseline, "measure": measure,
                     "execution": execution, **test})  # fmt: skip
    return with_holm(pd.DataFrame(rows), family=[r["object"] for r in rows])


def _seed_pairs(runs: pd.DataFrame, baseline: str, measure: str, execution: int):
    """(object, arm, its and the baseline's ``measure`` at ``execution`` by seed) for every
    arm but ``baseline``, the seeds where both have a value."""
    at = runs[runs["execution"] == execution]
    for obj, group in at.groupby("object", sort=True):
        wide = group.pivot(index="seed", columns="arm", values=measure)
        if baseline not in wide:
            raise ValueError(f"{obj}: no arm {baseline!r} to compare with")
        for arm in wide.columns.drop(baseline):
            yield obj, arm, wide[[arm, baseline]].dropna()


def comparison_name(arm: str, baseline: str) -> str:
    return f"{arm} - {baseline}"


def seed_differences(runs: pd.DataFrame, tests: pd.DataFrame, groups=None) -> pd.DataFrame:
    """The pooling's rows (``analysis.across_objects.REPLICATE_COLUMNS``, the seed the
    replicate): each arm's paired difference from the baseline per seed, for every
    measure and execution that ``tests`` (:func:`paired_against`) compares."""
    from .across_objects import REPLICATE_COLUMNS

    groups = groups or {}
    rows = []
    keys = tests[["baseline", "measure", "execution"]].drop_duplicates()
    for baseline, measure, execution in keys.itertuples(index=False):
        for obj, arm, pair in _seed_pairs(runs, baseline, measure, int(execution)):
            for seed, (value, base) in pair.iterrows():
                rows.append({"group": groups.get(obj, "library"), "object": obj,
                             "metric": measure, "comparison": comparison_name(arm, baseline),
                             "added": int(execution), "replicate": int(seed),
                             "diff": round(float(value - base), 6)})  # fmt: skip
    return pd.DataFrame(rows, columns=[*REPLICATE_COLUMNS])


def objects_against(runs: pd.DataFrame, tests: pd.DataFrame, groups=None, resamples=None):
    """``objects.csv``'s form for the cold start (``analysis.across_objects.objects_table``):
    each object's paired difference from the baseline over its seeds (``tests``), and per
    comparison, measure and execution the objects pooled by the random-effects model on
    the seeds' differences, beside the unweighted mean over objects and the permutation
    test of whether the objects differ. ``metric`` names the measure, ``added`` the
    execution."""
    from .across_objects import PERMUTATIONS, objects_table

    groups = groups or {}
    effects = pd.DataFrame({
        "group": [groups.get(o, "library") for o in tests["object"]],
        "object": tests["object"],
        "metric": tests["measure"],
        "comparison": [comparison_name(a, b) for a, b in zip(tests["arm"], tests["baseline"])],
        "added": tests["execution"],
        "n": tests["seeds"],
        "diff": tests["diff"],
        "ci_low": tests["ci_low"],
        "ci_high": tests["ci_high"],
        "p": tests["p_vs_baseline"],
    })  # fmt: skip
    differences = seed_differences(runs, tests, groups)
    return objects_table(effects, differences, PERMUTATIONS if resamples is None else resamples)


def pooled_curves(table: pd.DataFrame) -> pd.DataFrame:
    """Each arm's measures at each execution over the objects (``object`` = pooled): the
    mean of the objects' means over their seeds with its 95 % t interval over the objects
    (the object the unit), ``objects`` their count, ``seeds`` and ``seeds_fitted`` summed."""
    rows = []
    table = table[table["object"] != POOLED]
    for (arm, execution), group in table.groupby(["arm", "execution"], sort=False):
        row = {"object": POOLED, "arm": arm, "execution": execution,
               "seeds": int(group["seeds"].sum()),
               "seeds_fitted": int(group["seeds_fitted"].sum()), "objects": len(group)}  # fmt: skip
        for measure in MEASURES:
            row[measure], row[f"{measure}_low"], row[f"{measure}_high"] = _t_only(group[measure])
        rows.append(row)
    return pd.DataFrame(rows)


def pooled_summary(summary: pd.DataFrame, pooled: pd.DataFrame, target=TARGET) -> pd.DataFrame:
    """Per arm over the objects (``object`` = pooled): the mean of the objects' first fits
    and stops, ``objects_to_target`` (the objects whose top-1 reaches ``target`` within the
    budget), ``to_target`` on the mean over objects (:func:`pooled_curves`), and each
    measure at the end with its t interval over the objects."""
    rows = []
    for arm, group in summary[summary["object"] != POOLED].groupby("arm", sort=True):
        curve = pooled[pooled["arm"] == arm]
        reached = curve.loc[curve["top1_held"] >= target, "execution"]
        last = curve[curve["execution"] == curve["execution"].max()].iloc[0]
        row = {"object": POOLED, "arm": arm, "objects": len(group),
               "seeds": int(group["seeds"].sum()), "executions": int(group["executions"].max()),
               "first_fit": float(group["first_fit"].mean()),
               "fitted_seeds": int(group["fitted_seeds"].sum()),
               "to_target": float(reached.min()) if len(reached) else np.nan,
               "objects_to_target": int(group["to_target"].notna().sum()),
               "stopped_seeds": int(group["stopped_seeds"].sum()),
               "stop_execution": float(group["stop_execution"].mean())}  # fmt: skip
        for measure in MEASURES:
            for suffix in ("", "_low", "_high"):
                row[f"{measure}_end{suffix}"] = float(last[f"{measure}{suffix}"])
            row[f"{measure}_at_stop"] = float(group[f"{measure}_at_stop"].mean())
        rows.append(row)
    return pd.DataFrame(rows)


def _cell(row, measure, where="end", digits=2) -> str:
    mean = row[f"{measure}_{where}"]
    if np.isnan(mean):
        return "n/a"
    low, high = row[f"{measure}_{where}_low"], row[f"{measure}_{where}_high"]
    return f"{mean:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def cold_start_markdown(
    summary: pd.DataFrame, tests: pd.DataFrame, title: str, objects: pd.DataFrame | None = None
) -> str:
    """The arms per object: when a model could first be fit, the executions to the target,
    each measure at the end of the budget with its interval over the seeds, the stopping
    rule's execution; then each arm against the baseline, Holm-corrected per object. Rows
    of ``summary`` whose object is pooled (:func:`pooled_summary`) make a section across
    the objects, with the pooled comparisons of ``objects`` (:func:`objects_against`)."""
    lines = [f"# {title}", ""]
    lines.append(
        "Each robot starts from zero labels on the object's pool (every hypothesis but the "
        "test set, at its natural success rate) and executes one grasp at a time; the seed is "
        "the unit (mean and 95 % interval over the seeds: Wilson's for a share of seeds, "
        "else t). `first fit`: the executions "
        "until a model could be fit (a success and a failure seen; the paper's start: 10 of "
        "each), a mean over the seeds that fitted one within the budget (their count in "
        "brackets); `to target`: the first execution at which the top-1 grasp holds in "
        f"{TARGET:.0%} of the seeds (n/a: not within the budget); `stop`: the mean execution "
        "at which the stopping rule fires (of the seeds where it did)."
    )
    names = [o for o in dict.fromkeys(summary["object"]) if o != POOLED]
    for obj in sorted(names) + ([POOLED] if (summary["object"] == POOLED).any() else []):
        rows = summary[summary["object"] == obj].sort_values("arm")
        end = int(rows["executions"].iloc[0])
        if obj == POOLED:
            lines += ["", f"## Across {len(names)} objects", "",
                      "Each measure: the mean over the objects of their means over the seeds, "
                      "with its 95 % t interval over the objects (the object the unit); "
                      "`first fit` and `stop` the mean over the objects; `to target` on the "
                      "mean over the objects, with the objects whose own top-1 reaches it in "
                      "brackets."]  # fmt: skip
        else:
            lines += ["", f"## {obj}"]
        lines += ["", f"| arm | first fit | to target | top-1 holds at {end} | top-10 held at "
                      f"{end} | successes at {end} | balanced test error | test AUC | stop "
                      "(seeds) |",
                  "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for _, row in rows.iterrows():
            target = "n/a" if np.isnan(row["to_target"]) else f"{row['to_target']:.0f}"
            if obj == POOLED:
                target += f" ({int(row['objects_to_target'])} of {int(row['objects'])})"
            stop = ("never" if not row["stopped_seeds"]
                    else f"{row['stop_execution']:.0f} ({row['stopped_seeds']})")  # fmt: skip
            cells = [_cell(row, "top1_held"), _cell(row, "top_held"),
                     _cell(row, "successes", digits=1), _cell(row, "test_balanced_error", digits=3),
                     _cell(row, "test_auc", digits=3)]  # fmt: skip
            fit = "n/a" if np.isnan(row["first_fit"]) else f"{row['first_fit']:.1f}"
            lines.append(f"| {row['arm']} | {fit} ({row['fitted_seeds']}) | "
                         f"{target} | " + " | ".join(cells) + f" | {stop} |")  # fmt: skip
        if obj == POOLED:
            lines += _pooled_lines(objects)
            continue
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


def _pooled_lines(objects: pd.DataFrame | None) -> list[str]:
    """The pooled comparisons of :func:`objects_against` as a table."""
    from .across_objects import POOLING

    if objects is None:
        return []
    pooled = objects[(objects["object"] == POOLED) & objects["diff"].notna()]
    lines = ["", f"Each arm minus the baseline, pooled over the objects: {POOLING}; the seed "
             "is the replicate within an object. The permutation p is not corrected for the "
             "table's many rows.", "",
             "| arm - baseline | measure | at | random effects [95 %] | unweighted mean [95 %] "
             "| tau^2 | objects differ (permutation p) |",
             "|---|---|---|---|---|---|---|"]  # fmt: skip
    for r in pooled.sort_values(["comparison", "metric", "added"]).itertuples():
        lines.append(
            f"| {r.comparison} | {MEASURES[r.metric]} | {r.added} | {r.diff:+.3f} "
            f"[{r.ci_low:+.3f}, {r.ci_high:+.3f}] | {r.mean_unweighted:+.3f} "
            f"[{r.mean_ci_low:+.3f}, {r.mean_ci_high:+.3f}] | {r.tau2:.2g} | {r.p_het:.2g} |"
        )
    return lines
