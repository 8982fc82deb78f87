"""Robots from their first grasp over seeds: the target, the stopping rule, the paired test."""

import numpy as np
import pandas as pd

from graspstudy.analysis.cold_start import (
    arm_summary,
    cold_start_markdown,
    curves,
    objects_against,
    paired_against,
    pooled_curves,
    pooled_summary,
)


def robots(arm, held, stop=None, obj="paddle"):
    """One arm's runs: ``held[seed][t]`` the top-1 reading after execution t + 1."""
    rows = []
    for seed, readings in enumerate(held):
        for t, value in enumerate(readings):
            rows.append({"object": obj, "arm": arm, "seed": seed, "execution": t + 1,
                         "top1_held": value, "top_held": value, "successes": t * value,
                         "test_balanced_error": 0.3, "test_auc": 0.7, "fitted": t > 0,
                         "labeled": t + 1, "stopped": bool(stop) and t + 1 >= stop})  # fmt: skip
    return rows


def test_the_target_counts_every_seed_and_the_stop_reads_each_seed_where_it_fired():
    # 10 seeds; from execution 3 on, 9 of them hold, the tenth from execution 5
    held = [[0.2, 0.2, 1, 1, 1, 1]] * 9 + [[0.2, 0.2, 0, 0, 1, 1]]
    table = pd.DataFrame(robots("greedy", held, stop=4) + robots("random", [[0.2] * 6] * 10))
    summary = arm_summary(table).set_index("arm")
    assert summary.loc["greedy", "to_target"] == 3  # 9 of 10 at execution 3
    assert np.isnan(summary.loc["random", "to_target"])  # never within the budget
    assert summary.loc["greedy", "first_fit"] == 2
    assert (
        summary.loc["greedy", "stop_execution"] == 4
        and summary.loc["greedy", "stopped_seeds"] == 10
    )
    assert summary.loc["greedy", "top1_held_at_stop"] == 0.9
    assert summary.loc["random", "stopped_seeds"] == 0
    tests = paired_against(table, "random", "top1_held", 4)  # +0.8 in 9 seeds, -0.2 in one
    assert np.isclose(tests["diff"].item(), 0.7) and tests["p_holm_vs_baseline"].item() < 0.05
    page = cold_start_markdown(arm_summary(table), tests, "A robot")
    # 10 of 10 seeds hold at the end: Wilson's interval, inside [0, 1] and not a point
    assert "| greedy | 2.0 (10) | 3 | 1.00 [0.72, 1.00]" in page
    assert "| random | 2.0 (10) | n/a |" in page


def test_across_objects_the_seeds_differences_pool_by_random_effects_and_the_curves_average():
    # three objects; greedy's top-1 holds from execution 3 in every seed of two of them and in
    # 9 seeds of 10 of the third; random's reading stays at 0.2
    rows = []
    for obj, last in (("a", 1.0), ("b", 1.0), ("c", 0.0)):
        held = [[0.2, 0.2, 1, 1, 1, 1]] * 9 + [[0.2, 0.2] + [last] * 4]
        rows += robots("greedy", held, obj=obj) + robots("random", [[0.2] * 6] * 10, obj=obj)
    runs = pd.DataFrame(rows)
    tests = paired_against(runs, "random", "top1_held", 4)
    table = objects_against(runs, tests, resamples=999)
    pooled = table[table["object"] == "pooled"].iloc[0]
    per_object = table[table["object"] != "pooled"].set_index("object")["diff"]
    assert per_object["a"] == per_object["b"] == 0.8 and per_object["c"] < 0.8
    # the random-effects estimate lies among the objects' effects, its interval around it
    assert per_object.min() <= pooled["diff"] <= per_object.max()
    assert pooled["ci_low"] < pooled["diff"] < pooled["ci_high"] and pooled["n"] == 3
    assert pooled["replicates"] == 30 and np.isclose(pooled["mean_unweighted"], per_object.mean())
    assert 0 <= pooled["p_het"] <= 1
    means = pooled_curves(curves(runs)).set_index(["arm", "execution"])
    assert means.loc[("greedy", 4), "objects"] == 3
    assert np.isclose(
        means.loc[("greedy", 4), "top1_held"],
        curves(runs).query("arm == 'greedy' and execution == 4")["top1_held"].mean(),
    )
    summary = pooled_summary(arm_summary(runs), pooled_curves(curves(runs))).set_index("arm")
    assert summary.loc["greedy", "objects_to_target"] == 3  # c: 9 of 10 from execution 3
    assert summary.loc["greedy", "to_target"] == 3
    assert summary.loc["random", "objects_to_target"] == 0
    page = cold_start_markdown(
        pd.concat([arm_summary(runs), summary.reset_index()]), tests, "A robot", table
    )
    assert "## Across 3 objects" in page and "| greedy | 2.0 (30) | 3 (3 of 3) |" in page
    assert (
        f"| greedy - random | the top-1 grasp holds (share of seeds) | 4 | {pooled['diff']:+.3f}"
        in page
    )
