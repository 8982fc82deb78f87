"""The BarrettHand BH8-282's kinematics for the tests: where its fingertips are, and where the
closing hand's fingertips meet (the grasp centre of docs/contracts.md). Its URDF and its
description (``src/graspstudy/assets/hands/barrett_bh8_282/``) are what the trial simulates;
these numbers are the URDF's, typed again so that the tests hold the URDF to them."""

from __future__ import annotations

from functools import lru_cache

import numpy as np

FINGERS = ("f1", "f2", "f3")
SPREAD_JOINTS = ("f1_spread", "f2_spread")
PROXIMAL_JOINTS = tuple(f"{f}_proximal" for f in FINGERS)
DISTAL_JOINTS = tuple(f"{f}_distal" for f in FINGERS)
PROXIMAL_LIMIT = 2.44
DISTAL_LIMIT = 0.84
DISTAL_RATIO = DISTAL_LIMIT / PROXIMAL_LIMIT  # the coupling before TorqueSwitch breakaway
KNUCKLE_OFFSET = 0.05
KNUCKLE_HEIGHT = 0.02
PROXIMAL_LENGTH = 0.07
DISTAL_LENGTH = 0.056


def finger_tip(proximal: float, distal: float) -> np.ndarray:
    """Fingertip (y, z) of finger 3 in the palm frame for the given flexion angles; by
    symmetry fingers 1 and 2 at zero spread mirror it in y."""
    a, b = proximal, proximal + distal
    y = -KNUCKLE_OFFSET + PROXIMAL_LENGTH * np.sin(a) + DISTAL_LENGTH * np.sin(b)
    z = KNUCKLE_HEIGHT + PROXIMAL_LENGTH * np.cos(a) + DISTAL_LENGTH * np.cos(b)
    return np.array([y, z])


@lru_cache(maxsize=1)
def grasp_centre_depth() -> float:
    """Depth in front of the palm of the grasp centre: where the coupled fingertips of
    opposing fingers meet (y = 0) when the hand closes on nothing (docs/contracts.md,
    "Grasp frame")."""
    low, high = 0.0, PROXIMAL_LIMIT / 2
    for _ in range(60):  # bisection on the monotone fingertip y
        mid = (low + high) / 2
        if finger_tip(mid, DISTAL_RATIO * mid)[0] < 0:
            low = mid
        else:
            high = mid
    return float(finger_tip(low, DISTAL_RATIO * low)[1])
