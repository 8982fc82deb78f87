"""A robot from its first grasp: one measure against the executions, a panel per object,
a line per arm with its 95 % band over the seeds (Wilson for a share of seeds, else t)."""

from __future__ import annotations

import matplotlib.pyplot as plt

from .style import save_figure


def plot_cold_start(table, measure: str, label: str, path, target=None):
    """``table``: :func:`graspstudy.analysis.cold_start.curves`' rows; ``label`` the
    measure's; the arms in the order they first appear, the paper's balanced start dashed
    where an arm's name says so; ``target`` a dotted line (the top-1's)."""
    objects = list(dict.fromkeys(table["object"]))
    fig, axes = plt.subplots(1, len(objects), figsize=(5.5 * len(objects), 4), squeeze=False)
    colors = plt.get_cmap("tab10")
    for ax, obj in zip(axes[0], objects):
        rows = table[table["object"] == obj]
        for k, (arm, of_arm) in enumerate(rows.groupby("arm", sort=False)):
            line = "--" if "balanced" in arm else "-"
            x = of_arm["execution"]
            ax.plot(x, of_arm[measure], line, color=colors(k % 10), label=arm, lw=1.3)
            ax.fill_between(x, of_arm[f"{measure}_low"], of_arm[f"{measure}_high"],
                            color=colors(k % 10), alpha=0.12, lw=0)  # fmt: skip
        if target is not None:
            ax.axhline(target, color="0.4", lw=0.8, ls=":")
        ax.set_title(obj)
        ax.set_xlabel("executions from the first grasp")
        ax.set_ylabel(label)
    axes[0][-1].legend(fontsize=7, loc="best")
    fig.suptitle(f"{label}: mean and 95 % band over the seeds (Wilson for a share, else t)")
    fig.tight_layout()
    return save_figure(fig, path, formats=(".png", ".pdf"))
