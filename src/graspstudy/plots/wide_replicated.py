"""The wider grid taken apart over replicates: each arm's honest error per replicate, and
each comparison's paired differences with their interval."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from .style import save_figure


def plot_wide_replicated(table: pd.DataFrame, tests: pd.DataFrame, obj: str, path):
    """Left: each arm's honest validation error at the initial labels, a dot per replicate
    and the mean. Right: each comparison's differences (arm minus baseline) per replicate,
    the mean with its 95 % t interval, and the verdict after Holm's correction."""
    rows = table[table["object"] == obj]
    arms = list(dict.fromkeys(rows["arm"]))
    errors = tests[(tests["object"] == obj) & (tests["measure"] == "error")]
    fig, (left, right) = plt.subplots(
        1, 2, figsize=(11, 0.5 * max(len(arms), len(errors)) + 2), width_ratios=(1, 1.3)
    )
    jitter = np.random.default_rng(0)  # fixed: the same figure every run
    for k, arm in enumerate(arms):
        values = rows.loc[rows["arm"] == arm, "error"].to_numpy()
        left.scatter(values, k + jitter.uniform(-0.15, 0.15, len(values)), s=12, color="0.5")
        left.plot([values.mean()] * 2, [k - 0.3, k + 0.3], color="k", lw=2)
    left.set_yticks(range(len(arms)), arms)
    left.invert_yaxis()
    left.set_xlabel("honest validation error at the initial labels")
    left.set_title(f"{obj}: each arm, a dot per replicate")
    wide = rows.pivot(index="replicate", columns="arm", values="error")
    for k, row in enumerate(errors.itertuples()):
        difference = (wide[row.arm] - wide[row.baseline]).dropna().to_numpy()
        right.scatter(difference, k + jitter.uniform(-0.15, 0.15, len(difference)), s=12,
                      color="0.6")  # fmt: skip
        color = {"lower": "#2ca02c", "higher": "#d62728"}.get(row.verdict, "k")
        right.errorbar(row.diff, k, xerr=[[row.diff - row.ci_low], [row.ci_high - row.diff]],
                       fmt="o", color=color, capsize=4)  # fmt: skip
    right.axvline(0, color="0.3", lw=0.8)
    right.set_yticks(
        range(len(errors)), [f"{r.arm} - {r.baseline}\n({r.verdict})" for r in errors.itertuples()]
    )
    right.invert_yaxis()
    right.set_xlabel("difference in honest error (95 % t interval over replicates)")
    right.set_title("comparisons; colour: Holm p < 0.05")
    fig.tight_layout()
    return save_figure(fig, path, formats=(".png", ".pdf"))
