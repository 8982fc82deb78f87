"""Many SSKLR fits on one object solved together: they share the object's unlabeled set.

The study fits SSKLR on training sets that all hold the same unlabeled grasps U (4000 in
the paper's setup) plus a few labeled ones from one labeled set A (200): every realization,
both strategies, every step, every grid point of the selection. Their Gram blocks share
K_UU, and a fit's cost is almost all products with it. Run in lockstep, the products that
the fits ask for in one round become one matrix-matrix product over K_UU (read from memory
once for all of them, not once each), and the kernel rows of U that every fit needs
(soft-label neighbourhoods, predictions) are gathered once.

The answers are the same certified optima as one fit at a time; only the rounding of the
products differs (sums in another order), which moves p by about as much as solving the
same problem from another starting point does.
"""

from __future__ import annotations

import numpy as np
from scipy.special import expit

from .kernels import ProjectedGram, joint_kernel
from .learning import SSKLR, nearest_unlabeled
from .solvers import DIRECT_SIZE, newton_steps, solve_newton_many


class SharedUnlabeled:
    """The blocks of ``gram`` that fits on U + (subsets of A) share, gathered once.

    ``unlabeled``: U; ``anchors``: A, every labeled grasp a fit may use; ``scored``: further
    rows whose predictions are asked for (a test set). The training rows of a fit are U
    followed by its labeled rows (the order of ``SSKLR``).
    """

    def __init__(self, gram: ProjectedGram, unlabeled, anchors, scored=()):
        self.gram = gram
        self.unlabeled = np.asarray(unlabeled, dtype=int)
        self.anchors = np.unique(np.asarray(anchors, dtype=int))
        self._position = {int(a): i for i, a in enumerate(self.anchors)}
        U, A = self.unlabeled, self.anchors
        if len(np.intersect1d(U, A)):
            raise ValueError("the unlabeled set and the labeled anchors overlap")
        matrix = gram.matrix
        self.K_UU = matrix[np.ix_(U, U)]
        self.K_UA = matrix[np.ix_(U, A)]
        self.K_AA = matrix[np.ix_(A, A)]
        self.single = tuple(K.astype(np.float32) for K in (self.K_UU, self.K_UA, self.K_AA))
        # the raw (unprojected) kernel for the soft labels, and its neighbours ranked once
        points = gram.points
        self.raw_UA = joint_kernel(points[U], points[A], gram.sigma_s, gram.sigma_r, gram.rotation)
        self.ranked = None
        # rows whose predictions are asked for: the anchors, then the scored rows
        self.rows = np.concatenate([A, np.setdiff1d(np.asarray(scored, dtype=int), A)])
        self._row = {int(r): i for i, r in enumerate(self.rows)}
        self.K_RU = matrix[np.ix_(self.rows, U)]
        self.K_RA = matrix[np.ix_(self.rows, A)]

    def positions(self, labeled) -> np.ndarray:
        """Positions of labeled grasps in the anchors."""
        try:
            return np.array([self._position[int(i)] for i in labeled], dtype=int)
        except KeyError as missing:
            raise ValueError(f"labeled grasp {missing} is not among the anchors") from None

    def neighbours(self, labeled, k: int) -> np.ndarray:
        """:func:`nearest_unlabeled` of the labeled grasps, from one ranking of all anchors."""
        if self.ranked is None or len(self.ranked) < k:
            self.ranked = nearest_unlabeled(self.raw_UA, max(k, 50))
        return self.ranked[:k, self.positions(labeled)]

    def products(self, precision, batch, labeled_positions):
        """K x for each (problem, x) of ``batch``: one product over K_UU for all of them.

        As rows (x' K, K symmetric): OpenBLAS streams the large matrix once for a few
        right-hand rows, where K X with a few columns costs as much as one product each.
        """
        K_UU, K_UA, K_AA = (
            self.single if precision == "single" else (self.K_UU, self.K_UA, self.K_AA)
        )
        u = len(self.unlabeled)
        X_U = np.stack([x[:u] for _, x in batch])
        X_A = np.zeros((len(batch), len(self.anchors)), dtype=X_U.dtype)
        for j, (problem, x) in enumerate(batch):
            X_A[j, labeled_positions[problem]] = x[u:]
        top = X_U @ K_UU + X_A @ K_UA.T
        bottom = X_U @ K_UA + X_A @ K_AA
        return [
            np.concatenate([top[j], bottom[j, labeled_positions[problem]]])
            for j, (problem, _) in enumerate(batch)
        ]

    def proba(self, models, rows) -> list[np.ndarray]:
        """p(+1 | x) of each model fit by :func:`fit_many` at ``rows`` (Gram indices among
        the anchors and scored rows), in one product for all models."""
        at = np.array([self._row[int(r)] for r in rows], dtype=int)
        if len(at) == len(self.rows) and np.array_equal(at, np.arange(len(at))):
            at = slice(None)
        u = len(self.unlabeled)
        alpha_U = np.column_stack([m.alpha_[:u] for m in models])
        alpha_A = np.zeros((len(self.anchors), len(models)))
        for j, m in enumerate(models):
            alpha_A[self.positions(m.train_indices_[u:]), j] = m.alpha_[u:]
        scores = self.K_RU[at] @ alpha_U + self.K_RA[at] @ alpha_A
        return list(expit(2 * scores).T)


def batchable(model, unlabeled) -> bool:
    """Whether :func:`fit_many` solves this model in lockstep with others on ``unlabeled``:
    an SSKLR by Newton whose training sets are too large for direct Newton systems (below
    that size a fit is cheap, and is left to the model itself)."""
    return (
        type(model) is SSKLR
        and model.solver == "newton"
        and model.rank is None
        and len(unlabeled) + 1 > DIRECT_SIZE
    )


def fit_many(models, shared: SharedUnlabeled, labeled_sets, label_sets, warm_starts=None):
    """Fit each SSKLR of ``models`` on the shared unlabeled set plus its labeled grasps,
    all in lockstep; ``warm_starts``: a model fit on the same Gram per model, or None."""
    gram = shared.gram
    warm_starts = warm_starts or [None] * len(models)
    problems, prepared = [], []
    for model, labeled, y, warm in zip(models, labeled_sets, label_sets, warm_starts):
        labeled, y, unlabeled = model._check_gram(gram, labeled, y, shared.unlabeled)
        train, c = model._targets(
            gram,
            labeled,
            y,
            unlabeled,
            K_ul=shared.raw_UA[:, shared.positions(labeled)],
            neighbours=shared.neighbours(labeled, min(model.n_neighbors, len(unlabeled))),
        )
        options = model._newton_options(gram, train, warm)
        problems.append(newton_steps(c, model.epsilon, **options))
        prepared.append((train, c, shared.positions(labeled)))
    positions = [p for _, _, p in prepared]
    solutions = solve_newton_many(
        problems, lambda precision, batch: shared.products(precision, batch, positions)
    )
    for model, (train, c, _), solution in zip(models, prepared, solutions):
        model._fit_on_indices = True
        model._solved(gram, train, c, solution)
    return models


def learning_curves(
    make_model, shared: SharedUnlabeled, labeled, y, curves_of, n_added, seed, test=None
) -> list:
    """:func:`protocol.learning_curve` for many (realization, strategy) pairs at once:
    ``curves_of`` lists the pairs; each step fits all their models in lockstep. Returns one
    table per pair, in order."""
    from .protocol import Curve  # protocol imports the models, which this module extends

    curves = [Curve(labeled, y, r, strategy, n_added, seed, test) for r, strategy in curves_of]
    models = [make_model() for _ in curves]
    for step in range(n_added + 1):
        if step:
            for curve, proba in zip(curves, _proba_functions(shared, models)):
                curve.query(proba)
        sets = [curve.training_set for curve in curves]
        fit_many(
            models,
            shared,
            [s[0] for s in sets],
            [s[1] for s in sets],
            warm_starts=models if step else None,
        )
        for curve, proba in zip(curves, _proba_functions(shared, models)):
            curve.record(step, proba)
    return [curve.table() for curve in curves]


def _proba_functions(shared, models):
    """predict_proba on Gram indices for each model, from one product over all rows."""
    p_all = shared.proba(models, shared.rows)
    at = shared._row

    def function(p):
        def proba(indices):
            q = p[[at[int(i)] for i in indices]]
            return np.column_stack([1 - q, q])

        return proba

    return [function(p) for p in p_all]
