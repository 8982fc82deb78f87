"""Hand descriptions: a hand is its URDF (collision geometry, joints, masses, each number with
its source) and a description of how the trial drives it, a YAML file beside the URDF.

Built in (``assets/hands/NAME/``, found there): the BarrettHand BH8-282 (``barrett_bh8_282``,
the paper's hand and the default) and the Franka Emika Hand (``franka_hand``, a parallel-jaw
gripper). The config's ``hand:``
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

from ..base.params import Range, shown

DEFAULT_HAND = "barrett_bh8_282"
WRIST_JOINTS = ("wrist_x", "wrist_y", "wrist_z", "wrist_roll", "wrist_pitch", "wrist_yaw")
# the virtual arm's drives (stiffness, damping, force limit) in either engine; the hand's
# own come with its description
WRIST_GAINS = {"prismatic": (5000.0, 150.0, 200.0), "revolute": (50.0, 2.0, 30.0)}
ON_STALL = ("breakaway", "press")
# a hand's name names files of the run's own: letters, digits, _ and - (never a path)
HAND_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")

# a hand's files: bounded, so that a wrong file is refused rather than read for minutes
MAX_DESCRIPTION_BYTES = 1_000_000
MAX_URDF_BYTES = 10_000_000
MAX_MESH_BYTES = 50_000_000
MAX_MESH_FACES = 200_000  # a 1.3 M-face mesh takes 1.7 GB in a labeling job
# mesh formats SAPIEN, MuJoCo and rerun's URDF loader all read
MESH_SUFFIXES = (".stl", ".obj")
# the plausible values of a description's numbers (the config's overrides among them): a
# pre-grasp distance of 1 km hangs the approach, an infinite stiffness makes every trial
# unstable. Lengths in m, angles in rad; a joint's stroke and speed in its own unit.
RANGES = {
    "grasp_depth": Range(0.001, 0.5, "m"),
    "pregrasp_distance": Range(0.001, 0.5, "m"),
    "preshape": Range(-6.3, 6.3, "rad or m"),
    "closed": Range(1e-4, 6.3, "rad or m"),
    "follower_closed": Range(1e-4, 6.3, "rad or m"),
    "speed": Range(1e-3, 20.0, "rad/s or m/s"),
    "stiffness": Range(1e-3, 1e7, "N m/rad or N/m"),
    "damping": Range(0.0, 1e5, "N m s/rad or N s/m"),
    "effort": Range(1e-4, 1e4, "N m or N"),
    "stall_velocity": Range(1e-5, 10.0, "rad/s or m/s"),
}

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
    description: Path  # the YAML file
    urdf: Path
    meshes: tuple  # the URDF's mesh files (collision and visual), resolved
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
    # the closing joints move as one (one motor through a transmission, the Franka Hand's):
    # each engine constrains them equal, and they share one command
    coupled: bool = False

    @property
    def files(self) -> tuple:
        """Every file the hand is read from (the description, its URDF and meshes): what a
        simulating job depends on, so that editing any of them relabels."""
        return (self.description, self.urdf, *self.meshes)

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


def hands_folder() -> Path:
    """The built-in hands: one folder each, ``NAME/`` holding ``NAME.yaml`` (the
    description), its URDF and a README with the numbers' sources and licences."""
    return Path(str(resources.files("graspstudy") / "assets" / "hands"))


def built_in_hands() -> tuple:
    """The names of the built-in hands: the folders of :func:`hands_folder` with a
    description (a new hand is a new folder)."""
    return tuple(
        sorted(p.name for p in hands_folder().iterdir() if (p / f"{p.name}.yaml").is_file())
    )


def description_path(name) -> Path:
    return hands_folder() / name / f"{name}.yaml"


def hand_of(block=None) -> Hand:
    """The hand of a config ``hand:`` block (None or {}: the Barrett); a ``Hand`` as it is.
    A bad block or description raises ``ValueError`` naming the key (and the file)."""
    if isinstance(block, Hand):
        return block
    if not isinstance(block, (dict, type(None))):
        raise ValueError(f"hand must be a mapping, got {shown(block)}")
    block = dict(block or {})
    unknown = sorted(set(block) - {"name", "file", *OVERRIDES})
    if unknown:
        raise ValueError(
            f"unknown hand parameter {shown(unknown[0])}; known: name, file, {', '.join(OVERRIDES)}"
        )
    if "name" in block and "file" in block:
        raise ValueError("hand: give name (a built-in hand) or file (a description), not both")
    if "file" in block:
        if not isinstance(block["file"], str):
            raise ValueError(f"hand.file must be a path, got {shown(block['file'])}")
        path = Path(block["file"])
    else:
        name = block.get("name", DEFAULT_HAND)
        if name not in built_in_hands():
            raise ValueError(f"hand.name must be one of {built_in_hands()}, got {shown(name)}")
        path = description_path(name)
    if not path.is_file():
        raise ValueError(f"hand.file: {path}: no such file")
    if path.stat().st_size > MAX_DESCRIPTION_BYTES:
        raise ValueError(
            f"hand.file: {path}: over {MAX_DESCRIPTION_BYTES} bytes, not a description"
        )
    try:
        text = path.read_text()
    except UnicodeDecodeError:
        raise ValueError(f"hand.file: {path}: not a text file (a description is YAML)") from None
    overrides = {key: block[key] for key in OVERRIDES if key in block}
    return _load(str(path), text, tuple(sorted(overrides.items())))


@lru_cache(maxsize=8)
def _load(path, text, overrides) -> Hand:
    """The description at ``path`` (its ``text``) with ``overrides``: parsed once per
    process and content."""
    import yaml

    path = Path(path)
    try:
        raw = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark else ""
        problem = getattr(error, "problem", None) or "unreadable"
        raise ValueError(f"{path}: not valid YAML{where}: {problem}") from None
    if not isinstance(raw, dict):
        raise ValueError(f"{path}: a hand description is a mapping")
    for key, value in overrides:
        *outer, last = OVERRIDES[key]
        node = raw
        for name in outer:
            node = node.setdefault(name, {})
            if not isinstance(node, dict):
                raise ValueError(f"{path}: {'.'.join(outer)} must be a mapping")
        node[last] = value
    hand = _parse(raw, path)
    if "preshape" in dict(overrides) and not hand.preshape_joints:
        raise ValueError(f"hand.preshape: {hand.name} has no preshape joints")
    if "follower_effort" in dict(overrides) and not hand.follower_joints:
        raise ValueError(f"hand.follower_effort: {hand.name}'s fingers have no followers")
    return hand


def _parse(raw, path) -> Hand:
    """The ``Hand`` of a parsed description ``raw`` (read from ``path``): every key's type,
    range and reference to the URDF checked, each mistake one ``ValueError`` naming it."""

    def need(node, key, where=""):
        if key not in node:
            raise ValueError(f"{path}: {where}{key} is missing")
        return node[key]

    def mapping(node, key, where=""):
        value = need(node, key, where)
        if not isinstance(value, dict):
            raise ValueError(f"{path}: {where}{key} must be a mapping, got {shown(value)}")
        return value

    def name(node, key, where=""):
        value = need(node, key, where)
        if not isinstance(value, str):
            raise ValueError(f"{path}: {where}{key} must be a name, got {shown(value)}")
        return value

    def number(node, key, where=""):
        return RANGES[key].check(need(node, key, where), f"{path}: {where}{key}")

    def names(value, where):
        if not (isinstance(value, list) and all(isinstance(v, str) for v in value)):
            raise ValueError(f"{path}: {where} must be a list of names, got {shown(value)}")
        return tuple(value)

    def drive(node, key, where):
        node = mapping(node, key, where)
        return Drive(
            *(number(node, k, f"{where}{key}.") for k in ("stiffness", "damping", "effort"))
        )

    hand_name = name(raw, "name")
    if not HAND_NAME.fullmatch(hand_name):
        raise ValueError(
            f"{path}: name: {shown(hand_name)} is not a name (letters, digits, _ and -)"
        )
    folder = path.parent.resolve()
    urdf = _inside(folder, name(raw, "urdf"), f"{path}: urdf")
    links, joints, meshes = _urdf_contents(str(urdf), urdf.stat().st_mtime_ns, str(folder))
    palm = name(raw, "palm")
    parts = mapping(raw, "parts")
    if "palm" not in parts:
        raise ValueError(f"{path}: parts must map hand parts to links, the palm among them")
    pairs = tuple(
        (link, part) for part, links in parts.items() for link in names(links, f"parts.{part}")
    )
    pads = names(need(raw, "pads"), "pads")
    for where, link in (
        [("palm", palm)] + [("parts", p) for p, _ in pairs] + [("pads", p) for p in pads]
    ):
        if link not in links:
            raise ValueError(f"{path}: {where}: {shown(link)} is not a link of {urdf.name}")
    preshape = mapping(raw, "preshape")
    preshape_joints = names(need(preshape, "joints", "preshape."), "preshape.joints")
    close = mapping(raw, "close")
    on_stall = need(close, "on_stall", "close.")
    if on_stall not in ON_STALL:
        raise ValueError(f"{path}: close.on_stall must be one of {ON_STALL}, got {shown(on_stall)}")
    backdrivable = need(close, "backdrivable", "close.")
    if not isinstance(backdrivable, bool):
        raise ValueError(
            f"{path}: close.backdrivable must be true or false, got {shown(backdrivable)}"
        )
    coupled = close.get("coupled", False)
    if not isinstance(coupled, bool):
        raise ValueError(f"{path}: close.coupled must be true or false, got {shown(coupled)}")
    specs = need(raw, "fingers")
    if not isinstance(specs, list):
        raise ValueError(f"{path}: fingers must be a list, got {shown(specs)}")
    fingers = []
    for i, spec in enumerate(specs):
        where = f"fingers[{i}]."
        if not isinstance(spec, dict):
            raise ValueError(f"{path}: fingers[{i}] must be a mapping, got {shown(spec)}")
        follower = name(spec, "follower", where) if "follower" in spec else None
        finger = Finger(
            part=name(spec, "part", where),
            joint=name(spec, "joint", where),
            closed=number(spec, "closed", where),
            contact_link=name(spec, "contact_link", where),
            follower=follower,
            follower_closed=number(spec, "follower_closed", where) if follower else None,
        )
        if finger.part not in parts:
            raise ValueError(f"{path}: {where}part: {shown(finger.part)} is not one of parts")
        if finger.contact_link not in links:
            raise ValueError(
                f"{path}: {where}contact_link: {shown(finger.contact_link)} is no link"
            )
        fingers.append(finger)
    if len(fingers) < 2:
        raise ValueError(f"{path}: fingers: a hand needs at least two fingers")
    if len({f.part for f in fingers}) < len(fingers):
        raise ValueError(f"{path}: fingers: each finger is a part of its own")
    if len({f.follower is None for f in fingers}) > 1 or (
        fingers[0].follower and len({f.follower_closed / f.closed for f in fingers}) > 1
    ):
        raise ValueError(f"{path}: fingers: every finger has a follower or none, at one ratio")
    if coupled and (len({f.closed for f in fingers}) > 1 or fingers[0].follower):
        raise ValueError(f"{path}: close.coupled: coupled fingers have one stroke and no follower")
    driven = (
        preshape_joints
        + tuple(f.joint for f in fingers)
        + tuple(f.follower for f in fingers if f.follower)
    )
    for joint in driven:
        if joint not in joints:
            raise ValueError(f"{path}: {shown(joint)} is not a moving joint of {urdf.name}")
        if driven.count(joint) > 1:
            raise ValueError(f"{path}: joint {joint!r} is driven twice (one role per joint)")
    axes = _tool_axes(raw.get("tool_axes", {}), path)
    if preshape_joints:
        low, high = _preshape_range(preshape.get("range", [0.0, 0.0]), path)
        value = RANGES["preshape"].check(
            need(preshape, "value", "preshape."), f"{path}: preshape.value"
        )
        if not low <= value <= high:
            raise ValueError(f"{path}: preshape.value must be in [{low}, {high}], got {value}")
        preshape_drive = drive(preshape, "drive", "preshape.")
    else:
        low = high = value = 0.0
        preshape_drive = None
    return Hand(
        name=hand_name,
        description=path,
        urdf=urdf,
        meshes=meshes,
        palm=palm,
        parts=pairs,
        pads=pads,
        grasp_depth=number(raw, "grasp_depth"),
        approach_axis=axes[0],
        closing_axis=axes[1],
        pregrasp_distance=number(raw, "pregrasp_distance"),
        preshape_joints=preshape_joints,
        preshape=value,
        preshape_range=(low, high),
        preshape_drive=preshape_drive,
        fingers=tuple(fingers),
        close_speed=number(close, "speed", "close."),
        drive=drive(close, "drive", "close."),
        follower_drive=drive(close, "follower_drive", "close.") if fingers[0].follower else None,
        stall_velocity=number(close, "stall_velocity", "close."),
        on_stall=on_stall,
        backdrivable=backdrivable,
        coupled=coupled,
    )


def _preshape_range(value, path) -> tuple:
    if not (isinstance(value, list) and len(value) == 2):
        raise ValueError(f"{path}: preshape.range must be [low, high], got {shown(value)}")
    low, high = (RANGES["preshape"].check(v, f"{path}: preshape.range") for v in value)
    if low > high:
        raise ValueError(f"{path}: preshape.range must be [low, high], got {shown(value)}")
    return low, high


def _tool_axes(spec, path) -> tuple:
    """(approach, closing) unit axes of the root link (default +z and +y); they must be
    perpendicular unit vectors."""
    import numpy as np

    if not isinstance(spec, dict):
        raise ValueError(
            f"{path}: tool_axes must be a mapping (approach, closing), got {shown(spec)}"
        )
    axes = []
    for key, default in (("approach", (0.0, 0.0, 1.0)), ("closing", (0.0, 1.0, 0.0))):
        axis = spec.get(key, default)
        numbers = isinstance(axis, (list, tuple)) and all(
            isinstance(v, (int, float)) and not isinstance(v, bool) for v in axis
        )
        vector = np.asarray(axis, dtype=float) if numbers else None
        if vector is None or vector.shape != (3,) or not abs(np.linalg.norm(vector) - 1) <= 1e-6:
            raise ValueError(
                f"{path}: tool_axes.{key} must be a unit vector [x, y, z], got {shown(axis)}"
            )
        axes.append(tuple(float(v) for v in vector))
    if abs(np.dot(*axes)) > 1e-6:
        raise ValueError(f"{path}: tool_axes: approach and closing must be perpendicular")
    return tuple(axes)


def _inside(folder: Path, name: str, where: str) -> Path:
    """``name`` (relative to ``folder``, the hand's folder) as a path, if it is a file
    inside that folder; else ``ValueError`` saying which rule it breaks."""
    if "://" in name:
        raise ValueError(
            f"{where}: {shown(name)}: URLs (package://) are not resolved; give a path "
            "relative to the description's folder"
        )
    path = (folder / name).resolve()
    if not path.is_relative_to(folder):
        raise ValueError(f"{where}: {shown(name)} lies outside the hand's folder {folder}")
    if not path.is_file():
        raise ValueError(f"{where}: {path}: no such file")
    return path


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
def _urdf_contents(urdf, modified, folder) -> tuple:
    """(link names, names of the joints that move, the meshes' resolved paths) of a URDF in
    the hand's ``folder``: every mesh, collision or visual, a file inside that folder in a
    format both engines and rerun read (:data:`MESH_SUFFIXES`), of at most
    :data:`MAX_MESH_FACES` faces."""
    folder = Path(folder)
    if Path(urdf).stat().st_size > MAX_URDF_BYTES:
        raise ValueError(f"{urdf}: over {MAX_URDF_BYTES} bytes, not a hand's URDF")
    try:
        root = ET.parse(urdf).getroot()
    except ET.ParseError as error:
        raise ValueError(f"{urdf}: not valid XML: {error}") from None
    except UnicodeDecodeError:
        raise ValueError(f"{urdf}: not a text file (a URDF is XML)") from None
    if root.tag != "robot":
        raise ValueError(f"{urdf}: a URDF's root element is <robot>, got <{root.tag}>")
    links = {link.get("name") for link in root.iter("link")}
    joints = {j.get("name") for j in root.iter("joint") if j.get("type") != "fixed"}
    meshes = []
    for link in root.iter("link"):
        for kind in ("collision", "visual"):
            for mesh in link.findall(f"{kind}/geometry/mesh"):
                where = f"{urdf}: link {link.get('name')!r} {kind} mesh"
                path = _inside(folder, mesh.get("filename") or "", where)
                _check_mesh(str(path), path.stat().st_mtime_ns, where)
                meshes.append(path)
    return links, joints, tuple(dict.fromkeys(meshes))


@lru_cache(maxsize=64)
def _check_mesh(path, modified, where) -> None:
    """Refuse a hand mesh the engines could not load, or one too large for a job's memory."""
    import trimesh

    if Path(path).suffix.lower() not in MESH_SUFFIXES:
        raise ValueError(f"{where}: {path}: not a mesh file ({', '.join(MESH_SUFFIXES)})")
    if Path(path).stat().st_size > MAX_MESH_BYTES:
        raise ValueError(f"{where}: {path}: over {MAX_MESH_BYTES} bytes; simplify the mesh")
    try:
        mesh = trimesh.load(path, force="mesh", process=False)
        faces = len(mesh.faces)
    except Exception:  # trimesh raises many kinds of errors for a file it cannot read
        faces = 0
    if faces == 0:
        raise ValueError(f"{where}: {path}: not a mesh (no faces could be read)")
    if faces > MAX_MESH_FACES:
        raise ValueError(
            f"{where}: {path}: {faces} faces, more than {MAX_MESH_FACES}; simplify the mesh"
        )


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


def check_loaded(hand: Hand, loaded: dict, engine: str) -> None:
    """Stop where ``engine`` loaded fewer collision shapes on a link (``loaded``: link name ->
    shapes) than the URDF gives it: a part it could not load would label without it."""
    for link in ET.parse(hand.urdf).getroot().iter("link"):
        expected = len(link.findall("collision"))
        if loaded.get(link.get("name"), 0) < expected:
            raise ValueError(
                f"{hand.urdf}: {engine} loaded {loaded.get(link.get('name'), 0)} of the "
                f"{expected} collision shapes of link {link.get('name')!r}"
            )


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
        for mesh in link.findall("collision/geometry/mesh"):  # resolved where the URDF is,
            mesh.set("filename", str((hand.urdf.parent / mesh.get("filename")).resolve()))
    # the copy lives elsewhere: its meshes' paths are absolute, and MuJoCo keeps them whole
    # (its URDF reader strips a mesh's folder by default)
    ET.SubElement(ET.SubElement(robot, "mujoco"), "compiler", strippath="false")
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
