"""Bad input found when probed ends in one line naming the file or the key, before any
work, and writes nothing."""

import json
import warnings

import numpy as np
import pandas as pd
import pytest
from helpers import random_grasps

from graspstudy.cli import main


def one_line_error(capsys, *needles):
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert "Traceback" not in err
    for needle in needles:
        assert needle in err, err
    return err


@pytest.fixture
def study_files(tmp_path):
    """A small Gram, labels and dataset, as the workflow writes them."""
    X = random_grasps(60, 4)
    X[:, :3] *= 0.05
    hypotheses = pd.DataFrame(X, columns=["x", "y", "z", "qw", "qx", "qy", "qz"])
    hypotheses.insert(0, "id", np.arange(60))
    hypotheses.to_parquet(tmp_path / "hypotheses.parquet")
    assert main(["gram", str(tmp_path / "hypotheses.parquet"), str(tmp_path / "gram.npz")]) == 0
    labels = pd.DataFrame({"id": np.arange(60), "success": np.arange(60) % 3 == 0})
    labels.to_parquet(tmp_path / "labels.parquet")
    assert (
        main(
            [
                "dataset",
                str(tmp_path / "labels.parquet"),
                str(tmp_path / "dataset.json"),
                "--per-class",
                "8",
                "--unlabeled",
                "20",
            ]
        )
        == 0
    )
    return tmp_path


def select(files, dataset=None, gram=None):
    return main(
        [
            "select",
            str(gram or files / "gram.npz"),
            str(dataset or files / "dataset.json"),
            str(files / "labels.parquet"),
            str(files / "out.json"),
            "--model",
            "klr",
            "--folds",
            "2",
            "--train-sets",
            "1",
            "--initial",
            "4",
        ]
    )


def test_a_corrupt_dataset_json_names_the_file(study_files, capsys):
    bad = study_files / "dataset.json"
    bad.write_text('{"labeled": [1, 2],\n')
    assert select(study_files) == 2
    one_line_error(capsys, "dataset.json: not JSON")
    assert not (study_files / "out.json").exists()


def test_a_dataset_json_without_a_key_names_the_key(study_files, capsys):
    data = json.loads((study_files / "dataset.json").read_text())
    del data["test"]
    (study_files / "dataset.json").write_text(json.dumps(data))
    assert select(study_files) == 2
    one_line_error(capsys, "dataset.json: missing key 'test'")


def test_a_missing_file_says_no_such_file(study_files, capsys):
    assert select(study_files, dataset=study_files / "nowhere.json") == 2
    one_line_error(capsys, "nowhere.json: no such file")


def test_a_text_file_given_as_the_gram_names_it(study_files, capsys):
    fake = study_files / "fake.npz"
    fake.write_text("not a gram\n")
    assert select(study_files, gram=fake) == 2
    one_line_error(capsys, "fake.npz: not a Gram (.npz) file")


def test_a_missing_object_json_names_it(tmp_path, capsys):
    (tmp_path / "hypotheses.parquet").write_bytes(b"")
    code = main(["descriptors", str(tmp_path / "obj"), str(tmp_path / "d.parquet")])
    assert code == 2
    one_line_error(capsys, "object.json: no such file")


def test_a_corrupt_object_json_names_it(tmp_path, capsys):
    (tmp_path / "obj").mkdir()
    (tmp_path / "obj" / "object.json").write_text("{\n")
    assert main(["descriptors", str(tmp_path / "obj"), str(tmp_path / "d.parquet")]) == 2
    one_line_error(capsys, "object.json: not JSON")


def test_record_ids_without_recorded_name_the_file(tmp_path, capsys):
    from graspstudy.cli.registry import _read_ids

    path = tmp_path / "ids.json"
    path.write_text(json.dumps({"labeled": [1, 2]}))
    with pytest.raises(ValueError, match="ids.json: expected a list of ids or an object"):
        _read_ids(path)


def test_merging_chunks_with_other_columns_names_the_chunk(tmp_path, capsys):
    pd.DataFrame({"id": [0, 1], "success": [True, False]}).to_parquet(tmp_path / "a.parquet")
    pd.DataFrame({"id": [2], "outcome": ["held"]}).to_parquet(tmp_path / "b.parquet")
    args = ["merge", str(tmp_path / "all.parquet"), str(tmp_path / "a.parquet")]
    assert main([*args, str(tmp_path / "b.parquet")]) == 2
    one_line_error(capsys, "b.parquet: its columns differ from", "outcome")
    assert not (tmp_path / "all.parquet").exists()


def test_a_text_file_given_as_a_table_names_it(tmp_path, capsys):
    (tmp_path / "a.parquet").write_text("id,success\n")
    assert main(["merge", str(tmp_path / "all.parquet"), str(tmp_path / "a.parquet")]) == 2
    one_line_error(capsys, "a.parquet: not a Parquet table")


def test_the_findings_read_the_claims_csv_and_name_a_missing_column(tmp_path, capsys):
    summary = tmp_path / "summary.csv"
    pd.DataFrame({"object": ["paddle"], "kernel": ["geodesic"], "model": ["klr"],
                  "strategy": ["random"]}).to_csv(summary, index=False)  # fmt: skip
    claims = tmp_path / "claims.csv"
    pd.DataFrame({"claim": ["x"]}).to_csv(claims, index=False)
    args = ["findings", str(tmp_path / "findings.rst"), str(summary), "--claims", str(claims)]
    assert main(args) == 2
    one_line_error(capsys, "claims.csv: missing columns verdict")
    assert not (tmp_path / "findings.rst").exists()


def test_labeling_an_empty_table_is_refused(tmp_path, capsys):
    columns = ["id", "x", "y", "z", "qw", "qx", "qy", "qz"]
    pd.DataFrame({c: pd.Series(dtype=float) for c in columns}).to_parquet(tmp_path / "h.parquet")
    args = [
        "label",
        str(tmp_path / "obj"),
        str(tmp_path / "h.parquet"),
        str(tmp_path / "l.parquet"),
    ]
    assert main(args) == 2
    one_line_error(capsys, "h.parquet: no hypotheses to label")
    assert not (tmp_path / "l.parquet").exists()


def test_a_gram_of_an_empty_table_is_refused_without_warnings(tmp_path, capsys):
    columns = ["x", "y", "z", "qw", "qx", "qy", "qz"]
    pd.DataFrame({c: pd.Series(dtype=float) for c in columns}).to_parquet(tmp_path / "h.parquet")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert main(["gram", str(tmp_path / "h.parquet"), str(tmp_path / "g.npz")]) == 2
    one_line_error(capsys, "h.parquet: 0 hypotheses; a Gram needs at least 3")


def test_an_onpolicy_challenger_that_is_no_strategy_names_the_key(tmp_path, capsys):
    params = json.dumps({"challenger": "diverse_b0"})
    args = ["onpolicy", *(str(tmp_path / n) for n in ("o", "h", "l", "g", "d", "t", "s"))]
    assert main([*args, "--figure", str(tmp_path / "f.png"), "--params", params]) == 2
    one_line_error(capsys, "challenger: strategy must be one of")


def _wide_part(files, name, model, scale):
    argv = ["select", str(files / "gram.npz"), str(files / "dataset.json")]
    argv += [str(files / "labels.parquet"), str(files / name), "--model", model]
    argv += ["--folds", "2", "--train-sets", "1", "--initial", "4"]
    argv += ["--wide", json.dumps({"epsilon": [1.0, 0.01]}), "--bandwidth-scale", str(scale)]
    assert main(argv) == 0
    return str(files / name)


def test_the_wider_grids_merge_refuses_mixed_models_and_repeated_multipliers(study_files, capsys):
    klr = _wide_part(study_files, "klr_x1.json", "klr", 1)
    capsys.readouterr()
    out = study_files / "klr_wide.json"
    assert main(["select-wide", str(out), klr, klr]) == 2
    one_line_error(capsys, "klr_x1.json", "a bandwidth multiplier repeats")
    other = study_files / "ssklr_x2.json"
    other.write_text(json.dumps({"model": "ssklr", "bandwidth_scale": 2.0, "grid": []}))
    assert main(["select-wide", str(out), klr, str(other)]) == 2
    one_line_error(capsys, "several models: klr, ssklr")
    assert not out.exists()
    assert main(["select-wide", str(out), klr]) == 0
    assert json.loads(out.read_text())["wide"]["bandwidth_scale"] == 1.0


def test_the_wider_grid_is_refused_for_a_model_without_its_axes(study_files, capsys):
    argv = ["select", str(study_files / "gram.npz"), str(study_files / "dataset.json")]
    argv += [str(study_files / "labels.parquet"), str(study_files / "x.json")]
    argv += ["--model", "labelspreading", "--wide", "{}"]
    assert main(argv) == 2
    one_line_error(capsys, "the wider grid is for klr, ssklr")
    assert not (study_files / "x.json").exists()


def test_an_unknown_engine_is_named_before_any_work(study_files, capsys):
    args = [
        "engine-labels",
        str(study_files / "obj"),
        str(study_files / "hypotheses.parquet"),
        str(study_files / "dataset.json"),
        str(study_files / "engine_labels.parquet"),
        "--engine",
        "bullet",
    ]
    assert main(args) == 2
    one_line_error(capsys, "simulation.engine must be one of", "bullet")
    assert not (study_files / "engine_labels.parquet").exists()


def test_engine_tables_of_another_object_or_count_are_refused(study_files, capsys):
    (study_files / "paddle").mkdir()
    (study_files / "can").mkdir()
    labels = pd.DataFrame(
        {"id": [0, 1], "success": [True, False], "outcome": ["held", "dropped"],
         "ferrari_canny": [0.1, 0.0], "time_held": [2.25, 0.5]}
    )  # fmt: skip
    labels.to_parquet(study_files / "paddle" / "labels.parquet")
    other = labels.assign(role="labeled", approach="top", engine="mujoco")
    other.to_parquet(study_files / "can" / "engine_labels.parquet")
    common = ["--confusion", str(study_files / "c.csv"), "--mechanisms", str(study_files / "m.csv")]
    out = str(study_files / "agreement.csv")
    args = ["engine-agreement", out, "--labels", str(study_files / "paddle" / "labels.parquet")]
    assert (
        main(
            [*args, "--engine-labels", str(study_files / "can" / "engine_labels.parquet"), *common]
        )
        == 2
    )
    one_line_error(capsys, "engine_labels.parquet: not the labels of paddle")
    assert (
        main(
            [
                *args,
                "--engine-labels",
                *[str(study_files / "can" / "engine_labels.parquet")] * 2,
                *common,
            ]
        )
        == 2
    )
    one_line_error(capsys, "--labels has 1 tables, --engine-labels 2")
    assert not (study_files / "agreement.csv").exists()
