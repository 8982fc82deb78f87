"""The soft-label ablation: SSKLR with soft labels of a chosen quality.

Eq. (2) gives each labeled grasp's label to its K nearest unlabeled grasps (by the raw
joint kernel; :mod:`graspstudy.learn.soft_labels` scores how right they are).
:class:`OracleSoftLabelSSKLR` keeps eq. (2)'s neighbourhoods and masses but gives each
soft-labeled grasp its simulated label, a controlled share of them flipped: the ablation
that tells whether SSKLR loses to KLR because of its soft labels or in spite of them.
Its variants (``variant``) test where the real soft labels' errors do their harm: flips only among
the grasps whose real net soft label is a success (``success_flips``), or a failure
(``failure_flips``), or both (``class_flips``), each at the error rate the real soft labels
have there in the same fit; and ``prior_corrected``, the real soft labels with each class's
mass scaled for the unlabeled set's true class prior (an upper bound on an estimated one).
"""

from __future__ import annotations

import numpy as np

from ..base.names import SOFT_LABEL_VARIANTS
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
    ``noise``. At ``noise=0`` these are oracle soft labels. A ``variant`` (one of
    ``SOFT_LABEL_VARIANTS``, see the module) replaces the uniform ``noise``.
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
        unlabeled_weight=1.0,
        truth=None,
        noise=0.0,
        flip_draws=None,
        variant=None,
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
            unlabeled_weight,
        )
        self.truth = truth
        self.noise = noise
        self.flip_draws = flip_draws
        self.variant = variant

    def _check_params(self):
        super()._check_params()
        if self.truth is None:
            raise ValueError("OracleSoftLabelSSKLR needs truth: the label of every grasp")
        if not 0 <= self.noise <= 1:
            raise ValueError(f"noise must be a rate in [0, 1], got {self.noise!r}")
        if self.variant is not None and self.variant not in SOFT_LABEL_VARIANTS:
            raise ValueError(
                f"variant must be one of {', '.join(SOFT_LABEL_VARIANTS)}, got {self.variant!r}"
            )
        flipping = self.noise > 0 or (self.variant or "").endswith("_flips")
        if flipping and self.flip_draws is None:
            raise ValueError("flips need flip_draws (graspstudy.learn.ablation.flips)")

    def _targets(self, gram, labeled, y, unlabeled, K_ul=None, neighbours=None):
        train, c, weights = super()._targets(gram, labeled, y, unlabeled, K_ul, neighbours)
        u, l = len(unlabeled), len(labeled)
        joint = self.soft_joint_
        truth = np.asarray(self.truth)[unlabeled]
        if self.variant == "prior_corrected":
            prior, labeled_prior = np.mean(truth == 1), np.mean(np.asarray(y) == 1)
            scale = [(1 - prior) / max(1 - labeled_prior, 1e-12), prior / max(labeled_prior, 1e-12)]
            joint[l:] = joint[l:] * np.asarray(scale)
        else:
            joint[l:] = self._oracle_joint(joint[l:], truth, unlabeled)
        c = c.copy()
        c[:u] = joint[l:, 1] - joint[l:, 0]  # training rows: unlabeled first
        if weights is not None:  # the consistent marginal: the masses as they are now
            mass = joint.sum(axis=1)
            weights = np.concatenate([mass[l:], mass[:l]])
        return train, c, weights

    def _oracle_joint(self, soft, truth, unlabeled):
        """The unlabeled grasps' soft joint with each grasp's mass on its (flipped) truth."""
        mass = soft.sum(axis=1)
        label = truth
        draws = None if self.flip_draws is None else np.asarray(self.flip_draws)[unlabeled]
        if self.variant is None and self.noise > 0:
            label = np.where(draws < self.noise, -label, label)
        elif self.variant is not None:
            real = np.sign(soft[:, 1] - soft[:, 0])  # the real net soft label, 0 if none
            flip = np.zeros(len(label), dtype=bool)
            for anchored, sign in (("success", 1), ("failure", -1)):
                if self.variant in (f"{anchored}_flips", "class_flips"):
                    group = real == sign
                    if group.any():  # the real soft labels' error rate in this group
                        flip |= group & (draws < np.mean(truth[group] != sign))
            label = np.where(flip, -label, label)
        return np.column_stack([mass * (label == -1), mass * (label == 1)])
