import numpy as np
import pandas as pd
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from graspstudy import make_object
from graspstudy.geometry.descriptors import camera_positions, extract_descriptors, visible_from
from graspstudy.geometry.hypotheses import generate_hypotheses

NOISELESS = {"position_noise": 0.0, "direction_noise_deg": 0.0}


def _distance_to_edges(points, mesh):
    """Distance from each point to the nearest mesh edge segment."""
    a, b = mesh.vertices[mesh.edges_unique[:, 0]], mesh.vertices[mesh.edges_unique[:, 1]]
    ab = b - a
    t = np.clip(((points[:, None] - a) * ab).sum(-1) / (ab * ab).sum(-1), 0, 1)
    closest = a + t[..., None] * ab
    return np.linalg.norm(points[:, None] - closest, axis=-1).min(axis=1)


@pytest.fixture(scope="module")
def paddle():
    return make_object("table_tennis_paddle")


@pytest.fixture(scope="module")
def can():
    obj = make_object("watering_can")
    descriptors = extract_descriptors(obj, seed=1)
    return obj, descriptors, generate_hypotheses(obj, descriptors, n=6000, seed=2)


def test_noiseless_descriptors_lie_on_mesh_edges_along_them(paddle):
    table = extract_descriptors(paddle, seed=0, **NOISELESS)
    points = table[["px", "py", "pz"]].to_numpy()
    assert _distance_to_edges(points, paddle.mesh).max() < 1e-9
    counts = table["source"].value_counts()
    assert set(counts.index) == {"feature", "contour"}
    assert counts["feature"] > 100  # the blade's rims
    assert counts["contour"] > 0  # the handle's rounded-off silhouette


def test_descriptors_come_from_feature_edges_and_occluding_contours(can):
    _, descriptors, _ = can
    counts = descriptors["source"].value_counts()
    assert set(counts.index) == {"feature", "contour"}
    assert counts["feature"] > 100 and counts["contour"] > 100  # rims; the body's silhouette


def test_descriptors_lie_within_the_noise_of_the_contours(paddle):
    sigma = 0.0015
    table = extract_descriptors(paddle, seed=0, position_noise=sigma, direction_noise_deg=3.0)
    points = table[["px", "py", "pz"]].to_numpy()
    distance = _distance_to_edges(points, paddle.mesh)
    assert np.median(distance) < 2.5 * sigma and distance.max() < 6 * sigma
    directions = table[["dx", "dy", "dz"]].to_numpy()
    np.testing.assert_allclose(np.linalg.norm(directions, axis=1), 1.0)


def test_only_segments_a_camera_sees_are_kept():
    box = make_object("box", extents=(0.1, 0.1, 0.1))
    params = {**NOISELESS, "viewpoints": [[0, 35]]}  # one camera, on +x and above
    table = extract_descriptors(box, seed=0, **params)
    points = table[["px", "py", "pz"]].to_numpy()
    camera = camera_positions(box.mesh.bounds.mean(axis=0), [[0, 35]], 0.6)[0]
    assert visible_from(box.mesh, camera, points, 0.002).all()
    # the far bottom edge (x = -0.05, z = -0.05) is behind the box
    hidden = (np.abs(points[:, 0] + 0.05) < 1e-6) & (np.abs(points[:, 2] + 0.05) < 1e-6)
    assert not hidden.any()
    near_top = (np.abs(points[:, 0] - 0.05) < 1e-6) & (np.abs(points[:, 2] - 0.05) < 1e-6)
    assert near_top.sum() >= 10  # the near top edge: 10 cm in 7 mm segments


def test_spheres_have_occluding_contours_only():
    table = extract_descriptors(make_object("sphere", radius=0.05), seed=0)
    assert set(table["source"]) == {"contour"} and len(table) > 30


def test_descriptors_deterministic_per_seed(paddle):
    a, b = extract_descriptors(paddle, seed=3), extract_descriptors(paddle, seed=3)
    pd.testing.assert_frame_equal(a, b)
    assert not a.equals(extract_descriptors(paddle, seed=4))


@pytest.mark.parametrize(
    "params, message",
    [
        ({"segment_lenght": 0.01}, "unknown descriptor parameter 'segment_lenght'"),
        ({"segment_length": 0}, "segment_length must be positive"),
        ({"position_noise": -1}, "position_noise must be >= 0"),
    ],
)
def test_bad_descriptor_parameters(paddle, params, message):
    with pytest.raises(ValueError, match=message):
        extract_descriptors(paddle, **params)


def test_hypotheses_have_unit_canonical_quaternions_and_the_asked_count(can):
    _, _, table = can
    assert len(table) == 6000 and list(table["id"]) == list(range(6000))
    q = table[["qw", "qx", "qy", "qz"]].to_numpy()
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-12)
    assert (q[:, 0] >= 0).all()


def test_hypotheses_sit_on_the_surface_within_the_noise(can):
    obj, _, table = can
    positions = table[["x", "y", "z"]].to_numpy()
    _, distance, _ = trimesh.proximity.closest_point(obj.mesh, positions[::10])
    assert distance.max() < 6 * 0.0015


def test_hypothesis_frames_follow_the_pair(can):
    _, descriptors, table = can
    d = descriptors.set_index("id")
    pa = d.loc[table["descriptor_a"], ["px", "py", "pz"]].to_numpy()
    pb = d.loc[table["descriptor_b"], ["px", "py", "pz"]].to_numpy()
    da = d.loc[table["descriptor_a"], ["dx", "dy", "dz"]].to_numpy()
    db = d.loc[table["descriptor_b"], ["dx", "dy", "dz"]].to_numpy()
    np.testing.assert_allclose(table[["x", "y", "z"]].to_numpy(), pa)  # at the first descriptor
    frames = Rotation.from_quat(
        table[["qw", "qx", "qy", "qz"]].to_numpy(), scalar_first=True
    ).as_matrix()
    x, z = frames[:, :, 0], frames[:, :, 2]
    np.testing.assert_allclose(np.abs((x * da).sum(1)), 1.0, atol=1e-9)  # x along the edge
    offset = (pb - pa) / np.linalg.norm(pb - pa, axis=1, keepdims=True)
    assert np.abs((z * offset).sum(1)).max() < 1e-9  # z normal to the common plane
    residual = np.arcsin(np.abs((z * db).sum(1)))
    np.testing.assert_allclose(residual, table["coplanarity_residual"], atol=1e-9)
    assert table["coplanarity_residual"].max() <= np.radians(10.0) + 1e-12
    distance = np.linalg.norm(pb - pa, axis=1)
    assert distance.min() >= 0.01 and distance.max() <= 0.12


def test_both_approach_sides_are_hypotheses(can):
    _, _, table = can
    z = Rotation.from_quat(
        table[["qw", "qx", "qy", "qz"]].to_numpy(), scalar_first=True
    ).as_matrix()[:, :, 2]
    np.testing.assert_allclose(z[0::2], -z[1::2], atol=1e-12)
    assert set(table["side"]) == {1, -1}
    pairs = table[["descriptor_a", "descriptor_b"]].drop_duplicates()
    assert len(pairs) == 3000


def test_hypotheses_deterministic_per_seed(can):
    obj, descriptors, table = can
    pd.testing.assert_frame_equal(generate_hypotheses(obj, descriptors, n=6000, seed=2), table)
    assert not table.equals(generate_hypotheses(obj, descriptors, n=6000, seed=3))


def test_too_few_pairs_is_a_clear_error():
    sphere = make_object("sphere", radius=0.02)
    table = extract_descriptors(sphere, seed=0)
    with pytest.raises(ValueError, match="co-planar descriptor pairs found of the"):
        generate_hypotheses(sphere, table, n=100000, seed=0)
