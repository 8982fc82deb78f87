"""One grasp trial's scene in SAPIEN (CPU PhysX, no render device): the object, the hand on
its virtual wrist, stepping with a stability watch, and what the hand senses (the contract
of ``scene.GraspScene``)."""

from __future__ import annotations

import warnings
from functools import lru_cache
from operator import itemgetter

import numpy as np

from .hand import WRIST_GAINS, WRIST_JOINTS, check_loaded, collision_urdf
from .scene import (
    CONTACT_SEPARATION,
    STABILITY_PERIOD,
    Unstable,
    frame_points,
    pose_row,
    sorted_contacts,
)

ZERO_TORQUE = np.zeros(3, dtype=np.float32)
# a coupled hand's joints (hand.coupled) are held equal by a fixed tendon this stiff (N/m,
# N s/m along q_first - q_other), solved with at least this many position iterations: at
# PhysX's 8 the 70 N Franka jaws, one pressed on an object 2 cm off-centre, part by 2.6 mm,
# at 32 by 0.15 mm (tests/sim/test_parallel_jaw.py holds it)
TENDON_STIFFNESS = 1e7
TENDON_DAMPING = 100.0
COUPLED_ITERATIONS = 32


@lru_cache(maxsize=4)
def _hand_builder(hand):
    """The hand's articulation builder, parsed and configured once per process (that costs
    more than a short trial) and built into each trial's fresh scene, with the finger pads'
    material (its friction is set per trial: noisy executions vary it)."""
    import sapien
    from sapien import physx

    scene = sapien.Scene([physx.PhysxCpuSystem()])
    loader = scene.create_urdf_loader()
    loader.fix_root_link = True
    builder = loader.load_file_as_articulation_builder(collision_urdf(hand))
    if hand.meshes:  # SAPIEN logs a mesh it cannot read as it builds, and goes on without it
        built = builder.build(fix_root_link=True)
        check_loaded(
            hand, {link.name: len(link.collision_shapes) for link in built.links}, "SAPIEN"
        )
    pad = physx.PhysxMaterial(1.0, 1.0, 0.0)
    for link in builder.link_builders:
        link.collision_groups[2] = 1  # the hand's links never collide with each other
        if link.name in hand.pads:
            for record in link.collision_records:
                record.material = pad
    return builder, scene, pad


def configure_physx(p):
    """PhysX's process-wide settings for the trials of parameters ``p``."""
    # no render device here, and none is needed: SAPIEN's fallback notice is noise
    warnings.filterwarnings("ignore", message="Failed to find system libvulkan")
    import sapien
    from sapien import physx

    sapien.set_log_level("error")
    # gravity is applied to the object by hand (it turns with the hand in the hold test)
    physx.set_scene_config(
        gravity=np.zeros(3, dtype=np.float32), enable_enhanced_determinism=True, cpu_workers=0
    )
    physx.set_body_config(
        solver_position_iterations=int(p["solver_position_iterations"]),
        solver_velocity_iterations=int(p["solver_velocity_iterations"]),
    )
    physx.set_shape_config(contact_offset=p["contact_offset"], rest_offset=0.0)


def _row(pose) -> np.ndarray:
    return pose_row(pose.p, pose.q)


class SapienScene:
    """A fresh scene with ``obj`` (kinematic, in its own frame, which is the world frame)
    and the hand with its tool frame at ``pose`` (a grasp row), backed off
    the hand's ``pregrasp_distance`` along -z, fingers open at its preshape."""

    def __init__(self, obj, pose, params):
        import sapien
        from sapien import physx

        self.sapien, self.physx = sapien, physx
        self.p = params
        self.dt = params["timestep"]
        self.max_speed_squared = params["max_speed"] ** 2
        self.time = 0.0
        self.step_count = 0
        self.scene = sapien.Scene([physx.PhysxCpuSystem()])
        self.scene.set_timestep(self.dt)
        self.system = self.scene.physx_system
        self.step_physics = self.system.step  # the bare PhysX step (the benchmark times it)
        self.body = self._add_object(obj)
        self.grasp = sapien.Pose(p=pose[:3], q=pose[3:])
        self.grasp_rotation = self.grasp.to_transformation_matrix()[:3, :3]
        self.hand = self._add_hand()

    # --- building -----------------------------------------------------------------------

    def _add_object(self, obj):
        sapien, physx = self.sapien, self.physx
        body = physx.PhysxRigidDynamicComponent()
        material = physx.PhysxMaterial(obj.friction, obj.friction, 0.0)
        for part in obj.parts:
            shape = physx.PhysxCollisionShapeConvexMesh(
                np.asarray(part.vertices, dtype=np.float32), np.ones(3, dtype=np.float32), material
            )
            body.attach(shape)
        mass, com, axes, moments = obj.principal_inertia()
        body.set_mass(mass)
        body.set_cmass_local_pose(sapien.Pose(p=com, q=axes))
        body.set_inertia(moments.astype(np.float32))
        body.set_disable_gravity(True)
        body.set_kinematic(True)
        entity = sapien.Entity()
        entity.set_name("object")
        entity.add_component(body)
        self.scene.add_entity(entity)
        self.gravity_force = np.array([0.0, 0.0, -mass * self.p["gravity"]])
        return body

    def _add_hand(self):
        hand_description = self.p["hand"]
        builder, _, pad = _hand_builder(hand_description)
        # one trial runs at a time: the shared material holds this trial's friction
        pad.static_friction = pad.dynamic_friction = self.p["finger_friction"]
        builder.set_scene(self.scene)
        hand = builder.build(fix_root_link=True)
        hand.set_root_pose(self.grasp)
        self.links = {link.name: link for link in hand.links}
        self.palm = hand_description.palm
        part_of = hand_description.part_of
        self.part_of = {}  # link component -> the hand part it belongs to (f1, ..., palm)
        for link in hand.links:
            link.disable_gravity = True
            if link.name in part_of:
                self.part_of[link] = part_of[link.name]
        iterations = int(self.p["solver_position_iterations"])
        if hand_description.coupled:
            self._couple(hand, hand_description.closing_joints)
            iterations = max(iterations, COUPLED_ITERATIONS)
        hand.set_solver_position_iterations(iterations)
        hand.set_solver_velocity_iterations(int(self.p["solver_velocity_iterations"]))
        self.joints = {joint.name: joint for joint in hand.active_joints}
        self.index = {joint.name: i for i, joint in enumerate(hand.active_joints)}
        # the finger joints (not the virtual wrist), whose values recordings keep
        self.finger_joint_names = tuple(n for n in self.joints if n not in WRIST_JOINTS)
        self._finger_values = itemgetter(*(self.index[n] for n in self.finger_joint_names))
        for i, name in enumerate(WRIST_JOINTS):
            kind = "prismatic" if i < 3 else "revolute"
            self.joints[name].set_drive_property(*WRIST_GAINS[kind])
        for name in hand_description.finger_joints:
            drive = hand_description.drive_of(name)
            self.joints[name].set_drive_property(drive.stiffness, drive.damping, drive.effort)
        qpos = np.zeros(hand.dof)
        qpos[self.index["wrist_z"]] = -hand_description.pregrasp_distance
        for name in hand_description.preshape_joints:
            qpos[self.index[name]] = hand_description.preshape
        hand.set_qpos(qpos)
        self.target = qpos.copy()
        self.hand = hand
        self.apply_targets(self.joints)
        return hand

    @staticmethod
    def _couple(hand, names):
        """Hold the joints ``names`` equal: a stiff PhysX fixed tendon of length
        q_first - q_other from their common parent link, one for each other joint."""
        joints = {joint.name: joint for joint in hand.active_joints}
        first, *others = (joints[name] for name in names)
        for other in others:
            if other.parent_link != first.parent_link:
                raise ValueError(f"coupled joints {first.name}, {other.name}: not on one link")
            hand.create_fixed_tendon(
                [first.parent_link, first.child_link, other.child_link],
                [0.0, 1.0, -1.0],
                [0.0, 1.0, -1.0],
                stiffness=TENDON_STIFFNESS,
                damping=TENDON_DAMPING,
            )

    def apply_targets(self, names):
        """Send the joints ``names`` their targets in ``self.target``."""
        for name in names:
            self.joints[name].set_drive_target(float(self.target[self.index[name]]))

    def target_setters(self, names):
        return [self.joints[name].set_drive_target for name in names]

    def qpos(self):
        return self.hand.qpos  # float32, as PhysX keeps it

    def qvel(self):
        return self.hand.qvel

    def set_joint_limits(self, name, lower, upper):
        self.joints[name].set_limits(np.array([[lower, upper]]))

    def release(self):
        self.body.set_kinematic(False)

    # --- stepping -----------------------------------------------------------------------

    def step(self, gravity=None):
        """One PhysX step, under the force ``gravity`` on the object if given; every
        ``STABILITY_PERIOD`` steps a NaN or exploding state raises ``Unstable``."""
        if gravity is not None:
            self.body.add_force_torque(gravity, ZERO_TORQUE)
        self.step_physics()
        self.time += self.dt
        self.step_count += 1
        if self.step_count % STABILITY_PERIOD == 0:
            self._check_stable()

    def _check_stable(self):
        # written so that NaN fails each comparison
        pose = self.body.entity_pose
        if not abs(float(pose.p.sum()) + float(pose.q.sum())) < np.inf:
            raise Unstable("non-finite object pose")
        velocity = self.body.linear_velocity
        if not float(velocity @ velocity) <= self.max_speed_squared:
            raise Unstable("object speed beyond max_speed")
        if not abs(float(self.hand.qpos.sum())) < np.inf:
            raise Unstable("non-finite hand state")

    # --- sensing ------------------------------------------------------------------------

    def _object_contact_pairs(self):
        """(the PhysX contact, hand link component, its contact points within
        ``CONTACT_SEPARATION``, +1 if the object is the pair's first body else -1) for each
        link touching the object."""
        body, part_of = self.body, self.part_of
        for contact in self.system.get_contacts():
            a, b = contact.bodies
            other = b if a is body else a if b is body else None
            if other is None or other not in part_of:
                continue
            touching = [pt for pt in contact.points if pt.separation < CONTACT_SEPARATION]
            if touching:
                yield contact, other, touching, 1.0 if a is body else -1.0

    def object_contacts(self):
        """(hand link component, its contact points within ``CONTACT_SEPARATION``) for each
        link touching the object."""
        for _, other, touching, _ in self._object_contact_pairs():
            yield other, touching

    def touching(self) -> bool:
        return next(self.object_contacts(), None) is not None

    def contacts(self):
        """(frozenset of the touching hand parts, the Barrett's f1, f2, f3, palm; contacts)."""
        parts, points = set(), []
        for link, touching in self.object_contacts():
            parts.add(self.part_of[link])
            points.extend(pt.position for pt in touching)
        return frozenset(parts), points

    def contact_forces(self):
        """(points, unit normals, friction coefficients) of the hand's contacts on the
        object, in the world, each normal the direction the hand pushes the object (PhysX's
        normal points the way its first shape must move to leave the second), each
        coefficient the one PhysX applies to the pair: the mean of its two shapes'
        materials (PhysX's default combine mode; static and dynamic are equal here)."""
        points, normals, friction = [], [], []
        for contact, _, touching, sign in self._object_contact_pairs():
            mu = np.mean([shape.physical_material.static_friction for shape in contact.shapes])
            for pt in touching:
                points.append(pt.position)
                normals.append(sign * np.asarray(pt.normal, dtype=float))
                friction.append(mu)
        return sorted_contacts(points, normals, friction)

    def hand_frame(self):
        """The tool frame's pose in the world (the grasp frame, moved with the hand)."""
        return self.links["wrist_yaw_link"].entity_pose

    def hand_rotation(self):
        return self.hand_frame().to_transformation_matrix()[:3, :3]

    def link_pose(self, name):
        return _row(self.links[name].entity_pose)

    def relative_object_pose(self):
        return self.hand_frame().inv() * self.body.entity_pose

    def object_motion(self, reference):
        moved = reference.inv() * self.relative_object_pose()
        displacement = float(np.linalg.norm((reference * moved * reference.inv()).p))
        return displacement, float(2 * np.arccos(min(1.0, abs(moved.q[0]))))

    def frame(self):
        """(palm pose row, finger joint values, object pose row, contact points) now."""
        return (
            _row(self.links[self.palm].entity_pose),
            self._finger_values(self.hand.qpos.tolist()),
            _row(self.body.entity_pose),
            frame_points(self.contacts()[1]),
        )
