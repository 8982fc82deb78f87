"""The on-policy evaluation's statistics (Sec. V-C): seeds are the independent units."""

from __future__ import annotations

import numpy as np
import pandas as pd

from .summary import mean_interval


def summarize_run(run) -> dict:
    """The summary of a :class:`graspstudy.study.onpolicy.OnPolicyRun`: :func:`summarize`
    of AS against RS, and under ``challengers`` the same statistics for each challenger in
    AS's place; with the run's parameters."""
    tests, queries = run.tests, run.queries
    paper = tests["strategy"] == "uncertainty"
    summary = summarize(tests[paper], run.scores["uncertainty"], queries)
    for strategy in run.order[2:]:  # the same statistics, the challenger in AS's place
        mine = (tests["strategy"] == strategy).to_numpy()
        summary.setdefault("challengers", {})[strategy] = summarize(
            tests[mine], run.scores[strategy], queries.iloc[:0]
        )
    return {**summary, "params": run.params}


def _bootstrap_over_seeds(values) -> list | None:
    """95 % percentile-bootstrap interval of the mean over seeds (the independent units)."""
    values = np.asarray(values, dtype=float)
    values = values[~np.isnan(values)]
    if len(values) < 2:
        return None
    if np.ptp(values) == 0:
        return [float(values[0])] * 2
    _, low, high = mean_interval(values)
    return [low, high]


def _share(tests, column) -> dict:
    """Totals of a test, and the share right as a mean over seeds with its interval."""
    per_seed = tests.groupby("seed")[column].mean()
    return {
        "tests": len(tests),
        "right": int(tests[column].sum()),
        "share_mean_over_seeds": float(per_seed.mean()) if len(per_seed) else float("nan"),
        "share_ci95": _bootstrap_over_seeds(per_seed),
    }


def summarize(tests: pd.DataFrame, scores: pd.DataFrame, queries: pd.DataFrame) -> dict:
    """The paper's count (AS right on the top disagreements; the paper: 10 of 10) with the
    reader's checks beside it. Seeds are the independent units: every share comes as its
    mean over seeds with a 95 % bootstrap interval over seeds (the tests of one seed share
    one model pair, so they are not independent trials).

    - ``paper``: the top-k test, also split by which model says success;
    - ``balanced``: the headline, half the tests where AS says success, half where RS does;
    - ``scores``: accuracy and balanced accuracy of RS and AS over all unseen hypotheses
      and over all sign disagreements, from the stored simulated labels;
    - ``queries``: the success rate of each strategy's queries and their largest kernel
      value to the labeled grasps, beside the pool's median of it."""
    top = tests[tests["test"] == "disagreement"]
    n, k = len(top), int(top["active_right"].sum())
    summary = {
        "tests": n,
        "seeds": int(top["seed"].nunique()) if n else 0,
        "active_right": k,
        "random_right": int(top["random_right"].sum()),
        "active_share": k / n if n else float("nan"),
    }
    if n:
        active = _share(top, "active_right")
        summary["active_share_ci95_over_seeds"] = active["share_ci95"]
        summary["paper"] = {
            "active": active,
            "random": _share(top, "random_right"),
            "active_says_success": _share(top[top["active_says_success"]], "active_right"),
            "random_says_success": _share(top[~top["active_says_success"]], "active_right"),
        }
    balanced = tests[tests["test"] == "balanced_disagreement"]
    summary["balanced"] = {
        "active": _share(balanced, "active_right"),
        "random": _share(balanced, "random_right"),
        "active_says_success": int(balanced["active_says_success"].sum()),
        "random_says_success": int((~balanced["active_says_success"]).sum()),
    }
    if len(scores):
        summary["scores"] = {
            column: {
                "mean_over_seeds": float(scores[column].mean()),
                "ci95": _bootstrap_over_seeds(scores[column]),
            }
            for column in scores.columns
            if column != "seed"
        }
        difference = (
            scores["active_balanced_accuracy_unseen"] - scores["random_balanced_accuracy_unseen"]
        )
        summary["scores"]["active_minus_random_balanced_accuracy_unseen"] = {
            "mean_over_seeds": float(difference.mean()),
            "ci95": _bootstrap_over_seeds(difference),
            "seeds_active_higher": int((difference > 0).sum()),
        }
    if len(queries):
        summary["queries"] = {
            strategy: {
                "queries": len(group),
                "success_rate": float(group["success"].mean()),
                "median_max_kernel_to_labeled": float(group["max_kernel_to_labeled"].median()),
                "median_pool_max_kernel": float(group["pool_median_max_kernel"].median()),
            }
            for strategy, group in queries.groupby("strategy", sort=True)
        }
    return summary
