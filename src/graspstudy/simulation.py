"""The labeling oracle: a SAPIEN (PhysX, CPU) simulation of the Barrett hand executing a grasp.

The grasp pose places the hand's tool frame (``grasp_depth`` in front of the palm, +z the
approach, +y the closing direction of finger 3) at the hypothesis.

One trial, in a fresh scene so that every label depends on its pose alone (deterministic,
whatever the chunking):

1. The object sits in its own frame, which is the world frame, held still (kinematic).
2. The hand starts at the pre-grasp pose, the grasp pose moved back ``pregrasp_distance``
   along its -z; a hand already touching the object there is ``collision_at_pregrasp``.
3. Guarded approach along +z to the grasp pose, stopping at the first contact.
4. The fingers close with limited effort until they stall; a finger whose proximal link is
   blocked by contact lets its distal link close on (TorqueSwitch breakaway).
5. The object is released (dynamic, gravity on); the hand lifts ``lift_height`` and shakes
   (oscillating translation and rotation, ACRONYM-style).
6. The hold is tested under gravity along the six axis directions of the hand frame
   (as DexGraspNet does), so an object resting on an upturned palm does not pass.

Outcome: ``held`` (touching two fingers, or a finger and the palm, and moved little relative
to the hand), ``slipped`` (still touching the hand but moved or not held between two
links), ``dropped`` (lost), ``no_contact`` (the closed hand never touched it),
``collision_at_pregrasp``, or ``sim_unstable`` (NaN or exploding state, caught).

Gravity acts on the object only, as an applied force, so its direction can turn with the
hand in step 6; the hand itself is carried by its (virtual) arm and feels none.
"""

from __future__ import annotations

import tempfile
import warnings
from dataclasses import dataclass, field
from functools import lru_cache
from operator import itemgetter
from pathlib import Path

import numpy as np
import pandas as pd

from .grasps import as_grasp_rows
from .hand import (
    DISTAL_JOINTS,
    DISTAL_LIMIT,
    DISTAL_RATIO,
    PROXIMAL_JOINTS,
    PROXIMAL_LIMIT,
    SPREAD_JOINTS,
    WRIST_JOINTS,
    simulation_urdf,
)
from .params import with_defaults

OUTCOMES = ("held", "slipped", "dropped", "no_contact", "collision_at_pregrasp", "sim_unstable")
RESULT_COLUMNS = ("success", "outcome", "displacement", "rotation", "contact_links",
                  "time_held")

# Every physics and trial parameter, with units; config.yaml's `simulation:` overrides them.
DEFAULTS = {
    "timestep": 1 / 240,              # s
    "solver_position_iterations": 8,  # PhysX TGS iterations, hand and object
    "solver_velocity_iterations": 1,
    "contact_offset": 0.005,          # m, PhysX contact generation distance
    "gravity": 9.81,                  # m/s^2
    "finger_friction": 1.0,           # rubber pads; PhysX averages it with the object's
    "spread": 0.0,                    # rad, the preshape of fingers 1 and 2 (0 .. pi)
    # m in front of the palm where the grasp pose puts the hand's tool frame: deep enough
    # that the fingers envelop the edge rather than pinch it with their tips (where the
    # fingertips of the closing hand meet is 0.135 m; see hand.grasp_centre_depth)
    "grasp_depth": 0.09,
    "pregrasp_distance": 0.10,        # m behind the grasp pose, along -z
    "approach_speed": 0.3,            # m/s
    "close_speed": 3.0,               # rad/s of the proximal command
    "proximal_effort": 1.5,           # N m, limited effort of the flexion motors
    "distal_effort": 0.5,             # N m
    "close_time": 0.8,                # s at most to close
    "stall_velocity": 0.05,           # rad/s: below this for stall_time the fingers stalled
    "stall_time": 0.05,               # s
    "lift_height": 0.10,              # m, straight up in the world
    "lift_time": 0.35,                # s
    "shake_time": 1.0,                # s
    "shake_amplitude": 0.015,         # m of oscillating translation
    "shake_angle": 0.2,               # rad of oscillating rotation
    "shake_frequency": 2.0,           # Hz
    "hold_time": 0.15,                # s with gravity along each of the six hand axes
    # after lift and shake, relative to the hand: how far the object point at the grasp
    # centre moved, and how far the object turned, for a grasp that still holds
    "max_displacement": 0.03,         # m
    "max_rotation": 0.5,              # rad
    "lost_time": 0.1,                 # s without any contact: dropped
    "max_speed": 20.0,                # m/s: faster means the simulation exploded
    "record_every": 8,                # steps per recorded frame (30 frames/s at 1/240 s)
}

WRIST_GAINS = {"prismatic": (5000.0, 150.0, 200.0), "revolute": (50.0, 2.0, 30.0)}
FINGER_GAINS = {"spread": (20.0, 0.2, 2.0), "proximal": (10.0, 0.1), "distal": (2.0, 0.02)}
ZERO_TORQUE = np.zeros(3, dtype=np.float32)
BACKLASH = 0.01  # rad a stalled finger can still be pushed back


def check_params(params) -> dict:
    p = with_defaults(params, DEFAULTS, "simulation")
    for key, value in p.items():
        if key == "spread":
            if not 0 <= value <= np.pi:
                raise ValueError(f"simulation parameter spread must be in [0, pi], got {value}")
        elif not (isinstance(value, (int, float)) and value > 0):
            raise ValueError(f"simulation parameter {key} must be positive, got {value!r}")
    return p


@lru_cache(maxsize=4)
def _hand_urdf(depth) -> str:
    folder = Path(tempfile.mkdtemp(prefix="graspstudy-hand-"))
    return str(simulation_urdf(folder / "barrett_bh8_282_collision.urdf", depth))


@lru_cache(maxsize=4)
def _hand_builder(depth, finger_friction):
    """The hand's articulation builder, parsed and configured once per process (that costs
    more than a short trial) and built into each trial's fresh scene."""
    import sapien
    from sapien import physx

    scene = sapien.Scene([physx.PhysxCpuSystem()])
    loader = scene.create_urdf_loader()
    loader.fix_root_link = True
    builder = loader.load_file_as_articulation_builder(_hand_urdf(depth))
    pad = physx.PhysxMaterial(finger_friction, finger_friction, 0.0)
    for link in builder.link_builders:
        link.collision_groups[2] = 1  # the hand's links never collide with each other
        if link.name.startswith("f"):
            for record in link.collision_records:
                record.material = pad
    return builder, scene


def _configure_physx(p):
    # no render device here, and none is needed: SAPIEN's fallback notice is noise
    warnings.filterwarnings("ignore", message="Failed to find system libvulkan")
    from sapien import physx

    # gravity is applied to the object by hand (it turns with the hand in the hold test)
    physx.set_scene_config(gravity=np.zeros(3, dtype=np.float32),
                           enable_enhanced_determinism=True, cpu_workers=0)
    physx.set_body_config(solver_position_iterations=int(p["solver_position_iterations"]),
                          solver_velocity_iterations=int(p["solver_velocity_iterations"]))
    physx.set_shape_config(contact_offset=p["contact_offset"], rest_offset=0.0)


class _Unstable(Exception):
    pass


@dataclass
class _Trace:
    """What a recording needs, gathered cheaply during the trial and sent at the end."""

    times: list = field(default_factory=list)
    palm: list = field(default_factory=list)
    joints: list = field(default_factory=list)  # per frame: the finger joint values
    object: list = field(default_factory=list)
    contacts: list = field(default_factory=list)
    phases: list = field(default_factory=list)  # (time, phase)


def _pose_row(pose) -> np.ndarray:
    return np.concatenate([pose.p, pose.q])  # x, y, z, qw, qx, qy, qz


class GraspTrial:
    """One grasp of ``obj`` at ``pose`` (a grasp row in the object frame), in its own scene."""

    def __init__(self, obj, pose, params, rng, trace=False):
        import sapien
        from sapien import physx

        self.sapien, self.physx = sapien, physx
        self.p = params
        self.obj = obj
        self.rng = rng
        self.trace = _Trace() if trace else None
        self.dt = params["timestep"]
        self.max_speed_squared = params["max_speed"] ** 2
        self.record_every = int(params["record_every"])
        self.time = 0.0
        self.step_count = 0
        self.scene = sapien.Scene([physx.PhysxCpuSystem()])
        self.scene.set_timestep(self.dt)
        self.system = self.scene.physx_system
        self.step_physics = self.system.step  # the bare PhysX step (the benchmark times it)
        self.body = self._add_object(obj)
        self.grasp = sapien.Pose(p=pose[:3], q=pose[3:])
        self.hand = self._add_hand()

    # --- scene ------------------------------------------------------------------------

    def _add_object(self, obj):
        sapien, physx = self.sapien, self.physx
        body = physx.PhysxRigidDynamicComponent()
        material = physx.PhysxMaterial(obj.friction, obj.friction, 0.0)
        for part in obj.parts:
            shape = physx.PhysxCollisionShapeConvexMesh(
                np.asarray(part.vertices, dtype=np.float32), np.ones(3, dtype=np.float32),
                material)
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
        builder, _ = _hand_builder(self.p["grasp_depth"], self.p["finger_friction"])
        builder.set_scene(self.scene)
        hand = builder.build(fix_root_link=True)
        hand.set_root_pose(self.grasp)
        self.links = {link.name: link for link in hand.links}
        self.part_of = {}  # link component -> the hand part it belongs to: f1, f2, f3 or palm
        for link in hand.links:
            link.disable_gravity = True
            if link.name.startswith(("f1", "f2", "f3")) and "knuckle" not in link.name:
                self.part_of[link] = link.name[:2]
            elif link.name == "palm" or "knuckle" in link.name:
                self.part_of[link] = "palm"
        hand.set_solver_position_iterations(int(self.p["solver_position_iterations"]))
        hand.set_solver_velocity_iterations(int(self.p["solver_velocity_iterations"]))
        self.joints = {joint.name: joint for joint in hand.active_joints}
        self.index = {joint.name: i for i, joint in enumerate(hand.active_joints)}
        # the finger joints (not the virtual wrist), whose values recordings keep
        self.finger_joint_names = [name for name in self.joints if name not in WRIST_JOINTS]
        self._finger_values = itemgetter(*(self.index[n] for n in self.finger_joint_names))
        for i, name in enumerate(WRIST_JOINTS):
            kind = "prismatic" if i < 3 else "revolute"
            self.joints[name].set_drive_property(*WRIST_GAINS[kind])
        for name in SPREAD_JOINTS:
            self.joints[name].set_drive_property(*FINGER_GAINS["spread"])
        for name in PROXIMAL_JOINTS:
            self.joints[name].set_drive_property(*FINGER_GAINS["proximal"],
                                                 self.p["proximal_effort"])
        for name in DISTAL_JOINTS:
            self.joints[name].set_drive_property(*FINGER_GAINS["distal"], self.p["distal_effort"])
        qpos = np.zeros(hand.dof)
        qpos[self.index["wrist_z"]] = -self.p["pregrasp_distance"]
        for name in SPREAD_JOINTS:
            qpos[self.index[name]] = self.p["spread"]
        hand.set_qpos(qpos)
        self.target = qpos.copy()
        self.hand = hand
        self._apply_targets(self.joints)
        return hand

    def _apply_targets(self, names):
        for name in names:
            self.joints[name].set_drive_target(float(self.target[self.index[name]]))

    # --- stepping and sensing -----------------------------------------------------------

    def _step(self, gravity=None):
        if gravity is not None:
            self.body.add_force_torque(gravity, ZERO_TORQUE)
        self.step_physics()
        self.time += self.dt
        self.step_count += 1
        if self.step_count % 8 == 0:
            self._check_stable()
        if self.trace is not None and self.step_count % self.record_every == 0:
            self._record_frame()

    def _check_stable(self):
        # written so that NaN fails each comparison
        pose = self.body.entity_pose
        if not abs(float(pose.p.sum()) + float(pose.q.sum())) < np.inf:
            raise _Unstable("non-finite object pose")
        velocity = self.body.linear_velocity
        if not float(velocity @ velocity) <= self.max_speed_squared:
            raise _Unstable("object speed beyond max_speed")
        if not abs(float(self.hand.qpos.sum())) < np.inf:
            raise _Unstable("non-finite hand state")

    def _object_contacts(self):
        """(hand link component, its contact points within 1 mm) for each link touching the
        object."""
        body, part_of = self.body, self.part_of
        for contact in self.system.get_contacts():
            a, b = contact.bodies
            other = b if a is body else a if b is body else None
            if other is None or other not in part_of:
                continue
            touching = [pt for pt in contact.points if pt.separation < 1e-3]
            if touching:
                yield other, touching

    def _touching(self) -> bool:
        return next(self._object_contacts(), None) is not None

    def _contacts(self):
        """(set of touching hand parts among f1, f2, f3, palm; contact points)."""
        parts, points = set(), []
        for link, touching in self._object_contacts():
            parts.add(self.part_of[link])
            points.extend(pt.position for pt in touching)
        return parts, points

    def _hand_frame(self):
        """The tool frame's pose in the world (the grasp frame, moved with the hand)."""
        return self.links["wrist_yaw_link"].entity_pose

    def _relative_object_pose(self):
        return self._hand_frame().inv() * self.body.entity_pose

    def _phase(self, name):
        if self.trace is not None:
            self.trace.phases.append((self.time, name))

    def _record_frame(self):
        t = self.trace
        t.times.append(self.time)
        t.palm.append(_pose_row(self.links["palm"].entity_pose))
        t.joints.append(self._finger_values(self.hand.qpos.tolist()))
        t.object.append(_pose_row(self.body.entity_pose))
        t.contacts.append(np.array(self._contacts()[1], dtype=np.float32).reshape(-1, 3))

    # --- the phases -----------------------------------------------------------------------

    def _approach(self):
        self._phase("approach")
        z = self.index["wrist_z"]
        speed = self.p["approach_speed"] * self.dt
        while self.target[z] < 0:
            self.target[z] = min(0.0, self.target[z] + speed)
            self._apply_targets(("wrist_z",))
            self._step()
            if self._touching():
                self.target[z] = self.hand.qpos[z]  # guarded: stop at first contact
                self._apply_targets(("wrist_z",))
                return

    def _close(self):
        self._phase("close")
        prox = np.array([self.index[n] for n in PROXIMAL_JOINTS])
        drives = [self.joints[n] for n in PROXIMAL_JOINTS + DISTAL_JOINTS]
        finger_joints = [self.index[n] for n in PROXIMAL_JOINTS + DISTAL_JOINTS]
        finger_velocities = itemgetter(*finger_joints)
        proximal_links = [self.links[f"{n[:2]}_proximal_link"] for n in PROXIMAL_JOINTS]
        proximal = self.target[prox].tolist()
        step_angle = self.p["close_speed"] * self.dt
        stall_velocity = self.p["stall_velocity"]
        broken_away = [False] * 3
        still = 0
        steps = int(self.p["close_time"] / self.dt)
        qvel = self.hand.qvel.tolist()
        for step in range(steps):
            # TorqueSwitch: a finger whose proximal joint stalls with its proximal link on the
            # object is blocked; from then on its distal link closes on alone. The contacts
            # (costly to read) are read every other step, and only for stalled fingers.
            stalled = [k for k in range(3) if not broken_away[k]
                       and abs(qvel[prox[k]]) < stall_velocity] if step % 2 == 0 else []
            if stalled:
                touching = {link for link, _ in self._object_contacts()}
                for k in stalled:
                    broken_away[k] = proximal_links[k] in touching
            coupled = (DISTAL_RATIO * self.hand.qpos[prox]).tolist()  # float32, as PhysX's
            distal = [0.0] * 3
            for k in range(3):
                proximal[k] = min(PROXIMAL_LIMIT, proximal[k] + step_angle)
                distal[k] = DISTAL_LIMIT if broken_away[k] else min(DISTAL_LIMIT, coupled[k])
            for joint, value in zip(drives, proximal + distal):
                joint.set_drive_target(value)
            self._step()
            qvel = self.hand.qvel.tolist()
            moving = max(map(abs, finger_velocities(qvel)))
            still = still + 1 if moving < stall_velocity else 0
            if step * self.dt > 0.1 and still * self.dt >= self.p["stall_time"]:
                break
        self.target[finger_joints] = proximal + distal
        self._lock_fingers()

    def _lock_fingers(self):
        """The BH8's worm drives are not backdrivable: a stalled finger cannot be pushed
        open, while its motor keeps its grip. Each finger joint's lower limit moves up to
        where it stalled; the effort-limited drive keeps pressing."""
        qpos = self.hand.qpos
        for name in PROXIMAL_JOINTS + DISTAL_JOINTS:
            joint = self.joints[name]
            upper = PROXIMAL_LIMIT if name in PROXIMAL_JOINTS else DISTAL_LIMIT
            joint.set_limits(np.array([[max(0.0, qpos[self.index[name]] - BACKLASH), upper]]))

    def _move_wrist(self, offset_world, angles, duration, gravity_of=None, monitor=None):
        """Drive the wrist along a path: ``offset_world(s)`` (m, world) and ``angles(s)``
        (roll, pitch, yaw) for an array s of path fractions in (0, 1], over ``duration``
        seconds, under the object's weight (or the force ``gravity_of``)."""
        rotation = self.grasp.to_transformation_matrix()[:3, :3]
        wrist = [self.index[n] for n in WRIST_JOINTS]
        steps = max(1, int(round(duration / self.dt)))
        s = (np.arange(1, steps + 1) / steps)[:, None]
        # the whole path at once: world offsets into the wrist's (grasp) frame
        path = np.empty((steps, 6))
        offsets = np.broadcast_to(offset_world(s), (steps, 3))
        path[:, :3] = self.target[wrist[:3]] + offsets @ rotation
        path[:, 3:] = self.target[wrist[3:]] + np.broadcast_to(angles(s), (steps, 3))
        gravity = (self.gravity_force if gravity_of is None else gravity_of).astype(np.float32)
        drives = [self.joints[n] for n in WRIST_JOINTS]
        previous = [None] * 6
        for k, row in enumerate(path.tolist(), start=1):
            for joint, value, last in zip(drives, row, previous):
                if value != last:  # still wrist axes keep their targets
                    joint.set_drive_target(value)
            previous = row
            self._step(gravity)
            if monitor is not None and k % 4 == 0 and monitor():
                self.target[wrist] = row
                return False
        self.target[wrist] = path[-1]
        return True

    def run(self) -> dict:
        try:
            return self._run()
        except _Unstable:
            return self._result("sim_unstable")
        except RuntimeError as error:  # PhysX faults surface as runtime errors
            if "nan" in str(error).lower() or "physx" in str(error).lower():
                return self._result("sim_unstable")
            raise

    def _result(self, outcome, displacement=np.nan, rotation=np.nan, links=0, held=0.0):
        if self.trace is not None:
            self.trace.phases.append((self.time, outcome))
        return {"success": outcome == "held", "outcome": outcome,
                "displacement": float(displacement), "rotation": float(rotation),
                "contact_links": int(links), "time_held": float(held)}

    def _run(self) -> dict:
        self._phase("pregrasp")
        self._step()
        if self._touching():
            return self._result("collision_at_pregrasp")
        self._approach()
        self._close()
        parts, _ = self._contacts()
        if not parts:
            return self._result("no_contact")
        reference = self._relative_object_pose()
        self.body.set_kinematic(False)
        released = self.time
        lost = [0]

        def dropped():  # called every 4 steps
            lost[0] = 0 if self._touching() else lost[0] + 4
            return lost[0] * self.dt >= self.p["lost_time"]

        self._phase("lift")
        lift = np.array([0.0, 0.0, self.p["lift_height"]])
        ramp = lambda s: (1 - np.cos(np.pi * s)) / 2  # noqa: E731
        ok = self._move_wrist(lambda s: lift * ramp(s), lambda s: np.zeros(3),
                              self.p["lift_time"], monitor=dropped)
        if ok:
            self._phase("shake")
            cycles = self.p["shake_frequency"] * self.p["shake_time"]
            phase = self.rng.uniform(0, 2 * np.pi, 3)
            amplitude, angle = self.p["shake_amplitude"], self.p["shake_angle"]
            wave = lambda s: np.sin(2 * np.pi * cycles * s + phase)  # noqa: E731
            ok = self._move_wrist(lambda s: lift + amplitude * wave(s),
                                  lambda s: angle * wave(s) * np.array([1.0, 1.0, 0.5]),
                                  self.p["shake_time"], monitor=dropped)
        moved = reference.inv() * self._relative_object_pose()  # after lift and shake
        if ok:
            self._phase("hold")
            frame = self._hand_frame().to_transformation_matrix()[:3, :3]
            weight = np.linalg.norm(self.gravity_force)
            for axis in range(3):
                for sign in (1.0, -1.0):
                    force = sign * weight * frame[:, axis]
                    ok = self._move_wrist(lambda s: lift, lambda s: np.zeros(3),
                                          self.p["hold_time"], gravity_of=force,
                                          monitor=dropped)
                    if not ok:
                        break
                if not ok:
                    break
        held_for = self.time - released
        parts, _ = self._contacts()
        if not ok or not parts:
            return self._result("dropped", links=len(parts), held=held_for)
        # how far the object point that sat at the grasp centre moved, relative to the hand
        displacement = float(np.linalg.norm((reference * moved * reference.inv()).p))
        rotation = float(2 * np.arccos(min(1.0, abs(moved.q[0]))))
        grasped = len(parts - {"palm"}) >= 2 or ("palm" in parts and len(parts) >= 2)
        steady = (displacement <= self.p["max_displacement"]
                  and rotation <= self.p["max_rotation"])
        outcome = "held" if grasped and steady else "slipped"
        return self._result(outcome, displacement, rotation, len(parts), held_for)


def simulate_grasps(obj, poses, seed=0, record_dir=None, ids=None, progress=False,
                    **params) -> pd.DataFrame:
    """Execute each grasp row of ``poses`` (object frame) in SAPIEN; one result row each, in
    order: ``success``, ``outcome``, ``displacement`` and ``rotation`` of the object relative
    to the hand since release (m, rad), ``contact_links`` (hand parts touching it at the
    end), ``time_held`` (s from release until lost or the end).

    ``record_dir``: write ``{id}.rrd`` there for each grasp (``ids`` name them; default the
    row numbers). ``seed`` varies the shaking phases; the same inputs give the same labels.
    """
    poses = as_grasp_rows(poses, "poses")
    p = check_params(params)
    ids = np.arange(len(poses)) if ids is None else np.asarray(ids)
    if len(ids) != len(poses):
        raise ValueError(f"ids: {len(ids)} given for {len(poses)} poses")
    _configure_physx(p)
    import sapien

    sapien.set_log_level("error")
    rows = []
    iterator = range(len(poses))
    if progress:
        from tqdm import tqdm

        iterator = tqdm(iterator, desc=f"grasping {obj.name}", unit="grasp")
    recorder = None
    if record_dir is not None:
        from .recording import GraspRecorder

        recorder = GraspRecorder(obj)
    for i in iterator:
        rng = np.random.default_rng([seed, int(ids[i])])
        trial = GraspTrial(obj, poses[i], p, rng, trace=recorder is not None)
        result = trial.run()
        rows.append(result)
        if recorder is not None:
            recorder.write(trial, result, Path(record_dir) / f"{ids[i]}.rrd",
                           f"{obj.name}-{ids[i]}")
    table = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
    return table


def bare_step_rate(obj, pose, steps=600, **params) -> float:
    """PhysX steps per second of the same scene with no controller: the floor of a trial."""
    import time

    p = check_params(params)
    _configure_physx(p)
    trial = GraspTrial(obj, as_grasp_rows([pose])[0], p, np.random.default_rng(0))
    start = time.perf_counter()
    for _ in range(steps):
        trial.scene.step()
    return steps / (time.perf_counter() - start)


