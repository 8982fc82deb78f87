"""Many SSKLR fits on one object solved together: they share the object's unlabeled set.

The study fits SSKLR on training sets that all hold the same unlabeled grasps U (4000 in
the paper's setup) plus a few labeled ones from one labeled set A (200): every realization,
both strategies, every step, every grid point of the selection, every on-policy refit.
Their Gram blocks are blocks of one matrix over U and A, and a fit's cost is almost all
products with it. Run in lockstep, the products that the fits ask for in one round become
one matrix-matrix product (the matrix read from memory once for all of them, not once
each), and the kernel rows that every fit needs (soft-label neighbourhoods, predictions)
are gathered once.

The answers are the same certified optima as one fit at a time; only the rounding of the
products differs (sums in another order). With the same Newton iterations p moves by about
1e-11 at the selected epsilon (5e-8 at 1e-4; tests/learn/test_lockstep.py,
benchmarks/bench_lockstep.py); where the rounding moves a duality gap across the stopping
threshold, one Newton step more or less moves p by up to about 1e-7, the precision to which
the optimum fixes p.
Which fits share the rounds moves that rounding (the matrix product may take another path
for another number of rows), so a run is reproducible for a given cut of realizations into
jobs (``study.realizations_per_job``).
"""

from __future__ import annotations

import numpy as np
from scipy.special import expit

from .estimators import SSKLR
from .kernels import ProjectedGram, joint_kernel
from .soft_labels import nearest_unlabeled
from .solvers import solve_newton_many

# Unlabeled grasps from which fits go in lockstep (by conjugate gradients, preconditioned
# by the Gram's head eigenpairs): far faster than direct Newton steps at u = 1000 with the
# same queries, no faster at u = 100 (benchmarks/bench_lockstep.py measures it).
LOCKSTEP_SIZE = 200


class SharedUnlabeled:
    """The block of ``gram`` that fits on the unlabeled set U plus a few labeled grasps
    share, gathered once: over N = U followed by the ``anchors`` A (every other grasp a fit
    may train on), plus the rows of the ``scored`` grasps whose predictions are asked for.

    A fit's training rows are any of N in any order (``SSKLR``'s: its unlabeled grasps,
    then its labeled ones); its unlabeled grasps must lie in U.
    """

    def __init__(self, gram: ProjectedGram, unlabeled, anchors, scored=()):
        self.gram = gram
        self.unlabeled = np.asarray(unlabeled, dtype=int)
        U = self.unlabeled
        A = np.setdiff1d(np.asarray(anchors, dtype=int), U)
        self.columns = np.concatenate([U, A])
        rows = np.concatenate(
            [self.columns, np.setdiff1d(np.asarray(scored, dtype=int), self.columns)]
        )
        self._at = np.full(len(gram.points), -1)
        self._at[rows] = np.arange(len(rows))
        self.rows = rows
        self.K_RN = gram.matrix[np.ix_(rows, self.columns)]
        self.K = self.K_RN[: len(self.columns)]  # K_NN, a view
        self.K_single = self.K.astype(np.float32)
        # the raw (unprojected) kernel between U and N, for the soft labels
        points = gram.points
        self.raw = joint_kernel(
            points[U], points[self.columns], gram.sigma_s, gram.sigma_r, gram.rotation
        )
        self._ranked = {}  # column -> its unlabeled rows ranked (for fits on all of U)
        self._depth = 50  # how many of them

    def positions(self, indices, within=None) -> np.ndarray:
        """Positions of Gram indices among the columns N (``within="U"``: among U)."""
        indices = np.asarray(indices, dtype=int)
        at = self._at[indices]
        limit = len(self.unlabeled) if within == "U" else len(self.columns)
        outside = (at < 0) | (at >= limit)
        if outside.any():
            where = "the unlabeled set" if within == "U" else "the shared rows"
            raise ValueError(f"grasp {indices[outside][0]} is not in {where}")
        return at

    def soft_kernel(self, unlabeled, labeled, k):
        """(the raw kernel between ``unlabeled`` and ``labeled``, their ``k`` nearest
        unlabeled rows ranked, or None where ``unlabeled`` is not all of U)."""
        columns = self.positions(labeled)
        if not np.array_equal(unlabeled, self.unlabeled):
            return self.raw[np.ix_(self.positions(unlabeled, "U"), columns)], None
        if k > self._depth:  # rank deeper than before: rank every column again
            self._ranked, self._depth = {}, max(k, 50)
        missing = [c for c in columns.tolist() if c not in self._ranked]
        if missing:
            ranked = nearest_unlabeled(self.raw[:, missing], self._depth)
            self._ranked.update(zip(missing, ranked.T))
        neighbours = np.column_stack([self._ranked[c][:k] for c in columns.tolist()])
        return self.raw[:, columns], neighbours

    def products(self, precision, requests, train_positions):
        """K x for each (problem, x) of ``requests``: one product over the shared block for all
        of them. As rows (x' K, K symmetric): OpenBLAS streams the large matrix once for a
        few right-hand rows, where K X with a few columns costs as much as one product each.
        """
        K = self.K_single if precision == "single" else self.K
        # at least two rows: one alone would go to a matrix-vector product
        X = np.zeros((max(2, len(requests)), K.shape[0]), dtype=requests[0][1].dtype)
        for j, (problem, x) in enumerate(requests):
            X[j, train_positions[problem]] = x
        KX = X @ K
        return [KX[j, train_positions[problem]] for j, (problem, _) in enumerate(requests)]

    def rows_at(self, indices) -> np.ndarray:
        """Positions of Gram indices in ``self.rows`` (the shared and scored rows)."""
        at = self._at[np.asarray(indices, dtype=int)]
        if (at < 0).any():
            raise ValueError("a row to predict is not among the shared or scored rows")
        return at

    def proba(self, models) -> list[np.ndarray]:
        """p(+1 | x) of each model fit by :func:`fit_many` at every row of ``self.rows``
        (index them with :meth:`rows_at`), in one product for all models."""
        alpha = np.zeros((len(self.columns), max(2, len(models))))  # two, as in products
        for j, m in enumerate(models):
            alpha[self.positions(m.train_indices_), j] = m.alpha_
        return list(expit(2 * (self.K_RN @ alpha)).T[: len(models)])


def in_lockstep(model, unlabeled) -> bool:
    """Whether :func:`fit_many` solves this model in lockstep with others on ``unlabeled``:
    an SSKLR (any reading, or the soft-label ablation's) by Newton on at least
    ``LOCKSTEP_SIZE`` unlabeled grasps (below that a fit is cheap, and is left to the model
    itself)."""
    return (
        isinstance(model, SSKLR)
        and model.solver == "newton"
        and model.rank is None
        and len(unlabeled) >= LOCKSTEP_SIZE
    )


def fit_many(models, shared: SharedUnlabeled, training_sets, warm_starts=None, unlabeled=None):
    """Fit each SSKLR of ``models`` on its training set (labeled grasps, their labels) and
    the shared unlabeled set (or its own subset of it: ``unlabeled``, one per model), all in
    lockstep; ``warm_starts``: a model fit on the same Gram per model, or None."""
    gram = shared.gram
    warm_starts = warm_starts or [None] * len(models)
    pools = unlabeled if unlabeled is not None else [shared.unlabeled] * len(models)
    problems, prepared = [], []
    for model, (labeled, y), pool, warm in zip(models, training_sets, pools, warm_starts):
        train, c, steps = model.lockstep_problem(gram, labeled, y, pool, shared.soft_kernel, warm)
        problems.append(steps)
        prepared.append((train, c))
    positions = [shared.positions(train) for train, _ in prepared]
    solutions = solve_newton_many(
        problems, lambda precision, requests: shared.products(precision, requests, positions)
    )
    for model, (train, c), solution in zip(models, prepared, solutions):
        model.lockstep_solved(gram, train, c, solution)
    return models


def proba_functions(shared, models):
    """predict_proba on Gram indices for each model fit by :func:`fit_many`, from one
    product over all of the shared and scored rows."""

    def function(p):
        def proba(indices):
            q = p[shared.rows_at(indices)]
            return np.column_stack([1 - q, q])

        return proba

    return [function(p) for p in shared.proba(models)]


def fit_all(models, gram, training_sets, unlabeled=(), shared=None, warm_starts=None, pools=None):
    """Fit each model on its training set (labeled grasps, their labels) and the unlabeled
    set (or its own ``pools``, one per model): in lockstep over ``shared`` where given
    (:func:`fit_many`), else one at a time. ``warm_starts``: a model fit on the same Gram
    per model, or None."""
    if shared is not None:
        return fit_many(models, shared, training_sets, warm_starts, pools)
    warm_starts = warm_starts or [None] * len(models)
    pools = pools if pools is not None else [unlabeled] * len(models)
    for model, (labeled, y), pool, warm in zip(models, training_sets, pools, warm_starts):
        model.fit_indices(gram, labeled, y, pool, warm_start=warm)
    return models


def fit_groups(count: int, shared=None) -> list:
    """Which of ``count`` fits go together: all of them in lockstep over ``shared``; one at
    a time, each alone (in order), so that per-fit state such as a Gram's raw-kernel cache
    fills in the same order whichever caller asks."""
    return [range(count)] if shared is not None else [[i] for i in range(count)]


def predictors(models, shared=None):
    """predict_proba on Gram indices of each fitted model: from one product over the
    shared rows for models fit in lockstep, else each model's own."""
    if shared is None:
        return [model.predict_proba for model in models]
    return proba_functions(shared, models)


def shared_for(model, gram, unlabeled, anchors, scored=()):
    """The :class:`SharedUnlabeled` that ``model``'s kind fits in lockstep on
    ``unlabeled``, or None where it is fit one at a time (:func:`in_lockstep`)."""
    if not in_lockstep(model, unlabeled):
        return None
    return SharedUnlabeled(gram, unlabeled, anchors, scored)
