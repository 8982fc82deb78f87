"""The Ferrari-Canny grasp quality: an analytic cross-check of the simulated outcome.

epsilon is the radius of the largest ball about the origin inside the convex hull of the
contacts' primitive wrenches (Ferrari and Canny 1992, the L1 form that GraspIt! reports):
each contact's friction cone is linearised by ``edges`` unit-normal forces (4, a pyramid:
8 moves epsilon by little, correlation 0.993 over 123 paddle grasps, at 4.5 times the cost)
``f = n + mu (cos t u + sin t v)``, each with its torque about the centre of mass divided
by the object's size (its largest distance from the centre of mass), so forces and torques
are comparable. epsilon is 0 when the origin is not strictly inside the hull: no force
closure.
"""

from __future__ import annotations

import numpy as np

CONE_EDGES = 4


def primitive_wrenches(points, normals, mu, centre, scale, edges=CONE_EDGES) -> np.ndarray:
    """(k * edges, 6) wrenches [force, torque / scale] of the linearised friction cones at
    contact ``points`` with inward unit ``normals`` (the direction the hand pushes)."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    normals = np.asarray(normals, dtype=float).reshape(-1, 3)
    normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    # two tangents per normal: u orthogonal to n (from the least aligned axis), v = n x u
    helper = np.eye(3)[np.argmin(np.abs(normals), axis=1)]
    u = np.cross(normals, helper)
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    v = np.cross(normals, u)
    angles = 2 * np.pi * np.arange(edges) / edges
    forces = (
        normals[:, None, :]
        + mu * np.cos(angles)[None, :, None] * u[:, None, :]
        + mu * np.sin(angles)[None, :, None] * v[:, None, :]
    )
    arms = (points - np.asarray(centre, dtype=float))[:, None, :]
    torques = np.cross(np.broadcast_to(arms, forces.shape), forces) / scale
    return np.concatenate([forces, torques], axis=2).reshape(-1, 6)


def epsilon_quality(wrenches) -> float:
    """The radius of the largest origin-centred ball inside the hull of ``wrenches``
    (k x 6); 0 if the hull does not contain the origin strictly (or spans less than 6-D)."""
    from scipy.spatial import ConvexHull, QhullError

    wrenches = np.asarray(wrenches, dtype=float)
    if len(wrenches) < 7 or np.linalg.matrix_rank(wrenches - wrenches.mean(axis=0)) < 6:
        return 0.0
    try:
        # the forces alone must already surround the origin (the 6-D hull projects onto
        # their 3-D hull): a cheap exact test that rejects half the grasps without closure
        forces = ConvexHull(wrenches[:, :3])
        if not (-forces.equations[:, -1]).min() > 0:
            return 0.0
        hull = ConvexHull(wrenches)
    except QhullError:  # flat to qhull's precision: no interior, so no force closure
        return 0.0
    # facets: normal . x + offset <= 0 inside, unit normals; the origin's distance is -offset
    distance = -hull.equations[:, -1]
    return float(max(distance.min(), 0.0))


def ferrari_canny(points, normals, mu, centre, scale, edges=CONE_EDGES) -> float:
    """epsilon of point contacts with Coulomb friction ``mu`` (see the module docstring)."""
    if len(points) == 0:
        return 0.0
    return epsilon_quality(primitive_wrenches(points, normals, mu, centre, scale, edges))


CONTACT_OUTCOMES = ("held", "slipped", "dropped")  # the hand closed on the object


def epsilon_agreement(labels, name="") -> dict:
    """How well epsilon predicts the simulated outcome of one object's grasps (``labels``:
    success, outcome, epsilon): ROC AUC of epsilon for success over all grasps and over
    those the closed hand touched (``CONTACT_OUTCOMES``), the share of held grasps without
    force closure (epsilon 0), the share of dropped grasps in force closure, and of those
    whose epsilon is large: at least the median of the held grasps in force closure
    (``large_epsilon``; rim pinches often hold without closure, so the median of all held
    grasps can be 0)."""
    from sklearn.metrics import roc_auc_score

    success = labels["success"].to_numpy(bool)
    epsilon = labels["epsilon"].to_numpy(float)
    touched = labels["outcome"].isin(CONTACT_OUTCOMES).to_numpy()
    held, dropped = labels["outcome"].eq("held").to_numpy(), labels["outcome"].eq("dropped")
    dropped = dropped.to_numpy()

    def auc(mask):
        y = success[mask]
        return float(roc_auc_score(y, epsilon[mask])) if 0 < y.sum() < len(y) else np.nan

    closed = held & (epsilon > 0)
    large = float(np.median(epsilon[closed])) if closed.any() else np.nan
    return {
        "object": name,
        "grasps": len(labels),
        "touched": int(touched.sum()),
        "held": int(held.sum()),
        "force_closure": float(np.mean(epsilon[touched] > 0)) if touched.any() else np.nan,
        "auc": auc(np.ones(len(labels), bool)),
        "auc_touched": auc(touched),
        "held_without_closure": float(np.mean(epsilon[held] == 0)) if held.any() else np.nan,
        "large_epsilon": large,
        "dropped_with_closure": float(np.mean(epsilon[dropped] > 0)) if dropped.any() else np.nan,
        "dropped_with_large_epsilon": (
            float(np.mean(epsilon[dropped] >= large)) if dropped.any() and closed.any() else np.nan
        ),
        "median_epsilon_dropped": float(np.median(epsilon[dropped])) if dropped.any() else np.nan,
    }


def epsilon_disagreements(labels, recorded=(), per_kind=3, name=""):
    """Grasps where epsilon and the simulation disagree: ``per_kind`` held grasps without
    force closure (epsilon 0) and the ``per_kind`` dropped grasps with the largest epsilon
    (in force closure), recorded ones (``recorded``: ids with a recording) first, then by
    id; ``recorded`` says which have a recording (``graspstudy record`` makes the others)."""
    import pandas as pd

    table = labels.assign(recorded=labels["id"].isin(recorded))
    held = table[(table["outcome"] == "held") & (table["epsilon"] == 0)].sort_values(
        ["recorded", "id"], ascending=[False, True], kind="stable"
    )
    dropped = table[(table["outcome"] == "dropped") & (table["epsilon"] > 0)].sort_values(
        ["recorded", "epsilon", "id"], ascending=[False, False, True], kind="stable"
    )
    picks = pd.concat(
        [
            held.head(per_kind).assign(kind="held without force closure"),
            dropped.head(per_kind).assign(kind="dropped in force closure"),
        ],
        ignore_index=True,
    )
    picks.insert(0, "object", name)
    columns = ["object", "kind", "id", "recorded", "outcome", "epsilon", "contact_links"]
    return picks[columns + ["time_held"]]
