"""Grasps drawn on their object: the hypotheses, their simulated outcomes, the learned
affordance and the on-policy initial set."""

from __future__ import annotations

import numpy as np
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection

from ..base.grasps import ARROW_LENGTH, approach_arrows
from .style import (
    COLORS,
    plt,
    save_figure,
)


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


def plot_affordance(obj, hypotheses, probability, path, max_arrows=600, seed=0):
    """The learned affordance: hypotheses as approach arrows coloured by p(success)."""
    rows = hypotheses[["x", "y", "z", "qw", "qx", "qy", "qz"]].to_numpy()
    rng = np.random.default_rng(seed)
    shown = np.sort(rng.choice(len(rows), min(max_arrows, len(rows)), replace=False))
    cmap = plt.colormaps["RdYlGn"]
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
