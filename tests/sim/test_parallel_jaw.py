"""The parallel-jaw hand (the Franka Hand) through the trial's contract and its physical
sanity cases, in both engines with the same expected outcomes."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from graspstudy import make_object, simulate_grasps
from graspstudy.sim.engines import ENGINES, configure_engine, open_scene
from graspstudy.sim.hand import WRIST_JOINTS, hand_of
from graspstudy.sim.trial import GraspTrial, check_sim_params, robust_success

FRANKA = {"hand": {"name": "franka_hand"}}
FROM_BELOW = [1.0, 0.0, 0.0, 0.0]
FROM_ABOVE = list(Rotation.from_euler("x", np.pi).as_quat(scalar_first=True))


@pytest.fixture(scope="module")
def box():
    return make_object("box", extents=(0.04, 0.04, 0.04))  # fits the 80 mm opening


@pytest.fixture(params=list(ENGINES))
def engine(request):
    return request.param


def test_a_new_scene_has_the_jaws_open_behind_the_grasp_pose(box, engine):
    params = check_sim_params({"engine": engine, **FRANKA})
    configure_engine(params)
    hand = params["hand"]
    scene = open_scene(box, np.array([0.3, 0.1, -0.2, *FROM_BELOW]), params)
    assert set(scene.index) == set(WRIST_JOINTS) | {"left_finger_joint", "right_finger_joint"}
    assert set(scene.finger_joint_names) == set(hand.closing_joints)
    behind = hand.grasp_depth + hand.pregrasp_distance
    np.testing.assert_allclose(scene.link_pose("hand")[:3], [0.3, 0.1, -0.2 - behind], atol=1e-5)
    # open: the rubber tips' inner faces 80 mm apart, the left one on +y
    left, right = scene.link_pose("left_finger")[:3], scene.link_pose("right_finger")[:3]
    assert left[1] - right[1] == pytest.approx(0.08, abs=1e-5)
    assert not scene.touching()


def test_a_centred_grasp_on_a_small_box_holds_between_both_jaws(box, engine):
    result = simulate_grasps(
        box,
        [[0, 0, 0, *FROM_BELOW], [0, 0, 0, *FROM_ABOVE], [0.01, 0.01, 0, *FROM_BELOW]],
        engine=engine,
        **FRANKA,
    )
    assert (result["outcome"] == "held").all()
    assert (result["contact_links"] == 2).all()  # the two jaws, not the hand's body
    assert (result["ferrari_canny"] > 0).all()  # two opposing pads with friction: force closure
    assert (result["displacement"] < 0.02).all()


def test_the_coupled_jaws_close_as_one_and_centre_the_hand_on_an_off_centre_box(box, engine):
    """One motor drives both jaws (close.coupled): on a box 15 mm off the tool frame's
    closing axis the jaw that touches first cannot close on alone; it presses the
    compliant wrist aside until the other jaw arrives, and the two stay equal."""
    params = check_sim_params({"engine": engine, **FRANKA})
    configure_engine(params)
    assert params["hand"].coupled
    off = 0.015
    pose = np.array([0, off, 0, *FROM_BELOW])
    trial = GraspTrial(box, pose, params, np.random.default_rng(0), record=True)
    result = trial.run()
    joints = np.array(trial.trace.joints)
    assert result["outcome"] == "held" and result["contact_links"] == 2
    # m: the jaws as one (independent jaws part by the whole offset; MuJoCo's soft contacts
    # and constraint let them part by up to 2 mm as they land, PhysX's by 0.2)
    assert np.abs(joints[:, 0] - joints[:, 1]).max() < 2e-3
    # the wrist gave way by about the offset while the jaws closed on the box
    wrist_y = trial.scene.qpos()[trial.scene.index["wrist_y"]]
    assert abs(wrist_y) == pytest.approx(off, abs=0.005)


def test_coupled_fingers_need_one_stroke(tmp_path):
    import yaml

    franka = hand_of(FRANKA["hand"])
    raw = yaml.safe_load(franka.description.read_text())
    (tmp_path / "franka_hand.urdf").write_text(franka.urdf.read_text())
    raw["fingers"][1]["closed"] = 0.03
    (tmp_path / "uneven.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(ValueError, match="coupled fingers have one stroke"):
        hand_of({"file": str(tmp_path / "uneven.yaml")})
    raw["close"]["coupled"] = "yes"
    (tmp_path / "uneven.yaml").write_text(yaml.safe_dump(raw))
    with pytest.raises(ValueError, match="close.coupled must be true or false"):
        hand_of({"file": str(tmp_path / "uneven.yaml")})


def test_objects_the_jaws_miss_cannot_straddle_or_start_inside_fail(box, engine):
    far = simulate_grasps(box, [[0.3, 0, 0, *FROM_BELOW]], engine=engine, **FRANKA)
    assert far["outcome"].item() == "no_contact"
    inside = make_object("box", extents=(0.3, 0.3, 0.3))
    start = simulate_grasps(inside, [[0, 0, 0, *FROM_BELOW]], engine=engine, **FRANKA)
    assert start["outcome"].item() == "collision_at_pregrasp"
    # wider than the stroke: the jaws close on its face, hold nothing and it falls
    wide = make_object("box", extents=(0.1, 0.1, 0.1))
    face = simulate_grasps(wide, [[0, 0, 0, *FROM_BELOW]], engine=engine, **FRANKA)
    assert face["outcome"].item() == "dropped"


def test_a_heavy_slippery_object_slips_out_of_the_jaws(engine):
    heavy = make_object("box", extents=(0.04, 0.04, 0.04), density=8000.0, friction=0.05)
    result = simulate_grasps(
        heavy, [[0, 0, 0, *FROM_BELOW]], engine=engine, finger_friction=0.05, **FRANKA
    )
    assert result["outcome"].item() in ("slipped", "dropped")


def test_jaw_labels_are_deterministic_and_independent_of_batching(box, engine):
    poses = [[0, 0, 0, *FROM_BELOW], [0.012, 0.004, 0, *FROM_BELOW], [0.3, 0, 0, *FROM_BELOW]]
    together = simulate_grasps(box, poses, seed=3, engine=engine, **FRANKA)
    assert together.equals(simulate_grasps(box, poses, seed=3, engine=engine, **FRANKA))
    alone = simulate_grasps(box, poses[1:2], seed=3, ids=[1], engine=engine, **FRANKA)
    assert together.iloc[[1]].reset_index(drop=True).equals(alone)


def test_the_jaws_robust_labels_repeat_the_nominal_label_without_noise(box):
    poses = [[0, 0, 0, *FROM_BELOW], [0.3, 0, 0, *FROM_BELOW]]
    zero = {"position_sigma": 0.0, "rotation_sigma": 0.0, "friction_sigma": 0.0}
    robust = robust_success(box, poses, trials=2, noise=zero, **FRANKA)
    assert robust["p_success"].tolist() == [1.0, 0.0]
    noisy = robust_success(box, poses, trials=3, seed=1, **FRANKA)
    assert noisy["trials"].tolist() == [3, 3] and noisy["successes"].iloc[1] == 0


def test_a_jaw_recording_verifies_and_shows_the_franka_hand(box, tmp_path, engine):
    simulate_grasps(
        box, [[0, 0, 0, *FROM_BELOW]], record_dir=tmp_path, ids=[4], engine=engine, **FRANKA
    )
    rerun = Path(sys.executable).parent / "rerun"
    path = tmp_path / "4.rrd"
    subprocess.run([str(rerun), "rrd", "verify", str(path)], check=True, capture_output=True)
    printed = subprocess.run(
        [str(rerun), "rrd", "print", str(path)], check=True, capture_output=True, text=True
    ).stdout
    for entity in ("/hand/transforms", "/contacts", "visual_geometries/hand", "left_finger"):
        assert entity in printed
    assert "barrett" not in printed and "f1_proximal" not in printed


def test_a_hand_description_is_part_of_the_checked_parameters():
    assert check_sim_params(FRANKA)["hand"] == hand_of(FRANKA["hand"])
    assert check_sim_params({})["hand"].name == "barrett_bh8_282"


def _turned_franka(tmp_path, tool_axes):
    import yaml

    franka = hand_of(FRANKA["hand"])
    raw = yaml.safe_load(franka.urdf.with_suffix(".yaml").read_text())
    (tmp_path / "franka_hand.urdf").write_text(franka.urdf.read_text())
    path = tmp_path / "turned.yaml"
    path.write_text(yaml.safe_dump({**raw, "tool_axes": tool_axes}))
    return {"file": str(path)}


@pytest.mark.parametrize(
    "approach, closing", [([0, 0, 1], [0, -1, 0]), ([1, 0, 0], [0, 1, 0]), ([0, -1, 0], [1, 0, 0])]
)
def test_a_root_link_with_other_axes_is_turned_onto_the_tool_frame(
    box, engine, tmp_path, approach, closing
):
    params = check_sim_params(
        {
            "engine": engine,
            "hand": _turned_franka(tmp_path, {"approach": approach, "closing": closing}),
        }
    )
    configure_engine(params)
    turn = Rotation.from_euler("xyz", [0.3, -0.2, 0.5])
    scene = open_scene(box, np.array([0.3, 0.1, -0.2, *turn.as_quat(scalar_first=True)]), params)
    palm = Rotation.from_quat(scene.link_pose("hand")[3:], scalar_first=True)
    tool = turn.as_matrix()
    np.testing.assert_allclose(palm.apply(approach), tool[:, 2], atol=1e-5)
    np.testing.assert_allclose(palm.apply(closing), tool[:, 1], atol=1e-5)


def test_tool_axes_must_be_perpendicular_unit_vectors(tmp_path):
    with pytest.raises(ValueError, match="tool_axes.approach must be a unit"):
        hand_of(_turned_franka(tmp_path, {"approach": [0, 0, 2]}))
    with pytest.raises(ValueError, match="must be perpendicular"):
        hand_of(_turned_franka(tmp_path, {"approach": [0, 1, 0], "closing": [0, 1, 0]}))


def _meshed_franka(folder):
    """The Franka with each finger's boxes (collision and visual) as STL files in
    ``folder``/meshes, referred to relative to its URDF there."""
    import xml.etree.ElementTree as ET

    import trimesh
    import yaml

    franka = hand_of(FRANKA["hand"])
    (folder / "meshes").mkdir(parents=True)
    tree = ET.parse(franka.urdf)
    for link in tree.getroot().iter("link"):
        if not link.get("name").endswith("_finger"):
            continue
        for kind in ("collision", "visual"):
            for i, element in enumerate(link.findall(kind)):
                origin, geometry = element.find("origin"), element.find("geometry")
                box = geometry.find("box")
                mesh = trimesh.creation.box(extents=[float(v) for v in box.get("size").split()])
                turn = np.eye(4)
                turn[:3, :3] = Rotation.from_euler(
                    "xyz", [float(v) for v in (origin.get("rpy") or "0 0 0").split()]
                ).as_matrix()
                turn[:3, 3] = [float(v) for v in origin.get("xyz").split()]
                name = f"meshes/{link.get('name')}_{kind}_{i}.stl"
                mesh.apply_transform(turn).export(folder / name)
                element.remove(origin)
                geometry.remove(box)
                ET.SubElement(geometry, "mesh", filename=name)
    tree.write(folder / "meshed.urdf")
    raw = yaml.safe_load(franka.description.read_text())
    (folder / "meshed.yaml").write_text(
        yaml.safe_dump({**raw, "name": "meshed", "urdf": "meshed.urdf"})
    )
    return {"file": str(folder / "meshed.yaml")}


def test_a_hand_whose_meshes_sit_beside_it_labels_as_its_boxes_in_both_engines(
    box, engine, tmp_path, monkeypatch
):
    meshed = _meshed_franka(tmp_path / "hand")
    monkeypatch.chdir(tmp_path)  # the meshes resolve against the URDF's folder, not here
    poses = [[0, 0, 0, *FROM_BELOW], [0.012, 0.004, 0, *FROM_ABOVE], [0.3, 0, 0, *FROM_BELOW]]
    boxes = simulate_grasps(box, poses, engine=engine, **FRANKA)
    meshes = simulate_grasps(box, poses, engine=engine, hand=meshed)
    assert meshes["outcome"].tolist() == boxes["outcome"].tolist() == ["held", "held", "no_contact"]
    simulate_grasps(box, poses[:1], record_dir=tmp_path, ids=[0], engine=engine, hand=meshed)
    rerun = Path(sys.executable).parent / "rerun"
    subprocess.run([str(rerun), "rrd", "verify", str(tmp_path / "0.rrd")], check=True)
    printed = subprocess.run(
        [str(rerun), "rrd", "print", str(tmp_path / "0.rrd")], capture_output=True, text=True
    ).stdout
    # the visual meshes, read beside the URDF, are in the recording
    assert "visual_geometries/left_finger/visual_0 - data columns: [Asset3D" in printed


def test_an_engine_that_cannot_load_a_hand_mesh_stops(box, engine, tmp_path):
    meshed = hand_of(_meshed_franka(tmp_path))
    (tmp_path / "meshes" / "left_finger_collision_1.stl").unlink()  # after the config check
    with pytest.raises(ValueError, match="(collision shapes of link 'left_finger'|Error opening)"):
        simulate_grasps(box, [[0, 0, 0, *FROM_BELOW]], engine=engine, hand=meshed)
