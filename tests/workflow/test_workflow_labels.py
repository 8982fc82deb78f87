"""The label, dataset, outcomes and recordings stages on a small object."""

import json
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from runner import put_back, snakemake

from graspstudy.sim.trial import OUTCOMES, RESULT_COLUMNS

pytestmark = pytest.mark.workflow  # Snakemake runs: not in `make test-fast`

CONFIG = """seed: 1
objects:
  small_box: {type: box, extents: [0.05, 0.04, 0.04]}
hypotheses:
  count: 60
labels:
  chunks: 2
dataset:
  per_class: 3
  unlabeled: 20
recordings: labeled
study: {offline: []}
onpolicy: {objects: []}
"""


def test_label_stage_in_chunks(tmp_path):
    (tmp_path / "small.yaml").write_text(CONFIG)
    run = snakemake(tmp_path, "--configfile", str(tmp_path / "small.yaml"))
    assert run.returncode == 0, run.stderr[-3000:]
    folder = tmp_path / "results" / "small_box"
    labels = pd.read_parquet(folder / "labels.parquet")
    hypotheses = pd.read_parquet(folder / "hypotheses.parquet")
    assert list(labels["id"]) == list(hypotheses["id"])
    assert list(labels.columns) == ["id", *RESULT_COLUMNS]
    assert set(labels["outcome"]) <= set(OUTCOMES)
    assert (labels["success"] == (labels["outcome"] == "held")).all()
    chunks = sorted((folder / "labels").glob("chunk_*.parquet"))
    assert len(chunks) == 2
    dataset = json.loads((folder / "dataset.json").read_text())
    assert sorted(dataset["labels"]) == [-1] * 3 + [1] * 3
    success = labels.set_index("id")["success"]
    assert [1 if success[i] else -1 for i in dataset["labeled"]] == dataset["labels"]
    recordings = sorted((folder / "recordings").glob("*.rrd"))
    assert sorted(int(p.stem) for p in recordings) == dataset["labeled"]
    rerun = Path(sys.executable).parent / "rerun"
    subprocess.run(
        [str(rerun), "rrd", "verify", *map(str, recordings)], check=True, capture_output=True
    )
    assert (folder / "outcomes.png").stat().st_size > 10000
    assert (folder / "outcomes.rrd").exists()


def test_an_edited_hand_file_replans_its_labels(tmp_path):
    import shutil

    import yaml

    from graspstudy.sim.hand import hand_of

    franka = hand_of({"name": "franka_hand"})
    hand = tmp_path / "hand"
    hand.mkdir()
    shutil.copy(franka.urdf, hand / franka.urdf.name)
    shutil.copy(franka.description, hand / "mine.yaml")
    config = tmp_path / "hand.yaml"
    config.write_text(
        "objects:\n  small_box: {type: box, extents: [0.05, 0.04, 0.04]}\n"
        "hypotheses: {count: 12}\nlabels: {chunks: 1}\nstudy: {offline: []}\n"
        f"onpolicy: {{objects: []}}\nhand: {{file: {hand / 'mine.yaml'}}}\n"
    )
    target = "results/small_box/labels/chunk_0.parquet"

    def planned():
        run = snakemake(tmp_path, target, "--configfile", str(config), "-n", "--quiet", "rules")
        assert run.returncode == 0, run.stderr[-3000:]
        return "label_chunk" in run.stdout

    run = snakemake(tmp_path, target, "--configfile", str(config))
    assert run.returncode == 0, run.stderr[-3000:]
    assert not planned()
    with put_back(hand / "mine.yaml", tmp_path) as description:
        raw = yaml.safe_load(description.read_text())
        raw["close"]["drive"]["effort"] = 7.0
        description.write_text(yaml.safe_dump(raw))
        assert planned()  # the description is an input of the simulating rules
    assert not planned()  # as it was, with its time: nothing to do
    (hand / franka.urdf.name).write_text((hand / franka.urdf.name).read_text() + "\n")
    assert planned()  # and so is its URDF
