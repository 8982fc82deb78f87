"""Which objects the paper's edge hypotheses and the simulated hand can learn on: per object,
its descriptors, hypotheses and labels' outcomes, its held share with a Wilson interval, and
whether the protocol's balanced labeled set can be drawn from it at the study's size.

The protocol draws ``per_class`` held and ``per_class`` failed grasps for its labeled set
(``study.dataset``), so an object is learnable at H hypotheses where the lower end of its held
share's interval times H, and the lower end of its failed share's, reach ``per_class``. A
survey labels fewer hypotheses than a study (``learnability.hypotheses`` names the study's
H): its share, with its interval, stands for the study's.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from statsmodels.stats.proportion import proportion_confint

from ..base.names import OUTCOMES


def learnability_row(name, group, descriptors, hypotheses, labels, per_class, target) -> dict:
    """One object's row: counts, the held share and its 95 % Wilson interval, the held
    grasps expected among ``target`` hypotheses, and ``learnable``."""
    n, held = len(labels), int(labels["success"].sum())
    low, high = proportion_confint(held, n, alpha=0.05, method="wilson") if n else (np.nan,) * 2
    share = held / n if n else np.nan
    counts = labels["outcome"].value_counts()
    return {
        "object": name,
        "group": group,
        "descriptors": int(len(descriptors)),
        "hypotheses": int(len(hypotheses)),
        "labeled": n,
        "held": held,
        "held_share": share,
        "held_share_low": float(low),
        "held_share_high": float(high),
        **{outcome: int(counts.get(outcome, 0)) for outcome in OUTCOMES},
        "study_hypotheses": int(target),
        "per_class": int(per_class),
        "expected_held": share * target,
        # judged on the interval, not the estimate: a survey's object should not fall short
        # in the study
        "learnable": bool(low * target >= per_class and (1 - high) * target >= per_class),
    }


def learnability_table(rows) -> pd.DataFrame:
    table = pd.DataFrame(rows)
    return table.sort_values(["group", "object"], kind="stable").reset_index(drop=True)


def learnability_markdown(table: pd.DataFrame, source: str) -> str:
    """A Markdown section of a learnability table: how many are learnable, the held shares,
    each object's row."""
    learnable = table[table["learnable"]]
    target, per_class = int(table["study_hypotheses"].max()), int(table["per_class"].max())
    shares = table["held_share"]
    lines = [
        f"## Which objects the hand can learn on ({source})",
        "",
        f"{len(learnable)} of {len(table)} objects learnable: {per_class} held and {per_class} "
        f"failed labeled grasps drawable at {target} hypotheses, judged at the lower ends of "
        f"the 95 % Wilson intervals. Held share over the objects: median "
        f"{100 * shares.median():.1f} %, range {100 * shares.min():.1f}-{100 * shares.max():.1f}"
        f" %; descriptors median {int(table['descriptors'].median())}.",
        "",
        "| object | descriptors | labeled | held | held share [95 %] | learnable |",
        "|---|---|---|---|---|---|",
    ]
    for _, r in table.iterrows():
        lines.append(
            f"| {r['object']} | {int(r['descriptors'])} | {int(r['labeled'])} | {int(r['held'])}"
            f" | {100 * r['held_share']:.1f} % [{100 * r['held_share_low']:.1f}, "
            f"{100 * r['held_share_high']:.1f}] | {'yes' if r['learnable'] else 'no'} |"
        )
    return "\n".join(lines) + "\n"
