"""A robot from its first grasp: one measure against the executions, a panel per object
(and one of the mean over the objects), a line per arm with its 95 % band over the seeds
(Wilson for a share of seeds, else t; over the objects: t)."""

from __future__ import annotations

import math

import matplotlib.pyplot as plt

from ..base.names import POOLED
from .style import save_figure

COLUMNS = 3  # panels a row


def plot_cold_start(table, measure: str, label: str, path, target=None):
    """``table``: :func:`graspstudy.analysis.cold_start.curves`' rows; ``label`` the
    measure's; the arms in the order they first appear, the paper's balanced start dashed
    where an arm's name says so; ``target`` a dotted line (the top-1's); the rows of the
    pooled object (:func:`graspstudy.analysis.cold_start.pooled_curves`) the last panel."""
    names = [o for o in dict.fromkeys(table["object"]) if o != POOLED]
    objects = names + ([POOLED] if (table["object"] == POOLED).any() else [])
    columns = min(len(objects), COLUMNS)
    rows_of_panels = math.ceil(len(objects) / columns)
    fig, axes = plt.subplots(rows_of_panels, columns, figsize=(5.5 * columns, 4 * rows_of_panels),
                             squeeze=False)  # fmt: skip
    axes = axes.ravel()
    for ax in axes[len(objects) :]:
        ax.set_visible(False)
    arms = table["arm"].nunique()
    palette = "tab10" if arms <= 10 else "tab20"  # a colour of its own for every arm
    colors = plt.get_cmap(palette)
    for ax, obj in zip(axes, objects):
        rows = table[table["object"] == obj]
        for k, (arm, of_arm) in enumerate(rows.groupby("arm", sort=False)):
            line = "--" if "balanced" in arm else "-"
            x = of_arm["execution"]
            ax.plot(x, of_arm[measure], line, color=colors(k % colors.N), label=arm, lw=1.3)
            ax.fill_between(x, of_arm[f"{measure}_low"], of_arm[f"{measure}_high"],
                            color=colors(k % colors.N), alpha=0.12, lw=0)  # fmt: skip
        if target is not None:
            ax.axhline(target, color="0.4", lw=0.8, ls=":")
        ax.set_title(f"across {len(names)} objects (t over the objects)" if obj == POOLED else obj)
        ax.set_xlabel("executions from the first grasp")
        ax.set_ylabel(label)
    axes[len(objects) - 1].legend(fontsize=7, loc="best")
    fig.suptitle(f"{label}: mean and 95 % band over the seeds (Wilson for a share, else t)")
    fig.tight_layout()
    return save_figure(fig, path, formats=(".png", ".pdf"))


def plot_cold_start_objects(objects, measure: str, label: str, path):
    """The forest of :func:`graspstudy.analysis.cold_start.objects_against` for ``measure``:
    a row of panels per arm (minus the baseline), a column per execution compared."""
    from .across_objects import plot_objects_forest

    baseline = objects["comparison"].iloc[0].partition(" - ")[2]
    return plot_objects_forest(objects, path, metric=measure,
                               label=lambda comparison: comparison.partition(" - ")[0],
                               step="after {} executions", unit="seeds",
                               measure=label.removeprefix("the "),
                               note=f"; each row: the arm minus {baseline}")  # fmt: skip
