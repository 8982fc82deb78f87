"""How well the Ferrari-Canny epsilon (graspstudy.sim.quality) predicts the simulated
outcomes: per object, and the grasps where the two disagree."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.names import CONTACT_OUTCOMES


def epsilon_agreement(labels, name="") -> dict:
    """How well epsilon predicts the simulated outcome of one object's grasps (``labels``:
    success, outcome, epsilon): ROC AUC of epsilon for success over all grasps and over
    those the closed hand touched (``CONTACT_OUTCOMES``), the share of held grasps without
    force closure (epsilon 0), the share of dropped grasps in force closure, and of those
    whose epsilon is large: at least the median of the held grasps in force closure
    (``large_epsilon``; rim pinches often hold without closure, so the median of all held
    grasps can be 0)."""
    from sklearn.metrics import roc_auc_score

    success = labels["success"].to_numpy(bool)
    epsilon = labels["epsilon"].to_numpy(float)
    touched = labels["outcome"].isin(CONTACT_OUTCOMES).to_numpy()
    held, dropped = labels["outcome"].eq("held").to_numpy(), labels["outcome"].eq("dropped")
    dropped = dropped.to_numpy()

    def auc(mask):
        y = success[mask]
        return float(roc_auc_score(y, epsilon[mask])) if 0 < y.sum() < len(y) else np.nan

    closed = held & (epsilon > 0)
    large = float(np.median(epsilon[closed])) if closed.any() else np.nan
    return {
        "object": name,
        "grasps": len(labels),
        "touched": int(touched.sum()),
        "held": int(held.sum()),
        "force_closure": float(np.mean(epsilon[touched] > 0)) if touched.any() else np.nan,
        "auc": auc(np.ones(len(labels), bool)),
        "auc_touched": auc(touched),
        "held_without_closure": float(np.mean(epsilon[held] == 0)) if held.any() else np.nan,
        "large_epsilon": large,
        "dropped_with_closure": float(np.mean(epsilon[dropped] > 0)) if dropped.any() else np.nan,
        "dropped_with_large_epsilon": (
            float(np.mean(epsilon[dropped] >= large)) if dropped.any() and closed.any() else np.nan
        ),
        "median_epsilon_dropped": float(np.median(epsilon[dropped])) if dropped.any() else np.nan,
    }


def epsilon_disagreements(labels, recorded=(), per_kind=3, name=""):
    """Grasps where epsilon and the simulation disagree: ``per_kind`` held grasps without
    force closure (epsilon 0) and the ``per_kind`` dropped grasps with the largest epsilon
    (in force closure), recorded ones (``recorded``: ids with a recording) first, then by
    id; ``recorded`` says which have a recording (``graspstudy record`` makes the others)."""
    table = labels.assign(recorded=labels["id"].isin(recorded))
    held = table[(table["outcome"] == "held") & (table["epsilon"] == 0)].sort_values(
        ["recorded", "id"], ascending=[False, True], kind="stable"
    )
    dropped = table[(table["outcome"] == "dropped") & (table["epsilon"] > 0)].sort_values(
        ["recorded", "epsilon", "id"], ascending=[False, False, True], kind="stable"
    )
    picks = pd.concat(
        [
            held.head(per_kind).assign(kind="held without force closure"),
            dropped.head(per_kind).assign(kind="dropped in force closure"),
        ],
        ignore_index=True,
    )
    picks.insert(0, "object", name)
    columns = ["object", "kind", "id", "recorded", "outcome", "epsilon", "contact_links"]
    return picks[columns + ["time_held"]]


def epsilon_tables(labels: dict, recorded: dict | None = None) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(one :func:`epsilon_agreement` row per object, the :func:`epsilon_disagreements` of
    every object) from ``labels`` (object name -> its labels table) and ``recorded``
    (object name -> the ids with a recording, which come first among the disagreements)."""
    recorded = recorded or {}
    rows = [epsilon_agreement(table, name) for name, table in labels.items()]
    picks = [
        epsilon_disagreements(table, recorded.get(name, []), name=name)
        for name, table in labels.items()
    ]
    return pd.DataFrame(rows), pd.concat(picks, ignore_index=True)
