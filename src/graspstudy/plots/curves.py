"""Learning curves: the paper's Fig. 3-7, the readings of eq. (1) and (3), the kernels, the
objects side by side, the unlabeled-set sizes and the replicates."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.ticker import MaxNLocator, NullLocator

from ..base.names import (
    CONSTANT_PREDICTORS,
    MAIN_KERNEL,
    PAPER_FIGURES,
)
from .style import (
    METRIC_LABELS,
    PAPER_MODELS,
    READINGS,
    curve_label,
    plt,
    save_figure,
    style_of,
)


def plot_curves(
    stats, obj, metric, strategies, title, path, kernel=MAIN_KERNEL, models=PAPER_MODELS
):
    """Mean over realizations with a one-standard-deviation band, against added samples."""
    fig, ax = plt.subplots(figsize=(6, 4.2))
    rows = stats[
        (stats["object"] == obj) & (stats["kernel"] == kernel) & stats["model"].isin(models)
    ]
    for (model, strategy), group in rows.groupby(["model", "strategy"], sort=True):
        if strategy not in strategies:
            continue
        color, line = style_of(model, strategy)
        mean, std = group[f"{metric}_mean"].to_numpy(), group[f"{metric}_std"].to_numpy()
        label = (
            curve_label(model)
            if len(strategies) == 1
            else f"{'active ' if strategy == 'uncertainty' else ''}{curve_label(model)}"
        )
        ax.plot(group["step"], mean, line, color=color, label=label, linewidth=1.8)
        if len(strategies) == 1:
            ax.fill_between(
                group["step"], mean - std, mean + std, color=color, alpha=0.15, linewidth=0
            )
    constant_references(ax, stats, obj, metric)
    n = int(rows["realizations"].max()) if len(rows) else 0
    initial = int(rows.loc[rows["step"] == 0, "n_labeled_mean"].max()) if len(rows) else 0
    ax.set_xlabel(f"labeled samples added to the initial {initial}")
    ax.set_ylabel(METRIC_LABELS.get(metric, metric))
    ax.set_title(
        f"{obj}: {title}\nmean over {n} realizations"
        + (" ± 1 std" if len(strategies) == 1 else ""),
        fontsize=10,
    )
    ax.grid(alpha=0.3)
    ax.legend()
    return save_figure(fig, path, formats=(".png", ".pdf"))


def constant_references(ax, stats, obj, metric):
    """The constant predictors' score on a test-set panel (grey): what predicting the
    training prior, or the test set's own share, for every grasp gives."""
    if not metric.startswith("test_") or f"{metric}_mean" not in stats.columns:
        return
    rows = stats[(stats["object"] == obj) & stats["model"].isin(CONSTANT_PREDICTORS)]
    for (model, group), line in zip(rows.groupby("model", sort=True), ("--", ":")):
        value = group[f"{metric}_mean"].iloc[0]
        if np.isfinite(value):
            prior = "test" if CONSTANT_PREDICTORS[model] == "test" else "training"
            ax.axhline(
                value,
                color="0.55",
                linestyle=line,
                linewidth=1.1,
                label=f"constant p = {group['share'].iloc[0]:.2f} ({prior} prior)",
            )


def mean_line(ax, group, metric, model, style, width):
    """One model's mean curve of ``metric`` against the added samples (dots where it is
    evaluated at the checkpoints only)."""
    color, line = style
    if len(group) <= group["step"].max() and "o" not in line and "s" not in line:
        line += "o"
    ax.plot(
        group["step"],
        group[f"{metric}_mean"],
        line,
        color=color,
        linewidth=width,
        label=curve_label(model),
    )


def plot_readings(stats, obj, path, kernel=MAIN_KERNEL):
    """The readings of eq. (1) and (3) side by side: validation and test error, random and
    uncertainty sampling, and the two perplexities (the paper's ignores the labels)."""
    rows = stats[
        (stats["object"] == obj) & (stats["kernel"] == kernel) & stats["model"].isin(READINGS)
    ]
    panels = [
        ("error", "random"),
        ("error", "uncertainty"),
        ("test_error", "random"),
        ("test_balanced_error", "random"),
        ("test_brier", "random"),
        ("test_perplexity", "random"),
        ("test_cross_entropy_perplexity", "random"),
        ("test_log_loss", "random"),
        ("test_auc", "random"),
    ]
    panels = [(m, st) for m, st in panels if f"{m}_mean" in rows.columns]
    columns = 4
    lines = -(-len(panels) // columns)
    fig, axes = plt.subplots(lines, columns, figsize=(4.0 * columns, 3.2 * lines))
    axes = np.atleast_1d(axes).ravel()
    for ax, (metric, strategy) in zip(axes, panels):
        for model, group in rows[rows["strategy"] == strategy].groupby("model", sort=False):
            mean_line(ax, group, metric, model, style_of(model, "random"), 1.5)
        constant_references(ax, stats, obj, metric)
        ax.set_title(
            f"{METRIC_LABELS.get(metric, metric)}\n"
            f"{'uncertainty' if strategy == 'uncertainty' else 'random'} sampling",
            fontsize=9,
        )
        ax.set_xlabel("labeled samples added")
        ax.grid(alpha=0.3)
    for ax in axes[len(panels) :]:
        ax.axis("off")
    legend = {}  # every line once, the constant predictors' included
    for ax in axes[: len(panels)]:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            legend.setdefault(label, handle)
    fig.legend(list(legend.values()), list(legend), loc="lower right", fontsize=8, frameon=False)
    n = int(rows["realizations"].max()) if len(rows) else 0
    fig.suptitle(f"{obj}: readings of eq. (1) and (3), mean over {n} realizations", fontsize=10)
    fig.tight_layout()
    return save_figure(fig, path, formats=(".png", ".pdf"))


def plot_objects(stats, path, metric="error"):
    """The objects side by side: the main kernel's four error curves (Fig. 7) per object."""
    rows = stats[
        (stats["kernel"] == MAIN_KERNEL)
        & stats["model"].isin(PAPER_MODELS)
        & stats["strategy"].isin(("random", "uncertainty"))
    ]
    objects = sorted(rows["object"].unique())
    columns = min(3, len(objects))
    lines = -(-len(objects) // columns)
    fig, axes = plt.subplots(
        lines,
        columns,
        figsize=(4.2 * columns, 3.3 * lines),
        sharex=True,
        sharey=True,
        squeeze=False,
    )
    for ax, obj in zip(axes.flat, objects):
        for (model, strategy), group in rows[rows["object"] == obj].groupby(
            ["model", "strategy"], sort=True
        ):
            color, line = style_of(model, strategy)
            ax.plot(
                group["step"],
                group[f"{metric}_mean"],
                line,
                color=color,
                linewidth=1.5,
                label=f"{'active ' if strategy == 'uncertainty' else ''}{curve_label(model)}",
            )
        ax.set_title(obj, fontsize=9)
        ax.grid(alpha=0.3)
    for ax in axes.flat[len(objects) :]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("labeled samples added")
    for ax in axes[:, 0]:
        ax.set_ylabel("validation error" if metric == "error" else metric)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("The objects compared: mean validation error over realizations", fontsize=10)
    return save_figure(fig, path, formats=(".png", ".pdf"))


def plot_kernel_comparison(stats, obj, path, metric="error"):
    """The paper's geodesic kernel (projected onto the PSD cone) against the chordal one, per
    strategy: mean validation error over realizations with one-standard-deviation bands."""
    rows = stats[stats["object"] == obj]
    kernels = sorted(rows["kernel"].unique(), key=lambda k: k != MAIN_KERNEL)
    compared = rows[rows["kernel"] != MAIN_KERNEL][["model", "strategy"]].drop_duplicates()
    strategies = sorted(compared["strategy"].unique())
    fig, axes = plt.subplots(
        1, len(strategies), figsize=(5.2 * len(strategies), 4.2), sharey=True, squeeze=False
    )
    for ax, strategy in zip(axes[0], strategies):
        for model in sorted(compared.loc[compared["strategy"] == strategy, "model"]):
            color = style_of(model, "random")[0]
            for kernel, line in zip(kernels, ("-", ":", "-.")):
                group = rows[
                    (rows["kernel"] == kernel)
                    & (rows["model"] == model)
                    & (rows["strategy"] == strategy)
                ]
                mean = group[f"{metric}_mean"].to_numpy()
                std = group[f"{metric}_std"].to_numpy()
                sparse = len(group) and len(group) <= group["step"].max()  # checkpoints only
                ax.plot(
                    group["step"],
                    mean,
                    line + ("o" if sparse else ""),
                    color=color,
                    linewidth=1.8,
                    label=f"{curve_label(model)}, {kernel}",
                )
                ax.fill_between(
                    group["step"], mean - std, mean + std, color=color, alpha=0.08, linewidth=0
                )
        ax.set_title(
            f"{'uncertainty' if strategy == 'uncertainty' else 'random'} sampling", fontsize=10
        )
        ax.set_xlabel("labeled samples added")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("validation error" if metric == "error" else metric)
    n = int(rows["realizations"].max()) if len(rows) else 0
    fig.suptitle(
        f"{obj}: kernels compared (same n_neighbors and epsilon), mean ± 1 std "
        f"over {n} realizations",
        fontsize=10,
    )
    return save_figure(fig, path, formats=(".png", ".pdf"))


def plot_unlabeled_size(table, obj, path):
    """Does more unlabeled data keep helping? SSKLR's validation error after 10, 25 and 50
    added samples against the size of the unlabeled set, random and active."""
    rows = table[table["object"] == obj]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    shades = dict(zip(sorted(rows["step"].unique()), ("0.65", "0.4", "0.1")))
    for (strategy, step), group in rows.groupby(["strategy", "step"], sort=True):
        color = shades.get(step, "0.3")
        line = "--" if strategy == "uncertainty" else "-"
        ax.errorbar(
            group["unlabeled"],
            group["error_mean"],
            yerr=group["error_std"],
            fmt=line + "o",
            color=color,
            capsize=2,
            markersize=3,
            linewidth=1.4,
            label=f"{'active' if strategy == 'uncertainty' else 'random'}, {step} added",
        )
    ax.set_xscale("log")
    sizes = sorted(rows["unlabeled"].unique())
    ax.set_xticks(sizes, [str(int(u)) for u in sizes])  # the sizes run, not log-scale labels
    ax.xaxis.set_minor_locator(NullLocator())
    ax.set_xlabel("unlabeled grasps u (log scale)")
    ax.set_ylabel("validation error")
    n = int(rows["realizations"].max()) if len(rows) else 0
    ax.set_title(
        f"{obj}: SSKLR against the size of the unlabeled set\nmean ± 1 std over {n} realizations",
        fontsize=10,
    )
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return save_figure(fig, path, formats=(".png", ".pdf"))


def _fill_t_band(ax, group, color):
    """The 95 % t band (``mean`` +- ``half_width``) of a replicates-figure curve."""
    low, high = group["mean"] - group["half_width"], group["mean"] + group["half_width"]
    ax.fill_between(group["step"], low, high, color=color, alpha=0.2, linewidth=0)


def plot_replicates(means, bands, obj, path, metric="test_error"):
    """The independent replicates: each curve's ``metric`` per replicate (thin) and its
    mean over replicates with a 95 % t band, random and uncertainty sampling; and the
    headline differences (model - KLR, uncertainty - random) with their t bands."""
    rows, band = means[means["object"] == obj], bands[bands["object"] == obj]
    curves, differences = band[band["baseline_model"].isna()], band[band["baseline_model"].notna()]
    strategies = sorted(curves["strategy"].unique())
    fig, axes = plt.subplots(1, len(strategies) + 1, figsize=(4.4 * (len(strategies) + 1), 3.6))
    for ax, strategy in zip(axes, strategies):
        for model, group in curves[curves["strategy"] == strategy].groupby("model", sort=True):
            color, line = style_of(model, strategy)
            for _, replicate in rows[
                (rows["model"] == model) & (rows["strategy"] == strategy)
            ].groupby("replicate"):
                ax.plot(
                    replicate["step"],
                    replicate[metric],
                    line,
                    color=color,
                    alpha=0.25,
                    linewidth=0.7,
                )
            ax.plot(
                group["step"],
                group["mean"],
                line,
                color=color,
                linewidth=1.8,
                label=curve_label(model),
            )
            _fill_t_band(ax, group, color)
        ax.set_title(f"{METRIC_LABELS.get(metric, metric)}\n{strategy} sampling", fontsize=9)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel("labeled samples added")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    ax = axes[-1]
    keys = ["model", "strategy", "baseline_model", "baseline_strategy"]
    for number, (key, group) in enumerate(differences.groupby(keys, sort=True)):
        model, strategy, base_model, base_strategy = key
        label = (
            f"{curve_label(model)} - {curve_label(base_model)}, {strategy}"
            if model != base_model
            else f"{curve_label(model)}: {strategy} - {base_strategy}"
        )
        color = f"C{number}"
        ax.plot(group["step"], group["mean"], color=color, linewidth=1.6, label=label)
        _fill_t_band(ax, group, color)
    ax.axhline(0.0, color="0.2", linewidth=0.8)
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_title(
        f"difference of the {METRIC_LABELS.get(metric, metric)}\n(below 0: the first is better)",
        fontsize=9,
    )
    ax.set_xlabel("labeled samples added")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    n = rows["replicate"].nunique()
    fig.suptitle(
        f"{obj}: {n} independent replicates (new labeled, unlabeled and test sets, "
        "folds and selection each), mean ± 95 % t interval",
        fontsize=10,
    )
    fig.tight_layout()
    return save_figure(fig, path, formats=(".png", ".pdf"))


def plot_statistics(stats, folder, kind="paper") -> None:
    """The figures of the curve statistics in ``folder``: ``paper``, Fig. 3-7 per object
    ({object}_{figure}); ``kernels``, ``readings`` ({object}_kernels, {object}_readings);
    ``objects``, the objects side by side (objects)."""
    folder = Path(folder)
    objects = sorted(stats["object"].unique())
    if kind == "objects":
        plot_objects(stats, folder / "objects.png")
    elif kind in ("readings", "kernels"):
        plot = plot_readings if kind == "readings" else plot_kernel_comparison
        for obj in objects:
            plot(stats, obj, folder / f"{obj}_{kind}.png")
    elif kind == "paper":
        for obj in objects:
            for name, (metric, strategies, title) in PAPER_FIGURES.items():
                plot_curves(stats, obj, metric, strategies, title, folder / f"{obj}_{name}.png")
    else:
        raise ValueError(f"unknown kind of figures {kind!r}")
