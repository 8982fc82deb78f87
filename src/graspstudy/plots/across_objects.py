"""The forest plot across objects: each object's mean difference over its replicates with
its 95 % t interval, and each group's pooled random-effects estimate (a diamond) with the
permutation p of whether its objects differ."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..base.names import POOLED
from .style import curve_label, save_figure

GROUP_COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd"]


def _label(comparison: str) -> str:
    """``ssklr - klr (random)`` as the figures name the models."""
    head, _, strategy = comparison.partition(" (")
    first, _, second = head.partition(" - ")
    strategy = strategy.rstrip(")")
    if first in ("random", "uncertainty"):
        return f"{first} - {second}, {curve_label(strategy)}"
    return f"{curve_label(first)} - {curve_label(second)}, {strategy}"


def _rows(table):
    """The forest's rows top to bottom: each group's objects, then its pooled estimate; the
    pooled estimate over all groups last."""
    order = []
    groups = [g for g in dict.fromkeys(table["group"]) if g != "all"]
    for group in groups:
        names = sorted(
            table[(table["group"] == group) & (table["object"] != POOLED)]["object"].unique()
        )
        order += [(group, name) for name in names] + [(group, POOLED)]
    if "all" in set(table["group"]):
        order.append(("all", POOLED))
    return order, groups


def plot_objects_forest(
    table,
    path,
    metric="test_balanced_error",
    label=_label,
    step="{} added",
    unit="replicates",
    measure=None,
    note=" (for the AUC see objects.csv)",
):
    """One panel per comparison (rows) and step (columns) of ``objects.csv`` for ``metric``:
    objects as points with intervals, pooled estimates as diamonds, the heterogeneity
    test's permutation p beside them. ``label`` names a comparison, ``step`` titles a step,
    ``unit`` is what an object's interval is over, ``measure`` names the metric on the x
    axis (its name by default) and ``note`` ends the title."""
    table = table[table["metric"] == metric]
    comparisons = sorted(table["comparison"].unique(), key=lambda c: (" - klr" not in c, c))
    steps = sorted(table["added"].unique())
    order, groups = _rows(table)
    colors = {g: GROUP_COLORS[i % len(GROUP_COLORS)] for i, g in enumerate(groups)}
    colors["all"] = "0.15"
    height = 0.9 + 0.22 * len(order)
    fig, axes = plt.subplots(
        len(comparisons),
        len(steps),
        figsize=(3.3 * len(steps) + 1.6, height * len(comparisons)),
        squeeze=False,
        sharey=True,
    )
    y = {key: -i for i, key in enumerate(order)}
    for i, comparison in enumerate(comparisons):
        # one x scale per comparison, so that its steps read against each other
        shown = table[table["comparison"] == comparison]
        left = min(0.0, float(np.nanmin(shown["ci_low"])))
        right = max(0.0, float(np.nanmax(shown["ci_high"])))
        pad = 0.08 * (right - left or 1.0)
        for j, value in enumerate(steps):
            ax = axes[i, j]
            rows = table[(table["comparison"] == comparison) & (table["added"] == value)]
            ax.axvline(0.0, color="0.4", linewidth=0.8)
            if rows.empty:
                ax.text(
                    0.5,
                    0.5,
                    "the same model at 0 added",
                    transform=ax.transAxes,
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="0.4",
                )
            for _, row in rows.iterrows():
                key = (row["group"], row["object"])
                if key not in y or not np.isfinite(row["diff"]):
                    continue
                color = colors[row["group"]]
                if row["object"] == POOLED:
                    x, low, high = row["diff"], row["ci_low"], row["ci_high"]
                    ax.fill(
                        [low, x, high, x],
                        [y[key], y[key] + 0.3, y[key], y[key] - 0.3],
                        color=color,
                        alpha=0.85,
                    )
                    ax.text(
                        0.99,
                        y[key],
                        f"p_het {row['p_het']:.2g}",
                        transform=ax.get_yaxis_transform(),
                        fontsize=6,
                        va="center",
                        ha="right",
                        color=color,
                    )
                else:
                    ax.errorbar(
                        row["diff"],
                        y[key],
                        xerr=[[row["diff"] - row["ci_low"]], [row["ci_high"] - row["diff"]]],
                        fmt="o",
                        color=color,
                        markersize=3,
                        linewidth=0.9,
                        capsize=1.5,
                    )
            ax.set_xlim(left - pad, right + 3 * pad)  # room for p_het on the right
            ax.grid(axis="x", alpha=0.3)
            ax.tick_params(labelsize=7)
            if i == 0:
                ax.set_title(step.format(value), fontsize=9)
            if j == 0:
                ax.set_ylabel(label(comparison), fontsize=8)
    labels = [f"pooled ({g})" if name == POOLED else name for g, name in order]
    axes[0, 0].set_yticks(list(y.values()), labels)
    for ax in axes[:, 0]:
        ax.set_yticks(list(y.values()), labels, fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel(f"difference of the {measure or metric.replace('_', ' ')}", fontsize=8)
    n = int(table[table["object"] != POOLED]["n"].max())
    fig.suptitle(
        f"Across objects: each object's mean difference over its {n} {unit} (95 % t "
        f"interval); diamonds: the random-effects model on the {unit} (95 % t interval)\n"
        "p_het: the permutation test of whether the objects differ; below 0: the first is "
        f"lower{note}",
        fontsize=9,
    )
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.5 / fig.get_figheight()))
    return save_figure(fig, path, (".png", ".pdf"))
