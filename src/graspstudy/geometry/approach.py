"""What kind of grasp a pose is, from the object's shape: a pinch across a thin wall, rim or
blade, or an approach from the top, the side or below.

``pinch``: the object's material the fingers close across (the chord along the closing
axis, +y of the grasp frame, through the point ``PINCH_PROBE`` inside the grasp centre along
the approach) is thinner than ``PINCH_THICKNESS``: two point-like pads on either face of a
wall, where which engine holds it turns on friction about the contact line. Otherwise the
approach direction (+z) decides: ``top`` (within 45 degrees of straight down), ``bottom``
(of straight up) or ``side``.
"""

from __future__ import annotations

import numpy as np

from ..base.grasps import as_grasp_rows

APPROACHES = ("pinch", "top", "side", "bottom")
PINCH_THICKNESS = 0.015  # m: a wall the fingers close across, thinner than a finger pad
PINCH_PROBE = 0.005  # m inside the grasp centre along the approach, where the chord is cut
REACH = 0.1  # m either side of the probe the chord is looked for
# (x, z) offsets (m) of the closing span's probe lines from the grasp centre: a 3 x 3 grid
# over 18 x 18 mm, the Franka Hand's rubber tip (18.5 mm along the approach about its TCP)
SPAN_PROBES = tuple((x, z) for z in (-0.009, 0.0, 0.009) for x in (-0.009, 0.0, 0.009))


def grasp_axes(poses) -> tuple[np.ndarray, np.ndarray]:
    """(closing axes +y, approach axes +z) of grasp rows, in the object frame."""
    from scipy.spatial.transform import Rotation

    rows = as_grasp_rows(poses, "poses")
    matrices = Rotation.from_quat(rows[:, 3:], scalar_first=True).as_matrix()
    return matrices[:, :, 1], matrices[:, :, 2]


def closing_thickness(mesh, poses, offset=(0.0, PINCH_PROBE)) -> np.ndarray:
    """The chord of ``mesh`` along each pose's closing axis through its probe point (m):
    the inside segment containing the probe, or the nearest one within ``REACH``; inf if
    there is none. The probe lies ``offset`` (m along the grasp frame's x, the fingers'
    width, and z, the approach) from the grasp centre."""
    rows = as_grasp_rows(poses, "poses")
    closing, approach = grasp_axes(rows)
    across = np.cross(closing, approach)  # the grasp frame's +x
    probes = rows[:, :3] + offset[0] * across + offset[1] * approach
    # from outside the mesh, so that consecutive hits pair up as entry and exit
    start = float(np.linalg.norm(mesh.extents)) + float(np.abs(mesh.bounds).max()) + 1.0
    origins = probes - start * closing
    locations, index_ray, _ = mesh.ray.intersects_location(origins, closing, multiple_hits=True)
    along = np.einsum("ij,ij->i", locations - origins[index_ray], closing[index_ray]) - start
    thickness = np.full(len(rows), np.inf)
    for ray in np.unique(index_ray):
        hits = np.sort(along[index_ray == ray])
        pairs = hits[: len(hits) // 2 * 2].reshape(-1, 2)
        if not len(pairs):
            continue
        gap = np.where((pairs[:, 0] <= 0) & (pairs[:, 1] >= 0), 0.0, np.abs(pairs).min(axis=1))
        nearest = int(np.argmin(gap))
        if gap[nearest] <= REACH:
            thickness[ray] = float(pairs[nearest, 1] - pairs[nearest, 0])
    return thickness


def closing_span(mesh, poses) -> np.ndarray:
    """The widest chord of ``mesh`` along each pose's closing axis over ``SPAN_PROBES``, a
    grid of probe lines across the area a jaw's pad covers (m; inf where no line meets the
    object): what the fingers must straddle, where one probe line can pass beside a
    part the pads still close on."""
    chords = np.column_stack([closing_thickness(mesh, poses, offset) for offset in SPAN_PROBES])
    finite = np.where(np.isfinite(chords), chords, -np.inf).max(axis=1)
    return np.where(np.isfinite(finite), finite, np.inf)


def approach_class(mesh, poses) -> np.ndarray:
    """One of ``APPROACHES`` per grasp row of ``poses`` on ``mesh`` (object frame, z up)."""
    rows = as_grasp_rows(poses, "poses")
    _, approach = grasp_axes(rows)
    down = -approach[:, 2]
    kinds = np.where(down >= np.sqrt(0.5), "top", np.where(down <= -np.sqrt(0.5), "bottom", "side"))
    return np.where(closing_thickness(mesh, rows) < PINCH_THICKNESS, "pinch", kinds).astype(object)
