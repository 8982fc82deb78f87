"""The report's headline is written from the summary's numbers, not typed."""

import numpy as np
import pandas as pd

from graspstudy.analysis.headline import headline_lines, headline_rst


def summary():
    rows = []
    for model, strategy, error0, error50 in [
        ("klr", "random", 0.31, 0.17),
        ("ssklr", "random", 0.33, 0.21),
        ("klr", "uncertainty", 0.31, 0.13),
        ("ssklr", "uncertainty", 0.33, 0.18),
    ]:
        row = {
            "object": "paddle",
            "kernel": "geodesic",
            "model": model,
            "strategy": strategy,
            "error_mean@0": error0,
            "error_mean@50": error50,
            "perplexity_mean@0": 1.9,
            "perplexity_mean@50": 1.6 if model == "ssklr" else 1.2,
        }
        if model == "ssklr" and strategy == "random":
            row |= {
                "diff_vs_klr@0": 0.02,
                "ci_low_vs_klr@0": -0.01,
                "ci_high_vs_klr@0": 0.05,
                "p_holm_vs_klr@0": 0.9,
                "diff_vs_klr@50": 0.04,
                "ci_low_vs_klr@50": 0.02,
                "ci_high_vs_klr@50": 0.06,
                "p_holm_vs_klr@50": 0.15,
            }
        if strategy == "uncertainty":
            row |= {
                "diff_vs_random@50": error50 - (0.17 if model == "klr" else 0.21),
                "ci_low_vs_random@50": -0.07,
                "ci_high_vs_random@50": -0.01,
                "p_holm_vs_random@50": 0.2,
            }
        rows.append(row)
    rows.append(
        {
            "object": "paddle",
            "kernel": "chordal",
            "model": "ssklr",
            "strategy": "random",
            "error_mean@0": 0.9,
            "error_mean@50": 0.9,
            "diff_vs_klr@50": 0.5,
        }
    )
    return pd.DataFrame(rows)


def test_the_headline_states_the_summary_numbers_of_the_main_kernel():
    lines = headline_lines(summary())
    assert lines[0].endswith("0.330 vs 0.310, +0.020 [-0.010, +0.050], Holm p = 0.90.")
    assert (
        "after 50 added labels (validation error): 0.210 vs 0.170, +0.040 [+0.020, +0.060]"
        in lines[1]
    )
    assert "uncertainty against random sampling for KLR after 50" in lines[2]
    assert "0.130 vs 0.170, -0.040" in lines[2]
    assert "SSKLR 1.60, KLR 1.20" in lines[4]
    assert not any("0.900" in line for line in lines)  # the chordal kernel's row is not it


def test_the_onpolicy_line_counts_the_paper_test_and_the_unseen_grasps():
    result = {
        "tests": 100,
        "seeds": 10,
        "active_right": 20,
        "scores": {
            "active_minus_random_balanced_accuracy_unseen": {
                "mean_over_seeds": 0.038,
                "ci95": [0.026, 0.05],
            }
        },
    }
    text = headline_rst(summary(), {"watering_can": result})
    assert "right on 20 of the 100 hypotheses" in text and "+0.038 [+0.026, +0.050]" in text
    assert text.startswith("This report is the **graspstudy** study")
    assert "Barrett hand in SAPIEN as the robot" in text
    on_mujoco = headline_rst(summary(), {"watering_can": result}, engine="mujoco")
    assert "Barrett hand in MuJoCo as the robot" in on_mujoco


def test_the_headline_adds_the_test_set_measures_with_the_fold_as_unit():
    table = summary()
    at = (table["model"] == "ssklr") & (table["strategy"] == "random")
    at &= table["kernel"] == "geodesic"
    for column, value in {
        "test_auc_mean@50": 0.80,
        "diff_test_auc_vs_klr@50": -0.015,
        "ci_low_test_auc_vs_klr@50": -0.02,
        "ci_high_test_auc_vs_klr@50": -0.01,
        "p_holm_test_auc_vs_klr@50": 0.04,
        "ci_low_folds_test_auc_vs_klr@50": -0.03,
        "ci_high_folds_test_auc_vs_klr@50": 0.002,
        "p_holm_folds_test_auc_vs_klr@50": 0.6,
    }.items():
        table[column] = np.where(at, value, np.nan)
    table.loc[table["model"] == "klr", "test_auc_mean@50"] = 0.815
    line = headline_lines(table)[1]
    assert line.startswith("**paddle**, SSKLR against KLR with random sampling after 50")
    assert "0.210 vs 0.170, +0.040 [+0.020, +0.060], Holm p = 0.15; test ROC AUC: " in line
    assert "0.800 vs 0.815, -0.015 [-0.020, -0.010], Holm p = 0.04 (over the fold means " in line
    assert line.endswith("[-0.030, +0.002], Holm p = 0.60).")


def test_the_headline_states_each_selection_and_its_grid_edge():
    table = summary()
    table["selected"] = np.where(table["model"] == "klr", '{"epsilon": 0.0001}', None)
    table["selected_at_edge"] = np.where(table["model"] == "klr", "epsilon=low", "")
    line = next(line for line in headline_lines(table) if "hyperparameters selected" in line)
    assert line.endswith('KLR {"epsilon": 0.0001} (at the grid\'s edge: epsilon=low).')


def test_small_p_values_keep_their_digits():
    table = summary()
    table.loc[(table["model"] == "ssklr") & (table["strategy"] == "random"), "p_holm_vs_klr@50"] = (
        3.5e-4
    )
    assert "Holm p = 3.5e-04." in headline_lines(table)[1]


def claims():
    row = {"object": "paddle", "measure": "validation error", "unit": "fold means"}
    rows = [
        {
            **row,
            "grid": "paper",
            "paper": "SSKLR outperforms KLR at small l",
            "setting": "0 added",
            "estimate": 0.012,
            "ci_low": -0.018,
            "ci_high": 0.042,
            "verdict": "inconclusive",
            "evidence": "SSKLR - KLR over 20 realizations in 4 units",
        },
        {
            **row,
            "grid": "wide",
            "paper": "SSKLR outperforms KLR at small l",
            "setting": "0 added",
            "estimate": -0.012,
            "ci_low": -0.023,
            "ci_high": -0.001,
            "verdict": "confirmed",
            "evidence": "SSKLR - KLR over 20 realizations in 4 units",
        },
    ]
    return pd.DataFrame(rows)


def test_the_landing_page_opens_on_the_verdicts_and_the_headline_figure(tmp_path):
    from docutils.core import publish_parts

    figure = tmp_path / "paddle_fig7_error_all.png"
    # a real figure's size: its data URI longer than the 10,000 characters docutils takes a line
    figure.write_bytes(b"\x89PNG\r\n\x1a\n" + bytes(20_000))
    text = headline_rst(summary(), claims=claims(), figure=figure)
    titles = [line for k, line in enumerate(text.splitlines()[1:]) if set(line) == {"-"}]
    assert len(titles) == 4  # verdicts, figure, headline, each claim with its evidence
    assert text.index("Verdicts") < text.index("Headline figure") < text.index("\nHeadline\n")
    assert "data:image/png;base64," in text
    # one row per claim: the paper's grid's verdict and effect, the wider grid's verdict
    table = text[text.index("Verdicts") : text.index("Headline figure")]
    assert "**inconclusive**" in table and "+0.012 [-0.018, +0.042]" in table
    assert "**confirmed**" in table and "-0.012" not in table
    body = publish_parts(text, writer="html", settings_overrides={"halt_level": 2})["body"]
    assert body.count("<table") == 2 and "<img" in body
    assert "{{" not in text and "{%" not in text  # the report renders the page with Jinja
