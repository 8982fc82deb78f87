"""Physical sanity cases a fake oracle cannot pass, determinism, and recordings: each in
both engines, with the same expected outcomes."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from graspstudy import make_object, simulate_grasps
from graspstudy.sim.engines import ENGINES, configure_engine
from graspstudy.sim.hand import built_in_hands
from graspstudy.sim.trial import OUTCOMES, RESULT_COLUMNS, GraspTrial, check_sim_params

FROM_BELOW = [1.0, 0.0, 0.0, 0.0]  # approach +z: the hand comes up from below


def _grasp(position, quaternion=FROM_BELOW):
    return np.array([*position, *quaternion])


@pytest.fixture(scope="module")
def box():
    return make_object("box", extents=(0.05, 0.05, 0.05))


@pytest.fixture(params=list(ENGINES))
def engine(request):
    return request.param


def _trial(obj, pose, engine, record=False, **params):
    params = check_sim_params({"engine": engine, **params})
    configure_engine(params)
    return GraspTrial(obj, pose, params, np.random.default_rng(0), record=record)


def test_a_centred_enveloping_grasp_on_a_small_box_holds(box, engine):
    from_above = Rotation.from_euler("x", np.pi).as_quat(scalar_first=True)
    result = simulate_grasps(box, [_grasp([0, 0, 0]), _grasp([0, 0, 0], from_above)], engine=engine)
    assert list(result.columns) == list(RESULT_COLUMNS)
    assert result["success"].all() and (result["outcome"] == "held").all()
    assert (result["contact_links"] >= 2).all()
    assert (result["displacement"] < 0.01).all()


def test_a_grasp_30_cm_away_touches_nothing(box, engine):
    result = simulate_grasps(box, [_grasp([0.3, 0, 0])], engine=engine)
    assert result["outcome"].item() == "no_contact" and not result["success"].item()


def test_a_hand_placed_inside_the_object_fails(engine):
    inside = make_object("box", extents=(0.3, 0.3, 0.3))
    result = simulate_grasps(inside, [_grasp([0, 0, 0])], engine=engine)
    assert result["outcome"].item() == "collision_at_pregrasp"


def test_a_heavy_slippery_object_slips_out(engine):
    heavy = make_object("box", extents=(0.05, 0.05, 0.05), density=8000.0, friction=0.05)
    result = simulate_grasps(heavy, [_grasp([0, 0, 0])], engine=engine)
    assert result["outcome"].item() in ("slipped", "dropped")


def test_a_success_only_trial_stops_once_the_grasp_fails_with_the_same_success(box, engine):
    # the robust labels count successes only: a grasp that moved too far in the shake fails
    # whatever the hold test does, so the trial stops there; the others run as before
    heavy = make_object("box", extents=(0.05, 0.05, 0.05), density=8000.0, friction=0.05)
    for obj, pose in (
        (heavy, _grasp([0, 0, 0])),
        (box, _grasp([0, 0, 0])),
        (box, _grasp([0.3, 0, 0])),
    ):
        full = simulate_grasps(obj, [pose], seed=3, engine=engine)
        short = simulate_grasps(obj, [pose], seed=3, engine=engine, success_only=True)
        assert short["success"].item() == full["success"].item()
        if full["outcome"].item() == "slipped" and full["displacement"].item() > 0.03:
            assert short["time_held"].item() < full["time_held"].item()  # no hold test
        else:
            assert short.equals(full)


def test_an_object_resting_on_an_upturned_hand_is_dropped(engine):
    # a 12 cm ball on the hand held up from below: the fingertips touch it but cannot close
    # around it, so it falls off once gravity turns with the hand
    ball = make_object("sphere", radius=0.06)
    trial = _trial(ball, _grasp([0, 0, -0.04]), engine)
    result = trial.run()
    assert result["outcome"] == "dropped"
    assert trial.trace.after_close  # it was touched: not a grasp that missed
    outcome = simulate_grasps(ball, [_grasp([0, 0, -0.04])], engine=engine)["outcome"]
    assert outcome.item() == "dropped"


# a physics fault a plausible setting can still meet, provoked by settings the config check
# refuses: a weight beyond float32's range turns the object's state into NaN
FAULTY = "from graspstudy.base.params import Range\nfrom graspstudy.sim.trial import RANGES\n" + (
    "RANGES.update(gravity=Range(0.1, 1e40), max_speed=Range(1e-9, 1e200))\n"
)


@pytest.fixture
def faults_allowed(monkeypatch):
    from graspstudy.base.params import Range
    from graspstudy.sim import trial

    monkeypatch.setitem(trial.RANGES, "gravity", Range(0.1, 1e40))
    monkeypatch.setitem(trial.RANGES, "max_speed", Range(1e-9, 1e200))


def test_a_non_finite_state_is_labeled_sim_unstable(box, engine, faults_allowed):
    # (an exploding speed is allowed, so only the non-finite state can catch it)
    result = simulate_grasps(box, [_grasp([0, 0, 0])], engine=engine, gravity=1e39, max_speed=1e150)
    assert result["outcome"].item() == "sim_unstable" and not result["success"].item()


def test_a_collision_at_pregrasp_recording_still_shows_the_object_and_the_hand(tmp_path, engine):
    from rerun.chunk import RrdReader

    inside = make_object("box", extents=(0.3, 0.3, 0.3))
    result = simulate_grasps(
        inside, [_grasp([0, 0, 0])], record_dir=tmp_path, ids=[3], engine=engine
    )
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


def test_without_ferrari_canny_only_its_column_changes(box):
    poses = np.array([_grasp([0, 0, 0]), _grasp([0.3, 0, 0]), _grasp([0.02, 0, 0.01])])
    full = simulate_grasps(box, poses, seed=3)
    bare = simulate_grasps(box, poses, seed=3, ferrari_canny=False)
    assert bare.drop(columns="ferrari_canny").equals(full.drop(columns="ferrari_canny"))
    assert full["ferrari_canny"].iloc[0] > 0 and np.isnan(bare["ferrari_canny"].iloc[0])


def test_labels_are_deterministic_and_independent_of_batching(box, engine):
    poses = np.array([_grasp([0, 0, 0]), _grasp([0.01, 0.005, 0.0]), _grasp([0.02, 0, 0.01])])
    together = simulate_grasps(box, poses, seed=3, engine=engine)
    again = simulate_grasps(box, poses, seed=3, engine=engine)
    alone = simulate_grasps(box, poses[1:2], seed=3, ids=[1], engine=engine)
    assert together.equals(again)
    assert together.iloc[[1]].reset_index(drop=True).equals(alone)
    assert set(together["outcome"]) <= set(OUTCOMES)


def test_a_hypotheses_frame_is_executed_by_column_name_and_its_ids(box):
    import pandas as pd

    poses = np.array([_grasp([0, 0, 0]), _grasp([0.3, 0, 0])])
    frame = pd.DataFrame(poses, columns=["x", "y", "z", "qw", "qx", "qy", "qz"])
    frame = frame[["qx", "qy", "qz", "qw", "x", "y", "z"]].assign(id=[7, 9], side=[1, -1])
    assert simulate_grasps(box, frame, seed=3).equals(
        simulate_grasps(box, poses, seed=3, ids=[7, 9])
    )
    with pytest.raises(ValueError, match="poses: unknown column 'score'"):
        simulate_grasps(box, frame.assign(score=1.0))


def test_bad_simulation_parameters_are_refused():
    with pytest.raises(ValueError, match="unknown simulation parameter 'spred'"):
        check_sim_params({"spred": 1.0})
    with pytest.raises(
        ValueError, match="simulation parameter spread is the hand's: set hand.preshape"
    ):
        check_sim_params({"spread": 0.0})
    with pytest.raises(ValueError, match=r"preshape.value must be in \[0.0, 3.1416\], got 4.0"):
        check_sim_params({"hand": {"preshape": 4.0}})
    with pytest.raises(
        ValueError, match=r"simulation.timestep must be a number in \[0.0001, 0.02\] s, got -1"
    ):
        check_sim_params({"timestep": -1})
    with pytest.raises(ValueError, match="simulation.engine must be one of"):
        check_sim_params({"engine": "bullet"})
    with pytest.raises(ValueError, match="unknown simulation.mujoco parameter 'con'"):
        check_sim_params({"mujoco": {"con": "elliptic"}})
    with pytest.raises(ValueError, match="simulation.mujoco.cone must be one of"):
        check_sim_params({"mujoco": {"cone": "round"}})
    with pytest.raises(ValueError, match="below two timesteps"):
        check_sim_params({"mujoco": {"solref": [0.001, 1.0]}})


def test_an_exploding_simulation_is_labeled_not_raised(box, engine, faults_allowed):
    result = simulate_grasps(box, [_grasp([0, 0, 0])], max_speed=1e-6, engine=engine)
    assert result["outcome"].item() == "sim_unstable"


def test_a_recording_verifies_and_holds_the_expected_entities(box, tmp_path, engine):
    simulate_grasps(box, [_grasp([0, 0, 0])], record_dir=tmp_path, ids=[7], engine=engine)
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


@pytest.mark.parametrize("hand", built_in_hands())
def test_recorded_finger_joint_transforms_are_the_simulated_link_poses(box, tmp_path, engine, hand):
    """Recordings keep joint values and let rerun's URDF kinematics place the links: the
    transforms in the file are the link poses the simulation had, for either hand."""
    from rerun.chunk import RrdReader
    from scipy.spatial.transform import Rotation as R

    from graspstudy.sim.recording import GraspRecorder, _hand_tree

    trial = _trial(box, _grasp([0, 0, 0]), engine, record=True, hand={"name": hand})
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
    GraspRecorder(box, trial.p["hand"]).write(trial.trace, result, tmp_path / "g.rrd", "box-g")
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
    scene = trial.scene
    for name in names:
        joint = _hand_tree(trial.p["hand"].urdf).get_joint_by_name(name)
        translation, xyzw = last[joint.child_link]
        parent, child = scene.link_pose(joint.parent_link), scene.link_pose(joint.child_link)
        turn = R.from_quat(parent[3:], scalar_first=True)
        relative = turn.inv() * R.from_quat(child[3:], scalar_first=True)
        np.testing.assert_allclose(translation, turn.inv().apply(child[:3] - parent[:3]), atol=1e-5)
        assert abs(abs(xyzw @ relative.as_quat()) - 1) < 1e-6


def test_progress_in_a_log_is_one_line_per_update_with_its_rate(box, capsys):
    simulate_grasps(box, [_grasp([0.3, 0, 0])] * 2, progress=True)
    err = capsys.readouterr().err
    assert "\r" not in err and err.endswith("\n")
    last = err.strip().splitlines()[-1]
    assert "grasping box" in last and "2/2" in last and "grasp/s" in last


def test_simulating_leaves_no_file_in_the_temporary_or_working_folder(tmp_path):
    # each engine's copy of the hand lives in the process's own temporary folder, removed at
    # its end; MuJoCo's warnings of an unstable trial go to the log, not to MUJOCO_LOG.TXT
    scratch, work = tmp_path / "tmp", tmp_path / "work"
    scratch.mkdir()
    work.mkdir()
    code = FAULTY + (
        "import numpy as np\n"
        "from graspstudy import make_object, simulate_grasps\n"
        "box = make_object('box', extents=(0.05, 0.05, 0.05))\n"
        "for engine in ('sapien', 'mujoco'):\n"
        "    simulate_grasps(box, [np.array([0, 0, 0, 1.0, 0, 0, 0])], engine=engine,\n"
        "                    gravity=1e39, max_speed=1e150)\n"
    )
    env = {**os.environ, "TMPDIR": str(scratch)}
    run = subprocess.run([sys.executable, "-c", code], cwd=work, env=env, capture_output=True)
    assert run.returncode == 0, run.stderr.decode()[-2000:]
    assert "MuJoCo:" in run.stderr.decode()  # the warning reached the log
    assert list(scratch.iterdir()) == [] and list(work.iterdir()) == []
