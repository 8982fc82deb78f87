import dataclasses

import numpy as np
import pytest
from helpers import random_grasps

from graspstudy import ProjectedGram, bandwidths, joint_kernel, rotation_distance
from graspstudy.learn.kernels import BANDWIDTH_SUBSAMPLE


@pytest.mark.parametrize("rotation", ["geodesic", "chordal"])
def test_kernel_symmetric_with_unit_diagonal(rotation):
    X = random_grasps(80)
    K = joint_kernel(X, X, 0.7, 0.4, rotation)
    np.testing.assert_allclose(K, K.T, atol=1e-15)
    np.testing.assert_allclose(np.diag(K), 1.0, atol=1e-12)
    assert ((K > 0) & (K <= 1 + 1e-12)).all()


@pytest.mark.parametrize("rotation", ["geodesic", "chordal"])
def test_kernel_invariant_to_quaternion_sign(rotation):
    A, B = random_grasps(30, 1), random_grasps(40, 2)
    flipped_A, flipped_B = A.copy(), B.copy()
    flipped_A[:, 3:] *= -1
    flipped_B[::2, 3:] *= -1
    K = joint_kernel(A, B, 0.5, 0.3, rotation)
    np.testing.assert_allclose(joint_kernel(flipped_A, B, 0.5, 0.3, rotation), K, atol=1e-14)
    np.testing.assert_allclose(joint_kernel(A, flipped_B, 0.5, 0.3, rotation), K, atol=1e-14)


def test_rotation_distance_is_the_smaller_angle():
    A, B = random_grasps(200, 3), random_grasps(150, 4)
    f = rotation_distance(A, B)
    assert f.min() >= 0 and f.max() <= np.pi / 2 + 1e-12
    # the angle between r_a and r_b or -r_b, whichever is smaller (the paper's f)
    dots = np.clip(A[:, 3:] @ B[:, 3:].T, -1, 1)
    np.testing.assert_allclose(f, np.minimum(np.arccos(dots), np.arccos(-dots)), atol=1e-7)
    np.testing.assert_allclose(np.diag(rotation_distance(A, A)), 0, atol=1e-7)


def test_rotation_distance_of_a_known_rotation():
    identity = np.array([[0, 0, 0, 1, 0, 0, 0.0]])
    half = 0.6  # rotation of 2 * 0.6 rad about z: the rotation angle is 1.2 rad, f is half of it
    about_z = np.array([[0, 0, 0, np.cos(half), 0, 0, np.sin(half)]])
    assert rotation_distance(identity, about_z)[0, 0] == pytest.approx(half)


def _rotation_only(n, seed):
    X = random_grasps(n, seed)
    X[:, :3] = 0  # positions identical: the kernel is its rotation part alone
    return X


def test_chordal_kernel_is_positive_semidefinite():
    X = _rotation_only(400, 5)
    for sigma_r in (0.15, 0.4, 1.0):
        K = joint_kernel(X, X, 1.0, sigma_r, "chordal")
        assert np.linalg.eigvalsh(K).min() > -1e-10 * len(X)


def test_geodesic_kernel_is_indefinite_and_the_projection_handles_it():
    X = _rotation_only(400, 6)
    K = joint_kernel(X, X, 1.0, 1.0, "geodesic")
    assert np.linalg.eigvalsh(K).min() < -0.1  # measured: far from round-off
    gram = ProjectedGram.compute(X, 1.0, 1.0, "geodesic")
    assert gram.negative_mass > 0.1
    assert gram.negative_mass_fraction == pytest.approx(gram.negative_mass / len(X))
    scale = np.linalg.eigvalsh(gram.matrix).max()
    assert np.linalg.eigvalsh(gram.matrix).min() > -1e-10 * scale
    block = np.random.default_rng(0).choice(len(X), 120, replace=False)
    assert np.linalg.eigvalsh(gram.block(block)).min() > -1e-10 * scale
    # the projection is the nearest PSD matrix: it keeps the positive part exactly
    W, V = np.linalg.eigh(K)
    np.testing.assert_allclose(gram.matrix, (V * np.maximum(W, 0)) @ V.T, atol=1e-9)


def test_projection_leaves_a_psd_kernel_unchanged():
    X = random_grasps(150, 7)
    K = joint_kernel(X, X, 0.8, 0.3, "chordal")
    gram = ProjectedGram.compute(X, 0.8, 0.3, "chordal")
    assert gram.negative_mass < 1e-9
    np.testing.assert_allclose(gram.matrix, K, atol=1e-8)


def test_gram_save_load_roundtrip(tmp_path):
    X = random_grasps(60, 8)
    gram = ProjectedGram.compute(X, 0.8, 0.3)
    gram.save(tmp_path / "gram.npz")
    loaded = ProjectedGram.load(tmp_path / "gram.npz")
    np.testing.assert_array_equal(loaded.matrix, gram.matrix)
    assert (loaded.sigma_s, loaded.sigma_r, loaded.rotation, loaded.rank) == (
        gram.sigma_s,
        gram.sigma_r,
        gram.rotation,
        gram.rank,
    )
    assert list(tmp_path.iterdir()) == [tmp_path / "gram.npz"]  # no temporary left behind


@pytest.mark.parametrize("rotation", ["geodesic", "chordal"])
def test_bandwidths_are_stds_of_pairwise_distances(rotation):
    X = random_grasps(50, 9)
    sigma_s, sigma_r = bandwidths(X, rotation)
    a, b = np.triu_indices(len(X), 1)
    positions = np.linalg.norm(X[a, :3] - X[b, :3], axis=1)
    angles = np.array([rotation_distance(X[i : i + 1], X[j : j + 1])[0, 0] for i, j in zip(a, b)])
    expected_r = angles if rotation == "geodesic" else np.sin(angles)
    assert sigma_s == pytest.approx(positions.std(), rel=1e-10)
    assert sigma_r == pytest.approx(expected_r.std(), rel=1e-6)


def test_bandwidths_of_large_sets_use_a_fixed_subsample():
    X = random_grasps(BANDWIDTH_SUBSAMPLE + 500, 10)
    assert bandwidths(X) == bandwidths(X.copy())
    sigma_s, _ = bandwidths(X)
    assert sigma_s == pytest.approx(np.sqrt(6) * np.sqrt(1 - 8 / (3 * np.pi)) * 1.0, rel=0.05)


def test_blocks_grown_step_by_step_equal_the_gathered_ones():
    X = random_grasps(80, seed=3)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    rng = np.random.default_rng(0)
    order = rng.permutation(80)
    test = order[60:]
    for n in range(10, 30):  # an active-learning curve: one more training point per step
        train = order[:n]
        for rows, cols, dtype in (
            (train, None, np.float64),
            (train, None, np.float32),
            (test, train, np.float64),
        ):
            block = gram.block(rows, cols, dtype)
            expected = gram.matrix[np.ix_(rows, train)].astype(dtype)
            np.testing.assert_array_equal(block, expected)
            assert block.dtype == dtype and not block.flags.writeable
    shuffled = rng.permutation(order[:30])  # not an extension: gathered anew
    np.testing.assert_array_equal(gram.block(shuffled), gram.matrix[np.ix_(shuffled, shuffled)])


def test_tall_blocks_of_a_symmetric_matrix_are_gathered_exactly():
    from graspstudy.learn.kernels import gather

    X = random_grasps(900, seed=4)
    gram = ProjectedGram.compute(X, *bandwidths(X), head_size=10)
    assert np.array_equal(gram.matrix, gram.matrix.T)  # the projection keeps it symmetric
    rng = np.random.default_rng(1)
    rows, cols = rng.permutation(900)[:700], rng.permutation(900)[:40]
    expected = gram.matrix[np.ix_(rows, cols)]
    np.testing.assert_array_equal(gather(gram.matrix, rows, cols, symmetric=True), expected)
    np.testing.assert_array_equal(gram.block(rows, cols), expected)
    grown = gram.block(rows, np.append(cols, 5))  # one more column: read as a row
    np.testing.assert_array_equal(grown, gram.matrix[np.ix_(rows, np.append(cols, 5))])
    # a matrix that is not symmetric is gathered element by element: read by its columns,
    # the block would be another one
    asymmetric = dataclasses.replace(gram, matrix=gram.matrix + np.triu(np.full((900, 900), 1e-3)))
    expected = asymmetric.matrix[np.ix_(rows, cols)]
    assert not np.array_equal(gather(asymmetric.matrix, rows, cols, symmetric=True), expected)
    np.testing.assert_array_equal(asymmetric.block(rows, cols), expected)


def test_the_two_hop_gram_is_one_kernel_step_to_every_point_and_one_on():
    X = random_grasps(120, 3)
    gram = ProjectedGram.compute(X, *bandwidths(X), head_size=None)
    two_hop = gram.two_hop()
    n = len(X)
    i, j = 4, 77
    expected = sum(gram.matrix[i, h] * gram.matrix[h, j] for h in range(n)) / n
    assert two_hop.block([i], [j])[0, 0] == pytest.approx(expected, rel=1e-10)
    # its eigenpairs are the Gram's, squared over n, largest first: the Newton preconditioner
    V, w = two_hop.head_vectors, two_hop.head_values
    np.testing.assert_allclose(two_hop.matrix @ V[:, :5], V[:, :5] * w[:5], atol=1e-10)
    assert np.all(np.diff(w) <= 0) and np.min(np.linalg.eigvalsh(two_hop.matrix)) > -1e-10
    # smoother than the kernel it hops: each point's own value is a smaller share of its row
    assert np.mean(np.diag(two_hop.matrix) / two_hop.matrix.sum(axis=1)) < np.mean(
        np.diag(gram.matrix) / gram.matrix.sum(axis=1)
    )
