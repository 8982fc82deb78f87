"""The BarrettHand BH8-282: its URDF, kinematics, and the simulation copy SAPIEN loads.

The URDF in ``assets/`` is the hand alone, with visuals. SAPIEN without a render device
cannot load ``<visual>`` elements, so :func:`simulation_urdf` writes a collision-only copy
and prepends a *virtual wrist*: three prismatic and three revolute joints from a fixed root
at the grasp pose, which stand in for the robot arm. Driving those joints moves the hand
along its approach axis, lifts and shakes it.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from functools import lru_cache
from importlib import resources
from pathlib import Path

import numpy as np

FINGERS = ("f1", "f2", "f3")
SPREAD_JOINTS = ("f1_spread", "f2_spread")
PROXIMAL_JOINTS = tuple(f"{f}_proximal" for f in FINGERS)
DISTAL_JOINTS = tuple(f"{f}_distal" for f in FINGERS)
WRIST_JOINTS = ("wrist_x", "wrist_y", "wrist_z", "wrist_roll", "wrist_pitch", "wrist_yaw")
PROXIMAL_LIMIT = 2.44
DISTAL_LIMIT = 0.84
DISTAL_RATIO = DISTAL_LIMIT / PROXIMAL_LIMIT  # the coupling before TorqueSwitch breakaway
KNUCKLE_OFFSET = 0.05
KNUCKLE_HEIGHT = 0.02
PROXIMAL_LENGTH = 0.07
DISTAL_LENGTH = 0.056


def urdf_path() -> Path:
    return Path(str(resources.files("graspstudy") / "assets" / "barrett_bh8_282.urdf"))


def finger_tip(proximal: float, distal: float) -> np.ndarray:
    """Fingertip (y, z) of finger 3 in the palm frame for the given flexion angles; by
    symmetry fingers 1 and 2 at zero spread mirror it in y."""
    a, b = proximal, proximal + distal
    y = -KNUCKLE_OFFSET + PROXIMAL_LENGTH * np.sin(a) + DISTAL_LENGTH * np.sin(b)
    z = KNUCKLE_HEIGHT + PROXIMAL_LENGTH * np.cos(a) + DISTAL_LENGTH * np.cos(b)
    return np.array([y, z])


@lru_cache(maxsize=1)
def grasp_centre_depth() -> float:
    """Depth in front of the palm of the grasp centre: where the coupled fingertips of
    opposing fingers meet (y = 0) when the hand closes on nothing (docs/contracts.md,
    "Grasp frame")."""
    low, high = 0.0, PROXIMAL_LIMIT / 2
    for _ in range(60):  # bisection on the monotone fingertip y
        mid = (low + high) / 2
        if finger_tip(mid, DISTAL_RATIO * mid)[0] < 0:
            low = mid
        else:
            high = mid
    return float(finger_tip(low, DISTAL_RATIO * low)[1])


def _inertial(link, mass=0.01, inertia=1e-5):
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "mass", value=str(mass))
    ET.SubElement(
        inertial,
        "inertia",
        ixx=str(inertia),
        iyy=str(inertia),
        izz=str(inertia),
        ixy="0",
        ixz="0",
        iyz="0",
    )


def simulation_urdf(path, depth=None) -> Path:
    """Write the collision-only hand with its virtual wrist to ``path`` and return it.

    The wrist's root link is fixed at the grasp (tool) frame; with every wrist joint at zero
    the tool frame, ``depth`` in front of the palm (default :func:`grasp_centre_depth`),
    coincides with it.
    """
    depth = grasp_centre_depth() if depth is None else float(depth)
    tree = ET.parse(urdf_path())
    robot = tree.getroot()
    for link in robot.iter("link"):
        for visual in link.findall("visual"):
            link.remove(visual)
    parent = "wrist_root"
    root = ET.Element("link", name=parent)
    _inertial(root)
    links = [root]
    joints = []
    axes = ("1 0 0", "0 1 0", "0 0 1") * 2
    for name, axis in zip(WRIST_JOINTS, axes):
        child = f"{name}_link"
        link = ET.Element("link", name=child)
        _inertial(link)
        links.append(link)
        joint = ET.Element(
            "joint", name=name, type="prismatic" if name in WRIST_JOINTS[:3] else "revolute"
        )
        ET.SubElement(joint, "parent", link=parent)
        ET.SubElement(joint, "child", link=child)
        ET.SubElement(joint, "axis", xyz=axis)
        limit = "1.0" if joint.get("type") == "prismatic" else "3.1416"
        ET.SubElement(joint, "limit", lower=f"-{limit}", upper=limit, effort="1000", velocity="10")
        joints.append(joint)
        parent = child
    mount = ET.Element("joint", name="wrist_mount", type="fixed")
    ET.SubElement(mount, "parent", link=parent)
    ET.SubElement(mount, "child", link="palm")
    ET.SubElement(mount, "origin", xyz=f"0 0 {-depth:.6f}")
    joints.append(mount)
    for i, element in enumerate(links + joints):
        robot.insert(i, element)
    path = Path(path)
    tree.write(path)
    return path
