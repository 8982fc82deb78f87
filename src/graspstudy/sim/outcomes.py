"""What a grasp trial observed (``TrialTrace``) and the outcome it implies (pure).

The trial fills in a trace as it runs: the events the outcome is decided by, and, when the
grasp is recorded, one frame of the scene every ``record_every`` steps. The recorder reads
the trace, never the trial's internals.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

RESULT_COLUMNS = (
    "success",
    "outcome",
    "displacement",
    "rotation",
    "contact_links",
    "time_held",
    "ferrari_canny",
)


@dataclass
class TrialTrace:
    """One trial's observations. Events: ``unstable`` (NaN or exploding state), the hand
    ``touching_at_pregrasp``, the hand parts (the Barrett's f1, f2, f3, palm) touching the object
    ``after_close`` and ``at_end``, whether lift, shake and hold ``completed`` without
    losing the object, the object's ``displacement`` (m) and ``rotation`` (rad) relative to
    the hand since release, the ``time_held`` (s) from release, and the Ferrari-Canny
    ``ferrari_canny`` of the contacts at the end of closing (``graspstudy.sim.quality``; 0 without
    contact).

    Frames (recorded grasps only): ``times`` (s), the ``palm`` and ``object`` poses in the
    world (grasp rows: x, y, z, qw, qx, qy, qz), the finger ``joints`` values (in the order
    of ``finger_joint_names``), the ``contacts`` points (k x 3 each), and the ``phases``
    as (time, name) pairs, the outcome last.
    """

    finger_joint_names: tuple = ()
    unstable: bool = False
    touching_at_pregrasp: bool = False
    after_close: frozenset = frozenset()
    completed: bool = False
    at_end: frozenset = frozenset()
    displacement: float = np.nan
    rotation: float = np.nan
    time_held: float = 0.0
    ferrari_canny: float = 0.0
    times: list = field(default_factory=list)
    palm: list = field(default_factory=list)
    joints: list = field(default_factory=list)
    object: list = field(default_factory=list)
    contacts: list = field(default_factory=list)
    phases: list = field(default_factory=list)


def is_grasp(parts) -> bool:
    """Held between two links: two fingers, or a finger and the palm."""
    parts = set(parts)
    return len(parts - {"palm"}) >= 2 or ("palm" in parts and len(parts) >= 2)


def classify_outcome(trace: TrialTrace, max_displacement: float, max_rotation: float) -> dict:
    """The result row of a trial (``RESULT_COLUMNS``) from its trace, checked in this order:
    ``sim_unstable``; ``collision_at_pregrasp``; ``no_contact`` (the closed hand never
    touched the object); ``dropped`` (lost during lift, shake or hold, or not touching at
    the end); ``held`` (held between two links and moved at most ``max_displacement`` m
    and ``max_rotation`` rad relative to the hand); otherwise ``slipped``."""
    if trace.unstable:
        return _row("sim_unstable")
    if trace.touching_at_pregrasp:
        return _row("collision_at_pregrasp")
    if not trace.after_close:
        return _row("no_contact")
    links, quality = len(trace.at_end), trace.ferrari_canny
    if not trace.completed or not trace.at_end:
        return _row("dropped", links=links, held=trace.time_held, quality=quality)
    steady = trace.displacement <= max_displacement and trace.rotation <= max_rotation
    outcome = "held" if is_grasp(trace.at_end) and steady else "slipped"
    return _row(outcome, trace.displacement, trace.rotation, links, trace.time_held, quality)


def _row(outcome, displacement=np.nan, rotation=np.nan, links=0, held=0.0, quality=0.0) -> dict:
    return {
        "success": outcome == "held",
        "outcome": outcome,
        "displacement": float(displacement),
        "rotation": float(rotation),
        "contact_links": int(links),
        "time_held": float(held),
        "ferrari_canny": float(quality),
    }
