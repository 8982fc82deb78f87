"""Paddle-like grasp hypotheses for tests and benchmarks of the learning core: edge grasps
around a 15 cm disc rim.

Positions lie on the rim (both faces, 2 mm noise); the approach is either along the disc
normal or radial, x along the rim tangent, 3 degrees of rotation noise. A grasp "succeeds"
when it approaches along the normal away from the handle side: a nonlinear rule in both
position and rotation, with the structure (clusters on a manifold) of real edge hypotheses.
"""

import numpy as np
from scipy.spatial.transform import Rotation


def paddle_like_hypotheses(n, seed=0):
    rng = np.random.default_rng(seed)
    t = rng.uniform(0, 2 * np.pi, n)
    positions = np.column_stack(
        [0.075 * np.cos(t), 0.075 * np.sin(t), rng.choice([-0.005, 0.005], n)]
    ) + rng.normal(0, 0.002, (n, 3))
    x = np.column_stack([-np.sin(t), np.cos(t), np.zeros(n)])
    normal = rng.random(n) < 0.5
    flip = rng.choice([-1.0, 1.0], n)[:, None]
    z = np.where(
        normal[:, None],
        [0.0, 0.0, 1.0] * flip,
        np.column_stack([np.cos(t), np.sin(t), np.zeros(n)]) * flip,
    )
    frames = np.stack([x, np.cross(z, x), z], axis=2)
    q = Rotation.from_matrix(frames) * Rotation.from_rotvec(rng.normal(0, 0.05, (n, 3)))
    q = q.as_quat(scalar_first=True)
    q[q[:, 0] < 0] *= -1
    success = normal & (np.abs(t - np.pi) > 0.6)
    return np.column_stack([positions, q]), np.where(success, 1, -1)
