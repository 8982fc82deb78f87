"""graspstudy: learning grasp affordances under limited supervision (Erkan et al., IROS 2010).

The public API is importable from here. Its home modules live in subpackages that are the
layers of the architecture: ``base`` <- ``geometry`` <- ``sim``; ``base`` <- ``learn``;
``study`` composes them; ``analysis`` and ``plots`` read tables; ``cli`` on top
(``pyproject.toml``'s import-linter contract holds them). Each name's module is imported
when the name is first used, so that a workflow job (or ``graspstudy label``) does not pay
for libraries it does not need (scikit-learn, cvxpy, SAPIEN).
"""

from importlib import import_module

__version__ = "0.1.0"

_EXPORTS = {
    "base.grasps": ("GRASP_COLUMNS", "as_grasp_rows", "standardize_positions"),
    "geometry.descriptors": ("extract_descriptors",),
    "geometry.hypotheses": ("generate_hypotheses",),
    "geometry.objects": ("GraspObject", "load_object", "make_object", "object_names"),
    "sim.quality": ("hull_ball_radius", "ferrari_canny", "primitive_wrenches"),
    "sim.trial": ("simulate_grasps", "robust_success"),
    "learn.ablation": ("OracleSoftLabelSSKLR",),
    "learn.estimators": ("KLR", "SSKLR", "SelfTrainingKLR"),
    "learn.kernels": ("ProjectedGram", "bandwidths", "joint_kernel", "rotation_distance"),
    "learn.lockstep": ("SharedUnlabeled", "fit_all", "fit_many"),
    "learn.lowrank": ("LowRankGram",),
    "learn.metrics": (
        "balanced_error",
        "binary_entropy",
        "brier_score",
        "cross_entropy_perplexity",
        "error_rate",
        "log_loss",
        "perplexity",
        "roc_auc",
    ),
    "learn.query": (
        "QueryPool",
        "diverse_batch",
        "information_density",
        "random_sampling",
        "representativeness",
        "uncertainty_sampling",
    ),
    "learn.soft_labels": ("soft_labels", "soft_label_quality"),
    "learn.spreading": ("JointLabelSpreading",),
    "learn.gaussian_process": ("JointGaussianProcess", "JointKernel"),
    "learn.stopping": ("StabilizingPredictions",),
    "study.curves": ("learning_curve", "learning_curves"),
    "study.dataset": ("Realization", "make_realizations"),
    "study.selection": ("paper_grid", "select_model", "select_model_nested"),
    "analysis.calibration": (
        "brier_to_p",
        "expected_calibration_error",
        "label_stability",
        "prior_shifted",
        "reliability",
    ),
}
_MODULE_OF = {name: module for module, names in _EXPORTS.items() for name in names}
__all__ = sorted(_MODULE_OF)


def __getattr__(name):
    if name not in _MODULE_OF:
        raise AttributeError(f"module 'graspstudy' has no attribute {name!r}")
    value = getattr(import_module(f".{_MODULE_OF[name]}", __name__), name)
    globals()[name] = value  # later lookups skip this function
    return value


def __dir__():
    return sorted([*globals(), *__all__])
