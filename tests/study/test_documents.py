"""Documents rendered from named runs: a template quotes a run's tables through the helpers,
a lookup that does not find exactly one row fails with the file and the query, a p-value
says which it is, and a snapshot copies a run's tables byte for byte with its run.yaml."""

import pandas as pd
import pytest
import yaml

from graspstudy.study.documents import (
    RUN_FILE,
    Runs,
    render_documents,
    snapshot_run,
    stale_documents,
    write_documents,
)


def summary_table():
    row = {"object": "paddle", "kernel": "geodesic", "strategy": "random"}
    return pd.DataFrame(
        [
            {**row, "model": "klr", "error_mean@50": 0.172},
            {
                **row,
                "model": "ssklr",
                "error_mean@50": 0.21,
                "diff_vs_klr@50": 0.038,
                "ci_low_vs_klr@50": 0.019,
                "ci_high_vs_klr@50": 0.058,
                "p_holm_vs_klr@50": 0.0021,
                "p_vs_klr@50": 0.0001,
                "ci_low_folds_vs_klr@50": -0.013,
                "ci_high_folds_vs_klr@50": 0.089,
                "p_holm_folds_vs_klr@50": 0.2,
            },
            {**row, "model": "ssklr", "kernel": "chordal", "error_mean@50": 0.9},
        ]
    )


@pytest.fixture
def project(tmp_path):
    run = tmp_path / "docs" / "runs" / "default"
    run.mkdir(parents=True)
    summary_table().to_csv(run / "summary.csv", index=False)
    (run / RUN_FILE).write_text(
        yaml.safe_dump({"config": "config.yaml", "commit": "abc1234", "command": "make study"})
    )
    (tmp_path / "docs" / "templates").mkdir()
    return tmp_path


def template(project, name, text):
    (project / "docs" / "templates" / name).write_text(text)


def test_a_template_quotes_a_runs_summary_with_labelled_p_values(project):
    template(
        project,
        "findings.md.j2",
        "{% set d = runs.default.summary('paddle') %}"
        "SSKLR {{ d.mean('ssklr', 'random', 50) | num }} vs KLR "
        "{{ d.mean('klr', 'random', 50) | num }}, {{ d.diff('ssklr', 'random', 'klr', 50) }}, "
        "{{ d.p('ssklr', 'random', 'klr', 50) }}; fold means "
        "{{ d.diff('ssklr', 'random', 'klr', 50, unit='folds') }}, "
        "{{ d.p('ssklr', 'random', 'klr', 50, unit='folds') }} ({{ runs.default.named }}); "
        "{{ d.p('ssklr', 'random', 'klr', 50, kind='raw') }}\n",
    )
    template(project, "README.md.j2", "at {{ runs.default.commit }}\n")
    documents = render_documents(project)
    assert documents[project / "docs" / "findings.md"] == (
        "SSKLR 0.210 vs KLR 0.172, +0.038 [+0.019, +0.058], Holm p = 2.1e-03; fold means "
        "+0.038 [-0.013, +0.089], Holm p = 0.20 (`docs/runs/default` (`config.yaml`)); "
        "raw p = 1.0e-04\n"
    )
    assert documents[project / "README.md"] == "at abc1234\n"


@pytest.mark.parametrize(
    "text, message",
    [
        ("{{ runs.replicated.commit }}", "docs/runs/replicated: no such named run"),
        ("{{ runs.default.value('summary.csv', 'error_mean@50', model='ssklr') }}", "2 rows"),
        ("{{ runs.default.table('claims.csv') }}", "claims.csv: not in the run's snapshot"),
        ("{{ runs.default.summary('paddle').mean('klr', 'random', 10) }}", "error_mean@10"),
        ("{{ undefined_name }}", "undefined"),
    ],
)
def test_a_quote_that_does_not_find_its_number_fails_naming_it(project, text, message):
    template(project, "findings.md.j2", text)
    with pytest.raises(Exception, match=message):
        render_documents(project)


def test_a_stale_document_is_found_and_rewritten(project):
    template(project, "findings.md.j2", "{{ 0.1234 | num(2) }} {{ 0.18 | pct }}\n")
    assert stale_documents(project) == ["docs/findings.md"]
    assert write_documents(project) == [project / "docs" / "findings.md"]
    assert (project / "docs" / "findings.md").read_text() == "0.12 18 %\n"
    assert stale_documents(project) == [] and write_documents(project) == []


def test_a_snapshot_copies_the_quoted_tables_byte_for_byte(project, tmp_path):
    results = tmp_path / "results"
    (results / "paddle" / "selection").mkdir(parents=True)
    (results / "claims.csv").write_text("object,verdict\npaddle,refuted\n")
    (results / "paddle" / "onpolicy.json").write_text('{"tests": 10}')
    (results / "paddle" / "labels.parquet").write_bytes(b"large")  # not a quoted table
    (results / "figures").mkdir()
    (results / "figures" / "paddle_fig7_error_all.png").write_bytes(b"\x89PNG")
    (results / "figures" / "paddle_fig3_error_random.png").write_bytes(b"\x89PNG")  # not shown
    (results / "benchmarks" / "label").mkdir(parents=True)
    for chunk, seconds in enumerate((30.0, 50.0)):
        row = f"{seconds}\t0:00:30\t500\t0\t0\t0\t0\t0\t0\t{seconds - 1}\n"
        header = (
            "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
        )
        (results / "benchmarks" / "label" / f"paddle_{chunk}.tsv").write_text(header + row)
    stale = project / "docs" / "runs" / "default" / "old.csv"
    stale.write_text("x\n")
    config = tmp_path / "config.yaml"
    config.write_text("study:\n  folds: 4\n")
    # the figures a document shows are kept (a figure no template names is not)
    template(
        project, "README.md.j2", "![Fig. 7](docs/runs/default/figures/paddle_fig7_error_all.png)\n"
    )
    files = snapshot_run("default", results, config, "def5678", project, {"wall_s": 60})
    folder = project / "docs" / "runs" / "default"
    assert {f.relative_to(folder).as_posix() for f in files if f.is_file()} == {
        "claims.csv",
        "paddle/onpolicy.json",
        "stages.csv",
        "config.yaml",
        "figures/paddle_fig7_error_all.png",
        RUN_FILE,
    }
    stages = pd.read_csv(folder / "stages.csv", index_col="stage")
    assert stages.loc["label", "jobs"] == 2 and stages.loc["label", "seconds"] == 80
    assert (folder / "claims.csv").read_bytes() == (results / "claims.csv").read_bytes()
    assert not stale.exists()  # the folder is the run's, whole
    info = yaml.safe_load((folder / RUN_FILE).read_text())
    assert info["commit"] == "def5678" and info["wall_s"] == 60
    template(project, "findings.md.j2", "{{ runs.default.setting('study.folds') }} folds\n")
    assert render_documents(project)[project / "docs" / "findings.md"] == "4 folds\n"


def test_a_snapshot_of_layered_configs_keeps_them_merged_as_snakemake_does(project, tmp_path):
    results = tmp_path / "results"
    results.mkdir()
    (results / "claims.csv").write_text("object,verdict\npaddle,refuted\n")
    base, wide = tmp_path / "config.yaml", tmp_path / "wide.yaml"
    base.write_text("seed: 3\nstudy:\n  folds: 4\n  models: [klr, ssklr, selftraining]\n")
    wide.write_text("study:\n  models: [klr, ssklr]\n")
    snapshot_run("wide", results, [base, wide], "abc", project, {"note": "beside a test"})
    run = Runs(project).wide
    assert run.setting("study.folds") == 4 and run.setting("seed") == 3  # kept from the base
    assert run.setting("study.models") == ["klr", "ssklr"]  # the later file's
    assert run.info["command"] == f"snakemake --cores 2 --configfile {base} {wide}"
    assert run.info["note"] == "beside a test"


def test_a_snapshot_refuses_what_is_not_a_run(project, tmp_path):
    config = tmp_path / "config.yaml"
    config.write_text("seed: 0\n")
    with pytest.raises(ValueError, match="no such results folder"):
        snapshot_run("default", tmp_path / "none", config, "x", project)
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="no such config file"):
        snapshot_run("default", tmp_path / "empty", tmp_path / "none.yaml", "x", project)
    with pytest.raises(ValueError, match="none of the tables"):
        snapshot_run("default", tmp_path / "empty", config, "x", project)
    with pytest.raises(ValueError, match="letters, digits"):
        snapshot_run("../x", tmp_path / "empty", config, "x", project)


def test_a_runs_cost_per_stage_keeps_the_large_stages_and_sums_the_rest(project):
    folder = project / "docs" / "runs" / "default"
    stages = pd.DataFrame(
        {
            "stage": ["label", "curves", "spectra", "claims"],
            "jobs": [16, 18, 1, 1],
            "seconds": [600.0, 390.0, 6.0, 4.0],
            "cpu": [550.0, 380.0, 5.0, 3.0],
            "peak_mb": [240.0, 1250.0, 170.0, 200.0],
        }
    )
    stages.to_csv(folder / "stages.csv", index=False)
    template(
        project,
        "speed.md.j2",
        "{{ runs.default.stages(0.05) }}\n"
        "{{ (runs.default.stage_seconds('label') / runs.default.stage_seconds()) | pct }}\n",
    )
    lines = render_documents(project)[project / "docs" / "speed.md"].splitlines()
    assert lines[2].startswith("| label | 16 | 600 |")
    assert lines[4] == "| the other 2 stages (tables, figures, checks) | 2 | 10 | 8 | 200 |"
    assert lines[5] == "| total | 36 | 1000 | 938 | 1250 |" and lines[6] == "60 %"
    template(project, "speed.md.j2", "{{ runs.default.stage_seconds('labels') }}")
    with pytest.raises(ValueError, match="no stage labels"):
        render_documents(project)


def test_a_tables_rows_are_found_by_their_key_columns(project):
    folder = project / "docs" / "runs" / "default"
    pd.DataFrame(
        {"model": ["klr", "klr", "ssklr"], "strategy": ["random", "uncertainty", "random"],
         "labels": [37.6, 20.9, 38.9]}
    ).to_csv(folder / "strategies.csv", index=False)  # fmt: skip
    rows = Runs(project).default.by("strategies.csv", "model", "strategy")
    assert list(rows) == ["klr/random", "klr/uncertainty", "ssklr/random"]
    assert rows["klr/uncertainty"]["labels"] == 20.9
    assert list(Runs(project).default.by("strategies.csv", "strategy", model="klr")) == [
        "random",
        "uncertainty",
    ]


def test_a_paired_difference_pairs_rows_by_realization_and_counts_the_higher(project):
    folder = project / "docs" / "runs" / "default"
    pd.DataFrame(
        {"model": ["klr"] * 4 + ["ssklr"] * 4, "realization": [0, 1, 2, 3, 3, 2, 1, 0],
         "ece": [0.10, 0.20, 0.30, 0.40, 0.45, 0.38, 0.21, 0.05]}
    ).to_csv(folder / "calibration.csv", index=False)  # fmt: skip
    run = Runs(project).default
    paired = run.paired("calibration.csv", "ece", {"model": "ssklr"}, {"model": "klr"})
    # paired by realization, not by row order: -0.05, +0.01, +0.08, +0.05
    assert paired["diff"] == pytest.approx((-0.05 + 0.01 + 0.08 + 0.05) / 4)
    assert paired["pairs"] == 4 and paired["higher"] == 3
    assert paired["low"] <= paired["diff"] <= paired["high"]
    assert paired["text"].startswith("+0.022 [")
    with pytest.raises(ValueError, match="no rows"):
        run.paired("calibration.csv", "ece", {"model": "gp"}, {"model": "klr"})


def test_a_runs_simulation_setting_falls_back_to_the_simulators_default(project):
    folder = project / "docs" / "runs" / "default"
    (folder / "config.yaml").write_text(yaml.safe_dump({"simulation": {"timestep": 0.002}}))
    run = Runs(project).default
    assert run.simulation("timestep") == 0.002
    assert run.simulation("max_rotation") == 0.5
    with pytest.raises(ValueError, match="no such setting"):
        run.simulation("warp_speed")


def test_ranges_and_picks_render_as_the_documents_write_them(project):
    template(
        project,
        "page.md.j2",
        '{{ {"a": 0.291, "b": 0.318, "c": 9} | pick(["a", "b"]) | span }}; {{ [0.5, 0.5] | span }}',
    )
    assert render_documents(project)[project / "docs" / "page.md"] == "0.29-0.32; 0.50"
    template(project, "page.md.j2", '{{ {"a": 1} | pick(["z"]) }}')
    with pytest.raises(ValueError, match="no z among"):
        render_documents(project)


def claims_rows(verdicts):
    keys = {"grid": "paper", "paper": "p", "measure": "error", "estimate": 0.1, "ci_low": 0.0,
            "ci_high": 0.2, "unit": "folds", "rule": "r", "evidence": "e"}  # fmt: skip
    return pd.DataFrame(
        [{"object": "paddle", "claim": f"c{k}", "setting": "0 added", "verdict": v, **keys}
         for k, v in enumerate(verdicts)]
    )  # fmt: skip


def test_two_runs_verdicts_are_compared_and_set_side_by_side(project):
    other = project / "docs" / "runs" / "other"
    other.mkdir()
    (other / RUN_FILE).write_text((project / "docs" / "runs" / "default" / RUN_FILE).read_text())
    claims_rows(["confirmed", "refuted", "inconclusive"]).to_csv(
        project / "docs" / "runs" / "default" / "claims.csv", index=False
    )
    claims_rows(["refuted", "refuted", "confirmed"]).to_csv(other / "claims.csv", index=False)
    template(
        project,
        "page.md.j2",
        "{% set v = verdicts_compared(runs.default, runs.other) %}"
        "{{ v.compared }} {{ v.differ }} {{ v.opposite }}\n"
        '{{ claims_compare("Side by side", {"one": runs.default, "two": runs.other}) }}',
    )
    page = render_documents(project)[project / "docs" / "page.md"]
    assert page.startswith("3 2 1\n# Side by side")
    assert "| p (differs) | error | 0 added | confirmed +0.100 [+0.000, +0.200] | refuted" in page


def test_a_setting_the_runs_config_leaves_out_is_the_schemas_default(project):
    import shutil
    from pathlib import Path

    schemas = project / "workflow" / "schemas"
    schemas.mkdir(parents=True)
    repository = Path(__file__).resolve().parents[2]
    shutil.copy(repository / "workflow" / "schemas" / "config.schema.yaml", schemas)
    folder = project / "docs" / "runs" / "default"
    config = {"objects": {"table_tennis_paddle": {}}, "study": {"train_sets": 2}}
    (folder / "config.yaml").write_text(yaml.safe_dump(config))
    run = Runs(project).default
    assert run.setting("study.train_sets") == 2  # the run's own
    assert run.setting("study.folds") == 4  # the schema's default
    with pytest.raises(ValueError, match="no key 'study.no_such_key'"):
        run.setting("study.no_such_key")
