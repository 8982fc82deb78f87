"""The fast exact solver against cvxpy/Clarabel on the study's own problems, and what
Clarabel would cost where it solved them all."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..learn.models import model_spec, models_where
from .factories import model_factory
from .object_data import StudyData, realizations

# Clarabel's time for one SSKLR solve, measured on one core (benchmarks/bench_solvers.py):
# 5.5 s at n = 1060 and 46 min at n = 4060 training points, about n^4.6 between them.
CLARABEL_SECONDS = (1060, 5.5, 4.6)


def clarabel_estimate(n: int, fits: int) -> float:
    """Seconds that ``fits`` Clarabel solves of n training points take, by the law above."""
    n0, seconds, power = CLARABEL_SECONDS
    return fits * seconds * (n / n0) ** power


def clarabel_notice(data: StudyData, model: str, protocol: dict, curves: int) -> str:
    """What solving ``curves`` learning curves with cvxpy/Clarabel will cost, in words."""
    semi = model_spec(model).uses_unlabeled
    n = protocol["initial"] + protocol["added"] + (len(data.unlabeled) if semi else 0)
    fits = curves * (protocol["added"] + 1)
    seconds = clarabel_estimate(n, fits)
    estimate = (
        f"{seconds:.0f} s"
        if seconds < 120
        else f"{seconds / 60:.0f} min"
        if seconds < 7200
        else f"{seconds / 3600:.1f} h"
    )
    return (
        f"solving every step with cvxpy/Clarabel: {fits} fits of up to {n} points, about "
        f"{estimate} on one core (the default solver, newton, gives the same certified "
        "answers in seconds)"
    )


OBJECTIVE_TOLERANCE = 1e-6  # relative to max(1, |R|)
PROBABILITY_TOLERANCE = 1e-4


def spread(total: int, count: int | None) -> list[int]:
    """``count`` of the realization numbers 0..total-1, evenly spread (so that every fold
    is checked when ``count`` is at least the number of folds); all of them for None."""
    if count is None or count >= total:
        return list(range(total))
    return sorted({int(round(x)) for x in np.linspace(0, total - 1, count)})


def solver_check(
    data: StudyData,
    selections: dict,
    protocol: dict,
    seed: int,
    unlabeled: int,
    realizations_checked=None,
) -> pd.DataFrame:
    """Solve each realization's initial models of eq. (3) (every reading: the specs that say
    ``solver_checked``)
    with both solvers and compare:
    |dR| and the largest difference of p(success) over all hypotheses, on
    ``realizations_checked`` realizations spread over the folds (None: all). SSKLR uses a
    fixed-seed subsample of ``unlabeled`` points of the unlabeled set (Clarabel's cost
    grows steeply with n: see ``clarabel_estimate``)."""
    every = realizations(data, protocol, seed)
    numbers = spread(len(every), realizations_checked)
    rng = np.random.default_rng(seed)
    subset = np.sort(rng.choice(data.unlabeled, min(unlabeled, len(data.unlabeled)), replace=False))
    everything = np.arange(len(data.gram.points))
    rows = []
    for number in numbers:
        r = every[number]
        for model in [m for m in models_where(solver_checked=True) if m in selections]:
            fits = {}
            for solver in ("newton", "clarabel"):
                make, _, _ = model_factory(model, data.gram, solver)
                fits[solver] = make(**selections[model]).fit_indices(
                    data.gram, data.labeled[r.initial], data.labels[r.initial], subset
                )
            R = fits["newton"].objective_
            rows.append(
                {
                    "realization": number,
                    "model": model,
                    "unlabeled": len(subset) if model_spec(model).uses_unlabeled else 0,
                    "objective": R,
                    "objective_difference": abs(R - fits["clarabel"].objective_),
                    "max_probability_difference": float(
                        np.abs(
                            fits["newton"].predict_proba(everything)[:, 1]
                            - fits["clarabel"].predict_proba(everything)[:, 1]
                        ).max()
                    ),
                }
            )
    table = pd.DataFrame(rows)
    table["agree"] = (
        table["objective_difference"]
        <= OBJECTIVE_TOLERANCE * np.maximum(1, table["objective"].abs())
    ) & (table["max_probability_difference"] <= PROBABILITY_TOLERANCE)
    return table


def require_agreement(table: pd.DataFrame) -> None:
    """Raise ``ValueError`` naming the first realization where the solvers disagree."""
    worst = table.loc[~table["agree"]]
    if len(worst):
        first = worst.iloc[0]
        raise ValueError(
            f"newton and clarabel disagree on realization {first.realization} "
            f"({first.model}): |dR| = {first.objective_difference:.2e}, "
            f"max |dp| = {first.max_probability_difference:.2e}"
        )
