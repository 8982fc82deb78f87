"""How two hands label the same hypotheses: each hand's held share and outcome classes, and
how far they agree, split by the kind of grasp and by the width the hand closes across.

The unit is the grasp: every hypothesis of an object, executed once by each hand (the same
poses, the same trial). Shares come with their Wilson interval, the agreement on success
with its Wilson interval and Cohen's kappa with a percentile bootstrap over the grasps (the
engine comparison's, ``graspstudy.analysis.engines``); split by the approach class
(``graspstudy.geometry.approach``) and by the widest chord of the object along the closing
axis over the pads' area (``closing_span``; ``CHORDS``: what a parallel jaw's 80 mm stroke
can span and the Barrett's wider reach can).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.names import OUTCOMES
from .engines import engine_agreement, wilson_interval

# the widest chord of the object along the closing axis over the pads' area
# (geometry.approach.closing_span, m): upper bounds and names
CHORDS = ((0.015, "under 15 mm"), (0.04, "15-40 mm"), (0.08, "40-80 mm"), (np.inf, "over 80 mm"))
COLUMNS = ("id", "success", "outcome")


def chord_class(chord) -> np.ndarray:
    """The ``CHORDS`` name of each chord (m; inf: no material across the closing axis)."""
    bounds = np.array([bound for bound, _ in CHORDS])
    names = np.array([name for _, name in CHORDS] + ["none"])
    chord = np.asarray(chord, dtype=float)
    index = np.searchsorted(bounds, chord, side="right")
    return names[np.where(np.isinf(chord), len(CHORDS), np.minimum(index, len(CHORDS) - 1))]


def paired_hands(first: pd.DataFrame, second: pd.DataFrame, kinds: pd.DataFrame) -> pd.DataFrame:
    """One row per grasp labeled by both hands: ``success_1``, ``outcome_1`` (the first
    hand's), ``_2`` (the second's) and the grasp's ``approach`` and ``chord`` (``kinds``, by
    id). Both tables must label the same grasps."""
    if set(first["id"]) != set(second["id"]):
        raise ValueError("the two hands' labels name different grasps")
    pairs = first[list(COLUMNS)].merge(
        second[list(COLUMNS)], on="id", suffixes=("_1", "_2"), validate="one_to_one"
    )
    return pairs.merge(kinds[["id", "approach", "chord"]], on="id", validate="one_to_one")


def hand_agreement(pairs: pd.DataFrame, name: str, hands, seed=0) -> pd.DataFrame:
    """Agreement rows of one object's ``pairs`` (:func:`paired_hands`): all grasps, then per
    approach class and per chord class; ``hands`` names the first and the second."""
    return engine_agreement(pairs, name, hands, seed, splits=("approach", "chord"))


def outcome_shares(pairs: pd.DataFrame, name: str, hands) -> pd.DataFrame:
    """Per hand and outcome class: count, share and the share's Wilson interval."""
    rows = []
    for k, hand in enumerate(hands, start=1):
        counts = pairs[f"outcome_{k}"].value_counts()
        for outcome in OUTCOMES:
            count = int(counts.get(outcome, 0))
            low, high = wilson_interval(count, len(pairs))
            share = count / len(pairs)
            rows.append(
                {"object": name, "hand": hand, "outcome": outcome, "count": count,
                 "share": share, "share_low": low, "share_high": high}
            )  # fmt: skip
    return pd.DataFrame(rows)


def _percent(value, low=None, high=None) -> str:
    text = f"{100 * value:.1f} %"
    return text if low is None else f"{text} [{100 * low:.1f}, {100 * high:.1f}]"


def hands_markdown(agreement: pd.DataFrame, shares: pd.DataFrame, title: str) -> str:
    """The page: per object, each hand's outcome shares and the two hands' agreement."""
    lines = [
        f"# {title}",
        "",
        "The chord split: the widest chord of the object along the closing axis over a 3 x 3 "
        "grid of probe lines across 18 x 18 mm about the grasp centre, the area a jaw's pad "
        "covers (`graspstudy.geometry.approach.closing_span`); none: no line meets the object.",
        "",
    ]
    for name, table in agreement.groupby("object", sort=False):
        first, second = table["first"].iloc[0], table["second"].iloc[0]
        lines += [f"## {name}", "", f"| outcome | {first} | {second} |", "|---|---|---|"]
        mine = shares[shares["object"] == name]
        for outcome in OUTCOMES:
            cells = []
            for hand in (first, second):
                row = mine[(mine["hand"] == hand) & (mine["outcome"] == outcome)].iloc[0]
                cells.append(f"{row['count']} ({_percent(row['share'])})")
            lines.append(f"| {outcome} | {' | '.join(cells)} |")
        lines += [
            "",
            f"| split | group | grasps | agree on success | kappa | held by {first} | "
            f"held by {second} | {first} only | {second} only |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for row in table.itertuples():
            kappa = (
                "n/a" if np.isnan(row.kappa)
                else f"{row.kappa:.2f} [{row.kappa_low:.2f}, {row.kappa_high:.2f}]"
            )  # fmt: skip
            agree = _percent(row.agreement, row.agreement_low, row.agreement_high)
            lines.append(
                f"| {row.split} | {row.group} | {row.grasps} | {agree} | {kappa} | "
                f"{_percent(row.success_1)} | {_percent(row.success_2)} | {row.held_1_only} | "
                f"{row.held_2_only} |"
            )
        lines.append("")
    return "\n".join(lines)


def compare_hands(names, folders, objects, seed, title):
    """(agreement, outcome shares, confusions, the page) of two runs' labels of the same grasps of
    ``objects``, one run per hand (``names``, their results ``folders``): each grasp's
    approach and chord class from the object, the pairs of labels, their agreement, the
    outcome shares and the confusion of outcomes. Runs whose hypotheses differ are refused."""
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_table
    from ..geometry.approach import approach_class, closing_span
    from ..geometry.objects import GraspObject
    from .engines import engine_confusion

    (first, second), (first_dir, second_dir) = names, folders
    agreements, shares, confusions = [], [], []
    for name in objects:
        hypotheses = read_table(first_dir / name / "hypotheses.parquet", ("id", *GRASP_COLUMNS))
        other = read_table(second_dir / name / "hypotheses.parquet", ("id", *GRASP_COLUMNS))
        if not hypotheses[["id", *GRASP_COLUMNS]].equals(other[["id", *GRASP_COLUMNS]]):
            raise ValueError(f"{name}: the two runs' hypotheses differ: not the same grasps")
        mesh = GraspObject.load(first_dir / name / "object.json").mesh
        poses = hypotheses[list(GRASP_COLUMNS)]
        kinds = pd.DataFrame(
            {
                "id": hypotheses["id"],
                "approach": approach_class(mesh, poses),
                "chord": chord_class(closing_span(mesh, poses)),
            }
        )
        pairs = paired_hands(
            read_table(first_dir / name / "labels.parquet", ("id", "success", "outcome")),
            read_table(second_dir / name / "labels.parquet", ("id", "success", "outcome")),
            kinds,
        )
        agreements.append(hand_agreement(pairs, name, (first, second), seed))
        shares.append(outcome_shares(pairs, name, (first, second)))
        confusions.append(engine_confusion(pairs, name))
    agreement = pd.concat(agreements, ignore_index=True)
    shares = pd.concat(shares, ignore_index=True)
    page = hands_markdown(agreement, shares, title)
    return agreement, shares, pd.concat(confusions, ignore_index=True), page
