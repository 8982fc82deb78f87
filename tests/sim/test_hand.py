import xml.etree.ElementTree as ET

import numpy as np
import pytest

from graspstudy.sim.hand import (
    DISTAL_LIMIT,
    DISTAL_RATIO,
    PROXIMAL_LIMIT,
    finger_tip,
    grasp_centre_depth,
    simulation_urdf,
    urdf_path,
)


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
    path = simulation_urdf(tmp_path / "hand.urdf", depth=0.09)
    root = ET.parse(path).getroot()
    assert not list(root.iter("visual"))
    joints = _joints(path)
    assert [joints[n].get("type") for n in ("wrist_x", "wrist_y", "wrist_z")] == ["prismatic"] * 3
    assert joints["wrist_mount"].find("origin").get("xyz") == "0 0 -0.090000"
