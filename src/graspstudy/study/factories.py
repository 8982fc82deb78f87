"""A study model by its name (its spec in ``graspstudy.learn.models``) with its grid, and
SSKLR on simulated soft labels for the ablation."""

from __future__ import annotations

from ..learn.ablation import OracleSoftLabelSSKLR, flips
from ..learn.gaussian_process import AMPLITUDES
from ..learn.kernels import ProjectedGram
from ..learn.models import model_spec, models_where
from .object_data import StudyData
from .selection import (
    paper_grid,
    spreading_grid,
    wide_grid,
)


def model_factory(name: str, gram: ProjectedGram, solver="newton", wide=None):
    """``make(**params)`` for a study model on ``gram``'s kernel; returns (factory, the
    paper's grid for it, or with ``wide`` (the wider grid's axes) the wider grid at
    ``gram``'s bandwidths, whether it uses unlabeled data)."""
    spec = model_spec(name)
    if spec.grid in ("spreading", "spreading_knn"):
        grid = spreading_grid(spec.grid == "spreading_knn")
        fixed = {"rotation": gram.rotation}
    elif spec.grid == "amplitude":
        grid = [{"amplitude": a} for a in AMPLITUDES]
        fixed = {"rotation": gram.rotation}
    else:  # the paper's grid: KLR's, or SSKLR's with lambda and the soft labels' neighbours
        soft = spec.grid == "ssklr"
        grid = paper_grid(soft) if wide is None else wide_grid(soft, wide)
        fixed = {"rotation": gram.rotation, "solver": solver}
    if wide is not None and not spec.wide_grid:
        raise ValueError(
            f"the wider grid is for {', '.join(models_where(wide_grid=True))} (KLR's and "
            f"SSKLR's axes), not {name!r}"
        )
    return lambda **p: spec.make(**{**fixed, **p}), grid, spec.uses_unlabeled


def oracle_factory(data: StudyData, noise_percent: int, seed: int, solver="newton", variant=None):
    """``make(**params)`` for SSKLR whose soft labels are the simulated labels with
    ``noise_percent`` % of them flipped (the same grasps at every step and strategy, and
    nested across rates: see :func:`graspstudy.learn.ablation.flips`), or of the ablation's
    ``variant``."""
    if data.truth is None:
        raise ValueError("the soft-label ablation needs the simulated label of every grasp")
    if not 0 <= noise_percent <= 100:
        raise ValueError(f"soft-label noise must be a percentage, got {noise_percent}")
    draws = flips(len(data.gram.points), seed)
    return lambda **p: OracleSoftLabelSSKLR(
        rotation=data.gram.rotation,
        solver=solver,
        truth=data.truth,
        noise=noise_percent / 100,
        flip_draws=draws,
        variant=variant,
        **p,
    )
