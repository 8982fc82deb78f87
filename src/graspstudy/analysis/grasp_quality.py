"""How well the Ferrari-Canny quality (graspstudy.sim.quality) predicts the simulated
outcomes: per object, and the grasps where the two disagree."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.names import CONTACT_OUTCOMES


def quality_agreement(labels, name="") -> dict:
    """How well quality predicts the simulated outcome of one object's grasps (``labels``:
    success, outcome, quality): ROC AUC of quality for success over all grasps and over
    those the closed hand touched (``CONTACT_OUTCOMES``), the share of held grasps without
    force closure (quality 0), the share of dropped grasps in force closure, and of those
    whose quality is large: at least the median of the held grasps in force closure
    (``large_quality``; rim pinches often hold without closure, so the median of all held
    grasps can be 0)."""
    from sklearn.metrics import roc_auc_score

    success = labels["success"].to_numpy(bool)
    quality = labels["ferrari_canny"].to_numpy(float)
    touched = labels["outcome"].isin(CONTACT_OUTCOMES).to_numpy()
    held, dropped = labels["outcome"].eq("held").to_numpy(), labels["outcome"].eq("dropped")
    dropped = dropped.to_numpy()

    def auc(mask):
        y = success[mask]
        return float(roc_auc_score(y, quality[mask])) if 0 < y.sum() < len(y) else np.nan

    closed = held & (quality > 0)
    large = float(np.median(quality[closed])) if closed.any() else np.nan
    return {
        "object": name,
        "grasps": len(labels),
        "touched": int(touched.sum()),
        "held": int(held.sum()),
        "force_closure": float(np.mean(quality[touched] > 0)) if touched.any() else np.nan,
        "auc": auc(np.ones(len(labels), bool)),
        "auc_touched": auc(touched),
        "held_without_closure": float(np.mean(quality[held] == 0)) if held.any() else np.nan,
        "large_quality": large,
        "dropped_with_closure": float(np.mean(quality[dropped] > 0)) if dropped.any() else np.nan,
        "dropped_with_large_quality": (
            float(np.mean(quality[dropped] >= large)) if dropped.any() and closed.any() else np.nan
        ),
        "median_quality_dropped": float(np.median(quality[dropped])) if dropped.any() else np.nan,
    }


def grasp_quality_disagreements(labels, recorded=(), per_kind=3, name=""):
    """Grasps where quality and the simulation disagree: ``per_kind`` held grasps without
    force closure (quality 0) and the ``per_kind`` dropped grasps with the largest quality
    (in force closure), recorded ones (``recorded``: ids with a recording) first, then by
    id; ``recorded`` says which have a recording (``graspstudy record`` makes the others)."""
    table = labels.assign(recorded=labels["id"].isin(recorded))
    held = table[(table["outcome"] == "held") & (table["ferrari_canny"] == 0)].sort_values(
        ["recorded", "id"], ascending=[False, True], kind="stable"
    )
    dropped = table[(table["outcome"] == "dropped") & (table["ferrari_canny"] > 0)].sort_values(
        ["recorded", "ferrari_canny", "id"], ascending=[False, False, True], kind="stable"
    )
    picks = pd.concat(
        [
            held.head(per_kind).assign(kind="held without force closure"),
            dropped.head(per_kind).assign(kind="dropped in force closure"),
        ],
        ignore_index=True,
    )
    picks.insert(0, "object", name)
    columns = ["object", "kind", "id", "recorded", "outcome", "ferrari_canny", "contact_links"]
    return picks[columns + ["time_held"]]


def quality_tables(labels: dict, recorded: dict | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(one :func:`quality_agreement` row per object, the :func:`grasp_quality_disagreements` of
    every object) from ``labels`` (object name -> its labels table) and ``recorded``
    (object name -> the ids with a recording, which come first among the disagreements)."""
    recorded = recorded or {}
    rows = [quality_agreement(table, name) for name, table in labels.items()]
    picks = [
        grasp_quality_disagreements(table, recorded.get(name, []), name=name)
        for name, table in labels.items()
    ]
    return pd.DataFrame(rows), pd.concat(picks, ignore_index=True)
