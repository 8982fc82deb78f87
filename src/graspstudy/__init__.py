"""graspstudy: learning grasp affordances under limited supervision (Erkan et al., IROS 2010)."""

from .active import random_sampling, uncertainty_sampling
from .descriptors import extract_descriptors
from .grasps import GRASP_COLUMNS, as_grasp_rows, standardize_positions
from .hypotheses import generate_hypotheses
from .kernels import ProjectedGram, bandwidths, joint_kernel, rotation_distance
from .learning import KLR, SSKLR, SelfTrainingKLR, soft_labels
from .lowrank import LowRankGram
from .metrics import binary_entropy, cross_entropy_perplexity, error_rate, perplexity
from .objects import GraspObject, load_object, make_object, object_names
from .protocol import (
    Realization,
    learning_curve,
    make_realizations,
    paper_grid,
    select_model,
    select_model_nested,
)
from .simulation import simulate_grasps

__all__ = [
    "GRASP_COLUMNS",
    "GraspObject",
    "KLR",
    "LowRankGram",
    "ProjectedGram",
    "Realization",
    "SSKLR",
    "SelfTrainingKLR",
    "as_grasp_rows",
    "bandwidths",
    "binary_entropy",
    "cross_entropy_perplexity",
    "error_rate",
    "extract_descriptors",
    "generate_hypotheses",
    "joint_kernel",
    "learning_curve",
    "load_object",
    "make_object",
    "make_realizations",
    "object_names",
    "paper_grid",
    "perplexity",
    "random_sampling",
    "rotation_distance",
    "select_model",
    "select_model_nested",
    "simulate_grasps",
    "soft_labels",
    "standardize_positions",
    "uncertainty_sampling",
]
__version__ = "0.1.0"
