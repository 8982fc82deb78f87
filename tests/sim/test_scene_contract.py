"""Both engines' scenes keep the contract the trial runs against (graspstudy.sim.scene)."""

import numpy as np
import pytest
from barrett_numbers import DISTAL_JOINTS, PROXIMAL_JOINTS, SPREAD_JOINTS
from scipy.spatial.transform import Rotation

from graspstudy import make_object
from graspstudy.sim.engines import ENGINES, configure_engine, open_scene
from graspstudy.sim.hand import WRIST_JOINTS
from graspstudy.sim.trial import check_sim_params

JOINTS = set(WRIST_JOINTS + SPREAD_JOINTS + PROXIMAL_JOINTS + DISTAL_JOINTS)
TURNED = Rotation.from_euler("xyz", [0.3, -0.2, 0.5]).as_quat(scalar_first=True)


@pytest.fixture(params=list(ENGINES))
def params(request):
    p = check_sim_params({"engine": request.param})
    configure_engine(p)
    return p


@pytest.fixture(scope="module")
def box():
    return make_object("box", extents=(0.05, 0.05, 0.05))


def test_a_new_scene_has_the_hand_backed_off_at_the_grasp_pose_and_touches_nothing(box, params):
    pose = np.array([0.3, 0.1, -0.2, *TURNED])
    scene = open_scene(box, pose, params)
    assert set(scene.index) == JOINTS and len(scene.qpos()) == len(JOINTS)
    assert set(scene.finger_joint_names) == JOINTS - set(WRIST_JOINTS)
    rotation = Rotation.from_quat(TURNED, scalar_first=True).as_matrix()
    np.testing.assert_allclose(scene.grasp_rotation, rotation, atol=1e-6)
    np.testing.assert_allclose(scene.hand_rotation(), rotation, atol=1e-5)
    # the palm sits grasp_depth behind the tool frame, itself pregrasp_distance behind the pose
    palm = scene.link_pose("palm")
    behind = params["hand"].grasp_depth + params["hand"].pregrasp_distance
    np.testing.assert_allclose(palm[:3], pose[:3] - behind * rotation[:, 2], atol=1e-5)
    assert not scene.touching() and scene.contacts() == (frozenset(), [])
    np.testing.assert_allclose(
        scene.gravity_force, [0, 0, -box.mass * params["gravity"]], rtol=1e-6
    )
    palm_row, joints, obj, contacts = scene.frame()
    assert len(palm_row) == 7 and len(joints) == len(scene.finger_joint_names)
    np.testing.assert_allclose(obj, [0, 0, 0, 1, 0, 0, 0], atol=1e-6)
    assert contacts.shape == (0, 3)


def test_driving_the_wrist_moves_the_hand_and_the_held_object_stays(box, params):
    scene = open_scene(box, np.array([0.3, 0, 0, 1, 0, 0, 0]), params)
    z = scene.index["wrist_z"]
    start = scene.link_pose("palm")[2]
    set_z = scene.target_setters(["wrist_z"])[0]
    set_z(0.0)
    for _ in range(round(0.5 / scene.dt)):
        scene.step(gravity=scene.gravity_force)  # still held: its weight moves nothing
    assert scene.qpos()[z] == pytest.approx(0.0, abs=2e-3)
    assert scene.link_pose("palm")[2] - start == pytest.approx(
        params["hand"].pregrasp_distance, abs=2e-3
    )
    assert scene.time == pytest.approx(scene.step_count * scene.dt)
    reference = scene.relative_object_pose()
    np.testing.assert_allclose(scene.frame()[2], [0, 0, 0, 1, 0, 0, 0], atol=1e-6)
    assert scene.object_motion(reference) == pytest.approx((0.0, 0.0), abs=1e-6)


def test_a_released_object_falls_and_its_motion_relative_to_the_hand_is_measured(box, params):
    scene = open_scene(box, np.array([0.3, 0, 0, 1, 0, 0, 0]), params)
    reference = scene.relative_object_pose()
    scene.release()
    seconds = 0.2
    for _ in range(round(seconds / scene.dt)):
        scene.step(gravity=scene.gravity_force)
    fallen = 0.5 * params["gravity"] * seconds**2
    assert -scene.frame()[2][2] == pytest.approx(fallen, rel=0.05)
    displacement, rotation = scene.object_motion(reference)
    assert displacement == pytest.approx(fallen, rel=0.05) and rotation < 1e-3


def test_closing_on_the_box_senses_the_fingers_pushing_into_it(box, params):
    scene = open_scene(box, np.array([0, 0, 0, 1, 0, 0, 0]), params)
    scene.target[scene.index["wrist_z"]] = 0.0
    scene.apply_targets(["wrist_z"])
    for _ in range(round(0.5 / scene.dt)):
        scene.step()
    assert not scene.touching()  # the open hand around the box, the box between the fingers
    for name in PROXIMAL_JOINTS + DISTAL_JOINTS:
        scene.target[scene.index[name]] = 2.44 if name in PROXIMAL_JOINTS else 0.84
    scene.apply_targets(PROXIMAL_JOINTS + DISTAL_JOINTS)
    for _ in range(round(0.8 / scene.dt)):
        scene.step()
    parts, points = scene.contacts()
    assert {"f1", "f2", "f3"} <= parts and len(points) >= 3
    assert {scene.links["f3_proximal_link"], scene.links["f3_distal_link"]} & {
        link for link, _ in scene.object_contacts()
    }
    points, normals, friction = scene.contact_forces()
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1, atol=1e-5)
    # each finger pushes the box towards its centre: the normal points from the point inwards
    assert np.all(np.einsum("ij,ij->i", normals, -points) > 0)
    # the pads' friction with the box's, as the engine applies it (the mean of the two)
    np.testing.assert_allclose(friction, (params["finger_friction"] + box.friction) / 2, 1e-6)
    # a stalled finger's limit narrowed: it cannot be pushed open past it
    name = PROXIMAL_JOINTS[0]
    value = float(scene.qpos()[scene.index[name]])
    scene.set_joint_limits(name, value, 2.44)
    scene.target[scene.index[name]] = 0.0
    scene.apply_targets([name])
    for _ in range(round(0.3 / scene.dt)):
        scene.step()
    assert scene.qpos()[scene.index[name]] > value - 0.02


def test_the_palm_pressing_on_a_peg_has_the_palms_friction(params):
    """A 1 cm peg whose end the palm presses between the knuckles (which stand proud of the
    palm and carry the pads' material in PhysX): its contacts have the palm's friction."""
    peg = make_object("box", extents=(0.01, 0.01, 0.05))
    # the palm stops 2 mm inside the peg's near end (grasp_depth behind the tool frame)
    depth = params["hand"].grasp_depth - 0.025 + 0.002
    scene = open_scene(peg, np.array([0, -0.015, depth, 1, 0, 0, 0]), params)
    scene.target[scene.index["wrist_z"]] = 0.0
    scene.apply_targets(["wrist_z"])
    for _ in range(round(0.5 / scene.dt)):
        scene.step()
    assert {scene.part_of[link] for link, _ in scene.object_contacts()} == {"palm"}
    assert {scene.links["palm"]} == {link for link, _ in scene.object_contacts()}
    points, _, friction = scene.contact_forces()
    # the palm: PhysX's default material (0.3), and MuJoCo's palm as SAPIEN's
    assert len(points) >= 3
    np.testing.assert_allclose(friction, (0.3 + peg.friction) / 2, rtol=1e-6)


def test_the_schemas_engines_are_the_registrys():
    from pathlib import Path

    import yaml

    schema = Path(__file__).parents[2] / "workflow" / "schemas" / "config.schema.yaml"
    node = yaml.safe_load(schema.read_text())["properties"]["engines"]["properties"]["second"]
    assert node["enum"] == [*ENGINES, None]


def test_a_registered_engine_runs_the_trial_with_no_other_file_edited(box, monkeypatch):
    from graspstudy import simulate_grasps
    from graspstudy.sim import engines
    from graspstudy.sim.sapien_scene import SapienScene, configure_physx

    opened = []

    class CountedScene(SapienScene):  # a toy engine: SAPIEN's scene, counted
        def __init__(self, *args):
            opened.append(1)
            super().__init__(*args)

    toy = engines.EngineSpec("counted", CountedScene, configure_physx, lambda p: p["timestep"])
    registry = dict(ENGINES)  # a test-only registry
    engines.register_engine(toy, registry)
    monkeypatch.setattr(engines, "ENGINES", registry)
    poses = [[0, 0, 0, 1.0, 0, 0, 0], [0.3, 0, 0, 1.0, 0, 0, 0]]
    counted = simulate_grasps(box, poses, engine="counted")
    assert len(opened) == 2
    assert counted.equals(simulate_grasps(box, poses, engine="sapien"))
    with pytest.raises(ValueError, match="simulation.engine must be one of .*'counted'.*, got 'x'"):
        check_sim_params({"engine": "x"})


def test_a_frames_contact_points_are_in_one_order_whatever_the_engine_reports(box, params):
    from graspstudy.sim.scene import frame_points
    from graspstudy.sim.trial import GraspTrial

    points = np.random.default_rng(0).normal(size=(6, 3))
    assert frame_points(points).tobytes() == frame_points(points[::-1]).tobytes()
    pose, rng = np.array([0, 0, 0, 1.0, 0, 0, 0]), np.random.default_rng(0)
    trial = GraspTrial(box, pose, params, rng, record=True)
    trial.run()
    touching = [c for c in trial.trace.contacts if len(c) > 1]
    assert touching  # the hand closed on the box
    for c in touching:
        assert c.dtype == np.float32 and (c == frame_points(c)).all()
