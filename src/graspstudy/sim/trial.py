"""The labeling oracle: a physics simulation (SAPIEN's CPU PhysX, or MuJoCo) of a hand
executing a grasp: the BarrettHand by default, any hand description (``graspstudy.sim.hand``).

The grasp pose places the hand's tool frame (its ``grasp_depth`` in front of the palm, +z the
approach, +y the closing direction) at the hypothesis.

One trial, in a fresh scene so that every label depends on its pose alone (deterministic,
whatever the chunking):

1. The object sits in its own frame, which is the world frame, held still (kinematic).
2. The hand starts at the pre-grasp pose, the grasp pose moved back ``pregrasp_distance``
   along its -z; a hand already touching the object there is ``collision_at_pregrasp``.
3. Guarded approach along +z to the grasp pose, stopping at the first contact.
4. The fingers close with limited effort until they stall; a finger blocked by contact lets
   its follower link close on (the Barrett's TorqueSwitch breakaway) or presses with its full
   effort (a parallel jaw's grasping force), as its description says.
5. The object is released (dynamic, gravity on); the hand lifts ``lift_height`` and shakes
   (oscillating translation and rotation, ACRONYM-style).
6. The hold is tested under gravity along the six axis directions of the hand frame
   (as DexGraspNet does), so an object resting on an upturned palm does not pass.

Outcome: ``held`` (touching two fingers, or a finger and the palm, and moved little relative
to the hand), ``slipped`` (still touching the hand but moved or not held between two
links), ``dropped`` (lost), ``no_contact`` (the closed hand never touched it),
``collision_at_pregrasp``, or ``sim_unstable`` (NaN or exploding state, caught).

The parts: ``scene`` builds the scene, steps it and senses contacts; ``GraspTrial`` here
runs the controller's phases and fills in a ``TrialTrace``; ``outcomes.classify_outcome``
turns the trace into the label; ``recording`` writes a recorded trace.
"""

from __future__ import annotations

from operator import itemgetter
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..base.grasps import as_grasp_rows
from ..base.names import OUTCOMES
from ..base.params import Range, with_defaults
from ..geometry.hypotheses import HYPOTHESIS_EXTRAS
from .engines import configure_engine, engine_settings, engine_spec, open_scene
from .hand import WRIST_JOINTS, hand_of
from .noise import NOISE_DEFAULTS, check_noise, noisy_execution
from .outcomes import RESULT_COLUMNS, TrialTrace, classify_outcome
from .quality import ferrari_canny
from .scene import Unstable

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "DEFAULTS",
    "OUTCOMES",
    "RESULT_COLUMNS",
    "GraspTrial",
    "check_sim_params",
    "robust_success",
    "simulate_grasps",
]

# Every physics and trial parameter, with units; config.yaml's `simulation:` overrides them.
DEFAULTS = {
    "engine": "sapien",  # the physics engine behind the trial (graspstudy.sim.engines)
    "timestep": 1 / 240,  # s
    "solver_position_iterations": 8,  # PhysX TGS iterations, hand and object
    "solver_velocity_iterations": 1,
    "contact_offset": 0.005,  # m, PhysX contact generation distance
    "gravity": 9.81,  # m/s^2
    "finger_friction": 1.0,  # rubber pads; PhysX averages it with the object's
    # the hand and its numbers (the config's `hand:` block; graspstudy.sim.hand): its tool
    # frame and pre-grasp stand-off, preshape, closing speed, efforts and stall velocity
    "hand": {},
    "approach_speed": 0.3,  # m/s
    "close_time": 0.8,  # s at most to close
    "stall_time": 0.05,  # s the fingers stay below the hand's stall velocity: stalled
    "lift_height": 0.10,  # m, straight up in the world
    "lift_time": 0.35,  # s
    "shake_time": 1.0,  # s
    "shake_amplitude": 0.015,  # m of oscillating translation
    "shake_angle": 0.2,  # rad of oscillating rotation
    "shake_frequency": 2.0,  # Hz
    "hold_time": 0.15,  # s with gravity along each of the six hand axes
    # after lift and shake, relative to the hand: how far the object point at the grasp
    # centre moved, and how far the object turned, for a grasp that still holds
    "max_displacement": 0.03,  # m
    "max_rotation": 0.5,  # rad
    "lost_time": 0.1,  # s without any contact: dropped
    "max_speed": 20.0,  # m/s: faster means the simulation exploded
    # each nominal trial's Ferrari-Canny quality (graspstudy.sim.quality), the analytic
    # cross-check; false: NaN, and a study that reads no quality saves its 6-D hulls (up to
    # a third of an object's labeling: benchmarks/ferrari_canny_share.py)
    "ferrari_canny": True,
    "record_every": 8,  # steps per recorded frame (30 frames/s at 1/240 s)
    # steps a trial may plan at most (pre-grasp approach to the end of the hold test, at the
    # engine's timestep): a setting that plans more is refused before any job runs
    "max_steps": 20_000,
    # the noisy executions' model (graspstudy.sim.noise): wrist position (m) and rotation (rad)
    # standard deviations, the log-sd of the finger friction; the nominal label is exact
    "noise": dict(NOISE_DEFAULTS),
    # each other engine's own block of settings (MuJoCo's timestep, contact model and
    # solver: mujoco), used when it is the engine; timestep, solver iterations and
    # contact_offset above are SAPIEN's
    **{key: dict(spec.defaults) for key, spec in engine_settings().items()},
}

# the plausible values of each numeric setting (the schema states them too; a test holds
# them equal): a timestep of 1e-9 or an approach at 1 nm/s would hang a trial, infinite
# values make it explode
RANGES = {
    "timestep": Range(1e-4, 0.02, "s"),
    "solver_position_iterations": Range(1, 255, integer=True),
    "solver_velocity_iterations": Range(1, 255, integer=True),
    "contact_offset": Range(1e-4, 0.05, "m"),
    "gravity": Range(0.1, 100.0, "m/s^2"),
    "finger_friction": Range(0.01, 10.0),
    "approach_speed": Range(0.01, 5.0, "m/s"),
    "close_time": Range(0.05, 10.0, "s"),
    "stall_time": Range(0.001, 1.0, "s"),
    "lift_height": Range(0.001, 1.0, "m"),
    "lift_time": Range(0.01, 10.0, "s"),
    "shake_time": Range(0.01, 10.0, "s"),
    "shake_amplitude": Range(1e-4, 0.2, "m"),
    "shake_angle": Range(1e-4, 1.5, "rad"),
    "shake_frequency": Range(0.1, 20.0, "Hz"),
    "hold_time": Range(0.01, 5.0, "s"),
    "max_displacement": Range(1e-4, 1.0, "m"),
    "max_rotation": Range(1e-3, 3.15, "rad"),
    "lost_time": Range(0.001, 5.0, "s"),
    "max_speed": Range(0.1, 1000.0, "m/s"),
    "record_every": Range(1, 1000, "steps", integer=True),
    "max_steps": Range(100, 1_000_000, "steps", integer=True),
}

BACKLASH = 0.01  # rad a stalled finger can still be pushed back
MONITOR_PERIOD = 4  # steps of `timestep` between checks of the object's contact while moving


# the hand's numbers, once simulation parameters: where to set them now
MOVED_TO_HAND = {
    "spread": "preshape",
    "grasp_depth": "grasp_depth",
    "pregrasp_distance": "pregrasp_distance",
    "close_speed": "close_speed",
    "proximal_effort": "effort",
    "distal_effort": "follower_effort",
    "stall_velocity": "stall_velocity",
}


def check_sim_params(params) -> dict:
    moved = sorted(set(params) & set(MOVED_TO_HAND))
    if moved:
        raise ValueError(
            f"simulation parameter {moved[0]} is the hand's: set hand.{MOVED_TO_HAND[moved[0]]}"
        )
    p = with_defaults(params, DEFAULTS, "simulation")
    for key, value in p.items():
        if key == "noise":
            p["noise"] = check_noise(value)
        elif key in engine_settings():
            p[key] = engine_settings()[key].check(value)
        elif key == "hand":
            p["hand"] = hand_of(value)
        elif key == "ferrari_canny":
            if not isinstance(value, bool):
                raise ValueError(
                    f"simulation parameter ferrari_canny must be true or false, got {value!r}"
                )
        elif key == "engine":
            engine_spec(value)  # a known engine
        else:
            p[key] = RANGES[key].check(value, f"simulation.{key}")
    steps = planned_steps(p)
    if steps > p["max_steps"]:
        raise ValueError(
            f"simulation.max_steps: a trial would take {steps} steps, above the budget of "
            f"{p['max_steps']}: a longer phase or a smaller timestep needs a larger one"
        )
    return p


def planned_steps(p) -> int:
    """The steps of a trial that runs every phase to its end at checked parameters ``p``:
    the approach from the pre-grasp distance, the close, lift, shake and six holds."""
    dt = engine_spec(p["engine"]).timestep(p)
    seconds = (
        p["hand"].pregrasp_distance / p["approach_speed"]
        + p["close_time"]
        + p["lift_time"]
        + p["shake_time"]
        + 6 * p["hold_time"]
    )
    return int(np.ceil(seconds / dt)) + 1


class GraspTrial:
    """One grasp of ``obj`` at ``pose`` (a grasp row in the object frame), in its own scene:
    the controller's phases. ``run()`` returns the result row; ``trace`` holds what the
    trial observed (with frames when ``record`` is set); ``quality``: compute the contacts'
    Ferrari-Canny quality after closing (noisy executions, which count successes only, skip it).
    ``success_only``: stop once the trial cannot succeed, although its outcome could still
    change between the failures (an object that moved too far in the shake fails whether
    the hold test then drops it or not): the success is the same, the other columns
    describe the trial up to where it stopped."""

    def __init__(self, obj, pose, params, rng, record=False, quality=True, success_only=False):
        self.p = params
        self.quality = quality
        self.success_only = success_only
        self.obj = obj
        self.rng = rng
        self.record = record
        self.scene = open_scene(obj, pose, params)
        self.trace = TrialTrace(finger_joint_names=self.scene.finger_joint_names)
        # record_every and MONITOR_PERIOD count steps of `timestep`: the same periods in
        # seconds whatever the engine's own step
        per_step = params["timestep"] / self.scene.dt
        self.record_every = max(1, round(int(params["record_every"]) * per_step))
        self.monitor_every = max(1, round(MONITOR_PERIOD * per_step))

    def run(self) -> dict:
        trace = self.trace
        try:
            self._run()
        except Unstable:
            trace.unstable = True
        except RuntimeError as error:  # PhysX faults surface as runtime errors
            if "nan" not in str(error).lower() and "physx" not in str(error).lower():
                raise
            trace.unstable = True
        result = classify_outcome(trace, self.p["max_displacement"], self.p["max_rotation"])
        self._phase(result["outcome"])
        return result

    # --- stepping and the trace ---------------------------------------------------------

    def _step(self, gravity=None):
        self.scene.step(gravity)
        if self.record and self.scene.step_count % self.record_every == 0:
            self.record_frame()

    def record_frame(self):
        """Add the scene as it is now to the trace's frames."""
        palm, joints, obj, contacts = self.scene.frame()
        t = self.trace
        t.times.append(self.scene.time)
        t.palm.append(palm)
        t.joints.append(joints)
        t.object.append(obj)
        t.contacts.append(contacts)

    def _phase(self, name):
        if self.record:
            self.trace.phases.append((self.scene.time, name))

    # --- the phases -----------------------------------------------------------------------

    def _approach(self):
        scene = self.scene
        self._phase("approach")
        z = scene.index["wrist_z"]
        speed = self.p["approach_speed"] * scene.dt
        while scene.target[z] < 0:
            scene.target[z] = min(0.0, scene.target[z] + speed)
            scene.apply_targets(("wrist_z",))
            self._step()
            if scene.touching():
                scene.target[z] = scene.qpos()[z]  # guarded: stop at first contact
                scene.apply_targets(("wrist_z",))
                return

    def _close(self):
        scene, hand = self.scene, self.p["hand"]
        self._phase("close")
        fingers = hand.fingers
        n = len(fingers)
        closing = np.array([scene.index[f.joint] for f in fingers])
        names = hand.closing_joints + hand.follower_joints
        drives = scene.target_setters(names)
        finger_joints = [scene.index[name] for name in names]
        finger_velocities = itemgetter(*finger_joints)
        contact_links = [scene.links[f.contact_link] for f in fingers]
        closed = [f.closed for f in fingers]
        command = scene.target[closing].tolist()
        step_size = hand.close_speed * scene.dt
        stall_velocity = hand.stall_velocity
        breakaway = hand.on_stall == "breakaway"
        coupled = hand.coupled
        followers = bool(hand.follower_joints)  # once: the loop below runs every step
        if followers:
            ratio = hand.follower_ratio
            follower_closed = [f.follower_closed for f in fingers]
        # a pressing finger's target lies beyond its stroke: its drive gives its full effort
        pressed = [f.closed + hand.drive.effort / hand.drive.stiffness for f in fingers]
        blocked = [False] * n
        still = 0
        steps = int(self.p["close_time"] / scene.dt)
        qvel = scene.qvel().tolist()
        for step in range(steps):
            # a finger whose closing joint stalls with its contact link on the object is
            # blocked: its follower closes on alone (breakaway, the Barrett's TorqueSwitch)
            # or it presses with its full effort (press). The contacts (costly to read) are
            # read every other step, and only for stalled fingers.
            stalled = (
                [k for k in range(n) if not blocked[k] and abs(qvel[closing[k]]) < stall_velocity]
                if step % 2 == 0
                else []
            )
            if stalled:
                touching = {link for link, _ in scene.object_contacts()}
                for k in stalled:
                    blocked[k] = contact_links[k] in touching
            for k in range(n):
                command[k] = min(closed[k], command[k] + step_size)
            if breakaway:
                targets = list(command)
            else:
                targets = [pressed[k] if blocked[k] else command[k] for k in range(n)]
            if coupled:  # one motor: a finger stalled on the object makes them all press
                targets = [max(targets)] * n
            if followers:
                coupled = (ratio * scene.qpos()[closing]).tolist()
                for k in range(n):
                    limit = follower_closed[k]
                    targets.append(limit if blocked[k] and breakaway else min(limit, coupled[k]))
            for set_target, value in zip(drives, targets):
                set_target(value)
            self._step()
            qvel = scene.qvel().tolist()
            moving = max(map(abs, finger_velocities(qvel)))
            still = still + 1 if moving < stall_velocity else 0
            if step * scene.dt > 0.1 and still * scene.dt >= self.p["stall_time"]:
                break
        scene.target[finger_joints] = targets
        if not hand.backdrivable:
            self._lock_fingers()

    def _lock_fingers(self):
        """A hand that is not backdrivable (the BH8's worm drives) cannot be pushed open,
        while its motors keep their grip: each finger joint's lower limit moves up to where
        it stalled; the effort-limited drive keeps pressing."""
        scene, hand = self.scene, self.p["hand"]
        qpos = scene.qpos()
        ranges = hand.joint_ranges()
        for name in hand.closing_joints + hand.follower_joints:
            upper = ranges[name][1]
            scene.set_joint_limits(name, max(0.0, qpos[scene.index[name]] - BACKLASH), upper)

    def _move_wrist(self, offset_world, angles, duration, gravity_of=None, monitor=None):
        """Drive the wrist along a path: ``offset_world(s)`` (m, world) and ``angles(s)``
        (roll, pitch, yaw) for an array s of path fractions in (0, 1], over ``duration``
        seconds, under the object's weight (or the force ``gravity_of``)."""
        scene = self.scene
        rotation = scene.grasp_rotation
        wrist = [scene.index[n] for n in WRIST_JOINTS]
        steps = max(1, int(round(duration / scene.dt)))
        s = (np.arange(1, steps + 1) / steps)[:, None]
        # the whole path at once: world offsets into the wrist's (grasp) frame
        path = np.empty((steps, 6))
        offsets = np.broadcast_to(offset_world(s), (steps, 3))
        path[:, :3] = scene.target[wrist[:3]] + offsets @ rotation
        path[:, 3:] = scene.target[wrist[3:]] + np.broadcast_to(angles(s), (steps, 3))
        gravity = (scene.gravity_force if gravity_of is None else gravity_of).astype(np.float32)
        drives = scene.target_setters(WRIST_JOINTS)
        previous = [None] * 6
        for k, row in enumerate(path.tolist(), start=1):
            for set_target, value, last in zip(drives, row, previous):
                if value != last:  # still wrist axes keep their targets
                    set_target(value)
            previous = row
            self._step(gravity)
            if monitor is not None and k % self.monitor_every == 0 and monitor():
                scene.target[wrist] = row
                return False
        scene.target[wrist] = path[-1]
        return True

    def _run(self):
        """The phases, filling in the trace; returns early where the outcome is decided."""
        scene, trace, p = self.scene, self.trace, self.p
        if self.record:
            self.record_frame()  # the scene as set up: every recording shows object and hand
        self._phase("pregrasp")
        self._step()
        if scene.touching():
            trace.touching_at_pregrasp = True
            return
        self._approach()
        self._close()
        trace.after_close, _ = scene.contacts()
        if not trace.after_close:
            return
        trace.ferrari_canny = self._ferrari_canny() if self.quality else np.nan
        reference = scene.relative_object_pose()
        scene.release()
        released = scene.time
        lost = [0]

        def dropped():  # called every monitor_every steps
            lost[0] = 0 if scene.touching() else lost[0] + self.monitor_every
            return lost[0] * scene.dt >= p["lost_time"]

        self._phase("lift")
        lift = np.array([0.0, 0.0, p["lift_height"]])
        ramp = lambda s: (1 - np.cos(np.pi * s)) / 2  # noqa: E731
        ok = self._move_wrist(
            lambda s: lift * ramp(s), lambda s: np.zeros(3), p["lift_time"], monitor=dropped
        )
        if ok:
            self._phase("shake")
            cycles = p["shake_frequency"] * p["shake_time"]
            phase = self.rng.uniform(0, 2 * np.pi, 3)
            amplitude, angle = p["shake_amplitude"], p["shake_angle"]
            wave = lambda s: np.sin(2 * np.pi * cycles * s + phase)  # noqa: E731
            ok = self._move_wrist(
                lambda s: lift + amplitude * wave(s),
                lambda s: angle * wave(s) * np.array([1.0, 1.0, 0.5]),
                p["shake_time"],
                monitor=dropped,
            )
        motion = scene.object_motion(reference)  # after lift and shake
        moved_too_far = motion[0] > p["max_displacement"] or motion[1] > p["max_rotation"]
        if ok and not (self.success_only and moved_too_far):  # else a failure: slipped
            self._phase("hold")
            ok = self._hold(lift, dropped)
        trace.completed = ok
        trace.time_held = scene.time - released
        trace.at_end, _ = scene.contacts()
        if ok:
            trace.displacement, trace.rotation = motion

    def _ferrari_canny(self) -> float:
        """The Ferrari-Canny quality of the contacts now, each with the friction the engine
        applies to it; the object is still where it started, so world and object frame agree
        (torques about its centre of mass over its size)."""
        obj = self.obj
        centre = obj.principal_inertia()[1]
        return ferrari_canny(*self.scene.contact_forces(), centre, obj.size_about_centre())

    def _hold(self, lift, dropped) -> bool:
        """Gravity along each of the six axis directions of the hand frame in turn, while
        the hand stays still; False as soon as the object is lost."""
        frame = self.scene.hand_rotation()
        weight = np.linalg.norm(self.scene.gravity_force)
        for axis in range(3):
            for sign in (1.0, -1.0):
                force = sign * weight * frame[:, axis]
                if not self._move_wrist(
                    lambda s: lift,
                    lambda s: np.zeros(3),
                    self.p["hold_time"],
                    gravity_of=force,
                    monitor=dropped,
                ):
                    return False
        return True


def _poses_and_ids(poses, ids):
    """(grasp rows, their ids): a hypotheses table is read by column name and names its own
    grasps (its ``id``); otherwise the ids default to the row numbers."""
    if ids is None and hasattr(poses, "columns") and "id" in poses.columns:
        ids = poses["id"]
    poses = as_grasp_rows(poses, "poses", other_columns=HYPOTHESIS_EXTRAS)
    ids = np.arange(len(poses)) if ids is None else np.asarray(ids)
    if len(ids) != len(poses):
        raise ValueError(f"ids: {len(ids)} given for {len(poses)} poses")
    return poses, ids


def simulate_grasps(
    obj,
    poses,
    seed=0,
    record_dir=None,
    ids=None,
    progress=False,
    execution=0,
    success_only=False,
    **params,
) -> pd.DataFrame:
    """Execute each grasp row of ``poses`` (object frame) in SAPIEN; one result row each, in
    order: ``success``, ``outcome``, ``displacement`` and ``rotation`` of the object relative
    to the hand since release (m, rad), ``contact_links`` (hand parts touching it at the
    end), ``time_held`` (s from release until lost or the end), ``ferrari_canny`` (the
    Ferrari-Canny quality of the contacts at the end of closing, ``graspstudy.sim.quality``).

    ``record_dir``: write ``{id}.rrd`` there for each grasp (``ids`` name them; default the
    row numbers). ``seed`` varies the shaking phases; the same inputs give the same labels.
    ``execution``: 0 executes each pose as planned (the nominal label); k >= 1 is the k-th
    noisy execution under ``noise`` (its draws from ``seed``, the grasp's id and k), the
    same shaking phases as the nominal one (its ``ferrari_canny`` is not computed: NaN).
    ``success_only``: each trial stops once it cannot succeed (``GraspTrial``); ``success``
    is the same, the outcome may name another failure.
    """
    poses, ids = _poses_and_ids(poses, ids)
    p = check_sim_params(params)
    configure_engine(p)
    rows = []
    iterator = range(len(poses))
    if progress:
        from ..base.progress import progress_bar

        iterator = progress_bar(iterator, desc=f"grasping {obj.name}", unit="grasp")
    recorder = None
    if record_dir is not None:
        from .recording import GraspRecorder, recording_id

        recorder = GraspRecorder(obj, p["hand"])
    if not (isinstance(execution, (int, np.integer)) and execution >= 0):
        raise ValueError(f"execution must be a non-negative integer, got {execution!r}")
    for i in iterator:
        rng = np.random.default_rng([seed, int(ids[i])])
        pose, trial_params = poses[i], p
        if execution:
            pose, friction = noisy_execution(
                pose,
                p["finger_friction"],
                p["noise"],
                np.random.default_rng([seed, int(ids[i]), int(execution)]),
            )
            trial_params = {**p, "finger_friction": friction}
        trial = GraspTrial(
            obj,
            pose,
            trial_params,
            rng,
            record=recorder is not None,
            quality=p["ferrari_canny"] and not execution,
            success_only=success_only,
        )
        result = trial.run()
        rows.append(result)
        if recorder is not None:
            path = Path(record_dir) / f"{ids[i]}.rrd"
            recorder.write(trial.trace, result, path, recording_id(obj.name, path))
    import pandas as pd  # not at import: config checks load this module (check_sim_params)

    table = pd.DataFrame(rows, columns=list(RESULT_COLUMNS))
    return table


ROBUST_COLUMNS = ("trials", "successes", "p_success", "p_success_se")


def robust_success(obj, poses, trials: int, seed=0, ids=None, progress=False, **params):
    """Each grasp row of ``poses`` executed ``trials`` times under ``noise`` (noisy
    executions 1..trials, as in Dex-Net's robust grasp quality), one row each: ``trials``,
    ``successes``, ``p_success`` (their share) and ``p_success_se`` (its binomial standard
    error, sqrt(p (1 - p) / trials)). With zero noise every execution is the nominal one,
    so ``p_success`` is the nominal label (0 or 1)."""
    if not (isinstance(trials, (int, np.integer)) and not isinstance(trials, bool) and trials >= 1):
        raise ValueError(f"trials must be a positive integer, got {trials!r}")
    poses, ids = _poses_and_ids(poses, ids)
    successes = np.zeros(len(poses), dtype=int)
    for execution in range(1, trials + 1):
        table = simulate_grasps(
            obj,
            poses,
            seed=seed,
            ids=ids,
            progress=progress,
            execution=execution,
            success_only=True,  # only the successes are counted
            **params,
        )
        successes += table["success"].to_numpy(dtype=int)
    share = successes / trials
    import pandas as pd

    return pd.DataFrame(
        {
            "trials": np.full(len(poses), trials),
            "successes": successes,
            "p_success": share,
            "p_success_se": np.sqrt(share * (1 - share) / trials),
        },
        columns=list(ROBUST_COLUMNS),
    )
