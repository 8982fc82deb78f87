"""The figures' common style (matplotlib, headless): colours, the curves' colours, lines and
labels, the measures' axis labels, and saving a figure atomically as PNG and PDF."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..base.io import atomic_output  # noqa: E402
from ..base.names import (  # noqa: E402
    SOFT_LABEL_VARIANTS,
    noise_of,
)
from ..learn.models import MODELS, curve_style, model_label  # noqa: E402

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


PAPER_MODELS = ("klr", "ssklr", "selftraining")  # Fig. 3-7 (the readings have their own)
# the readings figure: the printed eq. (1) and (3) beside their other readings
READINGS = ("klr", "ssklr", *(name for name, spec in MODELS.items() if spec.reading))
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
