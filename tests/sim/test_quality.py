"""The Ferrari-Canny quality against hand computations and an independent optimisation."""

import numpy as np
import pytest
from scipy.optimize import minimize
from scipy.spatial.transform import Rotation

from graspstudy import make_object, simulate_grasps
from graspstudy.sim import trial as trial_module
from graspstudy.sim.quality import (
    distinct_contacts,
    ferrari_canny,
    hull_ball_radius,
    primitive_wrenches,
    tangent_basis,
)


def test_quality_of_a_cross_polytope_and_a_cube():
    # the 12 points +-e_k: facets x . s = 1 with s in {-1, 1}^6, at 1 / sqrt(6) from 0
    cross = np.vstack([np.eye(6), -np.eye(6)])
    assert hull_ball_radius(cross) == pytest.approx(1 / np.sqrt(6))
    # the cube [-1, 1]^6: facets at distance 1; shifted off the origin: 0.25 left
    cube = np.array(np.meshgrid(*[[-1.0, 1.0]] * 6)).reshape(6, -1).T
    assert hull_ball_radius(cube) == pytest.approx(1.0)
    assert hull_ball_radius(cube + [0.75, 0, 0, 0, 0, 0]) == pytest.approx(0.25)
    assert hull_ball_radius(cube + [1.5, 0, 0, 0, 0, 0]) == 0.0  # origin outside


def test_primitive_wrenches_of_one_contact_by_hand():
    # a contact at (0, 0, 0.1) pushing down (-z), mu = 0.5, 4 edges, size 0.2
    w = primitive_wrenches([[0, 0, 0.1]], [[0, 0, -1]], 0.5, np.zeros(3), 0.2, edges=4)
    assert w.shape == (4, 6)
    np.testing.assert_allclose(w[:, 2], -1.0)  # unit normal component
    np.testing.assert_allclose(np.linalg.norm(w[:, :2], axis=1), 0.5)  # on the cone's rim
    # torque (0, 0, 0.1) x f / 0.2 = (-0.1 f_y, 0.1 f_x, 0) / 0.2
    np.testing.assert_allclose(w[:, 3], -0.5 * w[:, 1], atol=1e-12)
    np.testing.assert_allclose(w[:, 4], 0.5 * w[:, 0], atol=1e-12)
    np.testing.assert_allclose(w[:, 5], 0.0, atol=1e-12)


THREE_FINGERS = np.radians([0, 120, 240])
POINTS = np.column_stack([np.cos(THREE_FINGERS), np.sin(THREE_FINGERS), np.zeros(3)])


def test_three_fingers_at_120_degrees_are_in_force_closure():
    """Three fingers pressing on a unit sphere's equator 120 degrees apart, mu = 0.5, size 1.
    By hand: every primitive wrench's torque about z is mu (sin t) (p x t) . z = mu sin t, so
    the support in the pure-twist direction is mu: epsilon <= 0.5. The epsilon, the radius
    of the ball in the hull, must equal the smallest support over all unit directions,
    found here independently by SLSQP in epigraph form (min s: W u <= s, |u| = 1)."""
    mu = 0.5
    epsilon = ferrari_canny(POINTS, -POINTS, mu, np.zeros(3), 1.0)
    W = primitive_wrenches(POINTS, -POINTS, mu, np.zeros(3), 1.0)
    twist = np.r_[0, 0, 0, 0, 0, 1.0]
    assert (W @ twist).max() == pytest.approx(mu)
    assert 0 < epsilon <= mu
    rng = np.random.default_rng(0)
    best = np.inf
    for _ in range(30):
        u = rng.normal(size=6)
        u /= np.linalg.norm(u)
        result = minimize(
            lambda x: x[6],
            np.r_[u, (W @ u).max()],
            method="SLSQP",
            constraints=[
                {"type": "ineq", "fun": lambda x: x[6] - W @ x[:6]},
                {"type": "eq", "fun": lambda x: x[:6] @ x[:6] - 1},
            ],
            options={"ftol": 1e-12, "maxiter": 500},
        )
        if result.success:
            best = min(best, result.fun)
    assert epsilon == pytest.approx(best, abs=1e-7)


def test_two_antipodal_point_contacts_have_no_force_closure():
    # point contacts cannot resist a torque about the line through them
    points = [[1.0, 0, 0], [-1.0, 0, 0]]
    assert ferrari_canny(points, [[-1.0, 0, 0], [1.0, 0, 0]], 1.0, np.zeros(3), 1.0) == 0.0
    assert ferrari_canny(np.empty((0, 3)), np.empty((0, 3)), 1.0, np.zeros(3), 1.0) == 0.0


def test_a_simulated_firm_grasp_has_a_positive_quality_and_a_miss_none():
    box = make_object("box", extents=[0.05, 0.05, 0.05])
    from_above = Rotation.from_euler("x", np.pi).as_quat(scalar_first=True)
    result = simulate_grasps(box, np.array([[0, 0, 0, *from_above], [0.3, 0, 0, 1, 0, 0, 0]]))
    assert result["outcome"].tolist() == ["held", "no_contact"]
    assert result["ferrari_canny"][0] > 0.05 and result["ferrari_canny"][1] == 0.0
    noisy = simulate_grasps(box, np.array([[0, 0, 0, *from_above]]), execution=1)
    assert np.isnan(noisy["ferrari_canny"][0])  # noisy executions count successes only


def _moved(contacts, rotation, shift):
    points, normals, mu, centre, scale = contacts
    R = rotation.as_matrix()
    return points @ R.T + shift, normals @ R.T, mu, R @ centre + shift, scale


def _assert_frame_invariant(contact_sets, rotations=20, seed=0):
    """epsilon within 1 % (and the closure decision the same) after rigid random motions
    of each contact set with its centre of mass."""
    rng = np.random.default_rng(seed)
    closed = 0
    for contacts in contact_sets:
        epsilon = ferrari_canny(*contacts)
        closed += epsilon > 0
        for rotation in Rotation.random(rotations, random_state=rng):
            moved = ferrari_canny(*_moved(contacts, rotation, rng.normal(size=3)))
            assert (moved > 0) == (epsilon > 0)
            assert moved == pytest.approx(epsilon, rel=0.01)
    return closed


def test_the_tangents_turn_with_the_contacts():
    rng = np.random.default_rng(1)
    points, centre = rng.normal(size=(5, 3)), rng.normal(size=3)
    normals = rng.normal(size=(5, 3))
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    u, v = tangent_basis(points, normals, centre)
    np.testing.assert_allclose(np.sum(u * normals, axis=1), 0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(u, axis=1), 1)
    R = Rotation.random(random_state=rng).as_matrix()
    ru, rv = tangent_basis(points @ R.T + 1.0, normals @ R.T, R @ centre + 1.0)
    np.testing.assert_allclose(ru, u @ R.T, atol=1e-12)
    np.testing.assert_allclose(rv, v @ R.T, atol=1e-12)


def test_repeated_contacts_count_once():
    points = np.array([[0.0, 0, 0], [0, 0, 0], [1, 0, 0]])
    normals = np.array([[0.0, 0, 1], [0, 0, 1], [0, 0, 1]])
    kept, kept_normals, kept_mu = distinct_contacts(points, normals, [0.3, 0.3, 0.6])
    np.testing.assert_array_equal(kept, points[[0, 2]])
    np.testing.assert_array_equal(kept_normals, normals[[0, 2]])
    np.testing.assert_array_equal(kept_mu, [0.3, 0.6])  # each contact keeps its friction
    # the same point with another normal is another contact (two faces meeting there)
    assert len(distinct_contacts(points[:2], [[0, 0, 1.0], [1.0, 0, 0]], 0.5)[0]) == 2


def test_each_contact_has_its_own_friction_a_palm_contact_the_palms():
    """A two-finger pinch against the palm (pads mu 0.65, the palm 0.4): every cone with the
    smaller coefficient lies inside the larger one's (n is the mean of a cone's edges), so
    the palm's own friction gives an epsilon between all-palm and all-pad, and the
    coefficient goes with its contact."""
    pinch = np.array([[0.02, 0.0, 0.0], [-0.02, 0.0, 0.0], [0.0, -0.03, 0.0]])
    normals = np.array([[-1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0]])
    centre, scale = np.array([0.0, 0.0, 0.005]), 0.05
    pad, palm = 0.65, 0.4
    epsilon = lambda mu: ferrari_canny(pinch, normals, mu, centre, scale)  # noqa: E731
    mixed = epsilon([pad, pad, palm])
    assert epsilon(palm) < mixed < epsilon(pad)
    assert epsilon([pad, pad, pad]) == epsilon(pad)
    assert epsilon([palm, pad, pad]) != pytest.approx(mixed)  # not the palm's coefficient
    with pytest.raises(ValueError, match="one per contact"):
        epsilon([pad, palm])


def test_quality_does_not_depend_on_the_frame_of_synthetic_contacts():
    """Sets whose world-axis pyramids gave frame-dependent epsilons: three fingers 120
    degrees apart, a two-finger pinch against the palm (2 + 1), and random contacts on a
    sphere about an off-centre centre of mass."""
    rng = np.random.default_rng(2)
    pinch = np.array([[0.02, 0.0, 0.0], [-0.02, 0.0, 0.0], [0.0, -0.03, 0.0]])
    pinch_normals = np.array([[-1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0]])
    sets = [
        (POINTS, -POINTS, 0.5, np.zeros(3), 1.0),
        (pinch, pinch_normals, 0.5, np.array([0.0, 0.0, 0.005]), 0.05),
    ]
    for _ in range(8):
        on_sphere = rng.normal(size=(int(rng.integers(3, 7)), 3))
        on_sphere /= np.linalg.norm(on_sphere, axis=1, keepdims=True)
        sets.append((on_sphere, -on_sphere, 0.4, rng.normal(scale=0.2, size=3), 1.2))
    assert _assert_frame_invariant(sets) >= 5  # most of them close, so both cases are held


def test_quality_does_not_depend_on_the_frame_of_simulated_contacts(monkeypatch):
    """The contact sets of simulated grasps at the end of closing (PhysX's points, repeats
    included), moved rigidly."""
    contact_sets = []

    def capture(points, normals, mu, centre, scale):
        assert np.shape(mu) == (len(points),)  # the engine's friction, contact by contact
        contact_sets.append((np.array(points), np.array(normals), mu, np.array(centre), scale))
        return ferrari_canny(points, normals, mu, centre, scale)

    monkeypatch.setattr(trial_module, "ferrari_canny", capture)
    box = make_object("box", extents=[0.05, 0.05, 0.05])
    poses = [
        [0, 0, 0, *Rotation.from_euler("xz", [np.pi, angle]).as_quat(scalar_first=True)]
        for angle in (0.0, 0.3, 0.7, 1.2)
    ]
    simulate_grasps(box, np.array(poses))
    assert len(contact_sets) == 4
    assert _assert_frame_invariant(contact_sets, rotations=10) >= 1


def test_quality_agreement_counts_the_disagreements():
    import pandas as pd

    from graspstudy.analysis.grasp_quality import quality_agreement

    labels = pd.DataFrame(
        {
            "outcome": ["held", "held", "held", "dropped", "dropped", "no_contact"],
            "success": [True, True, True, False, False, False],
            "ferrari_canny": [0.0, 0.2, 0.4, 0.35, 0.0, 0.0],
        }
    )
    row = quality_agreement(labels, "toy")
    assert row["held_without_closure"] == pytest.approx(1 / 3)
    assert row["large_quality"] == pytest.approx(0.3)  # median of the closed held: 0.2, 0.4
    assert row["dropped_with_closure"] == pytest.approx(0.5)
    assert row["dropped_with_large_quality"] == pytest.approx(0.5)  # 0.35 >= 0.3
    # AUC over the touched grasps (5): positives 0, .2, .4 against negatives .35, 0:
    # pairs won (ties 1/2): 0 vs .35 lost, 0 vs 0 half, .2 vs .35 lost, .2 vs 0 won,
    # .4 won twice -> 3.5 of 6
    assert row["auc_touched"] == pytest.approx(3.5 / 6)
    assert row["touched"] == 5 and row["held"] == 3
