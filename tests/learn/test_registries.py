"""The registries of models and query strategies: one spec each, read by everything that
lists them; a new model or strategy is one registration, then runs through the curves (and
the CLI) with no other file edited."""

import re
from pathlib import Path

import numpy as np
import pytest
import yaml
from helpers import random_grasps, smooth_labels

from graspstudy import ProjectedGram, bandwidths
from graspstudy.base.names import noise_curve, noise_of
from graspstudy.learn import models, query
from graspstudy.learn.estimators import KLR
from graspstudy.learn.metrics import binary_entropy
from graspstudy.learn.models import MODELS, ModelSpec, model_spec, models_where, register

SCHEMA = Path(__file__).parents[2] / "workflow" / "schemas" / "config.schema.yaml"
ON_THE_PAPERS_GRIDS = tuple(n for n, s in MODELS.items() if s.grid in ("klr", "ssklr"))


def _enum(*path):
    node = yaml.safe_load(SCHEMA.read_text())
    for part in path:
        node = node["properties"][part]
    return tuple(node["items"]["enum"])


@pytest.mark.parametrize(
    "path, expected",
    [
        (("study", "models"), tuple(MODELS)),
        (("study", "nested_selection"), ON_THE_PAPERS_GRIDS),
        (("study", "replicate_models"), ON_THE_PAPERS_GRIDS),
        (("study", "kernel_comparison"), ON_THE_PAPERS_GRIDS),
        (
            ("study", "random_at_checkpoints"),
            tuple(n for n in ON_THE_PAPERS_GRIDS if not MODELS[n].checkpoints_only),
        ),
        (("study", "wide_grid", "models"), models_where(wide_grid=True)),
        (("solver_check", "models"), models_where(solver_checked=True)),
    ],
    ids=lambda v: ".".join(v) if isinstance(v[0], str) and "klr" not in v else "",
)
def test_the_schemas_model_lists_are_the_registrys(path, expected):
    assert _enum(*path) == expected


def test_a_spec_builds_its_estimator_with_its_options_and_names_its_mistakes():
    summed = model_spec("klr_sum").make(epsilon=0.1)
    assert type(summed) is KLR and summed.likelihood == "sum" and summed.epsilon == 0.1
    assert model_spec("ssklr").uses_unlabeled and not model_spec("klr").uses_unlabeled
    assert models_where(grid="spreading_knn") == ("labelspreading_knn",)
    with pytest.raises(ValueError, match="model must be one of .*, got 'svm'"):
        model_spec("svm")
    with pytest.raises(ValueError, match="a model 'klr' is registered already"):
        register(ModelSpec("klr", KLR, "KLR", "k"))
    with pytest.raises(ValueError, match="model toy: grid must be one of"):
        ModelSpec("toy", KLR, "toy", "k", grid="svm")


class NearestCentroidKLR(KLR):
    """A toy model: KLR whose probabilities are pulled halfway towards 1/2."""

    def predict_proba(self, *args, **kwargs):
        return 0.25 + super().predict_proba(*args, **kwargs) / 2


def test_a_registered_toy_model_runs_through_the_curves_and_the_cli(monkeypatch):
    from graspstudy.cli import build_parser
    from graspstudy.plots.style import curve_label, style_of
    from graspstudy.study.factories import model_factory
    from graspstudy.study.object_data import StudyData
    from graspstudy.study.offline import run_curves

    toy = ModelSpec("toy", NearestCentroidKLR, "toy KLR", "#000000", lines={"random": ":"})
    registry = dict(MODELS)  # a test-only registry: the study's own is left as it is
    register(toy, registry)
    monkeypatch.setattr(models, "MODELS", registry)
    assert "toy" not in MODELS and model_spec("toy") is toy
    X = random_grasps(70, seed=4, spread=0.6)
    y = smooth_labels(X)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    labeled = np.r_[np.flatnonzero(y == 1)[:6], np.flatnonzero(y == -1)[:6]]
    rest = np.setdiff1d(np.arange(70), labeled)[:40]
    empty = np.zeros(0, dtype=int)
    data = StudyData(gram, labeled, y[labeled], rest, empty, empty)
    _, grid, semi = model_factory("toy", gram)
    assert grid == model_factory("klr", gram)[1] and not semi  # KLR's grid, by its spec
    protocol = {"folds": 3, "train_sets": 1, "initial": 4, "added": 3}
    curves = {
        name: run_curves(data, name, "uncertainty", {"epsilon": 1e-2}, protocol, 0, [0])
        for name in ("toy", "klr")
    }
    # the same queries (the halfway pull keeps the ranking), other probabilities
    assert curves["toy"]["queried"].tolist() == curves["klr"]["queried"].tolist()
    assert (curves["toy"]["perplexity"] > curves["klr"]["perplexity"]).all()
    assert style_of("toy", "random") == ("#000000", ":") and curve_label("toy") == "toy KLR"
    monkeypatch.setitem(MODELS, "toy", toy)  # the CLI's choices read the registry as it parses
    parser = build_parser()
    args = parser.parse_args(
        ["curves", "g", "d", "l", "s", "o", "--model", "toy", "--strategy", "random"]
    )
    assert args.model == "toy"


@pytest.mark.parametrize(
    "path, expected",
    [
        (("study", "strategies"), query.PAPER_STRATEGIES),
        (
            ("study", "query_strategies"),
            tuple(
                n for n in query.strategies_where(single=True) if n not in query.PAPER_STRATEGIES
            ),
        ),
        (("study", "batch_strategies"), query.strategies_where(batch=True)),
    ],
    ids=lambda v: ".".join(v) if isinstance(v, tuple) and v and v[0] == "study" else "",
)
def test_the_schemas_strategy_lists_are_the_registrys(path, expected):
    assert _enum(*path) == expected


def test_composite_strategy_names_are_built_and_read_in_one_place():
    assert (
        query.batch_name("diverse", 4) == "diverse_b4"
        and query.batch_name("density", 1) == "density"
    )
    assert query.batch_strategy("diverse_b4") == ("diverse", 4)
    assert query.batch_strategy("uncertainty") == ("uncertainty", 1)
    for name in ("density_b2", "diverse", "farthest", "random_b1"):
        with pytest.raises(ValueError, match="strategy must be one of"):
            query.batch_strategy(name)
    assert re.fullmatch(query.strategy_pattern(), "uncertainty_b12")
    assert not re.fullmatch(query.strategy_pattern(), "density_b2")
    assert noise_of(noise_curve(30)) == 30 and noise_of("ssklr") is None


def _least_uncertain(size, n, proba, rng, density, beta, kernel):
    """A toy strategy: the most confident candidates first (exploitation's opposite of
    uncertainty sampling)."""
    return query.top_batch(-binary_entropy(proba()), size).tolist()


def test_a_registered_toy_strategy_runs_through_the_curves(monkeypatch):
    from graspstudy.study.object_data import StudyData
    from graspstudy.study.offline import run_curves

    toy = query.StrategySpec("confident", _least_uncertain, "the least uncertain", batch=True)
    registry = dict(query.STRATEGIES)  # a test-only registry
    query.register_strategy(toy, registry)
    monkeypatch.setattr(query, "STRATEGIES", registry)
    X = random_grasps(70, seed=4, spread=0.6)
    y = smooth_labels(X)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    labeled = np.r_[np.flatnonzero(y == 1)[:8], np.flatnonzero(y == -1)[:8]]
    empty = np.zeros(0, dtype=int)
    data = StudyData(gram, labeled, y[labeled], empty, empty, empty)
    protocol = {"folds": 2, "train_sets": 1, "initial": 4, "added": 4}
    curve = {
        s: run_curves(data, "klr", s, {"epsilon": 1e-2}, protocol, 0, [0])
        for s in ("confident", "confident_b2", "uncertainty")
    }
    assert (curve["confident"]["queried"] != curve["uncertainty"]["queried"]).any()
    assert curve["confident_b2"]["n_labeled"].tolist() == [4, 6, 8]  # batches of 2
    with pytest.raises(ValueError, match="a strategy 'random' is registered already"):
        query.register_strategy(query.StrategySpec("random", _least_uncertain, "again"))
