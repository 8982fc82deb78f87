"""The soft labels of eq. (2), and how right they are against the simulated labels."""

from __future__ import annotations

import numpy as np


def soft_labels(K_ul, y, n_neighbors: int, neighbours=None, unlabeled_weight=1.0) -> np.ndarray:
    """The soft empirical joint p_j of eq. (2), shape (l + u, 2), columns for y = -1, +1.

    ``K_ul`` (u x l) holds the kernel values k(x_i, x_k) between unlabeled i and labeled k.
    Each labeled point k puts mass 1 on its own label; each of its ``n_neighbors`` unlabeled
    points with the largest kernel value (ties by lower index) gets mass s_ik = k(x_i, x_k)
    on y_k. Rows are labeled points first, then unlabeled; the whole table sums to one.
    ``neighbours``: those unlabeled points already ranked (at least ``n_neighbors`` rows of
    :func:`nearest_unlabeled` of ``K_ul``), to skip the sort. ``unlabeled_weight`` (lambda):
    the soft masses are lambda s_ik before the table is normalized, so lambda weighs the
    soft-labeled term against the labeled one (1: eq. (2) as printed).
    """
    K_ul = np.asarray(K_ul, dtype=float)
    u, l = K_ul.shape
    y = np.asarray(y)
    joint = np.zeros((l + u, 2))
    joint[np.arange(l), (y == 1).astype(int)] = 1.0
    k = min(int(n_neighbors), u)
    if k > 0:
        neighbours = nearest_unlabeled(K_ul, k) if neighbours is None else neighbours[:k]
        columns = np.broadcast_to((y == 1).astype(int), neighbours.shape)
        mass = np.take_along_axis(K_ul, neighbours, 0)
        np.add.at(
            joint,
            (l + neighbours, columns),
            mass if unlabeled_weight == 1 else unlabeled_weight * mass,
        )
    return joint / joint.sum()


def nearest_unlabeled(K_ul, k: int) -> np.ndarray:
    """(k, l): for each labeled column of ``K_ul``, its ``k`` unlabeled rows with the largest
    kernel value, in decreasing order; equal values keep the lower row first.

    The same rows as a stable sort of each whole column, from a partial one: the rows at or
    above the column's k-th largest value (ties included, in row order), sorted stably."""
    negative = -np.asarray(K_ul)
    u, l = negative.shape
    k = min(int(k), u)
    if k == 0 or 4 * k >= u:  # a partial sort saves little here
        return np.argsort(negative, axis=0, kind="stable")[:k]
    kth = np.partition(negative, k - 1, axis=0)[k - 1]
    ranked = np.empty((k, l), dtype=np.intp)
    for j in range(l):
        rows = np.flatnonzero(negative[:, j] <= kth[j])
        ranked[:, j] = rows[np.argsort(negative[rows, j], kind="stable")[:k]]
    return ranked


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
