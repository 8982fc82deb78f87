"""The soft-label ablation: SSKLR with soft labels of a chosen quality.

Eq. (2) gives each labeled grasp's label to its K nearest unlabeled grasps (by the raw
joint kernel; :mod:`graspstudy.learn.soft_labels` scores how right they are).
:class:`OracleSoftLabelSSKLR` keeps eq. (2)'s neighbourhoods and masses but gives each
soft-labeled grasp its simulated label, a controlled share of them flipped: the ablation
that tells whether SSKLR loses to KLR because of its soft labels or in spite of them.
"""

from __future__ import annotations

import numpy as np

from .estimators import SSKLR


def flips(n: int, seed: int) -> np.ndarray:
    """One uniform number per grasp: a grasp's label is flipped at noise rate r when its
    number is below r, so that the flipped sets of growing rates are nested."""
    return np.random.default_rng(seed).random(n)


class OracleSoftLabelSSKLR(SSKLR):
    """SSKLR whose soft labels are the simulated ones, a share ``noise`` of them flipped.

    The neighbourhoods, the soft-label masses and everything else are those of
    :class:`SSKLR` (eq. 2 and 3): only the class the mass goes to changes, to the true
    label of the unlabeled grasp (``truth``: -1/+1 for every Gram index), flipped where
    ``flip_draws`` (one uniform number per Gram index, see :func:`flips`) is below
    ``noise``. At ``noise=0`` these are oracle soft labels.
    """

    def __init__(
        self,
        epsilon=1e-3,
        n_neighbors=30,
        sigma_s=None,
        sigma_r=None,
        rotation="geodesic",
        solver="newton",
        tol=1e-13,
        max_iter=100,
        rank=None,
        marginal="paper",
        likelihood="mean",
        truth=None,
        noise=0.0,
        flip_draws=None,
    ):
        super().__init__(
            epsilon,
            n_neighbors,
            sigma_s,
            sigma_r,
            rotation,
            solver,
            tol,
            max_iter,
            rank,
            marginal,
            likelihood,
        )
        self.truth = truth
        self.noise = noise
        self.flip_draws = flip_draws

    def _check_params(self):
        super()._check_params()
        if self.truth is None:
            raise ValueError("OracleSoftLabelSSKLR needs truth: the label of every grasp")
        if not 0 <= self.noise <= 1:
            raise ValueError(f"noise must be a rate in [0, 1], got {self.noise!r}")
        if self.noise > 0 and self.flip_draws is None:
            raise ValueError("noise > 0 needs flip_draws (graspstudy.learn.ablation.flips)")

    def _targets(self, gram, labeled, y, unlabeled, K_ul=None, neighbours=None):
        train, c, weights = super()._targets(gram, labeled, y, unlabeled, K_ul, neighbours)
        u = len(unlabeled)
        label = np.asarray(self.truth)[unlabeled]
        if self.noise > 0:
            label = np.where(np.asarray(self.flip_draws)[unlabeled] < self.noise, -label, label)
        joint = self.soft_joint_
        mass = joint[len(labeled) :].sum(axis=1)
        joint[len(labeled) :] = np.column_stack([mass * (label == -1), mass * (label == 1)])
        c = c.copy()
        c[:u] = mass * label  # training rows: unlabeled first
        return train, c, weights
