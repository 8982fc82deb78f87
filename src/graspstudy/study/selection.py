"""Model selection (Sec. V-A): the paper's grid chosen at the initial step, the honest
nested selection, and a wider grid past the paper's edges."""

from __future__ import annotations

import itertools

import numpy as np
import pandas as pd

from ..base.grasps import as_labels
from ..base.names import SCORE_COLUMNS, SELECTION_SCORES
from ..learn.lockstep import fit_all, fit_groups, in_lockstep, predictors
from ..learn.metrics import brier_score, error_rate, log_loss
from .dataset import Realization, make_realizations

SCORES = dict(zip(SELECTION_SCORES, (error_rate, log_loss, brier_score)))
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
    :func:`grid_scores`)."""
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
    return {k: v for k, v in best.items() if k not in SCORE_COLUMNS}, rows


def chosen_params(document: dict, path="selection") -> dict:
    """The hyperparameters a selection JSON chose for the curves: the paper grid's
    (``paper``) or the wider grid's (``wide``; its bandwidth multiplier is the Gram's own,
    so it is left out)."""
    for key in ("paper", "wide"):
        if key in document:
            return {k: v for k, v in document[key].items() if k != "bandwidth_scale"}
    raise ValueError(f"{path}: no 'paper' or 'wide' choice in it")


def select_model(
    make_model, grid, gram, labeled, y, realizations, unlabeled=(), shared=None, by="error"
):
    """The paper's selection: fit each grid point on every realization's initial set and
    pick the lowest validation score ``by`` (one of ``SCORES``: the paper's error by
    default) averaged over realizations (ties: first in the grid).

    ``make_model(**params)`` builds an unfitted model. ``shared``: the
    :class:`graspstudy.learn.lockstep.SharedUnlabeled` of ``gram`` and ``unlabeled``, to fit the
    realizations of a grid point in lockstep. Returns (best params, table).
    """
    scores = grid_scores(make_model, grid, gram, labeled, y, realizations, unlabeled, shared)
    return best_of_grid(grid, scores, by)


def grid_scores(make_model, grid, gram, labeled, y, realizations, unlabeled=(), shared=None):
    """{score: (grid points x realizations)}: each ``SCORES`` entry on the validation fold of
    each grid point fit on each realization's initial set (see :func:`select_model`)."""
    labeled = np.asarray(labeled)
    y = as_labels(y, len(labeled), "y")
    scores = {name: np.zeros((len(grid), len(realizations))) for name in SCORES}
    # each fit warm-starts from the previous one of its realization with the same soft
    # labels (the grid orders epsilon from large to small within them): the same certified
    # optimum, found in fewer iterations
    previous, previous_labels = [None] * len(realizations), None
    for i, params in enumerate(grid):
        soft = {k: v for k, v in params.items() if k != "epsilon"}
        warm = previous if soft == previous_labels else None
        models = [make_model(**params) for _ in realizations]
        point = fit_and_validate(models, gram, labeled, y, realizations, unlabeled, shared, warm)
        for name in SCORES:
            scores[name][i] = point[name]
        previous, previous_labels = models, soft
    return scores


def check_score(by: str) -> str:
    if by not in SCORES:
        raise ValueError(f"selection score must be one of {', '.join(SCORES)}, got {by!r}")
    return by


def best_of_grid(grid, scores, by="error"):
    """(the grid point with the lowest mean score ``by``, first on ties; the table: each
    point's mean and spread over realizations of every score)."""
    check_score(by)
    rows = [
        {
            **params,
            **{
                f"{stat}_{name}": float(getattr(np, stat)(scores[name][i]))
                for name in SCORES
                for stat in ("mean", "std")
            },
        }
        for i, params in enumerate(grid)
    ]
    table = pd.DataFrame(rows)
    best = grid[int(np.argmin(table[f"mean_{by}"].to_numpy()))]
    return dict(best), table


def fit_and_validate(
    models, gram, labeled, y, realizations, unlabeled=(), shared=None, warm_starts=None
) -> dict:
    """Fit model j on realization j's initial set (in lockstep over ``shared`` where the
    models go in lockstep) and return {score: each one's score on its realization's
    validation fold} for every one of ``SCORES``."""
    sets = [(labeled[r.initial], y[r.initial]) for r in realizations]
    shared = shared if shared is not None and in_lockstep(models[0], unlabeled) else None
    warm_starts = warm_starts or [None] * len(models)
    scores = {name: np.zeros(len(models)) for name in SCORES}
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
            p = proba(labeled[r.validation])
            for name, score in SCORES.items():
                scores[name][j] = score(y[r.validation], p)
    return scores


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
    by="error",
) -> dict[int, dict]:
    """The honest selection: for each outer fold, choose by the same protocol run inside the
    other folds only (n_folds - 1 inner folds), so the outer validation fold is never seen;
    each choice the lowest mean score ``by``.

    Returns {fold: params}; :func:`nested_choices` gives each choice's inner score too.
    """
    choices = nested_choices(
        make_model, grid, gram, labeled, y, n_folds, n_train_sets, n_initial, seed, unlabeled,
        shared, by,
    )  # fmt: skip
    return {fold: params for fold, (params, _) in choices.items()}


def nested_choices(
    make_model, grid, gram, labeled, y, n_folds=4, n_train_sets=5, n_initial=10, seed=0,
    unlabeled=(), shared=None, by="error",
) -> dict[int, tuple[dict, float]]:  # fmt: skip
    """{fold: (the params :func:`select_model_nested` chooses for it, their mean inner score
    ``by``)}: the score the selection saw, which the outer fold's is judged against (their
    difference the selection's optimism)."""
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
    scores = grid_scores(make_model, grid, gram, labeled, y, inner, unlabeled, shared)
    folds = np.array(folds)
    choices = {}
    for fold in range(n_folds):
        best, table = best_of_grid(grid, {k: v[:, folds == fold] for k, v in scores.items()}, by)
        choices[fold] = (best, float(table[f"mean_{by}"].min()))
    return choices


def nested_over_bandwidths(parts: list[dict]) -> dict:
    """One model's nested choice over the bandwidth multipliers: ``parts`` its nested
    selections, one per multiplier (each with ``inner``, each fold's inner score, and
    ``outer``, the outer realizations' folds and scores at that multiplier's choice). Each
    fold takes the multiplier whose choice scored lowest inside it (ties: as
    :func:`best_over_bandwidths`, the paper's bandwidths, then the smaller multiplier), and
    is judged by that choice's outer scores: the honest estimate over every bandwidth."""
    order = sorted(parts, key=lambda part: (part["bandwidth_scale"] != 1, part["bandwidth_scale"]))
    folds = sorted(order[0]["inner"], key=int)
    nested, inner, outer = {}, {}, {name: [] for name in SCORES}
    fold_of = np.array(order[0]["outer"]["fold"])
    for fold in folds:
        scores = np.array([part["inner"][fold] for part in order])
        best = order[int(np.flatnonzero(np.isclose(scores, scores.min(), rtol=0, atol=1e-12))[0])]
        nested[fold] = {"bandwidth_scale": best["bandwidth_scale"], **best["nested"][fold]}
        inner[fold] = best["inner"][fold]
        for name in SCORES:
            outer[name].extend(np.asarray(best["outer"][name])[fold_of == int(fold)].tolist())
    selection = float(np.mean(list(inner.values())))
    honest = {f"mean_{name}": float(np.mean(values)) for name, values in outer.items()}
    return {
        "model": order[0]["model"],
        "nested": nested,
        "inner": inner,
        **honest,
        "std_error": float(np.std(outer["error"])),
        "selection_score": selection,
        "outer_realizations": len(outer["error"]),
    }
