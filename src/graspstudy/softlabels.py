"""How right SSKLR's soft labels are, and SSKLR with soft labels of a chosen quality.

Eq. (2) gives each labeled grasp's label to its K nearest unlabeled grasps (by the raw
joint kernel). :func:`soft_label_quality` scores those labels against the simulated ones;
:class:`OracleSoftLabelSSKLR` keeps eq. (2)'s neighbourhoods and masses but gives each
soft-labeled grasp its simulated label, a controlled share of them flipped: the ablation
that tells whether SSKLR loses to KLR because of its soft labels or in spite of them.
"""

from __future__ import annotations

import numpy as np

from .learning import SSKLR, nearest_unlabeled


def soft_label_quality(K_ul, y, truth, n_neighbors: int) -> dict:
    """Eq. (2)'s soft labels against the true labels ``truth`` of the unlabeled grasps.

    ``K_ul`` (u x l): the raw kernel between unlabeled and labeled grasps, ``y`` the l
    labels. Each (labeled grasp k, one of its K neighbours i) pair proposes y_k for i:
    ``pair_accuracy`` is the share of pairs where y_k is i's true label (``_success`` /
    ``_failure``: pairs anchored at a successful / failed grasp), ``mass_accuracy`` the
    same weighted by s_ik. ``accuracy``: the share of soft-labeled grasps whose net soft
    label (the sign of p_j(+1) - p_j(-1)) is their true label (exact ties count half).
    ``mass_ratio``: soft-label mass over labeled mass (sum s_ik / l).

    ``*_prior_corrected``: the same with each class's soft-label mass scaled by the ratio of
    its share among the unlabeled grasps (the true one, known here from the simulation: an
    upper bound on what an estimated prior gives) to its share among the labeled ones, the
    correction of a classifier trained on a balanced set for a shifted class prior.
    """
    K_ul, y, truth = np.asarray(K_ul, dtype=float), np.asarray(y), np.asarray(truth)
    u, l = K_ul.shape
    k = min(int(n_neighbors), u)
    neighbours = nearest_unlabeled(K_ul, k)  # (k, l)
    anchor = np.broadcast_to(y, neighbours.shape)
    mass = np.take_along_axis(K_ul, neighbours, 0)
    right = truth[neighbours] == anchor
    net = np.zeros(u)
    np.add.at(net, neighbours, mass * anchor)
    held = np.zeros(u, dtype=bool)
    held[neighbours] = True
    sign = np.sign(net[held])
    prior = np.mean(truth == 1)
    labeled_prior = np.mean(y == 1)  # a class absent from y anchors no pair
    weight = np.where(
        anchor == 1, prior / max(labeled_prior, 1e-12), (1 - prior) / max(1 - labeled_prior, 1e-12)
    )
    corrected = np.zeros(u)
    np.add.at(corrected, neighbours, weight * mass * anchor)
    corrected_sign = np.sign(corrected[held])
    row = {
        "n_labeled": l,
        "n_unlabeled": u,
        "n_neighbors": k,
        "success_share_unlabeled": float(np.mean(truth == 1)),
        "soft_labeled": int(held.sum()),
        "accuracy": float(np.mean(np.where(sign == 0, 0.5, sign == truth[held]))),
        "pair_accuracy": float(right.mean()),
        "mass_accuracy": float((mass * right).sum() / mass.sum()),
        "mass_ratio": float(mass.sum() / l),
        "accuracy_prior_corrected": float(
            np.mean(np.where(corrected_sign == 0, 0.5, corrected_sign == truth[held]))
        ),
        "mass_accuracy_prior_corrected": float(
            (weight * mass * right).sum() / (weight * mass).sum()
        ),
    }
    for name, label in (("success", 1), ("failure", -1)):
        pairs = anchor == label
        row[f"pair_accuracy_{name}"] = float(right[pairs].mean()) if pairs.any() else np.nan
    return row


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
            raise ValueError("noise > 0 needs flip_draws (graspstudy.softlabels.flips)")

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
