"""The study's planning as Python: which model runs which strategy and which curve files the
summary reads, asked without Snakemake; a registered model is planned with no file edited."""

import copy
import functools
from pathlib import Path

import pytest
import yaml

from graspstudy.learn import models
from graspstudy.learn.estimators import KLR
from graspstudy.study.config import checked_config
from graspstudy.study.plan import StudyPlan

ROOT = Path(__file__).parents[2]
SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


@functools.cache
def _checked_smoke():
    return checked_config(yaml.safe_load((ROOT / "tests" / "smoke.yaml").read_text()), SCHEMA)


def _smoke():
    """The smoke config, checked once (the check reads the objects), a copy per test."""
    return copy.deepcopy(_checked_smoke())


def test_the_smoke_plan_runs_each_model_with_the_strategies_its_spec_allows():
    plan = StudyPlan(_smoke())
    pairs = plan.model_strategies()
    assert plan.family_strategies("klr") == ["random", "uncertainty", "density", "diverse_b2"]
    for m in ("labelspreading", "labelspreading_knn", "ssklr_sum"):  # checkpoints only
        assert plan.family_strategies(m) == ["random"]
    assert plan.family_strategies("gaussian_process") == ["random", "uncertainty"]
    assert len(pairs) == len(set(pairs)) == 5 * 4 + 3 + 2
    curves = plan.study_curves()
    assert "<results>/table_tennis_paddle/curves/ssklr_noise30_random.parquet" in curves
    assert sum("_chordal" in c for c in curves) == 2
    names = [name for name, *_ in plan.curve_families()]
    assert names[: len(_smoke()["study"]["models"])] == _smoke()["study"]["models"]


def test_a_registered_toy_model_is_planned_with_no_other_file_edited(monkeypatch):
    toy = models.ModelSpec("toy", KLR, "toy KLR", "#000000", checkpoints_only=True)
    registry = dict(models.MODELS)
    models.register(toy, registry)
    monkeypatch.setattr(models, "MODELS", registry)  # a test-only registry
    config = _smoke()
    config["study"]["models"] = [*config["study"]["models"], "toy"]
    plan = StudyPlan(config)
    assert plan.family_strategies("toy") == ["random"]  # its spec: checkpoints only
    assert "<results>/table_tennis_paddle/curves/toy_random.parquet" in plan.study_curves()
    assert ("toy", ["table_tennis_paddle"], "toy", ["random"]) in plan.curve_families()


def test_the_report_lists_its_categories_in_reading_order():
    import re

    from graspstudy.study.plan import REPORT_CATEGORIES, report_category

    rules = Path(__file__).parents[2] / "workflow" / "rules"
    used = {
        m
        for f in rules.glob("*.smk")
        for m in re.findall(r'report_category\("([^"]+)"\)', f.read_text())
    }
    assert used and used <= set(REPORT_CATEGORIES)
    typed = [f.name for f in rules.glob("*.smk") if re.search(r'(?<!sub)category="', f.read_text())]
    assert not typed  # every category goes through report_category
    numbered = [report_category(name) for name in REPORT_CATEGORIES]
    assert sorted(numbered) == numbered and numbered[0] == "01 Summary"
    with pytest.raises(ValueError, match="not one of"):
        report_category("Misc")


def test_the_targets_follow_the_analyses_the_config_turns_on():
    config = _smoke()
    targets = StudyPlan(config).targets()
    assert "rule:unlabeled_size" in targets and "rule:readings_figure" in targets
    assert "<results>/table_tennis_paddle/selection/ssklr_wide.json" in targets
    config["study"]["unlabeled_sizes"] = []
    config["study"]["models"] = ["klr", "ssklr"]  # no other reading of eq. (1) or (3)
    config["study"]["wide_grid"]["models"] = []
    fewer = StudyPlan(config).targets()
    assert "rule:unlabeled_size" not in fewer and "rule:readings_figure" not in fewer
    assert not [t for t in fewer if "_wide" in t or "/gram_x" in t]


def test_a_survey_learns_only_on_the_objects_something_learns_on():
    config = _smoke()
    config["objects"] = {**config["objects"], "spare_box": {}}
    plan = StudyPlan(config)
    assert "<results>/spare_box/dataset.json" in plan.targets()
    config["learnability"]["survey"] = True
    plan = StudyPlan(config)
    assert "spare_box" not in plan.learned
    assert "<results>/spare_box/labels.parquet" in plan.targets()  # a survey labels it
    assert "<results>/spare_box/dataset.json" not in plan.targets()


def test_without_offline_objects_nothing_is_summarized():
    config = _smoke()
    config["study"]["offline"] = []
    targets = StudyPlan(config).targets()
    assert not [t for t in targets if t.endswith("summary.csv") or t == "rule:paper_figures"]
    assert "<results>/table_tennis_paddle/onpolicy.json" in targets
