"""The Ferrari-Canny quality against the simulated outcome."""

from __future__ import annotations

import numpy as np

from .style import (
    COLORS,
    plt,
    save_figure,
)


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
