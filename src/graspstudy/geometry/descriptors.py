"""ECV-like edge descriptors (Sec. II): short 3D edge segments on an object's contours.

A descriptor is a segment of about ECV's length (7 mm) with a position and a unit direction,
taken along two kinds of contour that a stereo vision system reconstructs:

- *feature edges*: sharp mesh edges whose dihedral angle exceeds a threshold (the rims of a
  paddle blade, the corners of a box);
- *occluding contours*: for each camera, the mesh edges between a face turned towards it and
  one turned away (the silhouette generators of a cylinder or a sphere).

Only segments that a camera sees are kept (a ray from the camera reaches them unblocked),
and each gets vision-like noise on its position and direction.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.params import with_defaults

DESCRIPTOR_COLUMNS = ("id", "px", "py", "pz", "dx", "dy", "dz", "source", "camera")
DEFAULTS = {
    "segment_length": 0.007,  # m, about an ECV segment
    "feature_angle_deg": 30.0,  # dihedral angle above which an edge is sharp
    "position_noise": 0.0015,  # m, standard deviation per axis
    "direction_noise_deg": 3.0,  # standard deviation of the direction's tilt
    "camera_distance": 0.6,  # m from the object's centre
    # (azimuth, elevation) in degrees: a rig on one side of the object, looking down at it
    "viewpoints": ((0.0, 35.0), (-40.0, 35.0), (40.0, 35.0)),
    "occlusion_tolerance": 0.002,  # m: a hit closer than this to the segment does not occlude
}


def camera_positions(center, viewpoints, distance) -> np.ndarray:
    """Camera centres on a sphere around ``center`` at (azimuth, elevation) degrees."""
    angles = np.radians(np.asarray(viewpoints, dtype=float).reshape(-1, 2))
    azimuth, elevation = angles[:, 0], angles[:, 1]
    directions = np.column_stack(
        [
            np.cos(elevation) * np.cos(azimuth),
            np.cos(elevation) * np.sin(azimuth),
            np.sin(elevation),
        ]
    )
    return np.asarray(center) + distance * directions


def _check(params) -> dict:
    merged = with_defaults(params, DEFAULTS, "descriptor")
    for key in ("segment_length", "camera_distance"):
        if not merged[key] > 0:
            raise ValueError(f"descriptor parameter {key} must be positive, got {merged[key]}")
    for key in ("position_noise", "direction_noise_deg", "occlusion_tolerance"):
        if not merged[key] >= 0:
            raise ValueError(f"descriptor parameter {key} must be >= 0, got {merged[key]}")
    if len(np.asarray(merged["viewpoints"]).reshape(-1, 2)) == 0:
        raise ValueError("descriptor parameter viewpoints: at least one camera is needed")
    return merged


def _segments(vertices, edges, length, rng):
    """Split each edge into pieces of about ``length``; stochastic rounding of the count keeps
    the expected number of segments proportional to the contour length."""
    a, b = vertices[edges[:, 0]], vertices[edges[:, 1]]
    span = np.linalg.norm(b - a, axis=1)
    counts = np.floor(span / length + rng.random(len(span))).astype(int)
    owner = np.repeat(np.arange(len(edges)), counts)
    offsets = np.concatenate([np.arange(k) for k in counts]) if counts.sum() else np.zeros(0)
    t = (offsets + 0.5) / np.repeat(np.maximum(counts, 1), counts)
    positions = a[owner] + t[:, None] * (b - a)[owner]
    directions = (b - a)[owner] / span[owner, None]  # zero-length edges own no segment
    return positions, directions


def visible_from(mesh, camera, points, tolerance) -> np.ndarray:
    """Whether each point is seen from ``camera``: no surface hit before it along the ray."""
    if len(points) == 0:
        return np.zeros(0, dtype=bool)
    offsets = points - camera
    distance = np.linalg.norm(offsets, axis=1)
    directions = offsets / distance[:, None]
    hits, rays, _ = mesh.ray.intersects_location(
        np.tile(camera, (len(points), 1)), directions, multiple_hits=False
    )
    first = np.full(len(points), np.inf)
    np.minimum.at(first, rays, np.linalg.norm(hits - camera, axis=1))
    return first >= distance - tolerance


def _perturb(directions, sigma, rng):
    """Tilt each unit direction by a normal angle (std ``sigma``) about a random axis
    perpendicular to it."""
    random = rng.normal(size=directions.shape)
    normal = random - (random * directions).sum(axis=1, keepdims=True) * directions
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    angle = rng.normal(0.0, sigma, len(directions))[:, None]
    tilted = np.cos(angle) * directions + np.sin(angle) * normal
    return tilted / np.linalg.norm(tilted, axis=1, keepdims=True)


def contour_edges(mesh, camera, feature_angle_deg) -> tuple[np.ndarray, np.ndarray]:
    """(sharp edges, occluding-contour edges for ``camera``) as vertex-index pairs."""
    adjacency = mesh.face_adjacency
    edges = mesh.face_adjacency_edges
    sharp = mesh.face_adjacency_angles > np.radians(feature_angle_deg)
    toward = ((camera - mesh.triangles_center) * mesh.face_normals).sum(axis=1) > 0
    contour = (toward[adjacency[:, 0]] != toward[adjacency[:, 1]]) & ~sharp
    return edges[sharp], edges[contour]


def extract_descriptors(obj, seed=0, **params) -> pd.DataFrame:
    """ECV-like descriptors of ``obj`` seen by the configured cameras, as a DataFrame with
    ``id, px, py, pz, dx, dy, dz`` (object frame), ``source`` ("feature" or "contour") and
    ``camera`` (the camera whose contour it is; -1 for feature edges)."""
    p = _check(params)
    rng = np.random.default_rng(seed)
    mesh = obj.mesh
    cameras = camera_positions(mesh.bounds.mean(axis=0), p["viewpoints"], p["camera_distance"])
    sharp, _ = contour_edges(mesh, cameras[0], p["feature_angle_deg"])
    positions, directions = _segments(mesh.vertices, sharp, p["segment_length"], rng)
    seen = np.zeros(len(positions), dtype=bool)
    for camera in cameras:
        seen |= visible_from(mesh, camera, positions, p["occlusion_tolerance"])
    blocks = [(positions[seen], directions[seen], "feature", -1)]
    for k, camera in enumerate(cameras):
        _, contour = contour_edges(mesh, camera, p["feature_angle_deg"])
        points, dirs = _segments(mesh.vertices, contour, p["segment_length"], rng)
        keep = visible_from(mesh, camera, points, p["occlusion_tolerance"])
        blocks.append((points[keep], dirs[keep], "contour", k))
    positions = np.vstack([b[0] for b in blocks])
    directions = np.vstack([b[1] for b in blocks])
    if len(positions) == 0:
        raise ValueError(f"object {obj.name!r}: no contour is visible from the cameras")
    positions = positions + rng.normal(0.0, p["position_noise"], positions.shape)
    directions = _perturb(directions, np.radians(p["direction_noise_deg"]), rng)
    table = pd.DataFrame(
        {
            "id": np.arange(len(positions)),
            "px": positions[:, 0],
            "py": positions[:, 1],
            "pz": positions[:, 2],
            "dx": directions[:, 0],
            "dy": directions[:, 1],
            "dz": directions[:, 2],
            "source": np.concatenate([[b[2]] * len(b[0]) for b in blocks]),
            "camera": np.concatenate([[b[3]] * len(b[0]) for b in blocks]).astype(int),
        }
    )
    return table
