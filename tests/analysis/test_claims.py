"""Each claim's rule gives each verdict on hand-made curve tables."""

import numpy as np
import pandas as pd
import pytest

from graspstudy.analysis.claims import (
    active_like_random,
    active_reaches_sooner,
    active_right_on_disagreements,
    claims_markdown,
    claims_side_by_side,
    claims_table,
    gap_shrinks,
    interval_verdict,
    ssklr_below_klr,
    ssklr_more_confident,
)


def curves(ssklr_minus_klr, steps=(0, 10, 50), spread=0.01, strategies=("random",), folds=4,
           seed=0):  # fmt: skip
    """Curves of KLR and SSKLR over ``folds`` folds x 5 realizations: KLR's error 0.3 (AUC
    0.7), SSKLR's shifted by ``ssklr_minus_klr[step]`` plus realization-level noise of
    ``spread``."""
    rng = np.random.default_rng(seed)
    rows = []
    for strategy in strategies:
        for realization in range(5 * folds):
            fold = realization // 5
            for step in steps:
                noise = spread * rng.normal()
                for model, shift in (("klr", 0.0), ("ssklr", ssklr_minus_klr[step] + noise)):
                    rows.append(
                        {"object": "thing", "kernel": "geodesic", "model": model,
                         "strategy": strategy, "realization": realization, "fold": fold,
                         "step": step, "error": 0.3 + shift, "test_balanced_error": 0.3 + shift,
                         "test_auc": 0.7 - shift, "perplexity": 1.5 + shift}
                    )  # fmt: skip
    return pd.DataFrame(rows)


def test_interval_verdicts():
    assert interval_verdict(-0.05, -0.01, -1) == "confirmed"
    assert interval_verdict(0.01, 0.05, -1) == "refuted"
    assert interval_verdict(-0.01, 0.05, -1) == "inconclusive"
    assert interval_verdict(0.01, 0.05, +1) == "confirmed"
    assert interval_verdict(np.nan, np.nan, 1) == "inconclusive"


@pytest.mark.parametrize(
    "shift, verdict", [(-0.05, "confirmed"), (0.05, "refuted"), (0.0, "inconclusive")]
)
def test_ssklr_better_at_small_l_on_every_measure(shift, verdict):
    rows = ssklr_below_klr("thing", curves({0: shift, 10: shift, 50: 0.0}))
    assert len(rows) == 6  # three measures at 0 and 10 added
    assert {row["verdict"] for row in rows} == {verdict}  # AUC's better side is up
    assert all(row["unit"].startswith("fold means") for row in rows)


def test_the_gap_shrinks_grows_or_has_no_premise():
    # the premise on folds 0, 2, 4, 6 and the change on 1, 3, 5, 7
    shrinks = gap_shrinks("thing", curves({0: -0.08, 10: -0.05, 50: -0.01}, folds=8))
    assert {row["verdict"] for row in shrinks} == {"confirmed"}
    grows = gap_shrinks("thing", curves({0: -0.04, 10: -0.05, 50: -0.09}, folds=8))
    assert {row["verdict"] for row in grows} == {"refuted"}
    behind = gap_shrinks("thing", curves({0: 0.03, 10: 0.04, 50: 0.08}, folds=8))
    assert {row["verdict"] for row in behind} == {"not reproduced"}
    assert "no SSKLR lead to shrink" in behind[0]["evidence"] and "grows" in behind[0]["evidence"]
    few = gap_shrinks("thing", curves({0: -0.08, 10: -0.05, 50: -0.01}).query("fold < 3"))
    assert {row["verdict"] for row in few} == {"not testable"}


def _naive_gap_verdict(table):
    """The rule the halves replace: the premise and the change on the same units."""
    from graspstudy.analysis.claims import _difference
    from graspstudy.analysis.summary import fold_mean_test

    start, folds = _difference(table, ("ssklr", "random"), ("klr", "random"), 0, "error")
    end, _ = _difference(table, ("ssklr", "random"), ("klr", "random"), 50, "error")
    _, low0, high0 = fold_mean_test(start, folds)
    if interval_verdict(low0, high0, -1) != "confirmed":
        return "not reproduced"
    _, low, high = fold_mean_test(end - start, folds)
    return interval_verdict(low, high, +1)


def test_a_gap_that_does_not_shrink_is_not_found_to_shrink_by_regression_to_the_mean():
    """SSKLR a constant 0.005 ahead at every step, each fold's start and end drawn apart
    (noise 0.03 per realization): a start selected for its lead shrinks back on the same
    folds (regression to the mean), so the naive rule finds shrinks that are not there;
    judged on the other half, the change holds its level."""
    naive, halves, leads = 0, 0, 0
    for seed in range(60):
        table = curves({0: -0.005, 10: -0.005, 50: -0.005}, spread=0.03, folds=8, seed=seed)
        table = table[table["step"] != 10]
        naive += _naive_gap_verdict(table) == "confirmed"
        row = next(r for r in gap_shrinks("thing", table) if r["measure"] == "validation error")
        leads += row["verdict"] != "not reproduced"
        halves += row["verdict"] == "confirmed"
    assert naive > halves
    assert halves <= 0.1 * leads + 1


def test_the_active_setting_compares_as_the_random_one():
    table = curves({0: 0.0, 10: 0.05, 50: 0.05}, strategies=("random", "uncertainty"))
    rows = active_like_random("thing", table)
    assert {r["setting"] for r in rows} == {"10 added", "50 added"}  # small l and large
    assert {r["verdict"] for r in rows} == {"confirmed"}
    flipped = table.copy()
    active = (flipped["strategy"] == "uncertainty") & (flipped["model"] == "ssklr")
    flipped.loc[active, "error"] -= 0.1
    rows = {(r["measure"], r["setting"]): r for r in active_like_random("thing", flipped)}
    assert rows["validation error", "10 added"]["verdict"] == "refuted"
    # the intersection-union test: the row's p is the larger of the two differences'
    assert rows["validation error", "10 added"]["p"] > 0
    level = curves({0: 0.0, 10: 0.0, 50: 0.0}, strategies=("random", "uncertainty"))
    assert {r["verdict"] for r in active_like_random("thing", level)} == {"inconclusive"}


def _klr_curve(strategy, errors):
    return pd.DataFrame(
        [{"model": "klr", "strategy": strategy, "step": step, "realization": 0, "error": e}
         for step, e in enumerate(errors)]
    )  # fmt: skip


def test_active_learning_reaches_ten_percent_sooner():
    def verdict(active, random):
        table = pd.concat([_klr_curve("uncertainty", active), _klr_curve("random", random)])
        return active_reaches_sooner("thing", table)[0]

    assert verdict([0.3, 0.09, 0.08], [0.3, 0.2, 0.09])["verdict"] == "confirmed"
    assert verdict([0.3, 0.2, 0.09], [0.3, 0.09, 0.08])["verdict"] == "refuted"
    missed = verdict([0.3, 0.2, 0.15], [0.3, 0.25, 0.2])
    assert missed["verdict"] == "not reproduced" and "lowest 0.150" in missed["evidence"]


def test_uncertainty_sampling_right_on_the_disagreements():
    def verdict(low, high):
        result = {"tests": 100, "seeds": 10, "active_right": 60, "active_share": 0.6,
                  "active_share_ci95_over_seeds": [low, high]}  # fmt: skip
        return active_right_on_disagreements("can", result)[0]["verdict"]

    assert verdict(0.55, 0.8) == "confirmed"
    assert verdict(0.1, 0.4) == "refuted"
    assert verdict(0.4, 0.8) == "inconclusive"
    assert active_right_on_disagreements("can", {"tests": 0}) == []

    # the paper's 10 of 10 as stated: every test won, or refuted by an interval below 1
    def every(right, high):
        result = {"tests": 10, "seeds": 10, "active_right": right, "active_share": right / 10,
                  "active_share_ci95_over_seeds": [0.5, high]}  # fmt: skip
        return active_right_on_disagreements("can", result)[1]["verdict"]

    assert every(10, 1.0) == "confirmed"
    assert every(9, 0.95) == "refuted"
    assert every(9, 1.0) == "inconclusive"
    # onpolicy.json's interval is a percentile bootstrap over seeds, and says so
    result = {"tests": 100, "seeds": 10, "active_right": 60, "active_share": 0.6,
              "active_share_ci95_over_seeds": [0.5, 0.7]}  # fmt: skip
    row = active_right_on_disagreements("can", result)[0]
    assert row["unit"] == "seeds (percentile bootstrap, 95 %)"


def test_the_claims_table_and_its_page():
    table = claims_table(
        curves({0: 0.05, 10: 0.05, 50: 0.08}, strategies=("random", "uncertainty"))
    )
    assert set(table["claim"]) >= {"ssklr_better_at_small_l", "gap_shrinks_with_l"}
    page = claims_markdown(table)
    assert page.startswith("# The paper's claims, judged") and "## thing" in page
    assert "**refuted**" in page


def test_two_runs_verdicts_side_by_side_mark_where_they_differ():
    worse = claims_table(curves({0: 0.05, 10: 0.05, 50: 0.08}))
    better = claims_table(curves({0: -0.05, 10: -0.05, 50: -0.02}))
    page = claims_side_by_side({"sapien": worse, "mujoco": better}, title="Two engines")
    assert page.startswith("# Two engines") and "| sapien | mujoco |" in page
    row = next(
        line for line in page.splitlines() if "validation error | random sampling, 0 added" in line
    )
    assert "(differs)" in row and "refuted +0.050" in row and "confirmed -0.050" in row
    same = claims_side_by_side({"a": worse, "b": worse})
    assert "(differs)" not in same


def test_over_replicates_the_replicate_is_the_unit():
    # 3 replicates whose realizations repeat the numbers 0..19: the claims must average each
    # replicate's 20 into one value and take the t interval over the 3
    replicates = []
    for replicate, shift in enumerate((-0.05, -0.051, -0.049)):
        table = curves({0: shift, 10: shift, 50: 0.0}, spread=0.0)
        replicates.append(table.assign(replicate=replicate))
    table = claims_table(pd.concat(replicates, ignore_index=True))
    rows = table[table["claim"] == "ssklr_better_at_small_l"]
    assert set(rows["unit"]) == {"replicate means (t interval, 95 %)"}
    assert set(rows["verdict"]) == {"confirmed"}
    error = rows[(rows["measure"] == "validation error") & (rows["setting"].str.contains(" 0 "))]
    assert error["estimate"].iloc[0] == pytest.approx(-0.05)
    assert "in 3 units" in error["evidence"].iloc[0]
    # the t interval over the three replicate means (standard deviation 0.001, t 4.3027)
    width = 2 * 4.302653 * 0.001 / np.sqrt(3)
    assert error["ci_high"].iloc[0] - error["ci_low"].iloc[0] == pytest.approx(width, rel=1e-4)


def test_each_row_names_its_grid():
    paper = claims_table(curves({0: 0.05, 10: 0.05, 50: 0.08}))
    wide = claims_table(curves({0: -0.05, 10: -0.05, 50: 0.0}), grid="wide")
    assert set(paper["grid"]) == {"paper"} and set(wide["grid"]) == {"wide"}
    page = claims_markdown(pd.concat([paper, wide], ignore_index=True))
    assert "| wide |" in page and "| paper |" in page
    # the verdicts side by side: refuted on the paper's grid, confirmed on the wider one
    assert (
        "| SSKLR outperforms KLR at small l | validation error | random sampling, 0 added "
        "| refuted | confirmed (changes) |" in page
    )


def test_no_confidence_to_compare_where_both_predict_one_half():
    # a large epsilon: both models' perplexity within 0.01 of 2 bits
    table = curves({0: -0.001, 10: -0.001, 50: 0.0}, spread=0.0005)
    table["perplexity"] = 1.999 + table["perplexity"] - 1.5
    rows = [r for r in ssklr_more_confident("thing", table)]
    assert {r["verdict"] for r in rows} == {"not testable"}
    assert all("no confidence to compare" in r["evidence"] for r in rows)
    # confident models are judged by the interval as before
    judged = ssklr_more_confident("thing", curves({0: -0.05, 10: -0.05, 50: 0.0}))
    assert judged[0]["verdict"] == "confirmed"
    # one dataset's validation sets give one spread per model: no unit to test it over
    assert judged[1]["verdict"] == "not testable" and np.isnan(judged[1]["ci_low"])


def test_over_replicates_the_spread_is_across_each_replicates_validation_sets():
    replicates = []
    for replicate in range(4):
        table = curves({0: -0.05, 10: -0.05, 50: 0.0}, seed=replicate)
        # SSKLR's validation sets alike, KLR's apart by fold
        klr = table["model"] == "klr"
        table.loc[klr, "perplexity"] += 0.05 * table.loc[klr, "fold"]
        replicates.append(table.assign(replicate=replicate))
    table = claims_table(pd.concat(replicates, ignore_index=True))
    row = table[table["claim"] == "ssklr_less_perplexity_variance"].iloc[0]
    assert row["unit"] == "replicate means (t interval, 95 %)" and row["estimate"] < -1
    assert row["verdict"] == "confirmed" and row["p_holm"] < 0.05


def test_the_verdicts_are_controlled_over_the_tables_tested_rows():
    from graspstudy.analysis.claims import _row, controlled

    def tested(p):
        return _row("thing", "c", "", "error", f"p {p}", -0.02, -0.03, -0.01, "", "confirmed",
                    "", p=p, side=-1)  # fmt: skip

    rows = controlled([tested(0.02), tested(0.02), tested(0.001), tested(0.3)])
    # Holm: 0.001 x 4 = 0.004 stays; the two at 0.02 become 0.06 (each alone: confirmed)
    assert [r["verdict"] for r in rows] == ["inconclusive", "inconclusive", "confirmed",
                                            "inconclusive"]  # fmt: skip
    assert rows[2]["p_holm"] == pytest.approx(0.004) and "_side" not in rows[0]
    # a row whose premise failed keeps its verdict, outside the family
    premise = {**tested(0.001), "verdict": "not reproduced"}
    assert [r["verdict"] for r in controlled([premise])] == ["not reproduced"]
