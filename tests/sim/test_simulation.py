"""Physical sanity cases a fake oracle cannot pass, determinism, and recordings."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from graspstudy import make_object, simulate_grasps
from graspstudy.sim.trial import OUTCOMES, RESULT_COLUMNS, check_sim_params

FROM_BELOW = [1.0, 0.0, 0.0, 0.0]  # approach +z: the hand comes up from below


def _grasp(position, quaternion=FROM_BELOW):
    return np.array([*position, *quaternion])


@pytest.fixture(scope="module")
def box():
    return make_object("box", extents=(0.05, 0.05, 0.05))


def test_a_centred_enveloping_grasp_on_a_small_box_holds(box):
    from_above = Rotation.from_euler("x", np.pi).as_quat(scalar_first=True)
    result = simulate_grasps(box, [_grasp([0, 0, 0]), _grasp([0, 0, 0], from_above)])
    assert list(result.columns) == list(RESULT_COLUMNS)
    assert result["success"].all() and (result["outcome"] == "held").all()
    assert (result["contact_links"] >= 2).all()
    assert (result["displacement"] < 0.01).all()


def test_a_grasp_30_cm_away_touches_nothing(box):
    result = simulate_grasps(box, [_grasp([0.3, 0, 0])])
    assert result["outcome"].item() == "no_contact" and not result["success"].item()


def test_a_hand_placed_inside_the_object_fails(box):
    inside = make_object("box", extents=(0.3, 0.3, 0.3))
    result = simulate_grasps(inside, [_grasp([0, 0, 0])])
    assert result["outcome"].item() == "collision_at_pregrasp"


def test_a_heavy_slippery_object_slips_out():
    heavy = make_object("box", extents=(0.05, 0.05, 0.05), density=8000.0, friction=0.05)
    result = simulate_grasps(heavy, [_grasp([0, 0, 0])])
    assert result["outcome"].item() in ("slipped", "dropped")


def test_an_object_resting_on_an_upturned_hand_is_dropped():
    # a 14 cm ball on the hand held up from below: the fingers touch it but cannot close
    # around it, so it falls off once gravity turns with the hand
    from graspstudy.sim.scene import configure_physx
    from graspstudy.sim.trial import GraspTrial

    ball = make_object("sphere", radius=0.07)
    params = check_sim_params({})
    configure_physx(params)
    trial = GraspTrial(ball, _grasp([0, 0, -0.05]), params, np.random.default_rng(0))
    result = trial.run()
    assert result["outcome"] == "dropped"
    assert trial.trace.after_close  # it was touched: not a grasp that missed
    assert simulate_grasps(ball, [_grasp([0, 0, -0.05])])["outcome"].item() == "dropped"


def test_a_collision_at_pregrasp_recording_still_shows_the_object_and_the_hand(tmp_path):
    from rerun.chunk import RrdReader

    inside = make_object("box", extents=(0.3, 0.3, 0.3))
    result = simulate_grasps(inside, [_grasp([0, 0, 0])], record_dir=tmp_path, ids=[3])
    assert result["outcome"].item() == "collision_at_pregrasp"
    chunks = {c.entity_path: c for c in RrdReader(tmp_path / "3.rrd").stream().to_chunks()}
    pose = chunks["/object"].to_record_batch()
    np.testing.assert_allclose(
        pose.column("Transform3D:translation").to_pylist()[0][0], [0, 0, 0], atol=1e-6
    )  # the object in its own frame
    palm = chunks["/hand/transforms"].to_record_batch()
    assert palm.column("Transform3D:child_frame").to_pylist()[0] == ["palm"]
    outcome = chunks["/outcome"].to_record_batch().column("TextDocument:text").to_pylist()
    assert "collision_at_pregrasp" in outcome[0][0] and "n/a" in outcome[0][0]


def test_the_outcome_panel_rounds_to_each_unit():
    from graspstudy.sim.recording import outcome_markdown

    text = outcome_markdown(
        {
            "success": True,
            "outcome": "held",
            "displacement": 0.0123456,
            "rotation": 0.1234567,
            "contact_links": 3,
            "time_held": 2.2500000000000657,
        }
    )
    assert "**displacement**: 12.3 mm" in text and "**time_held**: 2.25 s" in text
    assert "**rotation**: 0.123 rad (7.1 deg)" in text and "2.2500000" not in text


def test_labels_are_deterministic_and_independent_of_batching(box):
    poses = np.array([_grasp([0, 0, 0]), _grasp([0.01, 0.005, 0.0]), _grasp([0.02, 0, 0.01])])
    together = simulate_grasps(box, poses, seed=3)
    again = simulate_grasps(box, poses, seed=3)
    alone = simulate_grasps(box, poses[1:2], seed=3, ids=[1])
    assert together.equals(again)
    assert together.iloc[[1]].reset_index(drop=True).equals(alone)
    assert set(together["outcome"]) <= set(OUTCOMES)


def test_bad_simulation_parameters_are_refused():
    with pytest.raises(ValueError, match="unknown simulation parameter 'spred'"):
        check_sim_params({"spred": 1.0})
    with pytest.raises(ValueError, match="spread must be in"):
        check_sim_params({"spread": 4.0})
    with pytest.raises(ValueError, match="timestep must be positive"):
        check_sim_params({"timestep": -1})


def test_an_exploding_simulation_is_labeled_not_raised(box):
    result = simulate_grasps(box, [_grasp([0, 0, 0])], max_speed=1e-6, timestep=1 / 240)
    assert result["outcome"].item() == "sim_unstable"


def test_a_recording_verifies_and_holds_the_expected_entities(box, tmp_path):
    simulate_grasps(box, [_grasp([0, 0, 0])], record_dir=tmp_path, ids=[7])
    path = tmp_path / "7.rrd"
    rerun = Path(sys.executable).parent / "rerun"
    subprocess.run([str(rerun), "rrd", "verify", str(path)], check=True, capture_output=True)
    printed = subprocess.run(
        [str(rerun), "rrd", "print", str(path)], check=True, capture_output=True, text=True
    ).stdout
    for entity in (
        "/object/mesh",
        "/hand/transforms",
        "/contacts",
        "/phase",
        "/outcome",
        "visual_geometries/palm",
        "/viewport",
    ):
        assert entity in printed
    assert "collision_geometries" not in printed  # the same shapes as the visual ones
    assert "make_default: true" in printed  # the blueprint is the application's default


def test_recording_many_grasps_leaves_no_threads_behind(box, tmp_path):
    import threading

    def threads():
        return len(list(Path(f"/proc/{os.getpid()}/task").iterdir()))

    simulate_grasps(box, [_grasp([0, 0, 0.3])], record_dir=tmp_path)  # one-off set-up
    before = threads()
    simulate_grasps(box, [_grasp([0, 0, 0.3])] * 10, record_dir=tmp_path)
    assert threads() <= before + 1, threading.enumerate()


def test_recorded_finger_joint_transforms_are_the_simulated_link_poses(box, tmp_path):
    """Recordings keep joint values and let rerun's URDF kinematics place the links: the
    transforms in the file are the link poses the simulation had."""
    from rerun.chunk import RrdReader

    from graspstudy.sim.recording import GraspRecorder, _hand_tree
    from graspstudy.sim.scene import configure_physx
    from graspstudy.sim.trial import GraspTrial

    params = check_sim_params({})
    configure_physx(params)
    trial = GraspTrial(box, _grasp([0, 0, 0]), params, np.random.default_rng(0), record=True)
    trial._step()
    trial._approach()
    trial._close()
    trial.record_frame()  # the last frame is the state below
    result = {
        "success": True,
        "outcome": "held",
        "displacement": 0.0,
        "rotation": 0.0,
        "contact_links": 3,
        "time_held": 0.0,
    }
    GraspRecorder(box).write(trial.trace, result, tmp_path / "g.rrd", "box-g")
    chunks = RrdReader(tmp_path / "g.rrd").stream().to_chunks()
    batch = next(c for c in chunks if c.entity_path == "/hand/transforms").to_record_batch()
    last = {}  # child frame -> its last recorded (translation, xyzw)
    for child, translation, xyzw in zip(
        batch.column("Transform3D:child_frame").to_pylist(),
        batch.column("Transform3D:translation").to_pylist(),
        batch.column("Transform3D:quaternion").to_pylist(),
    ):
        last[child[0]] = np.asarray(translation[0]), np.asarray(xyzw[0])
    names = trial.trace.finger_joint_names
    assert len(last) == len(names) + 1  # and the palm
    links = trial.scene.links
    for name in names:
        joint = _hand_tree().get_joint_by_name(name)
        translation, xyzw = last[joint.child_link]
        simulated = links[joint.parent_link].entity_pose.inv() * links[joint.child_link].entity_pose
        np.testing.assert_allclose(translation, simulated.p, atol=1e-5)
        assert abs(abs(xyzw @ np.r_[simulated.q[1:], simulated.q[0]]) - 1) < 1e-6
