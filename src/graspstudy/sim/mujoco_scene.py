"""One grasp trial's scene in MuJoCo: the same hand file, object parts, drives and trial as
SAPIEN's (``sapien_scene``), behind the contract of ``scene.GraspScene``.

The hand is the project's URDF as MuJoCo compiles it (the collision-only copy with the
virtual wrist, ``hand.simulation_urdf``), its static links kept as bodies so the palm's
pose can be read. Each joint gets a position actuator with the gains and force limits
SAPIEN's drives have (a PhysX drive and a MuJoCo position actuator are the same law:
``kp (target - q) - kv qdot``, clipped to the force limit). The model is compiled once per
object and settings; a trial moves the virtual wrist's root to its grasp pose and resets
the state, which costs far less than compiling.

Contacts (``simulation.mujoco``; docs/robot.md, "The second engine: MuJoCo", says why):
elliptic friction cones with ``impratio``, ``condim`` 4 (torsional friction, a soft finger
pad's), ``solref``/``solimp`` per geom. A pair's friction is what PhysX gives it, the mean
of the two materials' coefficients: MuJoCo takes the larger of two geoms' coefficients,
so finger and palm geoms carry their pair's mean and the object the smaller of the two.
Hand geoms sense contacts within ``CONTACT_SEPARATION`` (``margin`` with an equal ``gap``:
reported there, pushing only when they touch).

The object is held still until ``release``: a free body put back at its pose with zero
velocity after every step (PhysX's kinematic body, at the resolution of a step).
"""

from __future__ import annotations

import warnings
from functools import partial

import numpy as np

from ..base.params import Range, shown, with_defaults
from .hand import WRIST_GAINS, WRIST_JOINTS, check_loaded, collision_urdf
from .scene import (
    CONTACT_SEPARATION,
    STABILITY_PERIOD,
    Unstable,
    frame_points,
    pose_row,
    sorted_contacts,
)

# The `simulation.mujoco` block: MuJoCo's own settings (docs/robot.md, "The second engine: MuJoCo").
MUJOCO_DEFAULTS = {
    # s: half MuJoCo's default; at 2 ms the labels still depend on the step (docs/robot.md)
    "timestep": 0.001,
    "integrator": "implicitfast",  # actuator damping integrated implicitly
    "cone": "elliptic",
    "impratio": 10.0,  # frictional-to-normal impedance: harder friction, less creep
    "condim": 4,  # normal, two tangential and torsional friction
    "torsional_friction": 0.005,  # m, MuJoCo's default torsional coefficient
    "solref": [0.002, 1.0],  # contact time constant (s: two timesteps) and damping ratio
    "solimp": [0.95, 0.99, 0.001],  # impedance from 0.95 to 0.99 over 1 mm of penetration
    "iterations": 100,  # constraint solver (Newton) iterations, MuJoCo's default
    "noslip_iterations": 0,  # MuJoCo's post-pass that removes slip in the friction cones
}
INTEGRATORS = ("euler", "implicitfast", "implicit", "rk4")
CONES = ("pyramidal", "elliptic")
CONDIMS = (1, 3, 4, 6)
# SAPIEN's palm carries PhysX's default material (0.3), the finger links the pads'
PALM_FRICTION = 0.3
OBJECT_NAME = "object"
# the plausible values of each setting (the schema states them too; a test holds them equal)
MUJOCO_RANGES = {
    "timestep": Range(1e-5, 0.01, "s"),
    "impratio": Range(1.0, 1000.0),
    "torsional_friction": Range(0.0, 0.1, "m"),
    "iterations": Range(1, 10_000, integer=True),
    "noslip_iterations": Range(0, 1000, integer=True),
}
# solref: MuJoCo takes a negative number there for another law and replaces what it cannot
# use without a word, so only the time constant-damping ratio form with positive values
SOLREF_RANGES = {"time constant": Range(2e-5, 1.0, "s"), "damping ratio": Range(0.1, 10.0)}
SOLIMP_RANGES = {
    "dmin": Range(1e-4, 0.9999),
    "dmax": Range(1e-4, 0.9999),
    "width": Range(1e-6, 0.1, "m"),
}


def check_mujoco(settings) -> dict:
    """The ``simulation.mujoco`` block with its defaults; a bad value raises ``ValueError``
    naming its key."""
    if not isinstance(settings, dict):
        raise ValueError(f"simulation parameter mujoco must be a mapping, got {settings!r}")
    s = with_defaults(settings, MUJOCO_DEFAULTS, "simulation.mujoco")
    choices = {"integrator": INTEGRATORS, "cone": CONES, "condim": CONDIMS}
    for key, allowed in choices.items():
        if s[key] not in allowed:
            raise ValueError(f"simulation.mujoco.{key} must be one of {allowed}, got {s[key]!r}")
    for key, bounds in MUJOCO_RANGES.items():
        s[key] = bounds.check(s[key], f"simulation.mujoco.{key}")
    for key, parts in (("solref", SOLREF_RANGES), ("solimp", SOLIMP_RANGES)):
        value = s[key]
        if not (isinstance(value, (list, tuple)) and len(value) == len(parts)):
            raise ValueError(
                f"simulation.mujoco.{key} must be {len(parts)} numbers, got {shown(value)}"
            )
        s[key] = [
            bounds.check(v, f"simulation.mujoco.{key}[{i}] ({what})")
            for i, (v, (what, bounds)) in enumerate(zip(value, parts.items()))
        ]
    if s["solref"][0] < 2 * s["timestep"]:
        raise ValueError(
            f"simulation.mujoco.solref's time constant {s['solref'][0]} is below two timesteps "
            f"({2 * s['timestep']}): MuJoCo's contacts would be unstable"
        )
    if not s["solimp"][0] <= s["solimp"][1]:
        raise ValueError(f"simulation.mujoco.solimp needs dmin <= dmax, got {s['solimp']}")
    return s


def _solimp(s):
    """MuJoCo's five impedance numbers: the three given, then its default midpoint and power."""
    return [*s["solimp"], 0.5, 2.0]


def _drive(hand, name):
    """(kp, kv, force limit) of joint ``name``, as SAPIEN drives it."""
    if name in WRIST_JOINTS:
        return WRIST_GAINS["prismatic" if name in WRIST_JOINTS[:3] else "revolute"]
    drive = hand.drive_of(name)
    return drive.stiffness, drive.damping, drive.effort


def configure_mujoco() -> None:
    """MuJoCo's warnings (a diverging state, too many contacts) go to Python's warnings, that
    is the job's log, not to a MUJOCO_LOG.TXT that MuJoCo grows in the working directory."""
    import mujoco

    mujoco.set_mju_user_warning(_warn)


def _warn(message: str) -> None:
    warnings.warn(f"MuJoCo: {message}", RuntimeWarning, stacklevel=2)


def build_model(obj, params):
    """The compiled MuJoCo model of ``obj`` and the hand for ``params``."""
    import mujoco

    s, hand = params["mujoco"], params["hand"]
    spec = mujoco.MjSpec.from_file(collision_urdf(hand))
    spec.compiler.fusestatic = False  # keep the palm a body of its own
    check_loaded(hand, {body.name: len(body.geoms) for body in spec.bodies}, "MuJoCo")
    option = spec.option
    option.timestep = s["timestep"]
    option.gravity = [0.0, 0.0, 0.0]  # applied to the object by hand, as in SAPIEN
    option.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{s['integrator'].upper()}")
    option.cone = getattr(mujoco.mjtCone, f"mjCONE_{s['cone'].upper()}")
    option.impratio = s["impratio"]
    option.iterations = int(s["iterations"])
    option.noslip_iterations = int(s["noslip_iterations"])
    friction = [1.0, s["torsional_friction"], 0.0001]
    for geom in spec.geoms:  # the hand's: sense within CONTACT_SEPARATION, never each other
        geom.contype, geom.conaffinity = 1, 2
        geom.margin = geom.gap = CONTACT_SEPARATION
        geom.condim = s["condim"]
        geom.friction = friction
        geom.solref, geom.solimp = s["solref"], _solimp(s)
    for joint in spec.joints:
        # joint limits as stiff as contacts: MuJoCo's limits are soft in acceleration
        # terms, and at its default time constant (0.02 s) the light finger links' limits
        # give way to the drives by 0.3-0.5 rad
        joint.solref_limit, joint.solimp_limit = s["solref"], _solimp(s)
    for name in WRIST_JOINTS + hand.finger_joints:
        kp, kv, limit = _drive(hand, name)
        actuator = spec.add_actuator(name=name, target=name, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        actuator.set_to_position(kp=kp, kv=kv)
        actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
        actuator.forcerange = [-limit, limit]
    if hand.coupled:  # one motor: every closing joint held equal to the first
        first, *others = hand.closing_joints
        for other in others:
            equality = spec.add_equality(type=mujoco.mjtEq.mjEQ_JOINT, name1=other, name2=first)
            polynomial = np.zeros(len(equality.data))  # q_other = 0 + 1 q_first
            polynomial[1] = 1.0
            equality.data = polynomial
            # as stiff as contacts; MuJoCo's default impedance (at the contacts' own the jaws
            # chatter on a box they squeeze between them)
            equality.solref = s["solref"]
    body = spec.worldbody.add_body(name=OBJECT_NAME)
    body.add_freejoint()
    mass, com, axes, moments = obj.principal_inertia()
    body.explicitinertial = True
    body.mass, body.ipos, body.iquat, body.inertia = mass, com, axes, moments
    for i, part in enumerate(obj.parts):
        mesh = spec.add_mesh(name=f"part_{i:03d}")
        mesh.uservert = np.asarray(part.vertices, dtype=float).ravel()
        mesh.userface = np.asarray(part.faces, dtype=np.int32).ravel()
        mesh.inertia = mujoco.mjtMeshInertia.mjMESH_INERTIA_SHELL  # thin parts compile too
        geom = body.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh.name)
        geom.contype, geom.conaffinity = 2, 1
        geom.condim = s["condim"]
        geom.friction = friction
        geom.solref, geom.solimp = s["solref"], _solimp(s)
        geom.density = 0.0  # the body's inertia is the object's, set above
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    return spec.compile()


_MODEL = {}  # the last object's compiled model: one object per labeling process


def _model(obj, params):
    key = (id(obj), params["hand"], repr(sorted(params["mujoco"].items())))
    if _MODEL.get("key") != key or _MODEL.get("obj") is not obj:
        _MODEL.clear()
        _MODEL.update(key=key, obj=obj, model=build_model(obj, params))
    return _MODEL["model"]


def _rotation(quaternion) -> np.ndarray:
    import mujoco

    matrix = np.empty(9)
    mujoco.mju_quat2Mat(matrix, np.asarray(quaternion, dtype=float))
    return matrix.reshape(3, 3)


class MujocoScene:
    """A fresh trial state with ``obj`` (held still, in its own frame, which is the world
    frame) and the hand with its tool frame at ``pose`` (a grasp row), backed off
    the hand's ``pregrasp_distance`` along -z, fingers open at its preshape."""

    def __init__(self, obj, pose, params):
        import mujoco

        self.mujoco = mujoco
        self.p = params
        m = self.model = _model(obj, params)
        self.data = d = mujoco.MjData(m)
        self.step_physics = partial(mujoco.mj_step, m, d)  # the bare step (the benchmark times it)
        self.dt = m.opt.timestep
        self.max_speed_squared = params["max_speed"] ** 2
        self.time = 0.0
        self.step_count = 0
        name = lambda kind, i: mujoco.mj_id2name(m, kind, i)  # noqa: E731
        bodies = {name(mujoco.mjtObj.mjOBJ_BODY, i): i for i in range(m.nbody)}
        self.links = bodies
        self.object_body = bodies[OBJECT_NAME]
        hand = self.hand = params["hand"]
        joints = WRIST_JOINTS + hand.finger_joints
        joint_ids = {n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, n) for n in joints}
        order = sorted(joints, key=lambda n: m.jnt_qposadr[joint_ids[n]])
        self.index = {n: int(m.jnt_qposadr[joint_ids[n]]) for n in order}
        self.hand_dofs = len(order)  # the hand's joints come first: one coordinate each
        self.joint_ids = joint_ids
        self.actuator = {n: mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in joints}
        self.finger_joint_names = tuple(n for n in order if n not in WRIST_JOINTS)
        self.object_qpos = int(m.jnt_qposadr[m.body_jntadr[self.object_body]])
        self.object_qvel = int(m.jnt_dofadr[m.body_jntadr[self.object_body]])
        self.object_geoms = m.geom_bodyid == self.object_body
        part_of = hand.part_of
        # hand body -> the hand part it belongs to (f1, ..., palm)
        self.part_of = {i: part_of[n] for n, i in bodies.items() if n in part_of}
        self._reset_model(obj, pose)
        mass = float(m.body_mass[self.object_body])
        self.gravity_force = np.array([0.0, 0.0, -mass * params["gravity"]])
        self.grasp_rotation = _rotation(pose[3:])
        self.home = np.array([0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
        qpos = np.zeros(self.hand_dofs)
        qpos[self.index["wrist_z"]] = -hand.pregrasp_distance
        for joint in hand.preshape_joints:
            qpos[self.index[joint]] = hand.preshape
        d.qpos[: self.hand_dofs] = qpos
        d.qpos[self.object_qpos : self.object_qpos + 7] = self.home
        self.target = qpos.copy()
        self.pinned = True
        self.apply_targets(joints)
        mujoco.mj_forward(m, d)
        self._posed = True

    def _reset_model(self, obj, pose):
        """The model's per-trial fields: the wrist's root at the grasp pose, the finger
        joints' limits (the trial narrows them) and this trial's frictions."""
        m = self.model
        root = self.links[f"{WRIST_JOINTS[0]}_link"]
        m.body_pos[root], m.body_quat[root] = pose[:3], pose[3:]
        for name, limits in self.hand.joint_ranges().items():
            m.jnt_range[self.joint_ids[name]] = limits
        pad = (self.p["finger_friction"] + obj.friction) / 2
        palm = (PALM_FRICTION + obj.friction) / 2
        for geom in range(m.ngeom):
            body = m.geom_bodyid[geom]
            part = self.part_of.get(body)
            if body == self.object_body:
                m.geom_friction[geom, 0] = min(pad, palm)
            elif part is not None:
                m.geom_friction[geom, 0] = palm if part == "palm" else pad

    # --- driving ------------------------------------------------------------------------

    def apply_targets(self, names):
        ctrl = self.data.ctrl
        for name in names:
            ctrl[self.actuator[name]] = self.target[self.index[name]]

    def target_setters(self, names):
        ctrl = self.data.ctrl
        return [lambda value, i=self.actuator[n]: ctrl.__setitem__(i, value) for n in names]

    def qpos(self):
        return self.data.qpos[: self.hand_dofs]  # a view: read it before the next step

    def qvel(self):
        return self.data.qvel[: self.hand_dofs]

    def set_joint_limits(self, name, lower, upper):
        self.model.jnt_range[self.joint_ids[name]] = (lower, upper)

    def release(self):
        self.pinned = False

    # --- stepping -----------------------------------------------------------------------

    def step(self, gravity=None):
        d = self.data
        d.xfrc_applied[self.object_body, :3] = 0.0 if gravity is None else gravity
        self.step_physics()
        if self.pinned:
            d.qpos[self.object_qpos : self.object_qpos + 7] = self.home
            d.qvel[self.object_qvel : self.object_qvel + 6] = 0.0
        self.time += self.dt
        self.step_count += 1
        self._posed = False
        if self.step_count % STABILITY_PERIOD == 0:
            self._check_stable()

    def _sync(self):
        """Body poses of the state now: mj_step leaves those of the step's start."""
        if not self._posed:
            self.mujoco.mj_kinematics(self.model, self.data)
            self._posed = True

    def _check_stable(self):
        d = self.data
        # MuJoCo resets a diverging state itself and counts it as a warning
        if d.warning[self.mujoco.mjtWarning.mjWARN_BADQACC].number:
            raise Unstable("MuJoCo reset a diverging state")
        if not abs(float(d.qpos.sum())) < np.inf:  # written so that NaN fails it
            raise Unstable("non-finite state")
        velocity = d.qvel[self.object_qvel : self.object_qvel + 3]
        if not float(velocity @ velocity) <= self.max_speed_squared:
            raise Unstable("object speed beyond max_speed")

    # --- sensing ------------------------------------------------------------------------

    def _object_contact_pairs(self):
        """(hand body, contact indices within ``CONTACT_SEPARATION``, +1 if the object is
        the pair's second geom else -1) per hand body touching the object."""
        d = self.data
        if not d.ncon:
            return
        contact = d.contact
        geoms = contact.geom
        bodies = self.model.geom_bodyid[geoms]
        on_object = self.object_geoms[geoms]
        close = contact.dist < CONTACT_SEPARATION
        pairs = {}
        for k in np.flatnonzero(close & (on_object[:, 0] != on_object[:, 1])):
            second = bool(on_object[k, 1])
            other = int(bodies[k, 0] if second else bodies[k, 1])
            if other in self.part_of:
                pairs.setdefault(other, ([], 1.0 if second else -1.0))[0].append(k)
        for other, (indices, sign) in pairs.items():
            yield other, indices, sign

    def object_contacts(self):
        positions = self.data.contact.pos
        for other, indices, _ in self._object_contact_pairs():
            yield other, positions[indices]

    def touching(self) -> bool:
        # the trial asks this every step of the approach: the short way (every geom but the
        # object's is the hand's)
        d = self.data
        if not d.ncon:
            return False
        contact = d.contact
        on_object = self.object_geoms[contact.geom]
        return bool(
            ((on_object[:, 0] != on_object[:, 1]) & (contact.dist < CONTACT_SEPARATION)).any()
        )

    def contacts(self):
        parts, points = set(), []
        for body, positions in self.object_contacts():
            parts.add(self.part_of[body])
            points.extend(positions)
        return frozenset(parts), points

    def contact_forces(self):
        """(points, unit normals, friction coefficients): MuJoCo's contact normal points
        from the pair's first geom to its second; its sliding coefficient is the pair's
        (the larger of the two geoms', which ``_reset_model`` makes the hand part's)."""
        points, normals, friction = [], [], []
        contact = self.data.contact
        for _, indices, sign in self._object_contact_pairs():
            points.extend(contact.pos[indices])
            normals.extend(sign * contact.frame[indices, :3])
            friction.extend(contact.friction[indices, 0])
        return sorted_contacts(points, normals, friction)

    def _pose(self, body):
        self._sync()
        d = self.data
        return d.xpos[body].copy(), d.xmat[body].reshape(3, 3).copy()

    def hand_rotation(self):
        return self._pose(self.links["wrist_yaw_link"])[1]

    def link_pose(self, name):
        self._sync()
        body = self.links[name]
        return pose_row(self.data.xpos[body], self.data.xquat[body])

    def relative_object_pose(self):
        """The object's pose in the tool frame: a 4 x 4 transform."""
        return np.linalg.inv(self._transform("wrist_yaw_link")) @ self._transform(OBJECT_NAME)

    def _transform(self, name):
        position, rotation = self._pose(self.links[name])
        transform = np.eye(4)
        transform[:3, :3], transform[:3, 3] = rotation, position
        return transform

    def object_motion(self, reference):
        moved = np.linalg.inv(reference) @ self.relative_object_pose()
        shift = reference @ moved @ np.linalg.inv(reference)
        cosine = (np.trace(moved[:3, :3]) - 1) / 2
        return float(np.linalg.norm(shift[:3, 3])), float(np.arccos(np.clip(cosine, -1, 1)))

    def frame(self):
        self._sync()
        d = self.data
        qpos = d.qpos
        return (
            self.link_pose(self.hand.palm),
            tuple(float(qpos[self.index[n]]) for n in self.finger_joint_names),
            pose_row(d.xpos[self.object_body], d.xquat[self.object_body]),
            frame_points(self.contacts()[1]),
        )
