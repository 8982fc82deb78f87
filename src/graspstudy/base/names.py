"""The registry of the study's names: solvers, kernels, recordings, figures, curve names
(the models' are in graspstudy.learn.models, the strategies' in graspstudy.learn.query).
Every layer reads them from here, so that a name means one thing everywhere."""

from __future__ import annotations

CHECKPOINTS = (0, 10, 25, 50)  # samples added: the summary's columns
POOLED = "pooled"  # objects.csv: the object of a row pooled across objects
# a trial's outcome classes (graspstudy.sim.outcomes classifies them), held the success
OUTCOMES = ("held", "slipped", "dropped", "no_contact", "collision_at_pregrasp", "sim_unstable")
# one colour per outcome class, in figures and recordings alike (held the successes' green)
OUTCOME_COLORS = {
    "held": "#2ca02c",
    "slipped": "#ff7f0e",
    "dropped": "#d62728",
    "no_contact": "#7f7f7f",
    "collision_at_pregrasp": "#9467bd",
    "sim_unstable": "#000000",
}
CONTACT_OUTCOMES = ("held", "slipped", "dropped")  # the hand closed on the object
RECORDINGS = ("all", "labeled", "none")  # which executed grasps get a rerun recording

SOLVERS = ("newton", "clarabel")  # the certified Newton solver and cvxpy/Clarabel
ROTATIONS = ("geodesic", "chordal")  # the joint kernel's rotation distance
# the reference lines of every test-set result: a model that predicts one p(success) for
# every grasp, the labeled set's share (all it could learn from its training sets, which
# are drawn from it) or the test set's own (the best constant there)
CONSTANT_PREDICTORS = {"constant_training_prior": "labels", "constant_test_prior": "test"}
# the soft-label ablation's variants (graspstudy.learn.ablation)
SOFT_LABEL_VARIANTS = ("success_flips", "failure_flips", "class_flips", "prior_corrected")
MAIN_KERNEL = "geodesic"  # the paper's; the chordal one is the comparison
# the validation scores a selection can minimise (study.selection_score): the paper's 0-1
# error, and two proper scoring rules (log loss, Brier), which p = 1/2 everywhere does not win
SELECTION_SCORES = ("error", "log_loss", "brier")
# a selection grid row's columns beside its parameters: each score's mean and spread
SCORE_COLUMNS = tuple(f"{stat}_{score}" for score in SELECTION_SCORES for stat in ("mean", "std"))

PAPER_FIGURES = {
    # name: (metric, strategies, title)
    "fig3_error_random": ("error", ("random",), "Error, random sampling (Fig. 3)"),
    "fig4_error_active": ("error", ("uncertainty",), "Error, uncertainty sampling (Fig. 4)"),
    "fig5_perplexity_random": ("perplexity", ("random",), "Perplexity, random sampling (Fig. 5)"),
    "fig6_perplexity_active": (
        "perplexity",
        ("uncertainty",),
        "Perplexity, uncertainty sampling (Fig. 6)",
    ),
    "fig7_error_all": ("error", ("random", "uncertainty"), "Error, all four (Fig. 7)"),
}


NOISE_CURVES = "ssklr_noise"  # SSKLR on simulated soft labels: ssklr_noise{percent}


def noise_curve(percent: int) -> str:
    """The curves' model name of SSKLR with simulated soft labels, ``percent`` flipped."""
    return f"{NOISE_CURVES}{int(percent)}"


def noise_of(name: str) -> int | None:
    """The flipped percentage of a :func:`noise_curve` name; None for any other name."""
    rest = name.removeprefix(NOISE_CURVES)
    return int(rest) if rest != name and rest.isdigit() else None
