"""What a grasp trial needs from a physics engine: the scene contract both engines keep.

A scene holds one trial: the object (held still until ``release``, in its own frame, which
is the world frame) and the hand on its virtual wrist with its tool frame at the grasp pose.
The trial (``graspstudy.sim.trial``) runs the controller's phases against this contract
alone; only building, stepping and sensing are per engine (``sapien_scene.SapienScene``,
``mujoco_scene.MujocoScene``; ``engines`` holds the list and opens a scene of either).

Gravity acts on the object only, as an applied force, so its direction can turn with the
hand (the hold test); the hand itself is carried by its (virtual) arm and feels none.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

STABILITY_PERIOD = 8  # steps between checks for a NaN or exploding state
CONTACT_SEPARATION = 1e-3  # m: contact points closer than this touch


class Unstable(Exception):
    """The simulation produced a NaN or exploding state."""


class GraspScene(Protocol):
    """The contract (tests/sim/test_scene_contract.py holds both engines to it).

    Joint state: ``index`` (joint name -> its position in ``qpos()``, ``qvel()`` and
    ``target``) over the six wrist joints and the eight finger joints (``qpos()`` and
    ``qvel()`` may be views of the engine's state: read them before the next step);
    ``target`` the drive targets (rad or m), sent with ``apply_targets(names)`` or, in hot
    loops, through ``target_setters(names)`` (one callable per joint taking its target).
    """

    dt: float  # s per step
    time: float  # s simulated
    step_count: int
    index: dict
    target: np.ndarray
    finger_joint_names: tuple  # the finger joints, in the order frames keep them
    links: dict  # link name -> the engine's key for it, as object_contacts() yields
    gravity_force: np.ndarray  # the object's weight (N, world)
    grasp_rotation: np.ndarray  # 3 x 3, the grasp (tool) frame's axes in the world

    def apply_targets(self, names) -> None: ...

    def target_setters(self, names) -> list: ...

    def qpos(self) -> np.ndarray: ...

    def qvel(self) -> np.ndarray: ...

    def set_joint_limits(self, name: str, lower: float, upper: float) -> None: ...

    def step(self, gravity=None) -> None:
        """One step, under the force ``gravity`` (N, world) on the object if given; every
        ``STABILITY_PERIOD`` steps a NaN or exploding state raises ``Unstable``."""

    def release(self) -> None:
        """The object, held still until now, moves freely from here on."""

    def object_contacts(self):
        """(link key, its contact points within ``CONTACT_SEPARATION``) per hand link
        touching the object."""

    def touching(self) -> bool: ...

    def contacts(self) -> tuple:
        """(frozenset of the touching hand parts, the Barrett's f1, f2, f3, palm; contacts)."""

    def contact_forces(self) -> tuple:
        """(points, unit normals, friction coefficients) of the hand's contacts on the
        object in the world, each normal the direction the hand pushes the object, each
        coefficient the one the engine applies to that pair of materials (a palm contact's
        is not a pad's), sorted (``sorted_contacts``)."""

    def hand_rotation(self) -> np.ndarray:
        """3 x 3: the tool frame's axes in the world now."""

    def link_pose(self, name: str) -> np.ndarray:
        """A link's pose in the world now (a grasp row)."""

    def relative_object_pose(self):
        """The object's pose in the tool frame now, in the engine's own pose type."""

    def object_motion(self, reference) -> tuple:
        """(displacement m, rotation rad) of the object relative to the hand since its
        relative pose was ``reference``: how far the object point at the grasp centre then
        moved, and the angle it turned."""

    def frame(self) -> tuple:
        """(palm pose row, finger joint values, object pose row, contact points) now."""


def pose_row(position, quaternion) -> np.ndarray:
    return np.concatenate([position, quaternion])  # x, y, z, qw, qx, qy, qz


def sorted_contacts(points, normals, friction) -> tuple:
    """Contacts as float arrays (k x 3, k x 3, k) in lexicographic order of point and
    normal: an engine lists them in no fixed order, and a hull of them is then computed
    alike in every run."""
    points = np.array(points, dtype=float).reshape(-1, 3)
    normals = np.array(normals, dtype=float).reshape(-1, 3)
    friction = np.array(friction, dtype=float).reshape(-1)
    order = np.lexsort(np.column_stack([points, normals]).T[::-1])
    return points[order], normals[order], friction[order]


def frame_points(points) -> np.ndarray:
    """Contact points as a frame records them: float32 rows (x, y, z) in lexicographic
    order. An engine reports a step's contacts in an order of its own (PhysX's varies from
    run to run with its memory layout), so a recording is the same in every run."""
    rows = np.array(points, dtype=np.float32).reshape(-1, 3)
    return rows[np.lexsort(rows.T[::-1])]
