"""The Ferrari-Canny grasp quality: an analytic cross-check of the simulated outcome.

The Ferrari-Canny quality (epsilon in the grasping literature) is the radius of the largest
ball about the origin inside the convex hull of the contacts' primitive wrenches (Ferrari
and Canny 1992, the L1 form that GraspIt! reports): each contact's friction cone is
linearised by ``edges`` unit-normal forces (8, an octagonal pyramid;
``benchmarks/bench_ferrari_canny.py`` compares 4 to 32) ``f = n + mu (cos t u + sin t v)``,
``mu`` the contact's own coefficient (a palm contact's is the palm material's, not a pad's),
each with its torque about the centre of mass divided by the object's size (its largest
distance from the centre of mass), so forces and torques are comparable. quality is 0 when
the origin is not strictly inside the hull: no force closure.

The tangents u, v come from the contact set itself (``tangent_basis``), so a rigid motion
of the contacts and the centre moves the wrenches by a rotation of wrench space and leaves
quality and the closure decision as they are: a basis from the world's axes would turn the
pyramid against the contacts and move both.
"""

from __future__ import annotations

import numpy as np

CONE_EDGES = 8
# a tangent direction shorter than this share of its source vector counts as none: the
# source is (numerically) along the normal
DEGENERATE = 1e-6
SAME_CONTACT = 1e-6  # m, and unit-normal distance, under which two contacts are one
HULL_OPTIONS = "Qx Q12"  # qhull's default for 6-D, and wide merges allowed, not an error


def _tangent_part(directions, normals):
    """The components of ``directions`` (k x 3) orthogonal to the unit ``normals``, unit
    length, and whether each was long enough to be a direction."""
    tangent = directions - np.sum(directions * normals, axis=1, keepdims=True) * normals
    length = np.linalg.norm(tangent, axis=1)
    usable = length > DEGENERATE * np.maximum(np.linalg.norm(directions, axis=1), 1e-300)
    return tangent / np.where(usable, length, 1.0)[:, None], usable


def tangent_basis(points, normals, centre) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangents (u, v = n x u) per contact, built from the contact geometry so that
    they turn with it. u is the tangent part of the first of these that has one: the arm
    from the centre of mass, the normal of the contacts' best-fit plane (where that plane
    is unique), the offset from the contacts' mean; a contact with none of them (a set
    symmetric about its normal) falls back to the world axis least aligned with it."""
    points, normals = np.asarray(points, dtype=float), np.asarray(normals, dtype=float)
    k = len(points)
    offsets = points - points.mean(axis=0)
    candidates = [points - np.asarray(centre, dtype=float)]
    if k >= 3:
        _, spread, axes = np.linalg.svd(offsets, full_matrices=False)
        if len(spread) == 3 and spread[2] < (1 - 1e-3) * spread[1]:
            candidates.append(np.broadcast_to(axes[2], (k, 3)))  # its sign does not matter
    candidates.append(offsets)
    candidates.append(np.eye(3)[np.argmin(np.abs(normals), axis=1)])  # never along n
    u = np.zeros((k, 3))
    missing = np.ones(k, dtype=bool)
    for directions in candidates:
        tangent, usable = _tangent_part(directions, normals)
        take = missing & usable
        u[take] = tangent[take]
        missing &= ~take
    return u, np.cross(normals, u)


def contact_friction(mu, k) -> np.ndarray:
    """Each of ``k`` contacts' Coulomb coefficient: ``mu`` is one for all or one a contact
    (a palm's material is not a finger pad's)."""
    mu = np.asarray(mu, dtype=float)
    if mu.ndim and mu.shape != (k,):
        raise ValueError(f"friction: one coefficient or one per contact ({k}), got {mu.shape}")
    return np.broadcast_to(mu, (k,))


def distinct_contacts(points, normals, mu) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The contacts (points, normals, friction coefficients) with repeats left out (the
    first of each kept): PhysX reports some points twice, and a repeated wrench adds nothing
    to the hull but makes qhull's facets degenerate."""
    points, normals = np.asarray(points, dtype=float), np.asarray(normals, dtype=float)
    mu = contact_friction(mu, len(points))
    near = lambda x: np.linalg.norm(x[:, None] - x[None], axis=2) < SAME_CONTACT  # noqa: E731
    repeat = np.tril(near(points) & near(normals), -1).any(axis=1)
    return points[~repeat], normals[~repeat], mu[~repeat]


def primitive_wrenches(points, normals, mu, centre, scale, edges=CONE_EDGES) -> np.ndarray:
    """(k * edges, 6) wrenches [force, torque / scale] of the linearised friction cones at
    contact ``points`` with inward unit ``normals`` (the direction the hand pushes) and
    Coulomb coefficient ``mu`` (one for all, or one a contact)."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    normals = np.asarray(normals, dtype=float).reshape(-1, 3)
    normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
    mu = contact_friction(mu, len(points))[:, None, None]
    u, v = tangent_basis(points, normals, centre)
    angles = 2 * np.pi * np.arange(edges) / edges
    forces = (
        normals[:, None, :]
        + mu * np.cos(angles)[None, :, None] * u[:, None, :]
        + mu * np.sin(angles)[None, :, None] * v[:, None, :]
    )
    arms = (points - np.asarray(centre, dtype=float))[:, None, :]
    torques = np.cross(np.broadcast_to(arms, forces.shape), forces) / scale
    return np.concatenate([forces, torques], axis=2).reshape(-1, 6)


def hull_ball_radius(wrenches) -> float:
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
        hull = ConvexHull(wrenches, qhull_options=HULL_OPTIONS)
    except QhullError:  # flat to qhull's precision: no interior, so no force closure
        return 0.0
    # facets: normal . x + offset <= 0 inside, unit normals; the origin's distance is -offset
    distance = -hull.equations[:, -1]
    return float(max(distance.min(), 0.0))


def ferrari_canny(points, normals, mu, centre, scale, edges=CONE_EDGES) -> float:
    """The Ferrari-Canny quality of point contacts with Coulomb friction ``mu`` (one for
    all, or one a contact: the coefficient its pair of materials has; see the module
    docstring)."""
    if len(points) == 0:
        return 0.0
    points, normals, mu = distinct_contacts(
        np.asarray(points, dtype=float).reshape(-1, 3),
        np.asarray(normals, dtype=float).reshape(-1, 3),
        mu,
    )
    return hull_ball_radius(primitive_wrenches(points, normals, mu, centre, scale, edges))
