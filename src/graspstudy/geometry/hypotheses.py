"""Grasp hypotheses from pairs of co-planar descriptors (Sec. II, after Detry et al.).

Two descriptors whose segments lie in a common plane suggest an edge the hand can hold.
The grasp sits at the first descriptor; its frame (docs/contracts.md, "Grasp frame") has
the approach ``z`` along either normal of that plane (both sides are hypotheses), ``x``
along the first descriptor's edge so the fingers close across it, and ``y = z x x``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.spatial.transform import Rotation

from ..base.grasps import GRASP_COLUMNS
from ..base.params import with_defaults

DEFAULTS = {
    "coplanarity_tolerance_deg": 10.0,  # largest angle between the second segment and the plane
    "min_distance": 0.01,  # m between the two descriptors
    "max_distance": 0.12,
    "min_spread_deg": 20.0,  # the pair's offset must leave the first edge's line by this much
}
BATCH = 20000
MAX_BATCHES = 500


def _check(params) -> dict:
    p = with_defaults(params, DEFAULTS, "hypothesis")
    if not 0 < p["min_distance"] < p["max_distance"]:
        raise ValueError(
            "hypothesis parameters need 0 < min_distance < max_distance, got "
            f"{p['min_distance']} and {p['max_distance']}"
        )
    if not 0 < p["coplanarity_tolerance_deg"] < 90:
        raise ValueError(
            f"coplanarity_tolerance_deg must be in (0, 90), got {p['coplanarity_tolerance_deg']}"
        )
    return p


def coplanar_pairs(positions, directions, rng, count, params):
    """Sample distinct co-planar pairs (i, j) until ``count`` are found, in sampling order.

    Returns the pairs, the plane normals (unit, from d_i x (p_j - p_i)) and the residuals
    (the angle in radians between d_j and the plane)."""
    m = len(positions)
    tolerance = np.sin(np.radians(params["coplanarity_tolerance_deg"]))
    min_spread = np.sin(np.radians(params["min_spread_deg"]))
    found, seen = [], set()
    for _ in range(MAX_BATCHES):
        i, j = rng.integers(m, size=(2, BATCH))
        offset = positions[j] - positions[i]
        distance = np.linalg.norm(offset, axis=1)
        normal = np.cross(directions[i], offset)
        spread = np.linalg.norm(normal, axis=1)
        ok = (
            (i != j)
            & (distance >= params["min_distance"])
            & (distance <= params["max_distance"])
            & (spread >= min_spread * distance)
        )
        normal[ok] /= spread[ok, None]
        sine = np.abs((normal * directions[j]).sum(axis=1))
        ok &= sine <= tolerance
        for a, b, n, s in zip(i[ok], j[ok], normal[ok], sine[ok]):
            if (a, b) not in seen:
                seen.add((a, b))
                found.append((a, b, n, np.arcsin(min(s, 1.0))))
                if len(found) == count:
                    pairs = np.array([(f[0], f[1]) for f in found])
                    return pairs, np.array([f[2] for f in found]), np.array([f[3] for f in found])
    raise ValueError(
        f"only {len(found)} co-planar descriptor pairs found of the {count} "
        "needed; loosen the tolerance or the distance range"
    )


def grasp_frames(positions, edge_directions, approach) -> np.ndarray:
    """Grasp rows (x, y, z, qw, qx, qy, qz), canonical qw >= 0, for frames with ``z`` the
    approach and ``x`` along the edge (made orthogonal to z)."""
    z = approach / np.linalg.norm(approach, axis=1, keepdims=True)
    x = edge_directions - (edge_directions * z).sum(axis=1, keepdims=True) * z
    x /= np.linalg.norm(x, axis=1, keepdims=True)
    y = np.cross(z, x)
    q = Rotation.from_matrix(np.stack([x, y, z], axis=2)).as_quat(scalar_first=True)
    q[q[:, 0] < 0] *= -1
    return np.column_stack([positions, q])


# the ECV pair a hypothesis comes from: written by generate_hypotheses, optional downstream
PAIR_COLUMNS = ("descriptor_a", "descriptor_b", "coplanarity_residual", "side")
# a hypotheses table's columns beside the seven grasp columns (source_id: a grasp file's own id)
HYPOTHESIS_EXTRAS = ("id", "source_id", *PAIR_COLUMNS)


def generate_hypotheses(obj, descriptors: pd.DataFrame, n=6000, seed=0, **params) -> pd.DataFrame:
    """``n`` grasp hypotheses of ``obj`` from its descriptors: ``id, x, y, z, qw, qx, qy, qz``,
    the pair's ``descriptor_a`` (the grasp position) and ``descriptor_b``, the pair's
    ``coplanarity_residual`` (radians) and ``side`` (+1: approach along the plane normal
    d_a x (p_b - p_a), -1: against it). Infeasible hypotheses are kept on purpose."""
    p = _check(params)
    if not (isinstance(n, (int, np.integer)) and n >= 2):
        raise ValueError(f"the hypothesis count must be an integer >= 2, got {n!r}")
    if len(descriptors) < 2:
        raise ValueError(f"object {obj.name!r}: {len(descriptors)} descriptors, need at least 2")
    positions = descriptors[["px", "py", "pz"]].to_numpy()
    directions = descriptors[["dx", "dy", "dz"]].to_numpy()
    rng = np.random.default_rng(seed)
    pairs, normals, residuals = coplanar_pairs(positions, directions, rng, (n + 1) // 2, p)
    # each pair gives two hypotheses, one per side of the plane, next to each other
    a = np.repeat(pairs[:, 0], 2)[:n]
    side = np.tile([1, -1], len(pairs))[:n]
    rows = grasp_frames(
        positions[a], directions[a], np.repeat(normals, 2, axis=0)[:n] * side[:, None]
    )
    table = pd.DataFrame(rows, columns=list(GRASP_COLUMNS))
    table.insert(0, "id", np.arange(n))
    ids = descriptors["id"].to_numpy()
    table["descriptor_a"] = ids[a]
    table["descriptor_b"] = ids[np.repeat(pairs[:, 1], 2)[:n]]
    table["coplanarity_residual"] = np.repeat(residuals, 2)[:n]
    table["side"] = side
    return table
