"""rerun recordings: the hypotheses overview of an object, every simulated grasp, the
learned affordance."""

from __future__ import annotations

import tempfile
from contextlib import contextmanager
from functools import lru_cache
from pathlib import Path

import numpy as np
import rerun as rr

from ..base.grasps import GRASP_COLUMNS, approach_arrows
from ..base.io import atomic_output

APP_ID = "graspstudy"
RGB = {
    "object": (180, 180, 180),
    "descriptor": (255, 127, 14),
    "hypothesis": (31, 119, 180),
    "success": (44, 160, 44),
    "failure": (214, 39, 40),
}
CONTACT_RADIUS = 0.002  # m: contact points big enough to see at the default zoom
# how a result row's values read in a recording's outcome panel: each to its unit's precision
RESULT_FORMATS = {
    "displacement": lambda v: f"{1000 * v:.1f} mm",
    "rotation": lambda v: f"{v:.3f} rad ({np.degrees(v):.1f} deg)",
    "time_held": lambda v: f"{v:.2f} s",
}


def recording_id(name: str, path) -> str:
    """A recording's ID, its own for every file of a study (the object, the file's folder
    and its name), and the same on every run: files opened together stay apart."""
    path = Path(path)
    return f"{name}/{path.parent.name}/{path.stem}"


def outcome_markdown(result: dict) -> str:
    """The outcome panel of a grasp recording: the outcome and each value in its unit."""

    def value(key, v):
        if isinstance(v, float) and np.isnan(v):
            return "n/a"
        return RESULT_FORMATS[key](v) if key in RESULT_FORMATS else str(v)

    lines = "\n".join(f"- **{k}**: {value(k, v)}" for k, v in result.items())
    return f"# {result['outcome']}\n\n{lines}"


@contextmanager
def recording(path, name):
    """A rerun recording stream of object ``name`` that saves to ``path`` atomically when
    the block ends."""
    with atomic_output(path) as tmp:
        rec = rr.RecordingStream(
            APP_ID, recording_id=recording_id(name, path), send_properties=False
        )
        rec.save(tmp)
        try:
            yield rec
            rec.flush()
        finally:
            rec.disconnect()


def log_mesh(rec, entity, mesh, color=RGB["object"]):
    rec.log(
        entity,
        rr.Mesh3D(
            vertex_positions=mesh.vertices,
            triangle_indices=mesh.faces,
            vertex_normals=mesh.vertex_normals,
            albedo_factor=color,
        ),
        static=True,
    )


def log_grasps(rec, entity, rows, colors, labels=None):
    """Grasp rows as approach arrows; ``labels`` show when an arrow is hovered."""
    tails, vectors = approach_arrows(rows)
    rec.log(
        entity,
        rr.Arrows3D(
            origins=tails,
            vectors=vectors,
            colors=colors,
            radii=0.0006,
            labels=labels,
            show_labels=False,
        ),
        static=True,
    )


def overview_blueprint(obj, title, legend):
    """An overview's layout: the 3D view from an oblique eye (the flat objects are not seen
    edge-on) beside a legend (markdown)."""
    import rerun.blueprint as rrb

    low, high = obj.mesh.bounds
    centre, size = (low + high) / 2, float(np.linalg.norm(high - low))
    eye = centre + 1.6 * size * np.array([0.55, -0.65, 0.55])
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(
                name=title,
                origin="/",
                eye_controls=rrb.EyeControls3D(
                    position=eye, look_target=centre, eye_up=(0.0, 0.0, 1.0)
                ),
            ),
            rrb.TextDocumentView(name="legend", origin="/legend"),
            column_shares=[3, 1],
        ),
        collapse_panels=False,
    ), legend


def _start_overview(rec, obj, title, legend):
    blueprint, text = overview_blueprint(obj, title, legend)
    rec.send_blueprint(blueprint, make_active=True, make_default=True)
    rec.log("legend", rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True)
    rec.log("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True)
    log_mesh(rec, "object/mesh", obj.mesh)


def _swatch(name):
    return "#{:02x}{:02x}{:02x}".format(*RGB[name])


def _rgb(hex_colour):
    return tuple(int(hex_colour[k : k + 2], 16) for k in (1, 3, 5))


def recordings_index(ids, results):
    """A recordings folder's ``index.csv``: one row per recording, ``id``, its outcome and
    measures (``simulate_grasps``'s columns) and ``file`` (``{id}.rrd``, in the folder)."""

    index = results.reset_index(drop=True).copy()
    index.insert(0, "id", np.asarray(ids))
    index["file"] = [f"{i}.rrd" for i in index["id"]]
    return index


def write_hypotheses_recording(obj, descriptors, hypotheses, path, outcomes=None):
    """The object, its descriptors, and every hypothesis as an approach arrow (coloured by
    outcome when ``outcomes``, one outcome name per hypothesis, is given), labeled with its
    id (and outcome)."""
    from ..base.names import OUTCOME_COLORS, OUTCOMES

    rows = hypotheses[list(GRASP_COLUMNS)].to_numpy()
    ids = hypotheses["id"].to_numpy()
    positions = descriptors[["px", "py", "pz"]].to_numpy()
    directions = descriptors[["dx", "dy", "dz"]].to_numpy()
    segments = np.stack([positions - 0.0035 * directions, positions + 0.0035 * directions], 1)
    arrows = "an approach arrow per grasp hypothesis, ending at the grasp position"
    if outcomes is None:
        legend = (
            f"# {obj.name}: hypotheses\n\n- grey: the object\n- orange "
            f"({_swatch('descriptor')}): edge descriptors\n- blue "
            f"({_swatch('hypothesis')}): {arrows}\n\nHover an arrow for its id."
        )
    else:
        outcomes = np.asarray(outcomes, dtype=str)
        unknown = sorted(set(outcomes) - set(OUTCOMES))
        if unknown:
            raise ValueError(f"outcomes: {unknown[0]!r} is not one of {OUTCOMES}")
        counts = {o: int((outcomes == o).sum()) for o in OUTCOMES}
        legend = (
            f"# {obj.name}: simulated outcomes\n\n{arrows}, coloured by its outcome:\n\n"
            + "\n".join(f"- {o} ({OUTCOME_COLORS[o]}): {n}" for o, n in counts.items())
            + "\n\nHover an arrow for its id and outcome; each class is an entity of its own "
            "(hide one in the blueprint panel)."
        )
    title = "hypotheses" if outcomes is None else "outcomes"
    with recording(path, obj.name) as rec:
        _start_overview(rec, obj, title, legend)
        rec.log(
            "object/descriptors",
            rr.LineStrips3D(segments, colors=RGB["descriptor"], radii=0.0008),
            static=True,
        )
        if outcomes is None:
            log_grasps(rec, "hypotheses", rows, RGB["hypothesis"], labels=[f"id {i}" for i in ids])
        else:
            for name in OUTCOMES:
                mask = outcomes == name
                if mask.any():
                    log_grasps(
                        rec,
                        f"hypotheses/{name}",
                        rows[mask],
                        _rgb(OUTCOME_COLORS[name]),
                        labels=[f"id {i}: {name}" for i in ids[mask]],
                    )


@lru_cache(maxsize=1)
def grasp_blueprint():
    """The default layout of a grasp recording: the 3D scene, the phases and the outcome."""
    import rerun.blueprint as rrb

    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Spatial3DView(name="grasp", origin="/"),
            rrb.Vertical(
                rrb.TextDocumentView(name="outcome", origin="/outcome"),
                rrb.TextLogView(name="phases", origin="/phase"),
            ),
            column_shares=[3, 1],
        ),
    )


class _BlueprintSource:
    """The grasp blueprint, encoded from its Python description once, as chunks replayed
    into every grasp recording (encoding it anew would cost more than the rest of a
    recording). This is what ``RecordingStream.send_blueprint`` does, less the encoding: a
    blueprint stream whose fresh memory sink is handed to the recording, as the default
    blueprint of the application."""

    def __init__(self):
        import rerun_bindings
        from rerun.chunk import RrdReader

        with tempfile.TemporaryDirectory() as folder:
            path = Path(folder) / "grasp.rbl"
            grasp_blueprint().save(APP_ID, path)
            reader = RrdReader(path)
            self.chunks = reader.stream(store=reader.blueprints()[0]).to_chunks()
        self.stream = rr.RecordingStream._from_native(
            rerun_bindings.new_blueprint(
                application_id=APP_ID,
                make_default=False,
                make_thread_default=False,
                default_enabled=True,
            )
        )

    def send_to(self, recording):
        import rerun_bindings

        memory = self.stream.memory_recording()  # a fresh sink: the last one was handed on
        rr.send_chunks(self.chunks, recording=self.stream)
        rerun_bindings.send_blueprint(
            memory.storage,
            False,
            True,  # not active, default
            recording=recording.to_native(),
        )


@lru_cache(maxsize=1)
def _blueprint_source():
    return _BlueprintSource()


@lru_cache(maxsize=4)
def _hand_tree(urdf):
    """A hand's URDF (with its visuals) as rerun reads it."""
    from rerun.urdf import UrdfTree

    return UrdfTree.from_file_path(urdf, entity_path_prefix="hand")


@lru_cache(maxsize=4)
def _hand_chunks(urdf):
    """The hand's visual geometry and static joint transforms as rerun's URDF loader emits
    them, once per process. The collision geometry (the same primitives again) is left out,
    and the loader's one-row chunks are merged into one chunk per entity: a chunk costs
    about 2 KB of metadata in every file."""
    tree = _hand_tree(urdf)
    chunks = tree.stream().drop(content=f"/hand/{tree.name}/collision_geometries/**")
    return _merge_static(chunks.to_chunks())


def _merge_static(chunks):
    """One chunk per entity for the one-row static ``chunks`` (others are kept as they are)."""
    import pyarrow as pa
    from rerun.chunk import Chunk

    single = [c for c in chunks if c.is_static and c.num_rows == 1]
    others = [c for c in chunks if not (c.is_static and c.num_rows == 1)]
    fields, columns = [], []
    for chunk in single:
        batch = chunk.to_record_batch()
        for field, column in zip(batch.schema, batch.columns):
            if field.metadata.get(b"rerun:kind") != b"data":
                continue  # the row ids: fresh ones are made
            metadata = {**field.metadata, b"rerun:entity_path": chunk.entity_path.encode()}
            fields.append(
                field.with_name(f"{chunk.entity_path}:{field.name}").with_metadata(metadata)
            )
            columns.append(column)
    merged = (
        Chunk.from_record_batch(
            pa.RecordBatch.from_arrays(columns, schema=pa.schema(fields)), index=None
        )
        if single
        else []
    )
    return merged + others


def _static_chunk(entity, archetype):
    from rerun.chunk import Chunk

    return Chunk.from_columns(
        entity,
        [],
        [
            batch.partition([len(batch.as_arrow_array())])
            for batch in archetype.as_component_batches()
        ],
    )


def _translation_xyzw(rows):
    """Translations and rerun's x, y, z, w quaternions of grasp-order pose rows."""
    rows = np.asarray(rows, dtype=np.float32)
    return rows[:, :3], rows[:, [4, 5, 6, 3]]


def _transform_columns(translations, xyzw, parent_frames=None, child_frames=None):
    """Transform3D columns, one row per transform; frames (strings) per row when given.
    Built from component batches: Transform3D.columns converts each frame name in Python
    and costs several times as much."""
    import pyarrow as pa

    components, archetype = rr.components, rr.Transform3D
    columns = [
        rr.ComponentColumn(
            archetype.descriptor_translation(), components.Translation3DBatch(translations)
        ),
        rr.ComponentColumn(archetype.descriptor_quaternion(), components.RotationQuatBatch(xyzw)),
    ]
    for descriptor, frames in (
        (archetype.descriptor_parent_frame(), parent_frames),
        (archetype.descriptor_child_frame(), child_frames),
    ):
        if frames is not None:
            columns.append(
                rr.ComponentColumn(
                    descriptor, components.TransformFrameIdBatch(pa.array(frames, pa.utf8()))
                )
            )
    return columns


class GraspRecorder:
    """Writes the recordings of grasps of ``obj``, one self-contained .rrd each: the object
    and the hand (static), their poses on the ``sim_time`` timeline, contact points, the
    phases and the outcome, with the default blueprint. What every grasp shares (the hand,
    the object, the blueprint) is encoded once."""

    def __init__(self, obj, hand=None):
        from .hand import hand_of

        self.hand = hand_of(hand)
        mesh = obj.mesh
        self.static = _hand_chunks(self.hand.urdf) + [
            _static_chunk("/", rr.ViewCoordinates.RIGHT_HAND_Z_UP),
            _static_chunk(
                "object/mesh",
                rr.Mesh3D(
                    vertex_positions=mesh.vertices,
                    triangle_indices=mesh.faces,
                    vertex_normals=mesh.vertex_normals,
                    albedo_factor=RGB["object"],
                ),
            ),
        ]

    def write(self, trace, result, path, recording_id):
        """Write the recording of one trial's ``trace`` (a ``TrialTrace``) and its result
        row to ``path``, with the ID ``recording_id``."""
        import rerun_bindings

        stream = rr.RecordingStream(APP_ID, recording_id=recording_id, send_properties=False)
        memory = stream.memory_recording()
        _blueprint_source().send_to(stream)
        chunks = _trial_chunks(trace, result, self.hand)
        rr.send_chunks(self.static + chunks, recording=stream)
        data = memory.storage.drain_as_bytes()
        # rerun keeps a dropped memory-sink stream (and its two threads) alive until it is
        # disconnected and swept, as rr.init sweeps: thousands of grasps would leave
        # thousands of threads
        stream.disconnect()
        del stream, memory
        rerun_bindings.flush_and_cleanup_orphaned_recordings()
        with atomic_output(path) as tmp:
            tmp.write_bytes(data)


def _trial_chunks(trace, result, hand):
    """The chunks of one trial's trace: the object's pose, the hand's frames, contacts,
    phases and the outcome."""
    from rerun.chunk import Chunk

    chunks = [
        _static_chunk(
            "outcome", rr.TextDocument(outcome_markdown(result), media_type=rr.MediaType.MARKDOWN)
        )
    ]
    if trace.phases:
        phase_times, phases = zip(*trace.phases)
        chunks.append(
            Chunk.from_columns(
                "phase",
                [rr.TimeColumn("sim_time", duration=np.asarray(phase_times))],
                rr.TextLog.columns(text=list(phases)),
            )
        )
    if not trace.times:
        return chunks
    times = np.asarray(trace.times)
    chunks.append(
        Chunk.from_columns(
            "object",
            [rr.TimeColumn("sim_time", duration=times)],
            _transform_columns(*_translation_xyzw(trace.object)),
        )
    )
    # every frame of the hand on one entity, as rerun's URDF example logs them: per recorded
    # frame one row for the palm in the world and one per finger joint
    per_frame, columns = _hand_transform_columns(
        hand, trace.finger_joint_names, trace.palm, trace.joints
    )
    chunks.append(
        Chunk.from_columns(
            "hand/transforms",
            [rr.TimeColumn("sim_time", duration=np.repeat(times, per_frame))],
            columns,
        )
    )
    lengths = [len(c) for c in trace.contacts]
    if sum(lengths):
        positions = np.concatenate([c for c in trace.contacts if len(c)])
        chunks.append(
            Chunk.from_columns(
                "contacts",
                [rr.TimeColumn("sim_time", duration=times)],
                rr.Points3D.columns(
                    positions=positions, radii=np.full(len(positions), CONTACT_RADIUS, np.float32)
                ).partition(lengths),
            )
        )
    return chunks


def _hand_transform_columns(hand, joint_names, palm, joint_values):
    """(rows per frame, Transform3D columns) of ``hand``'s frames for per-frame palm poses
    (grasp-order rows in the world) and finger joint values (frames x joints): the palm's
    pose, then each joint's transform from rerun's URDF kinematics, for all frames at once."""
    import pyarrow as pa

    values = np.asarray(joint_values, dtype=float)
    frames, joints = values.shape
    offsets = np.arange(0, frames * joints + 1, joints, dtype=np.int32)
    flat = (
        _hand_tree(hand.urdf)
        .compute_joint_transform_batches(
            pa.ListArray.from_arrays(offsets, pa.array(list(joint_names) * frames)),
            pa.ListArray.from_arrays(offsets, pa.array(values.ravel())),
        )
        .flatten()
    )
    translations = np.empty((frames, joints + 1, 3), dtype=np.float32)
    xyzw = np.empty((frames, joints + 1, 4), dtype=np.float32)
    translations[:, 0], xyzw[:, 0] = _translation_xyzw(palm)
    translations[:, 1:] = flat.field("translation").flatten().to_numpy().reshape(frames, joints, 3)
    xyzw[:, 1:] = flat.field("quaternion").flatten().to_numpy().reshape(frames, joints, 4)
    parents = ["tf#/"] + flat.field("parent_frame")[:joints].to_pylist()
    children = [hand.palm] + flat.field("child_frame")[:joints].to_pylist()
    return joints + 1, _transform_columns(
        translations.reshape(-1, 3), xyzw.reshape(-1, 4), parents * frames, children * frames
    )


def write_affordance_recording(obj, hypotheses, probability, path):
    """Every hypothesis as an approach arrow coloured by the learned p(success) (red 0 to
    green 1), with the probability as its label."""
    import matplotlib

    rows = hypotheses[list(GRASP_COLUMNS)].to_numpy()
    colors = (matplotlib.colormaps["RdYlGn"](np.asarray(probability))[:, :3] * 255).astype(np.uint8)
    legend = (
        f"# {obj.name}: learned affordance\n\nAn approach arrow per grasp hypothesis, "
        "coloured by SSKLR's p(success): red 0, yellow 0.5, green 1.\n\nHover an "
        "arrow for its id and p(success)."
    )
    with recording(path, obj.name) as rec:
        _start_overview(rec, obj, "affordance", legend)
        log_grasps(
            rec,
            "affordance",
            rows,
            colors,
            labels=[f"id {i}: p(success) = {p:.2f}" for i, p in zip(hypotheses["id"], probability)],
        )
