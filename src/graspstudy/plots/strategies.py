"""Figures of the query strategies beyond the paper: error against labels and rounds, where
the queries land, and where the stopping rule stops."""

from __future__ import annotations

import numpy as np

from ..learn.query import batch_strategy
from .style import curve_label, plt, save_figure

FIGURE_MODELS = ("klr", "ssklr")
# one colour per query strategy, solid for one grasp a round, dashed for batches
STRATEGY_COLORS = {
    "random": "0.35",
    "uncertainty": "#1f77b4",
    "density": "#2ca02c",
    "diverse": "#d62728",
}


def strategy_style(strategy: str) -> dict:
    query, size = batch_strategy(strategy)
    return {
        "color": STRATEGY_COLORS[query],
        "linestyle": "-" if size == 1 else "--",
        "label": query if size == 1 else f"{query}, {size} a round",
    }


def _mean_curves(curves, obj, model, columns):
    """(strategy, the mean of ``columns`` per step over realizations) for each strategy."""
    rows = curves[(curves["object"] == obj) & (curves["model"] == model)]
    for strategy, group in rows.groupby("strategy", sort=True):
        yield strategy, group.groupby("step", sort=True)[columns].mean()


def plot_strategies(curves, obj, path, metric="test_error", models=FIGURE_MODELS):
    """Per model (columns): the mean test error against labels added and against rounds
    (robot sessions) for every strategy, and, for one grasp a round, the median largest
    kernel value of the queried grasp to the training set, beside the pool's."""
    models = [m for m in models if m in set(curves["model"])]
    fig, axes = plt.subplots(
        3, len(models), figsize=(5.2 * len(models), 10.5), squeeze=False, constrained_layout=True
    )
    for column, model in enumerate(models):
        top, middle, bottom = axes[:, column]
        for strategy, mean in _mean_curves(curves, obj, model, [metric, "round"]):
            style = strategy_style(strategy)
            marker = "." if len(mean) < 15 else None
            top.plot(mean.index, mean[metric], marker=marker, **style)
            middle.plot(mean["round"], mean[metric], marker=marker, **style)
        rows = curves[
            (curves["object"] == obj)
            & (curves["model"] == model)
            & (curves["step"] > 0)
            & curves["strategy"].isin(["random", "uncertainty", "density"])
        ]
        if "queried_kernel" in rows:
            for strategy, group in rows.groupby("strategy", sort=True):
                median = group.groupby("step")[["queried_kernel", "pool_kernel"]].median()
                style = strategy_style(strategy)
                bottom.plot(median.index, median["queried_kernel"], **style)
                bottom.plot(
                    median.index, median["pool_kernel"], color=style["color"], lw=0.8, ls=":"
                )
        top.set_title(f"{curve_label(model)}: {obj}", fontsize=10)
        top.set_xlabel("labels added")
        middle.set_xlabel("rounds (robot sessions)")
        # the batches' rounds and as many of the single-grasp ones (their first 20 at most)
        middle.set_xlim(0, max(1, min(20, int(curves["round"].max()))))
        for ax in (top, middle):
            ax.set_ylabel("test error (mean over realizations)")
            ax.grid(alpha=0.3)
        bottom.set_xlabel("labels added")
        bottom.set_ylabel("largest kernel value to the training set")
        bottom.set_ylim(0, 1)
        bottom.set_title("queried grasp (solid), median of the pool (dotted)", fontsize=9)
        bottom.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    save_figure(fig, path, (".png", ".pdf"))


def plot_stopping(curves, summary, obj, path, metric="test_error", models=FIGURE_MODELS):
    """Per model: the mean test error against labels added for every strategy evaluated at
    every round, the rule's mean stop (filled) and the oracle stop with the same error
    (open); below, the mean kappa between successive models with the threshold."""
    models = [m for m in models if m in set(summary["model"])]
    fig, axes = plt.subplots(
        2, len(models), figsize=(5.2 * len(models), 7.5), squeeze=False, constrained_layout=True
    )
    for column, model in enumerate(models):
        top, bottom = axes[:, column]
        mine = summary[(summary["object"] == obj) & (summary["model"] == model)]
        shown = curves[curves["strategy"].isin(mine["strategy"])]
        for strategy, mean in _mean_curves(shown, obj, model, [metric, "stop_kappa"]):
            style = strategy_style(strategy)
            top.plot(mean.index, mean[metric], **style)
            stop = mine[mine["strategy"] == strategy].iloc[0]
            top.plot(
                stop["stop_added_mean"], stop[f"{metric}_at_stop_mean"], "o", color=style["color"]
            )
            top.plot(
                stop["oracle_added_mean"],
                stop[f"{metric}_at_stop_mean"],
                "o",
                mfc="none",
                color=style["color"],
            )
            bottom.plot(mean.index, mean["stop_kappa"].to_numpy(), **style)
        threshold = float(mine["threshold"].iloc[0]) if len(mine) else np.nan
        bottom.axhline(threshold, color="k", lw=0.8, ls=":", label=f"threshold {threshold:g}")
        top.set_title(
            f"{curve_label(model)}: {obj}\nstop (filled), oracle stop at its error (open)",
            fontsize=9,
        )
        top.set_ylabel("test error (mean over realizations)")
        bottom.set_ylabel("kappa, successive models on the unlabeled set")
        bottom.set_ylim(max(0.0, np.nanmin([0.6, bottom.get_ylim()[0]])), 1.005)
        for ax in (top, bottom):
            ax.set_xlabel("labels added")
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    axes[1, 0].legend(fontsize=8)
    save_figure(fig, path, (".png", ".pdf"))
