import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml
from barrett_numbers import (
    DISTAL_LIMIT,
    DISTAL_RATIO,
    PROXIMAL_LIMIT,
    finger_tip,
    grasp_centre_depth,
)

from graspstudy.sim.hand import built_in_hands, hand_of, simulation_urdf

BARRETT = hand_of()
FRANKA = hand_of({"name": "franka_hand"})


def urdf_path():
    return BARRETT.urdf


def _joints(path):
    return {j.get("name"): j for j in ET.parse(path).getroot().iter("joint")}


def test_urdf_joint_limits_and_axes():
    joints = _joints(urdf_path())
    for f in ("f1", "f2", "f3"):
        limit = joints[f"{f}_proximal"].find("limit")
        assert float(limit.get("lower")) == 0 and float(limit.get("upper")) == PROXIMAL_LIMIT
        limit = joints[f"{f}_distal"].find("limit")
        assert float(limit.get("upper")) == DISTAL_LIMIT
    for f in ("f1", "f2"):
        spread = joints[f"{f}_spread"]
        assert float(spread.find("limit").get("upper")) == pytest.approx(np.pi, abs=1e-4)
        x = float(spread.find("origin").get("xyz").split()[0])
        assert abs(x) == pytest.approx(0.025)  # 25 mm either side of the palm centre
    # fingers 1 and 2 spread in opposite senses; finger 3 is fixed
    assert joints["f1_spread"].find("axis").get("xyz") == "0 0 -1"
    assert joints["f2_spread"].find("axis").get("xyz") == "0 0 1"
    assert joints["f3_fixed"].get("type") == "fixed"
    assert DISTAL_RATIO == pytest.approx(0.84 / 2.44)


def test_masses_add_up_to_the_datasheets():
    root = ET.parse(urdf_path()).getroot()
    masses = {
        link.get("name"): float(link.find("inertial/mass").get("value"))
        for link in root.iter("link")
    }
    assert masses["palm"] == 0.5 and masses["f1_proximal_link"] == 0.06
    assert sum(masses.values()) == pytest.approx(1.2, abs=0.05)


def test_fingertip_positions_open_and_closed():
    np.testing.assert_allclose(finger_tip(0, 0), [-0.05, 0.02 + 0.07 + 0.056])  # straight up
    y, z = finger_tip(PROXIMAL_LIMIT, DISTAL_LIMIT)
    assert y > -0.05 and z < 0.02  # fully closed: folded over the palm
    # with the coupled distal, opposing fingertips meet on the palm axis
    depth = grasp_centre_depth()
    assert 0.1 < depth < 0.146
    theta = np.arccos(0)  # any angle: the coupling keeps the distal at a third
    assert finger_tip(theta, DISTAL_RATIO * theta)[0] > 0


def test_simulation_copy_has_no_visuals_and_a_virtual_wrist(tmp_path):
    path = simulation_urdf(BARRETT, tmp_path / "hand.urdf")
    root = ET.parse(path).getroot()
    assert not list(root.iter("visual"))
    joints = _joints(path)
    assert [joints[n].get("type") for n in ("wrist_x", "wrist_y", "wrist_z")] == ["prismatic"] * 3
    assert joints["wrist_mount"].find("origin").get("xyz") == "0 0 -0.090000"


def test_the_barretts_description_is_its_urdfs_numbers_and_the_trials_defaults():
    assert BARRETT.name == "barrett_bh8_282" and BARRETT.palm == "palm"
    assert BARRETT.closing_joints == ("f1_proximal", "f2_proximal", "f3_proximal")
    assert BARRETT.follower_joints == ("f1_distal", "f2_distal", "f3_distal")
    assert BARRETT.follower_ratio == DISTAL_RATIO
    assert BARRETT.joint_ranges()["f1_proximal"] == (0.0, PROXIMAL_LIMIT)
    assert BARRETT.joint_ranges()["f2_distal"] == (0.0, DISTAL_LIMIT)
    assert (BARRETT.grasp_depth, BARRETT.pregrasp_distance, BARRETT.preshape) == (0.09, 0.1, 0.0)
    assert (BARRETT.drive.effort, BARRETT.follower_drive.effort) == (1.5, 0.5)
    assert BARRETT.on_stall == "breakaway" and not BARRETT.backdrivable
    assert BARRETT.part_of["f1_knuckle"] == "palm" and BARRETT.part_of["f3_distal_link"] == "f3"


def test_the_franka_hand_has_its_published_stroke_force_tcp_and_masses():
    joints = _joints(FRANKA.urdf)
    assert built_in_hands() == ("barrett_bh8_282", "franka_hand")  # the folders of assets/hands
    for finger in FRANKA.fingers:
        joint = joints[finger.joint]
        assert joint.get("type") == "prismatic"
        assert float(joint.find("limit").get("upper")) == finger.closed == 0.04  # 80 mm stroke
    assert FRANKA.drive.effort == 70.0  # the continuous grasping force
    assert FRANKA.grasp_depth == 0.1034  # franka_description's TCP
    assert FRANKA.on_stall == "press" and FRANKA.backdrivable and not FRANKA.follower_joints
    masses = {
        link.get("name"): float(link.find("inertial/mass").get("value"))
        for link in ET.parse(FRANKA.urdf).getroot().iter("link")
    }
    assert masses == {"hand": 0.73, "left_finger": 0.015, "right_finger": 0.015}
    # the fingers close towards each other along the hand's y axis
    left, right = joints["left_finger_joint"], joints["right_finger_joint"]
    assert left.find("axis").get("xyz") == "0 -1 0" and right.find("axis").get("xyz") == "0 1 0"
    assert left.find("origin").get("xyz") == "0 0.04 0.0584"


def test_the_config_overrides_a_descriptions_numbers():
    hand = hand_of({"name": "franka_hand", "grasp_depth": 0.11, "effort": 40.0})
    assert (hand.grasp_depth, hand.drive.effort) == (0.11, 40.0)
    assert hand_of({"preshape": 0.5}).preshape == 0.5
    assert hand_of(hand) is hand and hand_of({}) == BARRETT


def test_the_simulation_copy_mounts_the_hands_root_link_behind_the_tool_frame(tmp_path):
    joints = _joints(simulation_urdf(FRANKA, tmp_path / "franka.urdf"))
    mount = joints["wrist_mount"]
    assert mount.find("child").get("link") == "hand"
    assert mount.find("origin").get("xyz") == "0 0 -0.103400"


def _description(tmp_path, **changes):
    raw = yaml.safe_load(open(FRANKA.urdf.with_suffix(".yaml")))
    raw.update(changes)
    (tmp_path / "franka_hand.urdf").write_text(FRANKA.urdf.read_text())
    path = tmp_path / "mine.yaml"
    path.write_text(yaml.safe_dump(raw))
    return str(path)


def test_a_users_description_is_read_and_its_mistakes_named(tmp_path):
    assert hand_of({"file": _description(tmp_path)}).fingers == FRANKA.fingers
    fingers = [
        dict(f, contact_link="thumb")
        for f in yaml.safe_load(open(FRANKA.urdf.with_suffix(".yaml")))["fingers"]
    ]
    cases = {
        "is not a link of franka_hand.urdf": {"pads": ["left_finger", "glove"]},
        "close.on_stall must be one of": {"close": {**FRANKA_CLOSE, "on_stall": "squeeze"}},
        r"grasp_depth must be a number in \[0.001, 0.5\] m, got -0.1": {"grasp_depth": -0.1},
        r"pregrasp_distance must be a number in .* got 1000000.0": {"pregrasp_distance": 1e6},
        "close.drive.stiffness must be a number in": {
            "close": {**FRANKA_CLOSE, "drive": {**FRANKA_CLOSE["drive"], "stiffness": np.inf}}
        },
        "close.backdrivable must be true or false, got 'no'": {
            "close": {**FRANKA_CLOSE, "backdrivable": "no"}
        },
        "tool_axes must be a mapping": {"tool_axes": [[0, 0, 1], [0, 1, 0]]},
        "tool_axes.approach must be a unit vector": {"tool_axes": {"approach": [np.nan] * 3}},
        r"palm must be a name, got \['hand'\]": {"palm": ["hand"]},
        "preshape must be a mapping": {"preshape": ["joints"]},
        "fingers: each finger is a part of its own": {"fingers": [FRANKA_FINGERS[0]] * 2},
        "joint 'left_finger_joint' is driven twice": {
            "fingers": [FRANKA_FINGERS[0], {**FRANKA_FINGERS[1], "joint": "left_finger_joint"}]
        },
        "urdf: '../franka_hand.urdf' lies outside the hand's folder": {
            "urdf": "../franka_hand.urdf"
        },
        "fingers\\[0\\].contact_link: 'thumb' is no link": {"fingers": fingers},
        "urdf: .*nowhere.urdf: no such file": {"urdf": "nowhere.urdf"},
        "pads must be a list of names, got 'left_finger'": {"pads": "left_finger"},
        "fingers must be a list": {"fingers": {"part": "left"}},
    }
    for message, change in cases.items():
        with pytest.raises(ValueError, match=message):
            hand_of({"file": _description(tmp_path, **change)})
    with pytest.raises(ValueError, match="hand.name must be one of"):
        hand_of({"name": "robotiq"})
    with pytest.raises(ValueError, match="give name .* or file"):
        hand_of({"name": "franka_hand", "file": "x.yaml"})
    with pytest.raises(ValueError, match="unknown hand parameter 'spread'"):
        hand_of({"spread": 0.0})
    with pytest.raises(ValueError, match="hand.file: .*absent.yaml: no such file"):
        hand_of({"file": str(tmp_path / "absent.yaml")})


def test_a_hand_name_is_a_name_never_a_path(tmp_path):
    # the engines write the hand's collision copy under its name: a path would write anywhere
    for name in ("../mine", "/tmp/mine", "sub/mine", ".mine", "", 7):
        with pytest.raises(ValueError, match=r"mine.yaml: name(:| must be a name)"):
            hand_of({"file": _description(tmp_path, name=name)})
    assert hand_of({"file": _description(tmp_path, name="my-hand_2")}).name == "my-hand_2"


FRANKA_CLOSE = yaml.safe_load(open(FRANKA.urdf.with_suffix(".yaml")))["close"]
FRANKA_FINGERS = yaml.safe_load(open(FRANKA.urdf.with_suffix(".yaml")))["fingers"]


def test_a_description_that_is_no_yaml_or_urdf_is_named_in_one_line(tmp_path):
    path = Path(_description(tmp_path))
    path.write_text("name: [franka\nurdf: x.urdf\n")
    with pytest.raises(ValueError, match=r"mine.yaml: not valid YAML at line \d"):
        hand_of({"file": str(path)})
    path.write_bytes(b"\xff\xfe\x00\x01" * 100)
    with pytest.raises(ValueError, match="mine.yaml: not a text file"):
        hand_of({"file": str(path)})
    path = Path(_description(tmp_path))
    (tmp_path / "franka_hand.urdf").write_text("<robot><link name='hand'></robot>")
    with pytest.raises(ValueError, match="franka_hand.urdf: not valid XML: mismatched tag"):
        hand_of({"file": str(path)})


def test_an_override_the_hand_has_no_joint_for_is_refused():
    with pytest.raises(ValueError, match="hand.preshape: franka_hand has no preshape joints"):
        hand_of({"name": "franka_hand", "preshape": 0.5})
    with pytest.raises(ValueError, match="hand.follower_effort: franka_hand's fingers have no"):
        hand_of({"name": "franka_hand", "follower_effort": 1.0})
    with pytest.raises(ValueError, match=r"hand.file must be a path, got \['x.yaml'\]"):
        hand_of({"file": ["x.yaml"]})


def _with_mesh(tmp_path, filename, content=None):
    """The Franka's description in tmp_path, its left finger's first collision box replaced
    by a mesh ``filename`` (``content`` written there, relative to tmp_path)."""
    path = _description(tmp_path)
    urdf = tmp_path / "franka_hand.urdf"
    tree = ET.parse(urdf)
    geometry = next(
        link for link in tree.getroot().iter("link") if link.get("name") == "left_finger"
    ).find("collision/geometry")
    geometry.remove(geometry.find("box"))
    ET.SubElement(geometry, "mesh", filename=filename)
    tree.write(urdf)
    if content is not None:
        (tmp_path / filename).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / filename).write_bytes(content)
    return {"file": path}


def test_hand_meshes_lie_beside_the_description_and_are_meshes(tmp_path, monkeypatch):
    import trimesh

    from graspstudy.sim import hand as hand_module

    box = trimesh.creation.box(extents=(0.02, 0.015, 0.02)).export(file_type="stl")
    hand = hand_of(_with_mesh(tmp_path, "meshes/finger.stl", box))
    assert hand.meshes == ((tmp_path / "meshes/finger.stl").resolve(),)
    assert hand.files == (tmp_path / "mine.yaml", hand.urdf, *hand.meshes)
    cases = {
        "URLs .package://. are not resolved": ("package://franka/finger.stl", None),
        "'../finger.stl' lies outside the hand's folder": ("../finger.stl", box),
        "/etc/hostname' lies outside the hand's folder": ("/etc/hostname", None),
        r"meshes/absent.stl: no such file": ("meshes/absent.stl", None),
        r"notes.txt: not a mesh file \(.stl, .obj\)": ("notes.txt", b"hello"),
        r"broken.stl: not a mesh \(no faces could be read\)": ("broken.stl", b"solid x\n"),
    }
    for i, (message, (filename, content)) in enumerate(cases.items()):
        folder = tmp_path / f"case{i}"
        folder.mkdir()
        with pytest.raises(ValueError, match=f"link 'left_finger' collision mesh: .*{message}"):
            hand_of(_with_mesh(folder, filename, content))
    monkeypatch.setattr(hand_module, "MAX_MESH_FACES", 4)
    hand_module._check_mesh.cache_clear()
    folder = tmp_path / "large"
    folder.mkdir()
    with pytest.raises(ValueError, match="finger.stl: 12 faces, more than 4; simplify"):
        hand_of(_with_mesh(folder, "finger.stl", box))


def test_a_preshape_range_is_two_numbers_low_to_high(tmp_path):
    raw = yaml.safe_load(BARRETT.description.read_text())
    (tmp_path / BARRETT.urdf.name).write_text(BARRETT.urdf.read_text())
    for value, message in (("ab", r"preshape.range must be \[low, high\], got 'ab'"),
                           ([1.0, 0.0], r"preshape.range must be \[low, high\]"),
                           ([0.0, "pi"], r"preshape.range must be a number in")):  # fmt: skip
        (tmp_path / "b.yaml").write_text(
            yaml.safe_dump({**raw, "preshape": {**raw["preshape"], "range": value}})
        )
        with pytest.raises(ValueError, match=message):
            hand_of({"file": str(tmp_path / "b.yaml")})
