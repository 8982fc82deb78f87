import numpy as np
import pytest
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


@pytest.fixture
def grasps():
    return random_grasps
