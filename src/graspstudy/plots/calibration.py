"""Reliability diagrams and calibration errors of the models."""

from __future__ import annotations

from .style import (
    curve_label,
    plt,
    save_figure,
    style_of,
)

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
