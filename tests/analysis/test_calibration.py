"""Calibration against robust success probabilities, and label stability, against direct
formulas."""

import numpy as np
import pandas as pd
import pytest

from graspstudy.analysis.calibration import (
    brier_to_p,
    calibration_rows,
    expected_calibration_error,
    label_stability,
    reliability,
)


def test_brier_to_p_is_the_mean_square_with_the_binomial_correction():
    q = np.array([0.9, 0.2, 0.5, 0.0])
    p = np.array([1.0, 0.4, 0.6, 0.0])
    trials = 5
    direct = np.mean((q - p) ** 2 - p * (1 - p) / (trials - 1))
    assert brier_to_p(q, p, trials) == pytest.approx(direct)
    assert brier_to_p(q, p, 1) == pytest.approx(np.mean((q - p) ** 2))  # no correction at R = 1


def test_the_correction_removes_the_binomial_noise_of_r_trial_shares():
    rng = np.random.default_rng(0)
    true = rng.uniform(0, 1, 200_000)
    q = np.clip(true + rng.normal(0, 0.1, true.size), 0, 1)
    shares = rng.binomial(9, true) / 9
    exact = np.mean((q - true) ** 2)
    assert brier_to_p(q, shares, 9) == pytest.approx(exact, abs=1e-3)
    assert np.mean((q - shares) ** 2) > exact + 0.015  # uncorrected, it is far off


def test_ece_and_reliability_by_hand():
    q = np.array([0.05, 0.15, 0.12, 0.95, 1.0])
    p = np.array([0.0, 0.5, 0.1, 1.0, 0.8])
    table = reliability(q, p, bins=10)
    assert table["bin"].tolist() == [0, 1, 9]
    assert table["count"].tolist() == [1, 2, 2]
    np.testing.assert_allclose(table["mean_proba"], [0.05, 0.135, 0.975])
    np.testing.assert_allclose(table["mean_p_success"], [0.0, 0.3, 0.9])
    by_hand = (1 * 0.05 + 2 * abs(0.135 - 0.3) + 2 * abs(0.975 - 0.9)) / 5
    assert expected_calibration_error(q, p, bins=10) == pytest.approx(by_hand)
    # perfectly calibrated within each bin: no error
    assert expected_calibration_error([0.3, 0.3, 0.7], [0.2, 0.4, 0.7]) == pytest.approx(0.0)


def test_calibration_rows_score_only_the_robust_test_grasps():
    robust = pd.DataFrame(
        {
            "id": [1, 2, 3],
            "role": ["labeled", "test", "test"],
            "trials": 4,
            "p_success": [1.0, 0.25, 0.75],
        }
    )
    predictions = pd.DataFrame(
        {
            "model": "klr",
            "strategy": "random",
            "realization": 0,
            "step": 0,
            "id": [1, 2, 3, 4],
            "proba": [0.9, 0.5, 0.5, 0.1],
            "train_share": 0.5,
        }
    )
    rows = calibration_rows(predictions, robust)
    assert len(rows) == 1 and rows["grasps"][0] == 2  # id 1 is labeled, id 4 not robust
    assert rows["brier_to_p"][0] == pytest.approx(brier_to_p([0.5, 0.5], [0.25, 0.75], 4))
    assert rows["ece"][0] == pytest.approx(0.0)  # both in one bin: mean 0.5 against 0.5
    # the test prior is 0.5 too: shifting from a balanced training set changes nothing
    assert rows["ece_prior_shifted"][0] == pytest.approx(0.0)


def test_a_prior_shift_by_hand():
    from graspstudy.analysis.calibration import prior_shifted

    # 0.5 learnt on a balanced set, moved to a 20 % prior: odds 1 x (0.25 / 1) = 0.25 -> 0.2
    assert prior_shifted([0.5], 0.5, 0.2)[0] == pytest.approx(0.2)
    # 0.8 (odds 4) from a 40 % prior (odds 2/3) to 60 % (odds 3/2): 4 x 9/4 = 9 -> 0.9
    assert prior_shifted([0.8], 0.4, 0.6)[0] == pytest.approx(0.9)


def test_label_stability_counts_nominal_labels_against_the_majority():
    nominal = pd.DataFrame(
        {
            "id": [1, 2, 3, 4],
            "success": [True, True, False, False],
            "outcome": ["held", "held", "dropped", "no_contact"],
        }
    )
    robust = pd.DataFrame({"id": [1, 2, 3, 4], "p_success": [1 / 3, 1.0, 2 / 3, 0.0]})
    table = label_stability(nominal, robust).set_index("outcome")
    assert table.loc["all", "disagreements"] == 2 and table.loc["all", "grasps"] == 4
    assert table.loc["held", "disagreement"] == 0.5
    assert table.loc["dropped", "disagreement"] == 1.0
    assert table.loc["no_contact", "disagreement"] == 0.0
    # Wilson's interval of 2 in 4 by hand: (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n)
    z, n, p = 1.959963984540054, 4, 0.5
    centre, half = p + z**2 / (2 * n), z * np.sqrt(p * (1 - p) / n + z**2 / (4 * n**2))
    assert table.loc["all", "disagreement_low"] == pytest.approx((centre - half) / (1 + z**2 / n))
    assert table.loc["all", "disagreement_high"] == pytest.approx((centre + half) / (1 + z**2 / n))
