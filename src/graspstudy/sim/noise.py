"""Execution noise: a real arm and hand never execute a grasp pose exactly.

A noisy execution moves the wrist's tool frame by a Gaussian offset (``position_sigma`` in m
per axis of the object frame), turns it by a Gaussian rotation vector about its own axes
(``rotation_sigma`` in rad per axis) and scales the finger pads' friction coefficient by a
log-normal factor (``friction_sigma``, the standard deviation of its logarithm: the median
stays the nominal coefficient, and it stays positive). All zero: the pose as planned.
"""

from __future__ import annotations

import math

import numpy as np

from ..base.params import Range, with_defaults

NOISE_DEFAULTS = {"position_sigma": 0.0, "rotation_sigma": 0.0, "friction_sigma": 0.0}
NOISE_RANGES = {
    "position_sigma": Range(0.0, 0.1, "m"),
    "rotation_sigma": Range(0.0, math.pi, "rad"),
    "friction_sigma": Range(0.0, 2.0, "(log-sd)"),
}


def check_noise(noise) -> dict:
    """The noise model with its defaults; a key out of range raises ``ValueError`` naming it."""
    if not isinstance(noise, dict):
        raise ValueError(f"simulation parameter noise must be a mapping, got {noise!r}")
    n = with_defaults(noise, NOISE_DEFAULTS, "simulation.noise")
    return {
        key: NOISE_RANGES[key].check(value, f"simulation.noise.{key}") for key, value in n.items()
    }


def is_exact(noise) -> bool:
    return not any(noise.values())


def noisy_execution(pose, finger_friction: float, noise: dict, rng) -> tuple[np.ndarray, float]:
    """(the executed grasp row, the executed finger friction) for the planned ``pose``
    (x, y, z, qw, qx, qy, qz); the quaternion stays in the planned one's hemisphere. No
    noise: the plan itself, bit for bit, and nothing drawn."""
    from scipy.spatial.transform import Rotation  # not at import: config checks load this module

    pose = np.asarray(pose, dtype=float)
    if is_exact(noise):
        return pose, finger_friction
    offset = rng.normal(0.0, 1.0, 3) * noise["position_sigma"]
    turn = rng.normal(0.0, 1.0, 3) * noise["rotation_sigma"]
    factor = math.exp(rng.normal(0.0, 1.0) * noise["friction_sigma"])
    planned = Rotation.from_quat(pose[3:], scalar_first=True)
    q = (planned * Rotation.from_rotvec(turn)).as_quat(scalar_first=True)
    if q @ pose[3:] < 0:
        q = -q
    return np.concatenate([pose[:3] + offset, q]), finger_friction * factor
