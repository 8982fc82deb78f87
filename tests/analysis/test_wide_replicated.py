"""The wider grid taken apart: arms compared over replicates, verdicts after Holm."""

import numpy as np
import pandas as pd
import pytest

from graspstudy.analysis.wide_replicated import arm_comparisons, arm_of, grid_points


def arm_rows(arm, errors, selected):
    return [
        {
            "object": "paddle",
            "replicate": r,
            "arm": arm,
            "error": e,
            "log_loss": 0.6 + e,
            "optimism": e - s,
        }  # fmt: skip
        for r, (e, s) in enumerate(zip(errors, selected))
    ]


def test_an_arm_lower_in_every_replicate_is_lower_and_noise_shows_no_difference():
    rng = np.random.default_rng(3)
    base = 0.30 + rng.normal(0, 0.01, 10)
    table = pd.DataFrame(
        arm_rows("klr", base, base - 0.01)
        # lower by 0.05 in every replicate, give or take 0.005
        + arm_rows("ssklr", base - 0.05 + rng.normal(0, 0.005, 10), base - 0.08)
        # the same as KLR but for noise centred on zero
        + arm_rows("klr_fine", base + rng.normal(0, 0.01, 10), base - 0.03)
    )
    tests = arm_comparisons(table, [("ssklr", "klr"), ("klr_fine", "klr")])
    verdict = tests.set_index(["arm", "measure"])["verdict"]
    assert verdict["ssklr", "error"] == "lower"
    assert verdict["ssklr", "log_loss"] == "lower"
    assert verdict["klr_fine", "error"] == "no difference shown"
    # the larger search is the more optimistic: its honest error exceeds its selected one more
    assert verdict["klr_fine", "optimism"] == "higher"
    # Holm over the object's six rows: never below the raw p-value
    assert (tests["p_holm_vs_baseline"] >= tests["p_vs_baseline"]).all()


def test_a_comparison_without_two_shared_replicates_is_refused():
    table = pd.DataFrame(arm_rows("klr", [0.3, 0.31], [0.3, 0.3]) + arm_rows("ssklr", [0.2], [0.2]))
    with pytest.raises(ValueError, match="share 1 replicates"):
        arm_comparisons(table, [("ssklr", "klr")])


def test_an_arm_file_names_its_object_replicate_and_arm_and_its_grid_counts_every_axis():
    assert arm_of("results/paddle/wide_replicated/7/klr_fine.json") == ("paddle", 7, "klr_fine")
    with pytest.raises(ValueError, match="not OBJECT/wide_replicated"):
        arm_of("results/paddle/wide_replicated/seven/klr.json")
    arm = {"bandwidth_scale": [0.5, 2], "epsilon": [1, 2, 3], "n_neighbors": [1, 10],
           "unlabeled_weight": [0.3]}  # fmt: skip
    assert grid_points(arm) == 12
    assert grid_points({"bandwidth_scale": [1], "epsilon": [1, 2]}) == 2


def test_the_command_writes_the_tables_the_page_and_the_figure(tmp_path):
    import json

    from graspstudy.cli import main

    rng = np.random.default_rng(0)
    arms = {"klr": {"model": "klr", "bandwidth_scale": [1.0], "epsilon": [1.0]},
            "ssklr": {"model": "ssklr", "bandwidth_scale": [1.0], "epsilon": [1.0],
                      "n_neighbors": [10], "unlabeled_weight": [1.0]}}  # fmt: skip
    paths = []
    for replicate in range(4):
        for arm, shift in (("klr", 0.0), ("ssklr", 0.05)):
            error = 0.3 + shift + rng.normal(0, 0.01)
            path = tmp_path / "paddle" / "wide_replicated" / str(replicate) / f"{arm}.json"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps({"nested": {"0": {"epsilon": 1.0}}, "mean_error": error,
                                        "mean_log_loss": 0.69, "mean_brier": 0.25,
                                        "selection_score": error - 0.01}))  # fmt: skip
            paths.append(str(path))
    out = [tmp_path / n for n in ("table.csv", "claims.csv", "page.md")] + [tmp_path / "figures"]
    command = ["wide-replicated", *map(str, out), *paths, "--arms", json.dumps(arms),
               "--comparisons", json.dumps([["ssklr", "klr"]])]  # fmt: skip
    assert main(command) == 0
    claims = pd.read_csv(tmp_path / "claims.csv")
    assert claims.set_index("measure").loc["error", "verdict"] == "higher"
    assert "| ssklr | klr | honest validation error |" in (tmp_path / "page.md").read_text()
    assert (tmp_path / "figures" / "paddle_wide_replicated.png").exists()
