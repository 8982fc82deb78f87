"""Figures of the study (matplotlib, headless): PNG and PDF."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator, NullLocator  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402

from ..base.grasps import ARROW_LENGTH, approach_arrows  # noqa: E402
from ..base.io import atomic_output  # noqa: E402
from ..base.names import (  # noqa: E402
    CONSTANT_PREDICTORS,
    MAIN_KERNEL,
    PAPER_FIGURES,
    SOFT_LABEL_VARIANTS,
    noise_of,
)
from ..learn.models import curve_style, model_label  # noqa: E402

COLORS = {
    "success": "#2ca02c",
    "failure": "#d62728",
    "hypothesis": "#1f77b4",
    "descriptor": "#ff7f0e",
}


def save_figure(fig, path, formats=None) -> list[Path]:
    """Save atomically (temporary file, then rename) as PNG, and as PDF beside it if asked."""
    path = Path(path)
    written = []
    for suffix in formats or (path.suffix,):
        target = path.with_suffix(suffix)
        with atomic_output(target) as tmp:
            fig.savefig(
                tmp, format=suffix[1:], dpi=150, bbox_inches="tight", metadata=_metadata(suffix)
            )
        written.append(target)
    plt.close(fig)
    return written


def _metadata(suffix):
    # no creation dates: the same inputs give the same bytes
    if suffix == ".pdf":
        return {"CreationDate": None, "ModDate": None}
    if suffix == ".png":
        return {"Software": None}
    return None


def draw_object(ax, mesh, alpha=0.25):
    ax.add_collection3d(
        Poly3DCollection(mesh.triangles, facecolor="0.7", edgecolor="none", alpha=alpha)
    )
    low, high = mesh.bounds
    margin = ARROW_LENGTH
    centre, half = (low + high) / 2, (high - low).max() / 2 + margin
    ax.set_xlim(centre[0] - half, centre[0] + half)
    ax.set_ylim(centre[1] - half, centre[1] + half)
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.view_init(elev=35, azim=-60)


def draw_grasps(ax, rows, color, label=None, linewidth=0.6):
    tails, vectors = approach_arrows(rows)
    ax.quiver(
        *tails.T, *vectors.T, color=color, linewidth=linewidth, arrow_length_ratio=0.25, label=label
    )


def plot_hypotheses(obj, descriptors, hypotheses, path, max_arrows=400, seed=0):
    """Fig. 2(c): the object, its descriptors and (a sample of) the hypotheses as approach
    arrows, over two views."""
    rows = hypotheses[["x", "y", "z", "qw", "qx", "qy", "qz"]].to_numpy()
    rng = np.random.default_rng(seed)
    chosen, sampled = _shown(np.arange(len(rows)), max_arrows, rng)
    shown = rows[chosen]
    positions = descriptors[["px", "py", "pz"]].to_numpy()
    directions = descriptors[["dx", "dy", "dz"]].to_numpy()
    half = 0.0035
    segments = np.stack([positions - half * directions, positions + half * directions], axis=1)
    fig = plt.figure(figsize=(11, 5.2))
    for k, (elevation, azimuth) in enumerate(((35, -60), (10, 30))):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        draw_object(ax, obj.mesh)
        ax.add_collection3d(
            Line3DCollection(
                segments, colors=COLORS["descriptor"], linewidths=1.5, label="descriptors"
            )
        )
        draw_grasps(ax, shown, COLORS["hypothesis"], label="hypotheses (approach)")
        ax.view_init(elev=elevation, azim=azimuth)
    fig.axes[0].legend(loc="upper left", fontsize=8)
    fig.suptitle(
        f"{obj.name}: {len(descriptors)} edge descriptors, {len(rows)} grasp "
        f"hypotheses ({sampled or 'all shown'})"
    )
    return save_figure(fig, path)


def _shown(chosen, max_arrows, rng):
    """(a sample of at most ``max_arrows`` of the indices ``chosen``, what a title says of
    it: "300 of 1305 shown", or "" when all are drawn)."""
    if len(chosen) <= max_arrows:
        return chosen, ""
    sample = np.sort(rng.choice(chosen, max_arrows, replace=False))
    return sample, f"{max_arrows} of {len(chosen)} shown"


def plot_outcomes(obj, hypotheses, labels, path, max_arrows=300, seed=0):
    """Fig. 2(a, b): successful and unsuccessful hypotheses on the object, side by side,
    each arrow coloured by its outcome class, the legend counting each class."""
    from matplotlib.lines import Line2D

    from ..base.names import OUTCOME_COLORS, OUTCOMES

    rows = hypotheses[["x", "y", "z", "qw", "qx", "qy", "qz"]].to_numpy()
    success = labels["success"].to_numpy(dtype=bool)
    outcome = labels["outcome"].to_numpy(dtype=str)
    rng = np.random.default_rng(seed)
    fig = plt.figure(figsize=(11, 5.6))
    for k, (mask, name) in enumerate(((success, "successful"), (~success, "unsuccessful"))):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        draw_object(ax, obj.mesh)
        chosen, note = _shown(np.flatnonzero(mask), max_arrows, rng)
        for kind in OUTCOMES:
            drawn = chosen[outcome[chosen] == kind]
            if len(drawn):
                draw_grasps(ax, rows[drawn], OUTCOME_COLORS[kind])
        note = f"\n({note})" if note else ""
        ax.set_title(f"{name}: {int(mask.sum())} of {len(rows)}{note}", fontsize=10)
    counts = {kind: int((outcome == kind).sum()) for kind in OUTCOMES}
    handles = [Line2D([], [], color=OUTCOME_COLORS[kind], lw=2) for kind in OUTCOMES]
    fig.legend(
        handles,
        [f"{kind.replace('_', ' ')} ({n})" for kind, n in counts.items()],
        loc="lower center",
        ncol=len(OUTCOMES),
        fontsize=9,
        frameon=False,
    )
    fig.suptitle(f"{obj.name}: simulated outcomes of {len(rows)} hypotheses", fontsize=11)
    return save_figure(fig, path)


PAPER_MODELS = ("klr", "ssklr", "selftraining")  # Fig. 3-7 (the readings have their own)
READINGS = ("klr", "klr_sum", "ssklr", "ssklr_consistent", "ssklr_sum")
# the soft-label ablation's curves (the models' own styles are their specs':
# graspstudy.learn.models)
VARIANT_STYLES = {
    ("ssklr_success_flips", "random"): ("#ff7f0e", "o:"),
    ("ssklr_failure_flips", "random"): ("#2ca02c", "s:"),
    ("ssklr_class_flips", "random"): ("#9edae5", "o-."),
    ("ssklr_prior_corrected", "random"): ("#e377c2", "s-."),
}


def style_of(curve: str, strategy: str, default=("0.3", "-")) -> tuple:
    """(colour, line format) of a curve: a model's (its spec's) or an ablation variant's."""
    return VARIANT_STYLES.get((curve, strategy)) or curve_style(curve, strategy, default)


def curve_label(model: str) -> str:
    """How a figure names a curve: a model (its spec's label) or a soft-label ablation's."""
    noise = noise_of(model)
    if noise is not None:
        return "SSKLR, simulated soft labels" + (f", {noise}% flipped" if noise else "")
    variant = model.removeprefix("ssklr_")
    if variant in SOFT_LABEL_VARIANTS:
        return SOFT_LABEL_VARIANT_LABELS[variant]
    return model_label(model)


SOFT_LABEL_VARIANT_LABELS = {
    "success_flips": "SSKLR, simulated, flips among success-anchored at their real rate",
    "failure_flips": "SSKLR, simulated, flips among failure-anchored at their real rate",
    "class_flips": "SSKLR, simulated, flips in each anchored class at its real rate",
    "prior_corrected": "SSKLR, real soft labels corrected for the class prior",
}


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
    _constant_references(ax, stats, obj, metric)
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


METRIC_LABELS = {
    "error": "validation error",
    "perplexity": "perplexity (bits)",
    "test_error": "test error (natural class balance)",
    "test_balanced_error": "balanced test error",
    "test_brier": "Brier score (test set)",
    "test_cross_entropy_perplexity": "cross-entropy perplexity (test set)",
    "test_perplexity": "perplexity (test set)",
    "test_log_loss": "log loss (test set, nats)",
    "test_auc": "ROC AUC (test set)",
}


def _constant_references(ax, stats, obj, metric):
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


def _mean_line(ax, group, metric, model, style, width):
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
            _mean_line(ax, group, metric, model, style_of(model, "random"), 1.5)
        _constant_references(ax, stats, obj, metric)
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


def plot_soft_labels(quality, stats, obj, path, n_neighbors=30, kernel=MAIN_KERNEL):
    """Why SSKLR does not beat KLR: (a) how right eq. (2)'s soft labels are against the
    number of labeled grasps, by the class of the labeled grasp they come from, corrected
    for the class prior, beside the success rate of the unlabeled set; (b) against K and u;
    (c, d) the ablation: SSKLR with simulated soft labels, a share of them flipped, against
    KLR and SSKLR."""
    q = quality[(quality["object"] == obj) & (quality["strategy"] == "random")]
    full = q[q["n_unlabeled"] == q["n_unlabeled"].max()]
    fig, axes = plt.subplots(1, 4, figsize=(17, 5.2))
    ax = axes[0]
    at_k = full[full["n_neighbors"] == n_neighbors].groupby("n_labeled").mean(numeric_only=True)
    for column, label, color in (
        ("accuracy", "net soft label of a grasp", "0.2"),
        ("pair_accuracy_success", "from a successful grasp", COLORS["success"]),
        ("pair_accuracy_failure", "from a failed grasp", COLORS["failure"]),
    ):
        ax.plot(at_k.index, at_k[column], "o-", color=color, label=label, markersize=3)
    if "accuracy_prior_corrected" in at_k.columns:
        ax.plot(
            at_k.index,
            at_k["accuracy_prior_corrected"],
            "s--",
            color="0.5",
            markersize=3,
            label="net soft label, class prior corrected",
        )
    ax.plot(
        at_k.index,
        at_k["success_share_unlabeled"],
        ":",
        color=COLORS["success"],
        label="success rate of the unlabeled set",
    )
    ax.set_xlabel("labeled grasps l")
    ax.set_ylabel("share of soft labels that are right")
    ax.set_title(f"(a) soft labels at K = {n_neighbors}, random sampling", fontsize=9)
    ax.set_ylim(0, 1)
    ax.legend(fontsize=7)
    ax = axes[1]
    first = q[q["step"] == 0]
    for u, group in first.groupby("n_unlabeled"):
        by_k = group.groupby("n_neighbors").mean(numeric_only=True)
        ax.plot(by_k.index, by_k["accuracy"], "o-", markersize=3, label=f"u = {u}")
    ax.set_xlabel("K (soft labels per labeled grasp)")
    ax.set_ylabel("share of soft-labeled grasps right")
    ax.set_title(f"(b) at the initial {int(first['n_labeled'].min())} labeled", fontsize=9)
    ax.legend(fontsize=7)
    curves = stats[(stats["object"] == obj) & (stats["kernel"] == kernel)]
    curves = curves[curves["strategy"] == "random"]
    ablation = sorted(
        (m for m in curves["model"].unique() if noise_of(m) is not None),
        key=noise_of,
    )
    greys = dict(zip(ablation, np.linspace(0.1, 0.75, max(len(ablation), 1))))
    for ax, metric in zip(axes[2:], ("error", "test_error")):
        variants = [f"ssklr_{v}" for v in SOFT_LABEL_VARIANTS]
        for model in ["klr", "ssklr", *ablation, *variants, "labelspreading", "labelspreading_knn"]:
            group = curves[curves["model"] == model]
            if not len(group) or f"{metric}_mean" not in group.columns:
                continue
            style = style_of(model, "random", (str(greys.get(model, 0.3)), "-."))
            _mean_line(ax, group, metric, model, style, 1.4)
        _constant_references(ax, stats, obj, metric)
        ax.set_xlabel("labeled samples added (random)")
        ax.set_ylabel(METRIC_LABELS.get(metric, metric))
        ax.grid(alpha=0.3)
    axes[2].set_title("(c) the ablation: validation error", fontsize=9)
    axes[3].set_title("(d) the ablation: test error", fontsize=9)
    handles, labels = axes[3].get_legend_handles_labels()  # (c) and (d): one legend below
    fig.legend(handles, labels, loc="lower right", ncol=3, fontsize=7, frameon=False)
    fig.suptitle(f"{obj}: SSKLR's soft labels", fontsize=10)
    fig.tight_layout(rect=(0, 0.2, 1, 1))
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


def plot_affordance(obj, hypotheses, probability, path, max_arrows=600, seed=0):
    """The learned affordance: hypotheses as approach arrows coloured by p(success)."""
    rows = hypotheses[["x", "y", "z", "qw", "qx", "qy", "qz"]].to_numpy()
    rng = np.random.default_rng(seed)
    shown = np.sort(rng.choice(len(rows), min(max_arrows, len(rows)), replace=False))
    cmap = matplotlib.colormaps["RdYlGn"]
    fig = plt.figure(figsize=(7, 5.6))
    ax = fig.add_subplot(projection="3d")
    draw_object(ax, obj.mesh)
    tails, vectors = approach_arrows(rows[shown])
    ax.quiver(
        *tails.T,
        *vectors.T,
        colors=cmap(probability[shown]),
        linewidth=0.7,
        arrow_length_ratio=0.25,
    )
    mappable = plt.cm.ScalarMappable(cmap=cmap, norm=plt.Normalize(0, 1))
    fig.colorbar(mappable, ax=ax, shrink=0.6, label="p(success)")
    ax.set_title(f"{obj.name}: learned grasp affordance (SSKLR on the labeled set)", fontsize=10)
    return save_figure(fig, path)


def plot_initial_set(obj, hypotheses, ids, labels, path):
    """Fig. 8(b): the initial training set of the on-policy evaluation, green successes and
    red failures."""
    rows = hypotheses[["x", "y", "z", "qw", "qx", "qy", "qz"]].to_numpy()[np.asarray(ids)]
    labels = np.asarray(labels)
    fig = plt.figure(figsize=(6.5, 5.6))
    ax = fig.add_subplot(projection="3d")
    draw_object(ax, obj.mesh)
    draw_grasps(ax, rows[labels == 1], COLORS["success"], label="successful", linewidth=1.5)
    draw_grasps(ax, rows[labels == -1], COLORS["failure"], label="unsuccessful", linewidth=1.5)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(f"{obj.name}: the initial {len(rows)} labeled grasps (Fig. 8b)", fontsize=10)
    return save_figure(fig, path)


# the calibration figure's models: the paper's, both readings of eq. (3), self-training
CALIBRATION_MODELS = ("klr", "ssklr", "ssklr_consistent", "selftraining")


def plot_calibration(rows, diagram, path, title="", models=CALIBRATION_MODELS):
    """Reliability diagrams against p_success (mean true success probability per bin of
    predicted probability), random and uncertainty sampling at 0/10/25/50 added, and the
    expected calibration error against the added samples (mean over realizations)."""
    steps = sorted(diagram["step"].unique())
    strategies = [s for s in ("random", "uncertainty") if s in set(diagram["strategy"])]
    fig, axes = plt.subplots(
        len(strategies),
        len(steps) + 1,
        figsize=(3 * (len(steps) + 1), 3 * len(strategies)),
        squeeze=False,
    )
    for r, strategy in enumerate(strategies):
        for c, step in enumerate(steps):
            ax = axes[r, c]
            ax.plot([0, 1], [0, 1], color="0.6", linewidth=0.8, linestyle=":")
            for model in models:
                points = diagram[
                    (diagram["model"] == model)
                    & (diagram["strategy"] == strategy)
                    & (diagram["step"] == step)
                ]
                if points.empty:
                    continue
                color, _ = style_of(model, strategy)
                ax.plot(
                    points["mean_proba"],
                    points["mean_p_success"],
                    "-",
                    color=color,
                    linewidth=1.2,
                    label=curve_label(model),
                )
                ax.scatter(
                    points["mean_proba"],
                    points["mean_p_success"],
                    color=color,
                    s=4 + 60 * points["count"] / points["count"].sum(),
                    zorder=3,
                )
            ax.set_xlim(0, 1)
            ax.set_ylim(0, 1)
            ax.set_title(f"{strategy} sampling, {step} added", fontsize=9)
            if r == len(strategies) - 1:
                ax.set_xlabel("predicted success probability")
            if c == 0:
                ax.set_ylabel("mean p_success (noisy executions)")
            ax.grid(alpha=0.3)
        ax = axes[r, -1]
        for model in models:
            group = rows[(rows["model"] == model) & (rows["strategy"] == strategy)]
            if group.empty:
                continue
            mean = group.groupby("step")[["ece", "ece_prior_shifted"]].mean()
            color, _ = style_of(model, strategy)
            ax.plot(mean.index, mean["ece"], "o-", color=color, label=curve_label(model))
            ax.plot(mean.index, mean["ece_prior_shifted"], "o:", color=color, markersize=3)
        ax.set_title(
            f"expected calibration error, {strategy} sampling\n"
            "(dotted: moved to the test prior, an oracle)",
            fontsize=8,
        )
        ax.set_xlabel("labeled samples added")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"{title}: calibration against robust success probabilities", fontsize=10)
    fig.tight_layout()
    return save_figure(fig, path, formats=(".png", ".pdf"))


def plot_grasp_quality(tables, summary, path):
    """Left: ROC curves of the Ferrari-Canny quality as a predictor of a held grasp, over the
    grasps the closed hand touched, per object.
    Right: the quality by outcome (held, slipped, dropped)."""
    from sklearn.metrics import roc_curve

    from ..base.names import CONTACT_OUTCOMES

    fig, (roc, box) = plt.subplots(1, 2, figsize=(11, 4.4))
    auc = summary.set_index("object")["auc_touched"]
    held = summary.set_index("object")["held"]
    cmap = plt.get_cmap("tab20")
    names = list(tables)
    for k, name in enumerate(names):
        labels = tables[name]
        touched = labels[labels["outcome"].isin(CONTACT_OUTCOMES)]
        if touched["success"].nunique() < 2:
            continue
        fpr, tpr, _ = roc_curve(touched["success"], touched["ferrari_canny"])
        label = f"{name} (AUC {auc[name]:.2f}, {held[name]} held)"
        roc.plot(fpr, tpr, color=cmap(k % 20), linewidth=1.3, label=label)
    roc.plot([0, 1], [0, 1], ":", color="0.6")
    roc.set_xlabel("false positive rate (not held, quality above the threshold)")
    roc.set_ylabel("true positive rate (held)")
    roc.set_title(
        "Ferrari-Canny quality as a predictor of a held grasp\n(grasps the closed hand touched)",
        fontsize=9,
    )
    roc.legend(fontsize=7, loc="lower right")
    roc.grid(alpha=0.3)
    width = 0.8 / len(CONTACT_OUTCOMES)
    colors = {"held": COLORS["success"], "slipped": "#ff7f0e", "dropped": COLORS["failure"]}
    for j, outcome in enumerate(CONTACT_OUTCOMES):
        data = [
            tables[n].loc[tables[n]["outcome"] == outcome, "ferrari_canny"].to_numpy()
            for n in names
        ]
        positions = np.arange(len(names)) + (j - 1) * width
        kept = [(p, d) for p, d in zip(positions, data) if len(d)]
        if not kept:
            continue
        parts = box.boxplot(
            [d for _, d in kept],
            positions=[p for p, _ in kept],
            widths=width * 0.9,
            patch_artist=True,
            showfliers=False,
        )
        for patch in parts["boxes"]:
            patch.set_facecolor(colors[outcome])
            patch.set_alpha(0.6)
        box.plot([], [], "s", color=colors[outcome], label=outcome)
    box.set_xticks(np.arange(len(names)))
    box.set_xticklabels(names, rotation=40, ha="right", fontsize=8)
    box.set_ylabel("Ferrari-Canny quality (torques over the object's size)")
    box.set_title("the quality at the end of closing, by simulated outcome", fontsize=9)
    box.legend(fontsize=8)
    box.grid(alpha=0.3, axis="y")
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
