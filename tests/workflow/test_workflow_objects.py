"""The object, descriptor and hypothesis stages of the workflow on a small config."""

import numpy as np
import pandas as pd
import pytest
from runner import snakemake

from graspstudy.geometry.objects import GraspObject

pytestmark = pytest.mark.workflow  # Snakemake runs: not in `make test-fast`


def test_stages_write_their_outputs(tmp_path):
    config = tmp_path / "small.yaml"
    config.write_text(
        "seed: 3\nobjects:\n  small_box: {type: box, extents: [0.05, 0.04, 0.03]}\n"
        "  table_tennis_paddle: {}\nhypotheses:\n  count: 300\n"
        "study: {offline: []}\nonpolicy: {objects: []}\ndataset: {per_class: 5, "
        "unlabeled: 50}\n"
    )
    # the stages up to the hypotheses' overview, not the labeling after them
    targets = [f"results/{name}/hypotheses.png" for name in ("small_box", "table_tennis_paddle")]
    run = snakemake(tmp_path, *targets, "--configfile", str(config))
    assert run.returncode == 0, run.stderr[-3000:]
    for name in ("small_box", "table_tennis_paddle"):
        folder = tmp_path / "results" / name
        obj = GraspObject.load(folder)
        assert obj.name == name and obj.mesh.is_watertight
        hypotheses = pd.read_parquet(folder / "hypotheses.parquet")
        assert len(hypotheses) == 300
        descriptors = pd.read_parquet(folder / "descriptors.parquet")
        assert set(hypotheses["descriptor_a"]) <= set(descriptors["id"])
        assert (folder / "hypotheses.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert (folder / "hypotheses.rrd").stat().st_size > 1000
        for stage in ("object", "descriptors", "hypotheses", "hypotheses_overview"):
            assert (tmp_path / "results" / "benchmarks" / stage / f"{name}.tsv").exists()
            assert (tmp_path / "results" / "logs" / stage / f"{name}.log").exists()
    np.testing.assert_allclose(
        GraspObject.load(tmp_path / "results" / "small_box").extents, (0.05, 0.04, 0.03)
    )


def test_a_results_folder_in_use_by_another_run_stops_a_second_one(tmp_path):
    import subprocess
    import sys
    import time

    results = tmp_path / "shared_results"
    config = tmp_path / "box.yaml"
    config.write_text(
        f"results: {results}\nobjects:\n  small_box: {{type: box, extents: [0.05, 0.04, 0.03]}}\n"
        "study: {offline: []}\nonpolicy: {objects: []}\n"
    )
    # a run from another working directory holds the folder (as a Snakemake run's onstart does)
    holder = subprocess.Popen(
        [
            sys.executable,
            "-c",
            "import sys, time\nfrom graspstudy.base.io import lock_folder\n"
            f"lock_folder({str(results)!r})\nprint('held', flush=True)\ntime.sleep(120)\n",
        ],
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert holder.stdout.readline().strip() == "held"
        second = tmp_path / "second"
        second.mkdir()
        target = f"{results}/small_box/object.json"
        run = snakemake(second, target, "--configfile", str(config))
        assert run.returncode != 0
        assert f"results: {results} is in use by process {holder.pid}" in run.stderr
        assert not (results / "small_box").exists()  # no job ran
    finally:
        holder.kill()
        holder.wait()
    time.sleep(0.1)
    run = snakemake(second, target, "--configfile", str(config))  # the lock went with it
    assert run.returncode == 0, run.stderr[-3000:]
    assert (results / "small_box" / "object.json").exists()
