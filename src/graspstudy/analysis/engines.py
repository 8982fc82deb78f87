"""How far two physics engines agree on the same grasps' labels, and why they differ.

The unit is the grasp: one object's labeled grasps and its robust labels' fixed test sample,
labeled once in each engine with the same poses and shaking phases. Agreement on success
comes with its Wilson interval, Cohen's kappa with a percentile bootstrap over the grasps
(``BOOTSTRAP`` resamples, a fixed seed); both per object, over all grasps and split by the
first engine's Ferrari-Canny closure after closing and by the approach
(``graspstudy.geometry.approach``).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.names import CONTACT_OUTCOMES, OUTCOMES

BOOTSTRAP = 2000
LABEL_COLUMNS = ("id", "success", "outcome", "ferrari_canny", "time_held")


def paired_labels(first: pd.DataFrame, second: pd.DataFrame) -> pd.DataFrame:
    """One row per grasp of ``second`` (an engine_labels table) with both engines' columns:
    ``success_1``, ``outcome_1``, ... from ``first`` (the study's labels), ``_2`` from
    ``second``; ``closure`` from the first engine's quality (with, without, no contact)."""
    columns = list(LABEL_COLUMNS)
    missing = np.setdiff1d(second["id"], first["id"])
    if len(missing):
        raise ValueError(f"grasp {missing[0]} of the second engine's labels has no first label")
    both = second[["id", "role", "approach", *columns[1:]]].merge(
        first[columns], on="id", suffixes=("_2", "_1"), validate="one_to_one"
    )
    touched = both["outcome_1"].isin(CONTACT_OUTCOMES)
    both["closure"] = np.where(
        ~touched,
        "no contact",
        np.where(both["ferrari_canny_1"] > 0, "with closure", "without closure"),
    )
    return both


def wilson_interval(successes: int, n: int) -> tuple[float, float]:
    from statsmodels.stats.proportion import proportion_confint

    low, high = proportion_confint(successes, n, alpha=0.05, method="wilson")
    return float(low), float(high)


def _binary_kappa(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cohen's kappa of binary labels along the last axis: (p_o - p_e) / (1 - p_e), NaN
    where either labeler gives one class only: kappa is then 0 (or undefined) whatever the
    other does, so it says nothing about their agreement (the agreement says it)."""
    observed = (a == b).mean(axis=-1)
    pa, pb = a.mean(axis=-1), b.mean(axis=-1)
    expected = pa * pb + (1 - pa) * (1 - pb)
    varied = (pa > 0) & (pa < 1) & (pb > 0) & (pb < 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(varied, (observed - expected) / (1 - expected), np.nan)


def _kappa(a: np.ndarray, b: np.ndarray, rng) -> tuple[float, float, float]:
    """Cohen's kappa of two binary label vectors and its 95 % bootstrap interval."""
    value = float(_binary_kappa(a, b))
    if np.isnan(value):
        return value, np.nan, np.nan
    draws = rng.integers(0, len(a), size=(BOOTSTRAP, len(a)))
    low, high = np.nanpercentile(_binary_kappa(a[draws], b[draws]), [2.5, 97.5])
    return value, float(low), float(high)


def _agreement_row(group: pd.DataFrame, rng) -> dict:
    a, b = group["success_1"].to_numpy(bool), group["success_2"].to_numpy(bool)
    same = int((a == b).sum())
    kappa, low, high = _kappa(a.astype(int), b.astype(int), rng)
    agreement_low, agreement_high = wilson_interval(same, len(group))
    return {
        "grasps": len(group),
        "agreement": same / len(group),
        "agreement_low": agreement_low,
        "agreement_high": agreement_high,
        "kappa": kappa,
        "kappa_low": low,
        "kappa_high": high,
        "success_1": float(a.mean()),
        "success_2": float(b.mean()),
        "held_both": int((a & b).sum()),
        "held_1_only": int((a & ~b).sum()),
        "held_2_only": int((~a & b).sum()),
    }


def engine_agreement(
    pairs: pd.DataFrame, name: str, engines, seed=0, splits=("closure", "approach", "role")
) -> pd.DataFrame:
    """The agreement table of one object's ``pairs`` (:func:`paired_labels`, or any table
    with ``success_1``, ``success_2`` and the ``splits`` columns): one row for all grasps,
    then one per split and group; ``engines`` names the first and second labeler."""
    rng = np.random.default_rng(seed)
    rows = [{"split": "all", "group": "all", **_agreement_row(pairs, rng)}]
    for split in splits:
        for group, part in pairs.groupby(split, sort=True):
            rows.append({"split": split, "group": group, **_agreement_row(part, rng)})
    table = pd.DataFrame(rows)
    table.insert(0, "second", engines[1])
    table.insert(0, "first", engines[0])
    table.insert(0, "object", name)
    return table


def engine_confusion(pairs: pd.DataFrame, name: str) -> pd.DataFrame:
    """Counts of each (first engine's outcome, second engine's outcome), every outcome pair
    listed (zeros included)."""
    counts = pd.crosstab(pairs["outcome_1"], pairs["outcome_2"])
    counts = counts.reindex(index=list(OUTCOMES), columns=list(OUTCOMES), fill_value=0)
    table = counts.stack().rename("count").reset_index()
    table.columns = ["outcome_1", "outcome_2", "count"]
    table.insert(0, "object", name)
    return table


def _phase(time_held: float, params) -> str:
    """The phase a drop happened in, from the time held after release: lift, shake, hold."""
    if time_held < params["lift_time"]:
        return "lift"
    return "shake" if time_held < params["lift_time"] + params["shake_time"] else "hold"


def mechanism(row, engines, params) -> str:
    """Why the two engines' labels of one grasp differ, in order of evidence: the failing
    engine never made contact (or collided, or went unstable); the holding engine holds
    without force closure (friction about a contact line); the failing engine lets the
    object slip beyond the limits; or it drops it, in the phase the time held ends in
    (``params``: the trial's, for the phases' durations)."""
    holder = 1 if row["success_1"] else 2
    loser = 3 - holder
    held_by, lost_by = engines[holder - 1], engines[loser - 1]
    outcome = row[f"outcome_{loser}"]
    if outcome in ("no_contact", "collision_at_pregrasp", "sim_unstable"):
        return f"{lost_by}: {outcome}"
    if row[f"ferrari_canny_{holder}"] == 0:
        return f"{held_by} holds without force closure"
    if outcome == "slipped":
        return f"{lost_by}: slipped beyond the limits"
    return f"{lost_by}: dropped in the {_phase(row[f'time_held_{loser}'], params)}"


def disagreement_mechanisms(pairs: pd.DataFrame, name: str, engines, params) -> pd.DataFrame:
    """The disagreements of one object counted by :func:`mechanism`, with their share."""
    differ = pairs[pairs["success_1"] != pairs["success_2"]]
    kinds = [mechanism(row, engines, params) for _, row in differ.iterrows()]
    counts = pd.Series(kinds, dtype=object).value_counts().sort_index()
    table = pd.DataFrame({"mechanism": counts.index, "count": counts.to_numpy(int)})
    table["share"] = table["count"] / max(len(differ), 1)
    table.insert(0, "object", name)
    return table.sort_values(["count", "mechanism"], ascending=[False, True], kind="stable")


def replay_sample(pairs: pd.DataFrame, per_kind: int) -> pd.DataFrame:
    """Disagreements to replay in both engines: up to ``per_kind`` of each direction (held
    in the first engine only, in the second only), lowest ids first."""
    differ = pairs[pairs["success_1"] != pairs["success_2"]]
    picks = [
        part.sort_values("id").head(per_kind) for _, part in differ.groupby("success_1", sort=True)
    ]
    return pd.concat(picks) if picks else differ
