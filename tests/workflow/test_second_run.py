"""Determinism: a second run of the smoke study, from nothing in another folder, gives the
local run's labels, selections and curves byte for byte."""

import pytest
from runner import ROOT, snakemake

# a Snakemake run: not in `make test-fast`; outside the smoke study's worker group, so that
# it runs beside the first run and asks for it only to compare
pytestmark = pytest.mark.workflow

SMOKE = str(ROOT / "tests" / "smoke.yaml")


def test_a_second_run_gives_identical_labels_selections_and_curves(request, tmp_path):
    # only what two curves need (labels, dataset, Gram, selections): not every model's
    compared = (
        "table_tennis_paddle/labels.parquet",
        "table_tennis_paddle/selection/ssklr.json",
        "table_tennis_paddle/curves/ssklr_uncertainty.parquet",
        "table_tennis_paddle/curves/klr_random.parquet",
    )
    targets = [f"results/{relative}" for relative in compared]
    again = snakemake(tmp_path, *targets, "--configfile", SMOKE)
    assert again.returncode == 0, again.stderr[-4000:]
    study = request.getfixturevalue("smoke_study")
    for relative in compared:
        assert (tmp_path / "results" / relative).read_bytes() == (
            study / "results" / relative
        ).read_bytes(), relative
