"""The learnability figure: each object's held share with its Wilson interval against the
share the protocol needs at the study's size."""

from __future__ import annotations

import matplotlib.pyplot as plt

from .style import save_figure


def plot_learnability(table, per_class, path):
    """Objects from the highest held share down; the needed share a dashed line."""
    table = table.sort_values("held_share", ascending=True, kind="stable")
    fig, ax = plt.subplots(figsize=(6.5, 1.2 + 0.17 * len(table)))
    colors = ["#2ca02c" if ok else "#d62728" for ok in table["learnable"]]
    y = range(len(table))
    ax.errorbar(
        table["held_share"],
        y,
        xerr=[
            table["held_share"] - table["held_share_low"],
            table["held_share_high"] - table["held_share"],
        ],
        fmt="none",
        ecolor="0.5",
        linewidth=0.8,
    )
    ax.scatter(table["held_share"], y, c=colors, s=14, zorder=3)
    target = int(table["study_hypotheses"].iloc[0])
    ax.axvline(
        per_class / target,
        color="0.2",
        linestyle="--",
        linewidth=0.9,
        label=f"{per_class} held of {target} (the protocol's labeled successes)",
    )
    ax.set_yticks(
        list(y),
        [f"{o} ({h} desc.)" for o, h in zip(table["object"], table["descriptors"])],
        fontsize=6,
    )
    ax.set_xlabel("held share of the labeled hypotheses (95 % Wilson interval)")
    learnable = int(table["learnable"].sum())
    ax.set_title(
        f"Which objects the hand can learn on: {learnable} of {len(table)} learnable (green)",
        fontsize=9,
    )
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return save_figure(fig, path, (".png", ".pdf"))
