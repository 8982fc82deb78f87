"""The figures drawn from small synthetic tables, without the workflow: each writes a PNG and
a PDF beside it, and a figure shows what its table holds."""

import numpy as np
import pandas as pd
import pytest

from graspstudy import make_object
from graspstudy.analysis.summary import curve_statistics
from graspstudy.base.names import OUTCOMES, PAPER_FIGURES
from graspstudy.geometry.descriptors import extract_descriptors
from graspstudy.geometry.hypotheses import generate_hypotheses
from graspstudy.plots.curves import plot_statistics
from graspstudy.plots.grasps import plot_hypotheses, plot_outcomes
from graspstudy.plots.learnability import plot_learnability

PNG, PDF = b"\x89PNG\r\n\x1a\n", b"%PDF"


def _drawn(path, pdf=True):
    """A PNG at ``path`` and, for the report's figures, the PDF beside it."""
    return path.read_bytes()[:8] == PNG and (
        not pdf or path.with_suffix(".pdf").read_bytes()[:4] == PDF
    )


@pytest.fixture(scope="module")
def stats():
    """Curve statistics of two models, both strategies, 4 realizations of 11 steps, and the
    chordal kernel's and a reading's random curves."""
    rng = np.random.default_rng(0)
    rows = []
    curves = [("geodesic", m, s) for m in ("klr", "ssklr") for s in ("random", "uncertainty")]
    curves += [("chordal", m, "random") for m in ("klr", "ssklr")]
    curves += [("geodesic", "ssklr_consistent", "random")]
    for kernel, model, strategy in curves:
        for realization in range(4):
            for step in range(11):
                error = 0.4 - 0.02 * step + rng.normal(0, 0.02)
                rows.append({"object": "box", "kernel": kernel, "model": model,
                             "strategy": strategy, "realization": realization, "step": step,
                             "n_labeled": 10 + step, "error": error, "test_error": error,
                             "perplexity": 1.9 - 0.03 * step, "test_balanced_error": error,
                             "test_auc": 1 - error})  # fmt: skip
    return curve_statistics(pd.DataFrame(rows))


@pytest.mark.parametrize("kind", ["paper", "kernels", "readings", "objects"])
def test_the_curve_figures_draw_the_statistics(stats, tmp_path, kind):
    plot_statistics(stats, tmp_path, kind)
    expected = {
        "paper": [f"box_{name}.png" for name in PAPER_FIGURES],
        "kernels": ["box_kernels.png"],
        "readings": ["box_readings.png"],
        "objects": ["objects.png"],
    }[kind]
    assert sorted(p.name for p in tmp_path.glob("*.png")) == sorted(expected)
    assert all(_drawn(tmp_path / name) for name in expected)


def test_the_hypotheses_and_outcomes_figures_draw_an_objects_grasps(tmp_path):
    obj = make_object("box", extents=(0.06, 0.04, 0.1))
    descriptors = extract_descriptors(obj, seed=0)
    hypotheses = generate_hypotheses(obj, descriptors, n=60, seed=0)
    outcome = np.array(OUTCOMES)[np.arange(60) % len(OUTCOMES)]
    labels = pd.DataFrame({"success": outcome == "held", "outcome": outcome})
    plot_hypotheses(obj, descriptors, hypotheses, tmp_path / "hypotheses.png")
    plot_outcomes(obj, hypotheses, labels, tmp_path / "outcomes.png")
    # an object's overviews are PNGs (their rerun recordings are the 3-D views)
    assert _drawn(tmp_path / "hypotheses.png", pdf=False)
    assert _drawn(tmp_path / "outcomes.png", pdf=False)


def test_the_learnability_figure_draws_each_object(tmp_path):
    table = pd.DataFrame(
        {
            "object": ["box", "mug", "plate"],
            "held_share": [0.3, 0.05, 0.15],
            "held_share_low": [0.25, 0.02, 0.1],
            "held_share_high": [0.35, 0.08, 0.2],
            "learnable": [True, False, True],
            "study_hypotheses": [6000] * 3,
            "descriptors": [180, 240, 90],
        }
    )
    plot_learnability(table, 100, tmp_path / "learnability.png")
    assert _drawn(tmp_path / "learnability.png")
