"""The study's models, one spec each: the one place a model is added.

A :class:`ModelSpec` says what a model is (its estimator and the options that make it that
model, e.g. SSKLR with p_m the marginal of p_j), how the study treats it (which grid its
hyperparameters are chosen on, whether its curves run at the checkpoints only or the paper's
strategies only, whether the solver check solves it by both solvers, whether the wider grid
chooses it again) and how figures and tables show it (its label, colour and line per
strategy). Everything that lists models (the names, the study's membership lists, the CLI's
choices, the figures' styles) is read from :data:`MODELS`; the config schema's model enums are
held equal to it by a test. A new model is one :func:`register` call.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import import_module
from types import MappingProxyType

# the hyperparameter grids a model can be chosen on (graspstudy.study.factories builds them):
# the paper's, of epsilon for KLR (klr) and of epsilon, lambda and the soft labels'
# neighbours for SSKLR (ssklr), both with the solver as an option; LabelSpreading's alpha
# (spreading), and k too (spreading_knn); the GP's kernel amplitude (amplitude)
GRIDS = ("klr", "ssklr", "spreading", "spreading_knn", "amplitude")
PAPER_LINES = MappingProxyType({"random": "-", "uncertainty": "--"})


@dataclass(frozen=True)
class ModelSpec:
    """One model of the study (the module's docstring)."""

    name: str
    # the estimator class, or where it lives ("module:Class"): imported when first fit, so
    # that reading the registry (the workflow's planning, the CLI) costs no scikit-learn
    estimator: type | str
    label: str
    color: str
    grid: str = "klr"
    options: MappingProxyType = field(default_factory=lambda: MappingProxyType({}))
    # curves by random sampling, evaluated at the summary's checkpoints only (a model whose
    # queries need no model between them, or whose fits are too slow for every step)
    checkpoints_only: bool = False
    paper_strategies_only: bool = False  # the paper's two strategies, no others
    solver_checked: bool = False  # eq. (3) in some reading: solved by both solvers
    wide_grid: bool = False  # its hyperparameters chosen again on the wider grid
    # another reading of eq. (1) or (3) than the printed one: the readings figure draws it
    # beside KLR and SSKLR
    reading: bool = False
    # strategy -> matplotlib line format
    lines: MappingProxyType = field(default_factory=lambda: PAPER_LINES)

    def __post_init__(self):
        if self.grid not in GRIDS:
            raise ValueError(f"model {self.name}: grid must be one of {GRIDS}, got {self.grid!r}")
        object.__setattr__(self, "options", MappingProxyType(dict(self.options)))
        object.__setattr__(self, "lines", MappingProxyType(dict(self.lines)))

    @property
    def estimator_class(self) -> type:
        if isinstance(self.estimator, str):
            module, _, name = self.estimator.partition(":")
            return getattr(import_module(module), name)
        return self.estimator

    def make(self, **params):
        """The estimator with this model's options and ``params``."""
        return self.estimator_class(**{**self.options, **params})

    @property
    def uses_unlabeled(self) -> bool:
        return self.estimator_class.uses_unlabeled


MODELS: dict[str, ModelSpec] = {}


def register(spec: ModelSpec, registry: dict | None = None) -> ModelSpec:
    """Add ``spec`` to ``registry`` (default :data:`MODELS`); a name taken is refused."""
    registry = MODELS if registry is None else registry
    if spec.name in registry:
        raise ValueError(f"a model {spec.name!r} is registered already")
    registry[spec.name] = spec
    return spec


KLR, SSKLR = "graspstudy.learn.estimators:KLR", "graspstudy.learn.estimators:SSKLR"
SELF_TRAINING = "graspstudy.learn.estimators:SelfTrainingKLR"
SPREADING = "graspstudy.learn.spreading:JointLabelSpreading"
GAUSSIAN_PROCESS = "graspstudy.learn.gaussian_process:JointGaussianProcess"

for _spec in (
    ModelSpec("klr", KLR, "KLR", "#1f77b4", solver_checked=True, wide_grid=True),
    # eq. (3) as printed: p_m = 1/n
    ModelSpec("ssklr", SSKLR, "SSKLR", "#d62728", "ssklr", solver_checked=True, wide_grid=True),
    ModelSpec("selftraining", SELF_TRAINING, "self-training KLR", "#2ca02c"),
    # p_m the marginal of p_j
    ModelSpec(
        "ssklr_consistent",
        SSKLR,
        "SSKLR, consistent p_m",
        "#9467bd",
        "ssklr",
        options={"marginal": "consistent"},
        solver_checked=True,
        reading=True,
    ),
    # lambda on the whole unlabeled term (p_m of an unlabeled grasp lambda times a labeled
    # one's), so that lambda -> 0 is KLR; ssklr's lambda weighs the soft labels' mass only
    ModelSpec(
        "ssklr_weighted",
        SSKLR,
        "SSKLR, lambda on the whole unlabeled term",
        "#ff7f0e",
        "ssklr",
        options={"marginal": "weighted"},
        wide_grid=True,
    ),
    # eq. (1) as printed: the summed likelihood
    ModelSpec(
        "klr_sum",
        KLR,
        "KLR, summed eq. (1)",
        "#17becf",
        options={"likelihood": "sum"},
        solver_checked=True,
        reading=True,
    ),
    # SSKLR at epsilon / l (not eq. (1)'s sum): its selected epsilon / l makes each Newton
    # solve at u = 4000 slow (docs/speed.md gives the costs), so its curves are random
    # sampling at the checkpoints
    ModelSpec(
        "ssklr_sum",
        SSKLR,
        "SSKLR at epsilon / l (data term x l)",
        "#e377c2",
        "ssklr",
        options={"likelihood": "sum"},
        checkpoints_only=True,
        solver_checked=True,
        reading=True,
        lines={"random": "o-", "uncertainty": "--"},
    ),
    # scikit-learn's LabelSpreading on the joint kernel, the off-the-shelf baseline: random
    # queries need no model between the checkpoints; no nested selection
    ModelSpec(
        "labelspreading",
        SPREADING,
        "LabelSpreading (joint kernel)",
        "#8c564b",
        grid="spreading",
        checkpoints_only=True,
        lines={"random": "o-"},
    ),
    ModelSpec(
        "labelspreading_knn",
        SPREADING,
        "LabelSpreading (kNN of the joint kernel)",
        "#bcbd22",
        grid="spreading_knn",
        options={"n_neighbors": 10},  # k selected
        checkpoints_only=True,
        lines={"random": "s-"},
    ),
    # GP classification, the probabilistic baseline: the paper's two strategies only
    ModelSpec(
        "gaussian_process",
        GAUSSIAN_PROCESS,
        "GP classification (joint kernel)",
        "#7f7f7f",
        grid="amplitude",
        paper_strategies_only=True,
    ),
):
    register(_spec)


def model_spec(name: str) -> ModelSpec:
    """The spec of model ``name``; an unknown name raises ``ValueError`` listing the known."""
    if name not in MODELS:
        raise ValueError(f"model must be one of {tuple(MODELS)}, got {name!r}")
    return MODELS[name]


def models_where(**flags) -> tuple:
    """The names of the models whose spec has each of ``flags`` (e.g. ``solver_checked=True``
    or ``grid="spreading"``), in registration order."""
    return tuple(n for n, s in MODELS.items() if all(getattr(s, k) == v for k, v in flags.items()))


def model_label(name: str) -> str:
    """How figures and tables name model ``name`` (a name not registered: itself)."""
    return MODELS[name].label if name in MODELS else name


def curve_style(name: str, strategy: str, default=("0.3", "-")) -> tuple:
    """(colour, line format) of model ``name``'s curve under ``strategy``."""
    spec = MODELS.get(name)
    if spec is None or strategy not in spec.lines:
        return default
    return spec.color, spec.lines[strategy]


MODEL_NAMES = tuple(MODELS)  # the models of the study as shipped (a later register adds more)
