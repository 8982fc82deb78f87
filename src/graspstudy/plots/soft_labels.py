"""Why SSKLR does not beat KLR: how right its soft labels are, and the ablation."""

from __future__ import annotations

import numpy as np

from ..base.names import (
    MAIN_KERNEL,
    SOFT_LABEL_VARIANTS,
    noise_of,
)
from .curves import constant_references, mean_line
from .style import (
    COLORS,
    METRIC_LABELS,
    plt,
    save_figure,
    style_of,
)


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
            mean_line(ax, group, metric, model, style, 1.4)
        constant_references(ax, stats, obj, metric)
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
