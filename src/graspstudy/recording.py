"""rerun recordings: the hypotheses overview of an object (and, later, every grasp)."""

from __future__ import annotations

from contextlib import contextmanager

import numpy as np
import rerun as rr

from .figures import approach_arrows
from .io import atomic_output

APP_ID = "graspstudy"
RGB = {"object": (180, 180, 180), "descriptor": (255, 127, 14), "hypothesis": (31, 119, 180),
       "success": (44, 160, 44), "failure": (214, 39, 40)}


@contextmanager
def recording(path, recording_id):
    """A rerun recording stream that saves to ``path`` atomically when the block ends."""
    with atomic_output(path) as tmp:
        rec = rr.RecordingStream(APP_ID, recording_id=recording_id, send_properties=False)
        rec.save(tmp)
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
