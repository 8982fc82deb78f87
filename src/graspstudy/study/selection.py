"""Model selection (Sec. V-A): the paper's grid chosen at the initial step, the honest
nested selection, and a wider grid past the paper's edges."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from ..base.grasps import as_labels
from ..learn.lockstep import fit_all, fit_groups, in_lockstep, predictors
from ..learn.metrics import error_rate
from .dataset import Realization, make_realizations

PAPER_NEIGHBORS = (10, 20, 30, 50)
PAPER_EPSILONS = (1e-2, 1e-3, 1e-4)
SPREADING_ALPHAS = (0.2, 0.5, 0.8)
# the wider grid by default (study.wide_grid): epsilon, K and lambda (the weight of SSKLR's
# soft-labeled term) past both of the paper's edges, each Gram's bandwidths times a
# multiplier. SSKLR's epsilon stops at 1e-3: below it each fit costs 10 to 40 times more
# (the Newton preconditioner keeps every eigenpair above 2 epsilon n), and the paper's grid
# already has SSKLR at 1e-4 (its selection table gives the errors there).
WIDE_GRID = {
    "bandwidth_scale": (0.125, 0.25, 0.5, 1.0, 2.0),
    "klr": {"epsilon": (1e3, 1e2, 1e1, 1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5)},
    "ssklr": {
        "epsilon": (1e3, 1e2, 1e1, 1.0, 1e-1, 1e-2, 1e-3),
        "n_neighbors": (1, 3, 10, 30, 50, 100),
        "unlabeled_weight": (0.03, 0.1, 0.3, 1.0, 3.0),
    },
}


def spreading_grid(knn: bool) -> list[dict]:
    """LabelSpreading's grid: alpha in {0.2, 0.5, 0.8} for the dense kernel graph; for the
    kNN graph, its k in the paper's K grid at scikit-learn's default alpha 0.2."""
    if knn:
        return [{"alpha": 0.2, "n_neighbors": k} for k in PAPER_NEIGHBORS]
    return [{"alpha": a} for a in SPREADING_ALPHAS]


def paper_grid(semi_supervised: bool) -> list[dict]:
    """The grid of Sec. V-A: n_neighbors in {10, 20, 30, 50} x epsilon in {1e-2, 1e-3, 1e-4}."""
    if not semi_supervised:
        return [{"epsilon": e} for e in PAPER_EPSILONS]
    return [
        {"n_neighbors": k, "epsilon": e}
        for k, e in itertools.product(PAPER_NEIGHBORS, PAPER_EPSILONS)
    ]


def wide_grid(semi_supervised: bool, axes: dict | None = None) -> list[dict]:
    """The wider grid at one bandwidth (each bandwidth multiplier is its own Gram): epsilon
    for KLR; K x lambda x epsilon for SSKLR (``axes`` overrides ``WIDE_GRID``'s). Epsilon
    varies fastest, from large to small, so that each fit warm-starts from the last (see
    :func:`grid_errors`)."""
    axes = {**WIDE_GRID["ssklr" if semi_supervised else "klr"], **(axes or {})}
    epsilons = sorted(axes["epsilon"], reverse=True)
    if not semi_supervised:
        return [{"epsilon": e} for e in epsilons]
    return [
        {"n_neighbors": int(k), "unlabeled_weight": float(w), "epsilon": e}
        for k, w, e in itertools.product(axes["n_neighbors"], axes["unlabeled_weight"], epsilons)
    ]


def best_over_bandwidths(selections: dict) -> tuple[dict, list[dict]]:
    """(the best point, the whole table) of one model's wider-grid selections, one per
    bandwidth multiplier (``{scale: grid rows with their mean_error}``): the lowest mean
    validation error over every multiplier. Ties (a plateau: past some epsilon the
    decision function only shrinks towards 0, its signs stay) go to the smallest epsilon,
    the least regularization that reaches the minimum, then to the paper's bandwidths
    (multiplier 1), the smaller multiplier and the earlier grid point."""
    order = sorted(selections, key=lambda scale: (float(scale) != 1, float(scale)))
    rows = [
        {"bandwidth_scale": float(scale), **row} for scale in order for row in selections[scale]
    ]
    if not rows:
        raise ValueError("no wider-grid selection to choose from")
    errors = np.array([row["mean_error"] for row in rows])
    tied = np.flatnonzero(np.isclose(errors, errors.min(), rtol=0, atol=1e-12))
    best = rows[min(tied, key=lambda i: (rows[i]["epsilon"], i))]
    return {k: v for k, v in best.items() if k not in ("mean_error", "std_error")}, rows


def chosen_params(document: dict, path="selection") -> dict:
    """The hyperparameters a selection JSON chose for the curves: the paper grid's
    (``paper``) or the wider grid's (``wide``; its bandwidth multiplier is the Gram's own,
    so it is left out)."""
    for key in ("paper", "wide"):
        if key in document:
            return {k: v for k, v in document[key].items() if k != "bandwidth_scale"}
    raise ValueError(f"{path}: no 'paper' or 'wide' choice in it")


def select_model(make_model, grid, gram, labeled, y, realizations, unlabeled=(), shared=None):
    """The paper's selection: fit each grid point on every realization's initial set and
    pick the lowest validation error averaged over realizations (ties: first in the grid).

    ``make_model(**params)`` builds an unfitted model. ``shared``: the
    :class:`graspstudy.learn.lockstep.SharedUnlabeled` of ``gram`` and ``unlabeled``, to fit the
    realizations of a grid point in lockstep. Returns (best params, table).
    """
    errors = grid_errors(make_model, grid, gram, labeled, y, realizations, unlabeled, shared)
    return best_of_grid(grid, errors)


def grid_errors(make_model, grid, gram, labeled, y, realizations, unlabeled=(), shared=None):
    """(grid points x realizations): the validation error of each grid point fit on each
    realization's initial set (see :func:`select_model`)."""
    labeled = np.asarray(labeled)
    y = as_labels(y, len(labeled), "y")
    errors = np.zeros((len(grid), len(realizations)))
    # each fit warm-starts from the previous one of its realization with the same soft
    # labels (the grid orders epsilon from large to small within them): the same certified
    # optimum, found in fewer iterations
    previous, previous_labels = [None] * len(realizations), None
    for i, params in enumerate(grid):
        soft = {k: v for k, v in params.items() if k != "epsilon"}
        warm = previous if soft == previous_labels else None
        models = [make_model(**params) for _ in realizations]
        errors[i] = fit_and_validate(
            models, gram, labeled, y, realizations, unlabeled, shared, warm
        )
        previous, previous_labels = models, soft
    return errors


def best_of_grid(grid, errors):
    """(the grid point with the lowest mean error, first on ties; the table)."""
    rows = [
        {**params, "mean_error": float(errors[i].mean()), "std_error": float(errors[i].std())}
        for i, params in enumerate(grid)
    ]
    table = pd.DataFrame(rows)
    best = grid[int(np.argmin(table["mean_error"].to_numpy()))]
    return dict(best), table


def fit_and_validate(
    models, gram, labeled, y, realizations, unlabeled=(), shared=None, warm_starts=None
) -> np.ndarray:
    """Fit model j on realization j's initial set (in lockstep over ``shared`` where the
    models go in lockstep) and return each one's error on its realization's validation
    fold."""
    sets = [(labeled[r.initial], y[r.initial]) for r in realizations]
    shared = shared if shared is not None and in_lockstep(models[0], unlabeled) else None
    warm_starts = warm_starts or [None] * len(models)
    errors = np.zeros(len(models))
    for group in fit_groups(len(models), shared):  # each fit and judged in turn unless in lockstep
        fit_all(
            [models[j] for j in group],
            gram,
            [sets[j] for j in group],
            unlabeled,
            shared,
            [warm_starts[j] for j in group],
        )
        probas = predictors([models[j] for j in group], shared)
        for j, proba in zip(group, probas):
            r = realizations[j]
            errors[j] = error_rate(y[r.validation], proba(labeled[r.validation]))
    return errors


def select_model_nested(
    make_model,
    grid,
    gram,
    labeled,
    y,
    n_folds=4,
    n_train_sets=5,
    n_initial=10,
    seed=0,
    unlabeled=(),
    shared=None,
) -> dict[int, dict]:
    """The honest selection: for each outer fold, choose by the same protocol run inside the
    other folds only (n_folds - 1 inner folds), so the outer validation fold is never seen.

    Returns {fold: params}.
    """
    labeled = np.asarray(labeled)
    y = as_labels(y, len(labeled), "y")
    outer = make_realizations(y, n_folds, n_train_sets, n_initial, seed)
    # every fold's inner realizations, as positions into the whole labeled set: one grid
    # run fits them all (in lockstep where it can)
    inner, folds = [], []
    for fold in range(n_folds):
        validation = next(r.validation for r in outer if r.fold == fold)
        side = np.setdiff1d(np.arange(len(y)), validation)
        for r in make_realizations(y[side], n_folds - 1, n_train_sets, n_initial, [seed, fold]):
            inner.append(
                Realization(r.number, r.fold, side[r.validation], side[r.initial], side[r.pool])
            )
            folds.append(fold)
    errors = grid_errors(make_model, grid, gram, labeled, y, inner, unlabeled, shared)
    folds = np.array(folds)
    return {fold: best_of_grid(grid, errors[:, folds == fold])[0] for fold in range(n_folds)}
