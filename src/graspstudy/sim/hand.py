"""Hand descriptions: a hand is its URDF (collision geometry, joints, masses, each number with
its source) and a description of how the trial drives it, a YAML file beside the URDF.

Built in: the BarrettHand BH8-282 (``barrett_bh8_282``, the paper's hand and the default)
and the Franka Emika Hand (``franka_hand``, a parallel-jaw gripper). The config's ``hand:``
block names one (``name``) or a user's description (``file``), and may override the numbers
a study varies (:data:`OVERRIDES`); docs/robot.md, "Hands", describes the format.

A description names the root link (the palm; its +z the approach and +y the closing
direction unless ``tool_axes`` says which of its axes they are), the hand parts contacts
are counted by, the links with the finger pads' material, the tool frame (``grasp_depth``
in front of the root link's origin) and the pre-grasp stand-off, the preshape joints, and
the fingers: each one closing joint driven from 0 towards ``closed``, optionally with a
follower joint coupled to it (the Barrett's distal links), and what a finger does when it
stalls on the object (``breakaway``: the follower closes on alone; ``press``: the finger
presses with its full effort).

SAPIEN without a render device cannot load ``<visual>`` elements, so :func:`simulation_urdf`
writes a collision-only copy and prepends a *virtual wrist*: three prismatic and three
revolute joints from a fixed root at the grasp pose, which stand in for the robot arm.
"""

from __future__ import annotations

import atexit
import re
import shutil
import tempfile
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache, lru_cache
from importlib import resources
from pathlib import Path

HANDS = ("barrett_bh8_282", "franka_hand")
DEFAULT_HAND = "barrett_bh8_282"
WRIST_JOINTS = ("wrist_x", "wrist_y", "wrist_z", "wrist_roll", "wrist_pitch", "wrist_yaw")
ON_STALL = ("breakaway", "press")
# a hand's name names files of the run's own: letters, digits, _ and - (never a path)
HAND_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")

# what the config's hand block may set beside name or file: the description's key for each
OVERRIDES = {
    "grasp_depth": ("grasp_depth",),
    "pregrasp_distance": ("pregrasp_distance",),
    "preshape": ("preshape", "value"),
    "close_speed": ("close", "speed"),
    "effort": ("close", "drive", "effort"),
    "follower_effort": ("close", "follower_drive", "effort"),
    "stall_velocity": ("close", "stall_velocity"),
}


@dataclass(frozen=True)
class Drive:
    """A joint drive: ``stiffness (target - q) - damping qdot``, limited to ``effort``."""

    stiffness: float
    damping: float
    effort: float


@dataclass(frozen=True)
class Finger:
    """One finger: its closing joint (0 open, ``closed`` closed), the link whose contact
    with the object marks it stalled on the object, and its optional follower joint."""

    part: str
    joint: str
    closed: float
    contact_link: str
    follower: str | None = None
    follower_closed: float | None = None


@dataclass(frozen=True)
class Hand:
    """A hand description (module docstring); hashable, so engines cache per hand."""

    name: str
    urdf: Path
    palm: str
    parts: tuple  # (link, part) pairs
    pads: tuple
    grasp_depth: float
    pregrasp_distance: float
    approach_axis: tuple  # the root link's axis along the tool frame's +z (approach)
    closing_axis: tuple  # the root link's axis along the tool frame's +y (closing)
    preshape_joints: tuple
    preshape: float
    preshape_range: tuple
    preshape_drive: Drive | None
    fingers: tuple
    close_speed: float
    drive: Drive
    follower_drive: Drive | None
    stall_velocity: float
    on_stall: str
    backdrivable: bool

    @property
    def part_of(self) -> dict:
        """Link name -> the hand part it belongs to."""
        return dict(self.parts)

    @property
    def closing_joints(self) -> tuple:
        return tuple(f.joint for f in self.fingers)

    @property
    def follower_joints(self) -> tuple:
        return tuple(f.follower for f in self.fingers if f.follower)

    @property
    def finger_joints(self) -> tuple:
        """Every driven joint of the hand (not the wrist): preshape, closing, followers."""
        return self.preshape_joints + self.closing_joints + self.follower_joints

    @property
    def follower_ratio(self) -> float:
        """How far a follower turns per unit of its closing joint (one ratio per hand)."""
        finger = self.fingers[0]
        return finger.follower_closed / finger.closed

    def joint_ranges(self) -> dict:
        """Each driven joint's range as the trial starts it (the trial narrows it as
        fingers stall)."""
        ranges = {f.joint: (0.0, f.closed) for f in self.fingers}
        ranges.update({f.follower: (0.0, f.follower_closed) for f in self.fingers if f.follower})
        ranges.update({name: tuple(self.preshape_range) for name in self.preshape_joints})
        return ranges

    def drive_of(self, name) -> Drive:
        if name in self.preshape_joints:
            return self.preshape_drive
        return self.drive if name in self.closing_joints else self.follower_drive


def description_path(name) -> Path:
    return Path(str(resources.files("graspstudy") / "assets" / f"{name}.yaml"))


def hand_of(block=None) -> Hand:
    """The hand of a config ``hand:`` block (None or {}: the Barrett); a ``Hand`` as it is.
    A bad block or description raises ``ValueError`` naming the key (and the file)."""
    if isinstance(block, Hand):
        return block
    if not isinstance(block, (dict, type(None))):
        raise ValueError(f"hand must be a mapping, got {block!r}")
    block = dict(block or {})
    unknown = sorted(set(block) - {"name", "file", *OVERRIDES})
    if unknown:
        raise ValueError(
            f"unknown hand parameter {unknown[0]!r}; known: name, file, {', '.join(OVERRIDES)}"
        )
    if "name" in block and "file" in block:
        raise ValueError("hand: give name (a built-in hand) or file (a description), not both")
    if "file" in block:
        path = Path(block["file"])
    else:
        name = block.get("name", DEFAULT_HAND)
        if name not in HANDS:
            raise ValueError(f"hand.name must be one of {HANDS}, got {name!r}")
        path = description_path(name)
    if not path.is_file():
        raise ValueError(f"hand.file: {path}: no such file")
    overrides = {key: block[key] for key in OVERRIDES if key in block}
    return _load(str(path), path.read_text(), tuple(sorted(overrides.items())))


@lru_cache(maxsize=8)
def _load(path, text, overrides) -> Hand:
    """The description at ``path`` (its ``text``) with ``overrides``: parsed once per
    process and content."""
    import yaml

    path = Path(path)
    raw = yaml.safe_load(text)
    if not isinstance(raw, dict):
        raise ValueError(f"{path}: a hand description is a mapping")
    for key, value in overrides:
        *outer, last = OVERRIDES[key]
        node = raw
        for name in outer:
            node = node.setdefault(name, {})
        node[last] = value
    return _parse(raw, path)


def _parse(raw, path) -> Hand:
    def need(node, key, where=""):
        if not isinstance(node, dict) or key not in node:
            raise ValueError(f"{path}: {where}{key} is missing")
        return node[key]

    def number(node, key, where="", positive=True):
        value = need(node, key, where)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"{path}: {where}{key} must be a number, got {value!r}")
        if positive and not value > 0:
            raise ValueError(f"{path}: {where}{key} must be positive, got {value!r}")
        return float(value)

    def names(value, where):
        if not (isinstance(value, list) and all(isinstance(v, str) for v in value)):
            raise ValueError(f"{path}: {where} must be a list of names, got {value!r}")
        return tuple(value)

    def drive(node, where):
        return Drive(*(number(node, k, where) for k in ("stiffness", "damping", "effort")))

    urdf = path.parent / str(need(raw, "urdf"))
    if not urdf.is_file():
        raise ValueError(f"{path}: urdf: {urdf}: no such file")
    links, joints = _urdf_names(str(urdf), urdf.stat().st_mtime_ns)
    palm = need(raw, "palm")
    parts = need(raw, "parts")
    if not isinstance(parts, dict) or "palm" not in parts:
        raise ValueError(f"{path}: parts must map hand parts to links, the palm among them")
    pairs = tuple(
        (link, part) for part, links in parts.items() for link in names(links, f"parts.{part}")
    )
    pads = names(need(raw, "pads"), "pads")
    for where, name in (
        [("palm", palm)] + [("parts", p) for p, _ in pairs] + [("pads", p) for p in pads]
    ):
        if name not in links:
            raise ValueError(f"{path}: {where}: {name!r} is not a link of {urdf.name}")
    preshape = need(raw, "preshape")
    preshape_joints = names(need(preshape, "joints", "preshape."), "preshape.joints")
    close = need(raw, "close")
    on_stall = need(close, "on_stall", "close.")
    if on_stall not in ON_STALL:
        raise ValueError(f"{path}: close.on_stall must be one of {ON_STALL}, got {on_stall!r}")
    fingers = []
    specs = need(raw, "fingers")
    if not isinstance(specs, list):
        raise ValueError(f"{path}: fingers must be a list, got {specs!r}")
    for i, spec in enumerate(specs):
        where = f"fingers[{i}]."
        finger = Finger(
            part=need(spec, "part", where),
            joint=need(spec, "joint", where),
            closed=number(spec, "closed", where),
            contact_link=need(spec, "contact_link", where),
            follower=spec.get("follower"),
            follower_closed=number(spec, "follower_closed", where) if "follower" in spec else None,
        )
        if finger.part not in parts:
            raise ValueError(f"{path}: {where}part: {finger.part!r} is not one of parts")
        if finger.contact_link not in links:
            raise ValueError(f"{path}: {where}contact_link: {finger.contact_link!r} is no link")
        fingers.append(finger)
    if len(fingers) < 2:
        raise ValueError(f"{path}: fingers: a hand needs at least two fingers")
    if len({f.follower is None for f in fingers}) > 1 or (
        fingers[0].follower and len({f.follower_closed / f.closed for f in fingers}) > 1
    ):
        raise ValueError(f"{path}: fingers: every finger has a follower or none, at one ratio")
    for joint in (
        preshape_joints
        + tuple(f.joint for f in fingers)
        + tuple(f.follower for f in fingers if f.follower)
    ):
        if joint not in joints:
            raise ValueError(f"{path}: {joint!r} is not a moving joint of {urdf.name}")
    axes = _tool_axes(raw.get("tool_axes") or {}, path)
    name = need(raw, "name")
    if not (isinstance(name, str) and HAND_NAME.fullmatch(name)):
        raise ValueError(f"{path}: name: {name!r} is not a name (letters, digits, _ and -)")
    hand = Hand(
        name=name,
        urdf=urdf,
        palm=palm,
        parts=pairs,
        pads=pads,
        grasp_depth=number(raw, "grasp_depth"),
        approach_axis=axes[0],
        closing_axis=axes[1],
        pregrasp_distance=number(raw, "pregrasp_distance"),
        preshape_joints=preshape_joints,
        preshape=number(preshape, "value", "preshape.", positive=False) if preshape_joints else 0.0,
        preshape_range=tuple(preshape.get("range", (0.0, 0.0))),
        preshape_drive=drive(need(preshape, "drive", "preshape."), "preshape.drive.")
        if preshape_joints
        else None,
        fingers=tuple(fingers),
        close_speed=number(close, "speed", "close."),
        drive=drive(need(close, "drive", "close."), "close.drive."),
        follower_drive=drive(need(close, "follower_drive", "close."), "close.follower_drive.")
        if fingers[0].follower
        else None,
        stall_velocity=number(close, "stall_velocity", "close."),
        on_stall=on_stall,
        backdrivable=bool(need(close, "backdrivable", "close.")),
    )
    low, high = hand.preshape_range
    if preshape_joints and not low <= hand.preshape <= high:
        raise ValueError(f"{path}: preshape.value must be in [{low}, {high}], got {hand.preshape}")
    return hand


def _tool_axes(spec, path) -> tuple:
    """(approach, closing) unit axes of the root link (default +z and +y); they must be
    perpendicular unit vectors."""
    import numpy as np

    axes = []
    for key, default in (("approach", (0.0, 0.0, 1.0)), ("closing", (0.0, 1.0, 0.0))):
        axis = spec.get(key, default)
        vector = np.asarray(axis, dtype=float) if isinstance(axis, (list, tuple)) else None
        if vector is None or vector.shape != (3,) or abs(np.linalg.norm(vector) - 1) > 1e-6:
            raise ValueError(
                f"{path}: tool_axes.{key} must be a unit vector [x, y, z], got {axis!r}"
            )
        axes.append(tuple(float(v) for v in vector))
    if abs(np.dot(*axes)) > 1e-6:
        raise ValueError(f"{path}: tool_axes: approach and closing must be perpendicular")
    return tuple(axes)


def _mount_rpy(hand) -> str | None:
    """The wrist mount's rotation (URDF roll, pitch, yaw) that turns the root link's approach
    and closing axes onto the tool frame's +z and +y; None when they are +z and +y."""
    import numpy as np
    from scipy.spatial.transform import Rotation

    approach, closing = np.array(hand.approach_axis), np.array(hand.closing_axis)
    if tuple(approach) == (0.0, 0.0, 1.0) and tuple(closing) == (0.0, 1.0, 0.0):
        return None
    # rows: the tool frame's x, y, z in the root link's coordinates (x = y cross z)
    to_tool = np.array([np.cross(closing, approach), closing, approach])
    with warnings.catch_warnings():  # at a pitch of +-90 degrees any split of roll and yaw
        warnings.simplefilter("ignore", UserWarning)  # gives the same rotation
        roll, pitch, yaw = Rotation.from_matrix(to_tool).as_euler("xyz")
    return f"{roll:.9f} {pitch:.9f} {yaw:.9f}"


@lru_cache(maxsize=8)
def _urdf_names(urdf, modified) -> tuple:
    """(link names, names of the joints that move) of a URDF."""
    root = ET.parse(urdf).getroot()
    links = {link.get("name") for link in root.iter("link")}
    joints = {j.get("name") for j in root.iter("joint") if j.get("type") != "fixed"}
    return links, joints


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


@cache
def scratch_folder() -> Path:
    """This process's own temporary folder, removed when the process ends: the engines'
    copies of hand descriptions live there, never beside a user's files."""
    folder = Path(tempfile.mkdtemp(prefix="graspstudy-"))
    atexit.register(shutil.rmtree, folder, ignore_errors=True)
    return folder


@lru_cache(maxsize=4)
def collision_urdf(hand: Hand) -> str:
    """``hand``'s collision-only URDF with its virtual wrist (:func:`simulation_urdf`),
    written once per process and hand into a folder of its own in :func:`scratch_folder`."""
    folder = Path(tempfile.mkdtemp(prefix=f"{hand.name}-", dir=scratch_folder()))
    return str(simulation_urdf(hand, folder / f"{hand.name}_collision.urdf"))


def simulation_urdf(hand: Hand, path, depth=None) -> Path:
    """Write ``hand``'s collision-only URDF with its virtual wrist to ``path`` and return it.

    The wrist's root link is fixed at the grasp (tool) frame; with every wrist joint at zero
    the tool frame, ``depth`` in front of the root link (default the hand's grasp_depth),
    coincides with it.
    """
    depth = hand.grasp_depth if depth is None else float(depth)
    tree = ET.parse(hand.urdf)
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
    ET.SubElement(mount, "child", link=hand.palm)
    rpy = _mount_rpy(hand)
    origin = {"xyz": f"0 0 {-depth:.6f}", **({"rpy": rpy} if rpy else {})}
    ET.SubElement(mount, "origin", **origin)
    joints.append(mount)
    for i, element in enumerate(links + joints):
        robot.insert(i, element)
    path = Path(path)
    tree.write(path)
    return path
