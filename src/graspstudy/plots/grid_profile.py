"""The wider grid's selection landscape: the validation error along each axis."""

from __future__ import annotations

import numpy as np
from matplotlib.ticker import NullLocator

from ..learn.models import curve_style, model_label
from .style import plt, save_figure

AXES = (
    ("bandwidth_scale", "bandwidth multiplier (both bandwidths)"),
    ("epsilon", "epsilon"),
    ("n_neighbors", "K (soft-labeled neighbours)"),
    ("unlabeled_weight", "lambda (weight of the soft-labeled term)"),
)


def profile(grid: list[dict], axis: str, realizations: int):
    """(values, lowest mean error at each value over every other axis, its standard
    error) of a selection grid along ``axis``."""
    values = sorted({row[axis] for row in grid if axis in row})
    best, errors = [], []
    for value in values:
        row = min((r for r in grid if r.get(axis) == value), key=lambda r: r["mean_error"])
        best.append(row["mean_error"])
        errors.append(row["std_error"] / np.sqrt(max(realizations, 1)))
    return np.array(values, dtype=float), np.array(best), np.array(errors)


def plot_wide_grid(wide: dict, paper: dict, obj: str, path) -> None:
    """One panel per axis of the wider grid: each model's lowest validation error at each
    value (over every other axis, with its standard error), the chosen value marked, and the
    paper's grid's choice as a dashed line. ``wide`` and ``paper``: model -> its selection
    JSON (``{model}_wide.json``, ``{model}.json``)."""
    fig, axes = plt.subplots(1, len(AXES), figsize=(4.2 * len(AXES), 3.6), sharey=True)
    for ax, (axis, label) in zip(axes, AXES):
        ticks = set()
        for model, document in sorted(wide.items()):
            n = document.get("realizations", 1)
            values, best, se = profile(document["grid"], axis, n)
            if not len(values):
                continue
            ticks |= set(values.tolist())
            color, _ = curve_style(model, "random")
            name = model_label(model)
            ax.errorbar(values, best, yerr=se, color=color, marker="o", ms=4, capsize=2,
                        label=name)  # fmt: skip
            chosen = document["wide"].get(axis)
            if chosen is not None:
                at = values == chosen
                ax.plot(values[at], best[at], "s", ms=10, mfc="none", color=color)
            if model in paper:
                ax.axhline(
                    min(row["mean_error"] for row in paper[model]["grid"]), color=color,
                    linestyle="--", linewidth=0.9, label=f"{name}, the paper's grid",
                )  # fmt: skip
        ax.set_xscale("log")
        ax.xaxis.set_minor_locator(NullLocator())
        ax.set_xticks(sorted(ticks), [f"{v:g}" for v in sorted(ticks)], fontsize=7)
        ax.set_xlabel(label)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("validation error at the initial step\n(lowest over the other axes)")
    axes[0].legend(fontsize=7, loc="best")
    fig.suptitle(
        f"{obj}: the wider grid's selection (squares: the choice; bars: one standard error "
        "over the realizations)",
        fontsize=10,
    )
    fig.tight_layout()
    save_figure(fig, path, (".png", ".pdf"))
