"""The registry of the study's names: strategies, solvers, kernels, recordings, figures
(the models' are in graspstudy.learn.models). Every layer reads them from here, so that a
name means one thing everywhere."""

from __future__ import annotations

CHECKPOINTS = (0, 10, 25, 50)  # samples added: the summary's columns
POOLED = "pooled"  # objects.csv: the object of a row pooled across objects
STRATEGIES = ("random", "uncertainty")
# beyond the paper: information density (Settles and Craven 2008) and a diverse batch
QUERY_STRATEGIES = (*STRATEGIES, "density", "diverse")
STUDY_STRATEGIES = (*STRATEGIES, "density")  # one grasp a round
BATCH_STRATEGIES = ("random", "uncertainty", "diverse")  # the batch family's (b > 1)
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


def batch_strategy(strategy: str) -> tuple[str, int]:
    """(query strategy, batch size) of a curve's strategy name: "uncertainty" is (the
    paper's) one grasp a round, "diverse_b5" a batch of 5 a round."""
    name, _, size = strategy.rpartition("_b")
    if name and size.isdigit() and int(size) > 1 and name in BATCH_STRATEGIES:
        return name, int(size)
    if strategy not in QUERY_STRATEGIES or strategy == "diverse":
        raise ValueError(
            f"strategy must be one of {STUDY_STRATEGIES} or a batch strategy "
            f"({'|'.join(BATCH_STRATEGIES)})_b<size>, got {strategy!r}"
        )
    return strategy, 1


ONPOLICY_ORDER = ("random", "uncertainty")  # RS and AS, in the order of the on-policy output


def onpolicy_strategies(challenger, queries: int) -> tuple:
    """RS, AS and the on-policy ``challenger``, if any: a strategy name of
    :func:`batch_strategy` other than those two whose rounds fit ``queries`` (each failure
    raises ``ValueError`` naming ``challenger``)."""
    if challenger is None:
        return ONPOLICY_ORDER
    try:
        _, size = batch_strategy(challenger)
    except ValueError as error:
        raise ValueError(f"challenger: {error}") from None
    if queries % size:
        raise ValueError(
            f"challenger: {queries} queries (queries) are not whole rounds of {size} ({challenger})"
        )
    if challenger in ONPOLICY_ORDER:
        raise ValueError(f"challenger: {challenger} is already one of {ONPOLICY_ORDER}")
    return (*ONPOLICY_ORDER, challenger)
