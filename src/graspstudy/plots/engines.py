"""The engine-agreement figure: per object, the outcome confusion of the two engines (or two
hands), and the agreement and kappa (with their intervals) and success shares over all
grasps and by split."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..base.names import OUTCOMES
from .style import save_figure

SHORT = {
    "held": "held",
    "slipped": "slipped",
    "dropped": "dropped",
    "no_contact": "no contact",
    "collision_at_pregrasp": "collision",
    "sim_unstable": "unstable",
}


def _confusion(ax, confusion, first, second):
    counts = (
        confusion.pivot(index="outcome_1", columns="outcome_2", values="count")
        .reindex(index=list(OUTCOMES), columns=list(OUTCOMES))
        .fillna(0)
        .to_numpy(int)
    )
    ax.imshow(np.log1p(counts), cmap="Blues")
    for (i, j), count in np.ndenumerate(counts):
        if count:
            color = "white" if count > counts.max() / 3 else "black"
            ax.text(j, i, str(count), ha="center", va="center", fontsize=7, color=color)
    labels = [SHORT[o] for o in OUTCOMES]
    ax.set_xticks(range(len(OUTCOMES)), labels, rotation=45, ha="right", fontsize=7)
    ax.set_yticks(range(len(OUTCOMES)), labels, fontsize=7)
    ax.set_xlabel(f"{second} outcome")
    ax.set_ylabel(f"{first} outcome")


def _groups(rows):
    order = {"all": 0, "closure": 1, "approach": 2, "role": 3, "chord": 4}
    rows = rows.assign(rank=rows["split"].map(order)).sort_values(["rank", "group"], kind="stable")
    return rows, list(rows["group"])


def plot_engine_agreement(agreement, confusion, path, labelers="engine"):
    """One row per object: confusion of outcomes, agreement and kappa by group, success
    shares of the two engines (or hands: ``labelers``) by group (n under each group)."""
    objects = list(dict.fromkeys(agreement["object"]))
    fig, axes = plt.subplots(
        len(objects),
        3,
        figsize=(15, 4.2 * len(objects)),
        squeeze=False,
        gridspec_kw={"width_ratios": [1, 1.6, 1.6]},
    )
    for row, name in zip(axes, objects):
        rows = agreement[agreement["object"] == name]
        first, second = rows["first"].iloc[0], rows["second"].iloc[0]
        _confusion(row[0], confusion[confusion["object"] == name], first, second)
        row[0].set_title(f"{name}: outcomes, {rows['grasps'].iloc[0]} grasps")
        rows, labels = _groups(rows)
        x = np.arange(len(rows))
        for offset, metric, color in ((-0.2, "agreement", "C0"), (0.2, "kappa", "C1")):
            values = rows[metric].to_numpy(float)
            errors = np.abs(rows[[f"{metric}_low", f"{metric}_high"]].to_numpy(float).T - values)
            row[1].bar(x + offset, values, 0.4, color=color, label=metric)
            row[1].errorbar(x + offset, values, yerr=errors, fmt="none", ecolor="black", lw=0.8)
        row[1].set_ylim(min(0.0, float(np.nanmin(rows["kappa_low"]))), 1.0)
        row[1].set_title("agreement on success and Cohen's kappa (95 % intervals)")
        row[1].legend(fontsize=7, loc="lower left")
        row[2].bar(x - 0.2, rows["success_1"], 0.4, color="C2", label=first)
        row[2].bar(x + 0.2, rows["success_2"], 0.4, color="C3", label=second)
        row[2].set_title(f"success share per {labelers}")
        row[2].legend(fontsize=7)
        ticks = [f"{label}\nn={n}" for label, n in zip(labels, rows["grasps"])]
        for ax in row[1:]:
            ax.set_xticks(x, ticks, fontsize=7, rotation=30, ha="right")
            ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    return save_figure(fig, path, (".png", ".pdf"))
