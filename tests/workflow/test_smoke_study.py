"""The smoke configuration end to end, as a user runs it: every stage, well-formed outputs,
the report, recordings that verify; then that removing an intermediate plans only what needs it."""

import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from runner import ROOT, put_back, snakemake

from graspstudy.study.config import checked_config
from graspstudy.study.plan import StudyPlan

# Snakemake runs: not in `make test-fast`. One worker runs these tests (they change the
# shared study: one removes an intermediate and puts it back); the SLURM test runs on another.
pytestmark = [pytest.mark.workflow, pytest.mark.xdist_group("smoke_study")]

SMOKE = str(ROOT / "tests" / "smoke.yaml")
SMOKE_CONFIG = yaml.safe_load(Path(SMOKE).read_text())
PNG = b"\x89PNG\r\n\x1a\n"
# the smoke config's strategies beyond the paper: study.query_strategies, study.batch_strategies
NEW_STRATEGIES = {"density", "diverse_b2"}


@pytest.fixture
def study(smoke_study):
    return smoke_study


def test_every_output_exists_and_is_well_formed(study):
    results = study / "results"
    for name in ("table_tennis_paddle", "watering_can"):
        folder = results / name
        for png in ("hypotheses.png", "outcomes.png"):
            assert (folder / png).read_bytes()[:8] == PNG
        labels = pd.read_parquet(folder / "labels.parquet")
        assert {"id", "success", "outcome"} <= set(labels.columns)
    curves = pd.read_parquet(
        results / "table_tennis_paddle" / "curves" / "ssklr_uncertainty.parquet"
    )
    expected = {
        "kernel",
        "model",
        "strategy",
        "realization",
        "fold",
        "step",
        "n_labeled",
        "queried",
        "error",
        "perplexity",
        "cross_entropy_perplexity",
        "balanced_error",
        "brier",
        "test_error",
        "test_balanced_error",
        "test_brier",
        "test_log_loss",
        "test_auc",
        "train_share",
    }
    assert expected <= set(curves.columns) and set(curves["kernel"]) == {"geodesic"}
    assert curves["realization"].nunique() == 6 and curves["step"].max() == 4
    # the kernel comparison: random sampling, at the checkpoints (4 added: step 0 only)
    chordal = pd.read_parquet(
        results / "table_tennis_paddle" / "curves" / "ssklr_random_chordal.parquet"
    )
    assert set(chordal["kernel"]) == {"chordal"} and set(chordal["step"]) == {0}
    assert len(chordal) == curves["realization"].nunique()
    consistent = pd.read_parquet(
        results / "table_tennis_paddle" / "curves" / "ssklr_consistent_random.parquet"
    )
    assert set(consistent["step"]) == {0}  # study.random_at_checkpoints
    summary = pd.read_csv(results / "summary.csv")
    # a row per curve the plan runs (main, chordal, the soft-label ablation), and the two
    # constant predictors of each offline object
    schema = ROOT / "workflow" / "schemas" / "config.schema.yaml"
    plan = StudyPlan(checked_config(SMOKE_CONFIG, schema))
    assert len(summary) == len(plan.study_curves()) + 2 * len(plan.offline)
    # every file the plan names as a target is what the run made
    missing = [
        t
        for t in plan.targets()
        if not t.startswith("rule:") and not (results / t.removeprefix("<results>/")).exists()
    ]
    assert not missing
    models = ~summary["model"].str.startswith("constant_")
    assert summary.loc[models, "error_mean@0"].between(0, 1).all()
    constant = summary[summary["model"] == "constant_test_prior"].iloc[0]
    assert constant["test_balanced_error_mean@0"] == 0.5 and constant["test_auc_mean@0"] == 0.5
    claims = pd.read_csv(results / "claims.csv")
    verdicts = {"confirmed", "refuted", "inconclusive", "not reproduced", "not testable"}
    assert len(claims) and set(claims["verdict"]) <= verdicts
    assert "The paper's claims, each judged" in (results / "findings.rst").read_text()
    readings = {"ssklr_noise0", "ssklr_noise30", "ssklr_consistent", "klr_sum"}
    assert readings <= set(summary["model"])
    spreading = summary[summary["model"].str.startswith("labelspreading")]
    assert set(spreading["strategy"]) == {"random"} and spreading["nested_selected"].isna().all()
    assert set(summary["kernel"]) == {"geodesic", "chordal"}
    # paired tests at the checkpoints reached (4 added: only the initial step, which the
    # strategies share: models are compared, strategies not)
    tests = summary.filter(like="p_vs_")
    assert set(tests.columns) == {"p_vs_klr@0"}
    assert tests.stack().dropna().between(0, 1).all()
    ssklr = summary[summary["model"] == "ssklr"].set_index("strategy")
    # tested once, with random sampling: the initial models do not depend on the strategy
    assert ssklr["p_vs_klr@0"].notna().tolist() == [
        strategy == "random" for strategy in ssklr.index
    ]
    assert summary.loc[summary["model"] == "klr", "p_vs_klr@0"].isna().all()
    spectra = pd.read_csv(results / "kernels.csv")
    assert {"object", "kernel", "rank", "negative_mass"} <= set(spectra.columns)
    # paddle and can geodesic, paddle chordal, paddle at twice the bandwidths (wider grid)
    assert len(spectra) == 4
    assert sorted(spectra["bandwidth_scale"]) == [1.0, 1.0, 1.0, 2.0]
    # the unlabeled-set size changes the unlabeled set only: same realizations, same
    # randomly queried grasps, other errors (random sampling: at the checkpoints)
    small = pd.read_parquet(
        results / "table_tennis_paddle" / "curves" / "ssklr_random_u100.parquet"
    )
    full = pd.read_parquet(results / "table_tennis_paddle" / "curves" / "ssklr_random.parquet")
    assert set(small["unlabeled"]) == {100} and set(full["unlabeled"]) == {300}
    assert set(small["step"]) == {0}  # 4 added: the initial step is the only checkpoint
    full = full[full["step"].isin(small["step"])].reset_index(drop=True)
    for column in ("realization", "fold", "step", "n_labeled", "queried"):
        assert small[column].tolist() == full[column].tolist(), column
    sizes = pd.read_csv(results / "unlabeled_size.csv")
    assert set(sizes["unlabeled"]) == {100, 300} and sizes["error_mean"].between(0, 1).all()
    figures = sorted((results / "figures").glob("*.png"))
    # Fig. 3-7, kernels, unlabeled size, readings, soft labels, replicates, calibration,
    # Ferrari-Canny quality, strategies, stopping, the wider grid, the engines' agreement,
    # learnability, the forest across objects, the cold start's five measures and its three
    # forests across objects
    assert len(figures) == 26 and all(f.read_bytes()[:8] == PNG for f in figures)
    assert all(f.with_suffix(".pdf").read_bytes()[:4] == b"%PDF" for f in figures)
    summary, long = (pd.read_csv(results / f"{name}.csv") for name in ("summary", "summary_long"))
    stepped = summary[[c for c in summary.columns if "@" in c]]
    assert len(long) == stepped.notna().sum().sum()  # every value of the wide table once
    check = pd.read_csv(results / "table_tennis_paddle" / "solver_check.csv")
    readings = {"klr", "ssklr", "ssklr_consistent", "klr_sum", "ssklr_sum"}
    assert check["agree"].all() and set(check["model"]) == readings
    onpolicy = json.loads((results / "table_tennis_paddle" / "onpolicy.json").read_text())
    assert onpolicy["tests"] == 8 and 0 <= onpolicy["active_share"] <= 1
    # every on-policy recordings folder has its index, one row a file, as the others have
    folders = (results / "table_tennis_paddle" / "onpolicy_recordings").iterdir()
    for folder in sorted(f for f in folders if f.is_dir()):  # not Snakemake's timestamp
        index = pd.read_csv(folder / "index.csv")
        assert sorted(index["file"]) == sorted(p.name for p in folder.glob("*.rrd"))
        tests = {"disagreement", "balanced_disagreement"}
        assert all(p.startswith("query_") or p in tests for p in index["purpose"])
    assert (results / "table_tennis_paddle" / "affordance.png").read_bytes()[:8] == PNG
    html = (results / "report.html").read_text(errors="ignore")
    # the landing page: the headline written from this run's summary (findings.rst)
    findings = (results / "findings.rst").read_text()
    assert "SSKLR against KLR with random sampling after 0 added labels" in findings
    assert "Everything below is written from" in html and "SSKLR against KLR with random" in html
    assert "System Message" not in html  # every page the report renders is valid rst
    assert "summary.csv" in html and "fig3_error_random" in html
    assert "label_stability.csv" in html and "table_tennis_paddle_calibration" in html
    assert "strategies.csv" in html and "table_tennis_paddle_stopping" in html


def test_new_strategies_run_for_every_model_that_queries_and_are_summarized(study):
    results = study / "results"
    summary = pd.read_csv(results / "summary.csv")
    querying = {"klr", "ssklr", "selftraining", "ssklr_consistent", "klr_sum"}
    pairs = set(zip(summary["model"], summary["strategy"]))
    assert {(m, s) for m in querying for s in NEW_STRATEGIES} <= pairs
    batch = pd.read_parquet(results / "table_tennis_paddle" / "curves" / "ssklr_diverse_b2.parquet")
    assert batch["step"].tolist()[:3] == [0, 2, 4] and batch["round"].tolist()[:3] == [0, 1, 2]
    strategies = pd.read_csv(results / "strategies.csv")
    ssklr = strategies[strategies["model"] == "ssklr"].set_index("strategy")
    assert {"uncertainty", "density", "diverse_b2"} <= set(ssklr.index)
    assert (ssklr["rounds_mean"] <= ssklr["labels_mean"]).all()
    assert ssklr.loc["density", "queried_kernel_median"] > 0
    assert "p_holm_vs_labels_vs_random" in strategies.columns
    stopping = pd.read_csv(results / "stopping.csv")
    assert set(stopping["threshold"]) == {0.9} and stopping["stop_added_mean"].between(0, 4).all()
    assert (stopping["oracle_added_mean"] <= stopping["stop_added_mean"] + 1e-9).all()
    onpolicy = json.loads((results / "table_tennis_paddle" / "onpolicy.json").read_text())
    challenger = onpolicy["challengers"]["diverse_b2"]
    assert challenger["tests"] == 8 and 0 <= challenger["active_share"] <= 1
    assert onpolicy["queries"]["diverse_b2"]["queries"] == 2 * 4  # 2 seeds, 2 rounds of 2


def test_soft_labels_are_scored_and_the_ablation_runs_on_the_same_realizations(study):
    results = study / "results"
    quality = pd.read_csv(results / "soft_labels.csv")
    columns = {
        "object",
        "strategy",
        "realization",
        "step",
        "n_labeled",
        "n_unlabeled",
        "n_neighbors",
        "accuracy",
        "pair_accuracy_success",
        "pair_accuracy_failure",
        "mass_accuracy",
        "mass_ratio",
        "success_share_unlabeled",
        "accuracy_prior_corrected",
        "mass_accuracy_prior_corrected",
    }
    assert columns <= set(quality.columns)
    assert set(quality["n_neighbors"]) == {10, 20, 30, 50}
    assert set(quality["n_unlabeled"]) == {100, 300} and set(quality["step"]) == {0}
    assert quality[["accuracy", "pair_accuracy"]].stack().between(0, 1).all()
    curves = results / "table_tennis_paddle" / "curves"
    plain = pd.read_parquet(curves / "ssklr_random.parquet")
    at_checkpoints = plain[plain["step"] == 0].reset_index(drop=True)  # 4 added: step 0
    for noise in (0, 30):
        ablation = pd.read_parquet(curves / f"ssklr_noise{noise}_random.parquet")
        assert set(ablation["model"]) == {f"ssklr_noise{noise}"}
        for column in ("realization", "fold", "step", "n_labeled", "queried"):
            assert ablation[column].tolist() == at_checkpoints[column].tolist(), column
    # simulated soft labels change the fits, and flipping 30 % of them changes them again
    exact = pd.read_parquet(curves / "ssklr_noise0_random.parquet")
    noisy = pd.read_parquet(curves / "ssklr_noise30_random.parquet")
    assert not np.allclose(exact["brier"], at_checkpoints["brier"])
    assert not np.allclose(exact["brier"], noisy["brier"])


def test_replicates_draw_their_own_data_and_are_the_unit_of_the_headline_tests(study):
    results = study / "results"
    paddle = results / "table_tennis_paddle"
    main = json.loads((paddle / "dataset.json").read_text())
    labeled = [set(main["labeled"])]
    for replicate in (1,):
        data = json.loads((paddle / "replicates" / str(replicate) / "dataset.json").read_text())
        assert sorted(data["labels"]) == [-1] * 12 + [1] * 12  # balanced, 12 per class
        assert not set(data["labeled"]) & set(data["unlabeled"])
        assert not set(data["test"]) & (set(data["labeled"]) | set(data["unlabeled"]))
        labeled.append(set(data["labeled"]))
        curves = pd.read_parquet(
            paddle / "replicates" / str(replicate) / "curves" / "ssklr_random.parquet"
        )
        assert curves["realization"].nunique() == 6 and curves["step"].max() == 4
    assert labeled[0] != labeled[1]
    table = pd.read_csv(results / "replicates.csv")
    columns = {
        "object",
        "metric",
        "model",
        "strategy",
        "baseline_model",
        "baseline_strategy",
        "added",
        "replicates",
        "diff",
        "ci_low",
        "ci_high",
        "boot_low",
        "boot_high",
        "p_vs_baseline",
        "p_holm_vs_baseline",
        "lower_in",
        "method",
    }
    assert columns <= set(table.columns)
    # ssklr - klr at step 0 (the only checkpoint reached), once: the strategies share it;
    # 2 metrics
    assert len(table) == 2 and (table["replicates"] == 2).all()
    assert (table["ci_low"] <= table["diff"]).all() and (table["diff"] <= table["ci_high"]).all()
    assert table["p_holm_vs_baseline"].between(0, 1).all()
    html = (results / "report.html").read_text(errors="ignore")
    assert "replicates.csv" in html
    # the paper's claims over the replicates: the replicate is the interval's unit
    claims = pd.read_csv(results / "claims_replicates.csv")
    intervals = claims[claims["ci_low"].notna()]
    assert len(intervals) and set(intervals["unit"]) == {"replicate means (t interval, 95 %)"}
    assert (results / "claims_replicates.md").read_text().startswith("# The paper's claims")


def test_the_comparisons_across_objects_are_per_object_and_pooled(study):
    results = study / "results"
    # the watering can (on-policy only) runs the replicate models' curves for the comparison
    can = results / "watering_can"
    assert (can / "replicates" / "1" / "curves" / "ssklr_uncertainty.parquet").is_file()
    table = pd.read_csv(results / "objects.csv")
    objects = table[table["object"] != "pooled"]
    assert set(objects["object"]) == {"table_tennis_paddle", "watering_can"}
    assert set(objects["group"]) == {"library"} and (objects["n"] == 2).all()
    # 4 added in the smoke study: the initial step is the only checkpoint, SSKLR - KLR once
    assert set(table["added"]) == {0} and set(table["comparison"]) == {"ssklr - klr (random)"}
    assert set(table["metric"]) == {"test_balanced_error", "test_auc"}
    pooled = table[table["object"] == "pooled"]
    assert len(pooled) == 2 and (pooled["n"] <= 2).all()
    assert ((pooled["ci_low"] <= pooled["diff"]) & (pooled["diff"] <= pooled["ci_high"])).all()
    assert pooled["p_het"].between(0, 1).all() and (pooled["tau2"] >= 0).all()
    # the pooling's rows: every replicate of both objects (2 each), beside objects.csv
    rows = pd.read_csv(results / "objects_replicates.csv")
    assert len(rows) == 2 * 2 * 2 and set(rows["replicate"]) == {0, 1}
    assert (pooled["replicates"] == 4).all()
    assert (results / "figures" / "objects_forest.png").read_bytes()[:8] == PNG
    findings = (results / "findings.rst").read_text()
    assert "across 2 library objects, ssklr - klr (random)" in findings
    learnability = pd.read_csv(results / "learnability.csv")
    assert list(learnability["object"]) == ["table_tennis_paddle", "watering_can"]
    count = SMOKE_CONFIG["hypotheses"]["count"]
    assert (learnability["labeled"] == count).all()
    assert (learnability["held_share"] * count).round().eq(learnability["held"]).all()


def test_the_wider_grid_chooses_again_and_every_claim_is_judged_under_both(study):
    results = study / "results"
    paddle = results / "table_tennis_paddle"
    for model in ("klr", "ssklr"):
        choice = json.loads((paddle / "selection" / f"{model}_wide.json").read_text())
        scales = {row["bandwidth_scale"] for row in choice["grid"]}
        assert scales == {1.0, 2.0} and choice["wide"]["bandwidth_scale"] in scales
        best = min(row["mean_error"] for row in choice["grid"])
        chosen = [row for row in choice["grid"]
                  if all(row[k] == v for k, v in choice["wide"].items())]  # fmt: skip
        assert len(chosen) == 1 and chosen[0]["mean_error"] == pytest.approx(best)
        curves = pd.read_parquet(paddle / "curves" / f"{model}_wide_random.parquet")
        assert curves["realization"].nunique() == 6 and curves["step"].max() == 4
    ssklr = json.loads((paddle / "selection" / "ssklr_wide.json").read_text())
    assert {row["unlabeled_weight"] for row in ssklr["grid"]} == {0.3, 1.0}
    assert (paddle / "gram_x2.npz").exists()
    figure = results / "figures" / "table_tennis_paddle_wide_grid.png"
    assert figure.read_bytes()[:8] == PNG
    wide = pd.read_csv(results / "summary_wide.csv")
    assert set(wide["model"]) >= {"klr", "ssklr"}
    summary = pd.read_csv(results / "summary.csv")
    rows = summary[summary["model"].isin(["klr", "ssklr"])]
    assert rows["wide_selected"].notna().all() and "wide_edge_gap_se" in summary.columns
    claims = pd.read_csv(results / "claims.csv")
    paddle_claims = claims[claims["object"] == "table_tennis_paddle"]
    paper, wider = (set(paddle_claims.loc[paddle_claims["grid"] == g, "claim"])
                    for g in ("paper", "wide"))  # fmt: skip
    assert paper and paper == wider


def test_robots_from_their_first_grasp_count_every_execution_and_are_reported(study):
    results = study / "results"
    section = SMOKE_CONFIG["cold_start"]
    runs = pd.read_parquet(results / "table_tennis_paddle" / "cold_start.parquet")
    assert set(runs["arm"]) == set(section["arms"]) and runs["seed"].nunique() == section["seeds"]
    for _, robot in runs.groupby(["arm", "seed"]):
        assert robot["execution"].tolist() == list(range(1, section["executions"] + 1))
        assert robot["picked"].is_unique  # no grasp executed twice
    test = json.loads((results / "table_tennis_paddle" / "dataset.json").read_text())["test"]
    assert not set(runs["picked"]) & set(test)  # the test set held out
    summary = pd.read_csv(results / "cold_start_summary.csv")
    assert set(summary["arm"]) == set(section["arms"])
    tests = pd.read_csv(results / "cold_start_tests.csv")
    assert set(tests["execution"]) == {6, 12} and "klr_random" not in set(tests["arm"])
    page = (results / "cold_start.md").read_text()
    assert all(f"| {arm} |" in page for arm in section["arms"])
    assert (results / "figures" / "cold_start_top1_held.png").read_bytes()[:8] == PNG
    objects = pd.read_csv(results / "cold_start_objects.csv")  # one object: nothing pooled
    per_object = objects[objects["object"] != "pooled"]
    assert set(per_object["object"]) == {"table_tennis_paddle"} and len(per_object) == len(tests)
    assert objects.loc[objects["object"] == "pooled", "diff"].isna().all()


def test_robust_labels_repeat_noisy_executions_of_labeled_and_test_grasps(study):
    folder = study / "results" / "table_tennis_paddle"
    data = json.loads((folder / "dataset.json").read_text())
    table = pd.read_parquet(folder / "robust_labels.parquet")
    columns = ["id", "role", "trials", "successes", "p_success", "p_success_se", "noise_scale"]
    assert list(table.columns)[:7] == columns
    assert table.loc[table["role"] == "labeled", "id"].tolist() == data["labeled"]
    test = table[table["role"] == "test"]
    assert len(test) == 10 and set(test["id"]) <= set(data["test"])
    assert (table["trials"] == 3).all() and table["p_success"].isin([0, 1 / 3, 2 / 3, 1]).all()
    assert (table["position_sigma"] == 0.005).all()  # the smoke config's noise
    doubled = pd.read_parquet(folder / "robust_labels_x2.parquet")
    assert (doubled["role"] == "labeled").all() and (doubled["position_sigma"] == 0.01).all()


def test_the_second_engine_labels_the_same_grasps_and_the_agreement_is_tabled(study):
    results = study / "results"
    agreement = pd.read_csv(results / "engine_agreement.csv")
    assert set(agreement["object"]) == {"table_tennis_paddle", "watering_can"}
    assert set(agreement["first"]) == {"sapien"} and set(agreement["second"]) == {"mujoco"}
    for name, table in agreement.groupby("object"):
        data = json.loads((results / name / "dataset.json").read_text())
        labels = pd.read_parquet(results / name / "engine_labels.parquet")
        # the labeled grasps and the robust labels' test sample, in the second engine
        robust = pd.read_parquet(results / "table_tennis_paddle" / "robust_labels.parquet")
        assert labels.loc[labels["role"] == "labeled", "id"].tolist() == data["labeled"]
        assert (labels["role"] == "test").sum() == 10 and set(labels["engine"]) == {"mujoco"}
        if name == "table_tennis_paddle":
            assert labels["id"].tolist() == robust["id"].tolist()
        overall = table[table["split"] == "all"].iloc[0]
        assert overall["grasps"] == len(labels) and 0 <= overall["agreement"] <= 1
        assert set(table["split"]) == {"all", "closure", "approach", "role"}
        index = pd.read_csv(results / name / "engine_replays" / "index.csv")
        for row in index.itertuples():  # each disagreement recorded in both engines
            assert row.outcome_1 != row.outcome_2
            for recording in (row.recording_1, row.recording_2):
                assert (results / name / "engine_replays" / recording).stat().st_size
    confusion = pd.read_csv(results / "engine_confusion.csv")
    assert confusion.groupby("object")["count"].sum().to_dict() == (
        agreement[agreement["split"] == "all"].set_index("object")["grasps"].to_dict()
    )
    mechanisms = pd.read_csv(results / "engine_disagreements.csv")
    disagree = agreement[agreement["split"] == "all"].set_index("object")
    counted = mechanisms.groupby("object")["count"].sum()
    for name, count in counted.items():
        assert count == disagree.loc[name, "held_1_only"] + disagree.loc[name, "held_2_only"]


def test_label_stability_per_noise_level_and_outcome(study):
    table = pd.read_csv(study / "results" / "label_stability.csv")
    assert sorted(table["noise_scale"].unique()) == [0.0, 0.5, 1.0, 2.0]
    overall = table[table["outcome"] == "all"].set_index("noise_scale")
    assert (overall["grasps"] == 24).all()
    assert overall["disagreement"].between(0, 1).all()
    assert overall.loc[0.0, "disagreements"] == 0  # an exact execution repeats its label
    assert overall.loc[0.0, "trials"] == 1
    # the outcomes' rows add up to all
    by_level = table[table["outcome"] != "all"].groupby("noise_scale")["grasps"].sum()
    assert (by_level == 24).all()


def test_calibration_scores_every_main_curve_against_p_success(study):
    folder = study / "results" / "table_tennis_paddle"
    rows = pd.read_csv(folder / "calibration.csv")
    assert {"klr", "ssklr", "ssklr_consistent", "selftraining"} <= set(rows["model"])
    assert set(rows["strategy"]) == {"random", "uncertainty"} | NEW_STRATEGIES
    assert (rows["grasps"] == 10).all()  # the robust test grasps
    assert rows["ece"].between(0, 1).all() and rows["brier_to_p"].between(-0.5, 1).all()
    assert rows["ece_prior_shifted"].between(0, 1).all()
    assert (rows.loc[rows["step"] == 0, "train_share"] == 0.5).all()  # balanced initial sets
    diagram = pd.read_csv(folder / "reliability.csv")
    assert diagram["count"].sum() == 10 * len(rows)  # every prediction in one bin
    assert (study / "results" / "figures" / "table_tennis_paddle_calibration.png").stat().st_size


def test_ferrari_canny_cross_check_per_object(study):
    table = pd.read_csv(study / "results" / "grasp_quality.csv").set_index("object")
    assert set(table.index) == {"table_tennis_paddle", "watering_can"}
    assert table["auc"].between(0.5, 1).all()  # the quality says more than chance
    labels = pd.read_parquet(study / "results" / "table_tennis_paddle" / "labels.parquet")
    assert (labels.loc[labels["outcome"] == "no_contact", "ferrari_canny"] == 0).all()
    assert (labels["ferrari_canny"] >= 0).all()


def test_recordings_verify(study):
    recordings = sorted((study / "results" / "table_tennis_paddle" / "recordings").glob("*.rrd"))
    assert len(recordings) == 24  # the labeled set: 12 successes, 12 failures
    rerun = Path(sys.executable).parent / "rerun"
    subprocess.run(
        [str(rerun), "rrd", "verify", *map(str, recordings[:6])], check=True, capture_output=True
    )


def test_a_recordings_folder_has_an_index_of_its_grasps(study):
    folder = study / "results" / "table_tennis_paddle" / "recordings"
    index = pd.read_csv(folder / "index.csv")
    assert sorted(index["file"]) == sorted(path.name for path in folder.glob("*.rrd"))
    labels = pd.read_parquet(folder.parent / "labels.parquet").set_index("id")
    # the recordings re-run the labeled grasps: the same outcomes as their labels
    assert (index["outcome"].to_numpy() == labels.loc[index["id"], "outcome"].to_numpy()).all()
    assert {"success", "displacement", "time_held", "ferrari_canny"} <= set(index.columns)


def test_every_recording_of_the_study_has_its_own_id(study):
    from rerun.chunk import RrdReader

    files = sorted((study / "results").rglob("*.rrd"))
    assert len(files) > 24 + 2 * 2  # grasps, on-policy grasps, overviews of both objects
    ids = [RrdReader(path).recordings()[0].recording_id for path in files]
    assert len(set(ids)) == len(ids), [i for i in ids if ids.count(i) > 1][:4]


def test_the_outcomes_overview_has_a_legend_and_labeled_arrows(study):
    from rerun.chunk import RrdReader

    path = study / "results" / "table_tennis_paddle" / "outcomes.rrd"
    chunks = {c.entity_path: c for c in RrdReader(path).stream().to_chunks()}
    legend = chunks["/legend"].to_record_batch().column("TextDocument:text").to_pylist()
    labels = pd.read_parquet(study / "results" / "table_tennis_paddle" / "labels.parquet")
    for outcome, count in labels["outcome"].value_counts().items():
        assert f"- {outcome} (#" in legend[0][0] and f"): {count}\n" in legend[0][0]
        # an entity per outcome class, each arrow labeled with its id and class
        arrows = chunks[f"/hypotheses/{outcome}"].to_record_batch().column("Arrows3D:labels")
        assert len(arrows.to_pylist()[0]) == count
        assert all(label.endswith(f": {outcome}") for label in arrows.to_pylist()[0])
    assert RrdReader(path).blueprints()  # the oblique view beside the legend


def test_the_summary_is_a_function_of_its_curves(study, tmp_path):
    from graspstudy.cli import main

    results = study / "results"
    # the curves of the summary: all but the unlabeled-size ones (``_u{size}``) and the
    # wider grid's (``summary_wide.csv``), of the offline object (the watering can's are the
    # comparison across objects')
    offline = results / "table_tennis_paddle"
    curves = sorted(
        str(p)
        for p in offline.glob("curves/*.parquet")
        if not re.search(r"_u\d+$", p.stem) and "_wide_" not in p.stem
    )
    selections = sorted(str(p) for p in offline.glob("selection/*.json"))
    out = tmp_path / "summary.csv"
    argv = ["aggregate", str(tmp_path / "stats.parquet"), str(out), *curves]
    argv += [
        "--datasets",
        str(offline / "dataset.json"),
        "--labels",
        str(offline / "labels.parquet"),
    ]
    assert main([*argv, "--selections", *selections]) == 0
    assert out.read_bytes() == (results / "summary.csv").read_bytes()


def _planned_rules(workdir):
    dry = snakemake(workdir, "--configfile", SMOKE, "-n")
    assert dry.returncode == 0, dry.stderr[-2000:]
    text = dry.stdout + dry.stderr
    if "Nothing to be done" in text:
        return set()
    table = text.split("Job stats:")[1].split("total")[0]
    return {line.split()[0] for line in table.splitlines()[3:] if line.strip()}


def test_removing_an_intermediate_plans_only_what_depends_on_it(study, tmp_path):
    assert _planned_rules(study) == set()
    # one model's selection: its curves (its family's one job, no merge) and what reads the
    # summary
    selection = study / "results" / "table_tennis_paddle" / "selection" / "labelspreading_knn.json"
    with put_back(selection, tmp_path):
        selection.unlink()
        planned = _planned_rules(study)
        assert {"select", "curves_labelspreading_knn", "aggregate", "paper_figures"} <= planned
        assert not planned & {"curves_klr", "curves_ssklr", "curves_part"}
        assert not planned & {
            "label_chunk",
            "gram",
            "hypotheses",
            "descriptors",
            "dataset",
            "curves",
        }
    # the same file back, with its time: nothing left to do (the rerun itself is the
    # selection and summary jobs the full run has already run)
    assert _planned_rules(study) == set()
