"""Robots from their first grasp over seeds: the target, the stopping rule, the paired test."""

import numpy as np
import pandas as pd

from graspstudy.analysis.cold_start import arm_summary, cold_start_markdown, paired_against


def robots(arm, held, stop=None):
    """One arm's runs: ``held[seed][t]`` the top-1 reading after execution t + 1."""
    rows = []
    for seed, readings in enumerate(held):
        for t, value in enumerate(readings):
            rows.append({"object": "paddle", "arm": arm, "seed": seed, "execution": t + 1,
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
    assert "| greedy | 2.0 | 3 | 1.00 [0.72, 1.00]" in page and "| random | 2.0 | n/a |" in page
