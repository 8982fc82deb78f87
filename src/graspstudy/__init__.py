"""graspstudy: learning grasp affordances under limited supervision (Erkan et al., IROS 2010)."""

from .grasps import GRASP_COLUMNS, as_grasp_rows, standardize_positions
from .kernels import ProjectedGram, bandwidths, joint_kernel, rotation_distance
from .learning import KLR, SSKLR, soft_labels

__all__ = [
    "GRASP_COLUMNS", "KLR", "SSKLR", "ProjectedGram", "as_grasp_rows", "bandwidths",
    "joint_kernel", "rotation_distance", "soft_labels", "standardize_positions",
]
__version__ = "0.1.0"
