"""The strategy table and the stopping rule's report on hand-made curves."""

import numpy as np
import pandas as pd
import pytest

from graspstudy.analysis.strategies import (
    labels_needed,
    stopping_rows,
    stopping_summary,
    strategy_table,
)


def _curve(strategy, realization, errors, size=1, kappas=None):
    steps = np.arange(len(errors)) * size
    return pd.DataFrame(
        {
            "object": "paddle",
            "kernel": "geodesic",
            "model": "klr",
            "strategy": strategy,
            "realization": realization,
            "step": steps,
            "round": steps // size,
            "test_error": errors,
            "stop_kappa": [np.nan, *kappas] if kappas is not None else np.nan,
            "queried_kernel": [np.nan] + [0.1] * (len(errors) - 1),
            "pool_kernel": [np.nan] + [0.4] * (len(errors) - 1),
        }
    )


def test_labels_and_rounds_to_random_samplings_final_error():
    # random ends at 0.30 and 0.20 (target 0.25); uncertainty gets there after 2 and 4,
    # a batch of 2 after 1 round (2 labels) and never (counted as 4 + 2 = 6 labels)
    curves = pd.concat(
        [
            _curve("random", 0, [0.5, 0.4, 0.35, 0.32, 0.30]),
            _curve("random", 1, [0.5, 0.3, 0.26, 0.22, 0.20]),
            _curve("uncertainty", 0, [0.5, 0.3, 0.25, 0.2, 0.2]),
            _curve("uncertainty", 1, [0.5, 0.3, 0.3, 0.3, 0.24]),
            _curve("uncertainty_b2", 0, [0.5, 0.25, 0.2], size=2),
            _curve("uncertainty_b2", 1, [0.5, 0.3, 0.3], size=2),
        ]
    )
    needed = labels_needed(curves).set_index(["strategy", "realization"])
    assert needed["target"].iloc[0] == pytest.approx(0.25)
    assert needed.loc[("random", 1), "labels"] == 3 and not needed.loc[("random", 0), "reached"]
    assert needed.loc[("uncertainty", 0), "labels"] == 2
    assert needed.loc[("uncertainty", 1), "labels"] == 4
    assert needed.loc[("uncertainty_b2", 0), ["labels", "rounds"]].tolist() == [2, 1]
    assert needed.loc[("uncertainty_b2", 1), ["labels", "rounds", "reached"]].tolist() == [
        6,
        3,
        False,
    ]
    table = strategy_table(curves).set_index("strategy")
    # paired by realization: (2 - 5, 4 - 3) against random, whose realization 0 counts as 5
    assert table.loc["uncertainty", "diff_labels_vs_random"] == pytest.approx(-1.0)
    assert table.loc["uncertainty_b2", "diff_rounds_vs_uncertainty"] == pytest.approx(-1.0)
    assert table.loc["uncertainty", "far_query_share"] == 1.0
    assert "p_holm_vs_labels_vs_random" in table.columns


def test_the_stopping_report_stops_where_the_rule_does():
    errors = [0.5, 0.4, 0.3, 0.25, 0.3, 0.2]
    curves = pd.concat(
        [
            _curve("uncertainty", 0, errors, kappas=[0.9, 0.995, 0.999, 1.0, 0.5]),
            _curve("uncertainty", 1, errors, kappas=[0.9, 0.9, 0.9, 0.9, 0.9]),
        ]
    )
    rows = stopping_rows(curves, threshold=0.99, window=3).set_index("realization")
    # three kappas of at least 0.99 end at row 4: stop after 4 added, error 0.3 there,
    # first reached after 2 (the oracle), best 0.2
    assert rows.loc[0, ["stopped", "stop_added", "oracle_added"]].tolist() == [True, 4, 2]
    assert rows.loc[0, "test_error_at_stop"] == 0.3 and rows.loc[0, "best_test_error"] == 0.2
    assert not rows.loc[1, "stopped"] and rows.loc[1, "stop_added"] == 5  # never: the end
    summary = stopping_summary(rows.reset_index()).iloc[0]
    assert summary["stopped_share"] == 0.5 and summary["stop_added_mean"] == 4.5
    assert summary["excess_over_best_mean"] == pytest.approx(0.05)


def test_a_batch_strategy_meets_random_and_top_batches_of_its_size():
    curves = pd.concat(
        [
            _curve("random", 0, [0.5, 0.4, 0.3, 0.3, 0.25]),
            _curve("random_b2", 0, [0.5, 0.3, 0.25], size=2),
            _curve("uncertainty_b2", 0, [0.5, 0.3, 0.25], size=2),
            _curve("diverse_b2", 0, [0.5, 0.25, 0.2], size=2),
            _curve("random", 1, [0.5, 0.4, 0.3, 0.3, 0.25]),
            _curve("random_b2", 1, [0.5, 0.3, 0.25], size=2),
            _curve("uncertainty_b2", 1, [0.5, 0.25, 0.25], size=2),
            _curve("diverse_b2", 1, [0.5, 0.25, 0.2], size=2),
        ]
    )
    diverse = strategy_table(curves).set_index("strategy").loc["diverse_b2"]
    assert diverse["diff_labels_vs_random_batch"] == pytest.approx(-2.0)  # 2 against 4
    assert diverse["diff_labels_vs_top_batch"] == pytest.approx(-1.0)  # 2 against 4, 2
    assert diverse["diff_test_error_final_vs_top_batch"] == pytest.approx(-0.05)


def test_every_model_is_also_counted_to_klrs_target():
    # KLR's random curves end at 0.25 (its target and the common one); SSKLR's at 0.35 (its
    # own): to its own target SSKLR needs 1 label, to KLR's it needs 3 or never
    klr = pd.concat([_curve("random", r, [0.5, 0.4, 0.3, 0.25]) for r in (0, 1)])
    ssklr = pd.concat(
        [
            _curve("random", 0, [0.5, 0.35, 0.3, 0.25]),
            _curve("random", 1, [0.5, 0.35, 0.4, 0.45]),
        ]
    ).assign(model="ssklr")
    needed = labels_needed(pd.concat([klr, ssklr])).set_index(["model", "realization"])
    assert needed.loc[("ssklr", 0), ["labels", "common_labels"]].tolist() == [1, 3]
    assert needed.loc[("ssklr", 1), ["common_reached", "common_labels"]].tolist() == [False, 4]
    np.testing.assert_allclose(needed["common_target"], 0.25)
    table = strategy_table(pd.concat([klr, ssklr])).set_index("model")
    assert table.loc["ssklr", "target"] == pytest.approx(0.35)
    assert table.loc["ssklr", "common_labels_mean"] == pytest.approx(3.5)
    assert table.loc["ssklr", "common_reached"] == 1
