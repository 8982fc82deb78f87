"""Data the tests (and the benchmarks) share: random grasp rows, a learnable rule on them,
and paddle-like edge hypotheses.

``paddle_like_hypotheses``: edge grasps around a 15 cm disc rim. Positions lie on the rim
(both faces, 2 mm noise); the approach is either along the disc normal or radial, x along
the rim tangent, 3 degrees of rotation noise. A grasp "succeeds" when it approaches along the
normal away from the handle side: a nonlinear rule in both position and rotation, with the
structure (clusters on a manifold) of real edge hypotheses.
"""

import numpy as np
from scipy.spatial.transform import Rotation


def random_grasps(n, seed=0, spread=1.0):
    """Grasp rows with normal positions and uniformly random unit quaternions (qw >= 0)."""
    rng = np.random.default_rng(seed)
    q = Rotation.random(n, random_state=seed).as_quat(scalar_first=True)
    q[q[:, 0] < 0] *= -1
    return np.column_stack([spread * rng.normal(size=(n, 3)), q])


def smooth_labels(X):
    """A nonlinear but learnable rule on position and rotation, both classes present."""
    score = X[:, 0] + 0.8 * np.sin(2 * X[:, 1]) + 1.5 * (X[:, 3] ** 2 - 0.5)
    return np.where(score > np.median(score), 1, -1)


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
