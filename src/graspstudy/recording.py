"""rerun recordings: the hypotheses overview of an object (and, later, every grasp)."""

from __future__ import annotations

from contextlib import contextmanager
from functools import lru_cache

import numpy as np
import rerun as rr

from .figures import approach_arrows
from .io import atomic_output

APP_ID = "graspstudy"
RGB = {"object": (180, 180, 180), "descriptor": (255, 127, 14), "hypothesis": (31, 119, 180),
       "success": (44, 160, 44), "failure": (214, 39, 40)}


@contextmanager
def recording(path, recording_id, blueprint=None):
    """A rerun recording stream that saves to ``path`` atomically when the block ends."""
    with atomic_output(path) as tmp:
        # a short-lived stream: its batcher need not wait to gather rows (measured: 2-3 ms
        # less per grasp recording than the default)
        rec = rr.RecordingStream(APP_ID, recording_id=recording_id, send_properties=False,
                                 batcher_config=rr.ChunkBatcherConfig.LOW_LATENCY())
        rec.save(tmp, default_blueprint=blueprint)
        try:
            yield rec
            rec.flush()
        finally:
            rec.disconnect()


def log_mesh(rec, entity, mesh, color=RGB["object"]):
    rec.log(entity, rr.Mesh3D(vertex_positions=mesh.vertices, triangle_indices=mesh.faces,
                              vertex_normals=mesh.vertex_normals, albedo_factor=color),
            static=True)


def log_grasps(rec, entity, rows, colors, labels=None):
    tails, vectors = approach_arrows(rows)
    rec.log(entity, rr.Arrows3D(origins=tails, vectors=vectors, colors=colors, radii=0.0006,
                                labels=labels), static=True)


def write_hypotheses_recording(obj, descriptors, hypotheses, path, outcomes=None):
    """The object, its descriptors, and every hypothesis as an approach arrow (coloured by
    outcome when ``outcomes``, a bool array of successes, is given)."""
    rows = hypotheses[["x", "y", "z", "qw", "qx", "qy", "qz"]].to_numpy()
    positions = descriptors[["px", "py", "pz"]].to_numpy()
    directions = descriptors[["dx", "dy", "dz"]].to_numpy()
    segments = np.stack([positions - 0.0035 * directions, positions + 0.0035 * directions], 1)
    with recording(path, f"{obj.name}-hypotheses") as rec:
        rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        log_mesh(rec, "object/mesh", obj.mesh)
        rec.log("object/descriptors", rr.LineStrips3D(segments, colors=RGB["descriptor"],
                                                       radii=0.0008), static=True)
        if outcomes is None:
            log_grasps(rec, "hypotheses", rows, RGB["hypothesis"])
        else:
            outcomes = np.asarray(outcomes, dtype=bool)
            for name, mask in (("success", outcomes), ("failure", ~outcomes)):
                log_grasps(rec, f"hypotheses/{name}", rows[mask], RGB[name])


@lru_cache(maxsize=1)
def grasp_blueprint():
    """The default layout of a grasp recording: the 3D scene, the phases and the outcome."""
    import rerun.blueprint as rrb

    return rrb.Blueprint(
        rrb.Horizontal(
            # the collision geometry is the visual geometry again: hidden, as in rerun's
            # URDF example
            rrb.Spatial3DView(name="grasp", origin="/", overrides={
                f"hand/{_hand_tree().name}/collision_geometries": rrb.EntityBehavior(
                    visible=False)}),
            rrb.Vertical(rrb.TextDocumentView(name="outcome", origin="/outcome"),
                         rrb.TextLogView(name="phases", origin="/phase")),
            column_shares=[3, 1],
        ),
        collapse_panels=True,
    )


@lru_cache(maxsize=1)
def _hand_tree():
    """The hand's URDF as rerun reads it: its visual and collision geometry, logged as is."""
    from rerun.urdf import UrdfTree

    from .hand import urdf_path

    return UrdfTree.from_file_path(urdf_path(), entity_path_prefix="hand")


def _transform_columns(rows, **frames):
    n = len(rows)
    rows = np.asarray(rows, dtype=float).reshape(n, 7)
    extra = {key: [value] * n for key, value in frames.items()}
    return rr.Transform3D.columns(translation=rows[:, :3], quaternion=rows[:, [4, 5, 6, 3]],
                                  **extra)


def write_grasp_recording(trial, result, path, recording_id):
    """One simulated grasp: the object and the hand (its URDF's geometry, static), their
    poses on the ``sim_time`` timeline, contact points, the phases and the outcome."""
    trace = trial.trace
    with recording(path, recording_id, grasp_blueprint()) as rec:
        rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        log_mesh(rec, "object/mesh", trial.obj.mesh)
        _hand_tree().log_urdf_to_recording(rec)
        summary = "\n".join(f"- **{k}**: {v}" for k, v in result.items())
        rec.log("outcome", rr.TextDocument(f"# {result['outcome']}\n\n{summary}",
                                           media_type=rr.MediaType.MARKDOWN), static=True)
        for time, phase in trace.phases:
            rec.set_time("sim_time", duration=time)
            rec.log("phase", rr.TextLog(phase))
        if not trace.times:
            return
        times = [rr.TimeColumn("sim_time", duration=np.asarray(trace.times))]
        rec.send_columns("object", times, _transform_columns(trace.object))
        rec.send_columns("hand/pose", times,
                         _transform_columns(trace.palm, parent_frame="tf#/", child_frame="palm"))
        # the finger links' poses from their joint values, through the URDF's kinematics
        values = np.asarray(trace.joints)  # frames x finger joints
        tree = _hand_tree()
        for k, name in enumerate(trial.finger_joint_names):
            joint = tree.get_joint_by_name(name)
            rec.send_columns(f"hand/joints/{joint.child_link}", times,
                             joint.compute_transform_columns(values[:, k], clamp=False))
        lengths = [len(c) for c in trace.contacts]
        if sum(lengths):
            positions = np.concatenate([c for c in trace.contacts if len(c)])
            rec.send_columns("contacts", times,
                             rr.Points3D.columns(positions=positions).partition(lengths))


def write_affordance_recording(obj, hypotheses, probability, path):
    """Every hypothesis as an approach arrow coloured by the learned p(success) (red 0 to
    green 1), with the probability as its label."""
    import matplotlib

    rows = hypotheses[["x", "y", "z", "qw", "qx", "qy", "qz"]].to_numpy()
    colors = (matplotlib.colormaps["RdYlGn"](np.asarray(probability))[:, :3] * 255).astype(
        np.uint8)
    with recording(path, f"{obj.name}-affordance") as rec:
        rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
        log_mesh(rec, "object/mesh", obj.mesh)
        log_grasps(rec, "affordance", rows, colors,
                   labels=[f"p = {p:.2f}" for p in probability])
