"""A bad config stops the workflow before any job, with one line naming the key."""

import pytest
import yaml
from runner import ROOT, snakemake

from graspstudy.config import check_config, schema_errors

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


def _default():
    return yaml.safe_load((ROOT / "config.yaml").read_text())


def test_default_and_smoke_configs_are_valid():
    assert schema_errors(_default(), SCHEMA) == []
    check_config(yaml.safe_load((ROOT / "tests" / "smoke.yaml").read_text()), SCHEMA)


@pytest.mark.parametrize("change, message", [
    ({"hypotheses": {"cuont": 5}}, "hypotheses.cuont: unknown key"),
    ({"hypotheses": {"count": "many"}}, "hypotheses.count: expected integer"),
    ({"descriptors": {"position_noise": -0.1}}, "descriptors.position_noise"),
    ({"objects": {"paddle": {"type": "table_tennis_padle"}}}, "unknown object type"),
    ({"objects": {"box": {"extent": [1, 1, 1]}}}, "objects.box.extent: not a parameter"),
    ({"objects": {"mug": {"density": "heavy"}}}, "objects.mug.density: expected number"),
    ({"colour": "red"}, "colour: unknown key"),
])
def test_bad_config_is_named(change, message):
    config = {**_default(), **change}
    with pytest.raises(ValueError, match=message):
        check_config(config, SCHEMA)


def test_workflow_stops_before_any_job(tmp_path):
    config = tmp_path / "bad.yaml"
    config.write_text("objects:\n  table_tennis_paddle: {}\nhypotheses:\n  cuont: 5\n")
    run = snakemake(tmp_path, "--configfile", str(config))
    assert run.returncode != 0
    assert "config: hypotheses.cuont: unknown key" in run.stderr + run.stdout
    assert not (tmp_path / "results").exists()


@pytest.mark.parametrize("change, message", [
    ({"study": {"folds": 3}}, "study.folds: 3 folds do not divide the 100"),
    ({"study": {"offline": ["teapot"]}}, "study.offline: 'teapot' is not one of the objects"),
    ({"study": {"added": 200}}, "study.added: 200 samples to add"),
    ({"hypotheses": {"count": -5}}, "hypotheses.count"),
    ({"dataset": {"per_class": 0}}, "dataset.per_class"),
    ({"study": {"unlabeled_sizes": [4000]}}, "study.unlabeled_sizes: 4000 is not below"),
    ({"study": {"models": ["klr"], "kernel_comparison": ["ssklr"]}},
     "study.kernel_comparison: 'ssklr' is not one of study.models"),
    ({"study": {"models": ["klr"], "kernel_comparison": [], "unlabeled_sizes": [100]}},
     "study.unlabeled_sizes: needs ssklr"),
])
def test_bad_protocol_in_config_is_named(change, message):
    config = {**_default(), **change}
    with pytest.raises(ValueError, match=message):
        check_config(config, SCHEMA)
