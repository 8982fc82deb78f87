"""KLR (Sec. III-B) and semi-supervised KLR with soft labels (Sec. III-C), scikit-learn style."""

from __future__ import annotations

import numpy as np
from scipy.special import expit

from .grasps import as_grasp_rows, as_labels
from .kernels import ProjectedGram, bandwidths, joint_kernel
from .lowrank import LowRankGram, solve_low_rank
from .solvers import DIRECT_SIZE, SOLVERS, solve


def soft_labels(K_ul, y, n_neighbors: int) -> np.ndarray:
    """The soft empirical joint p_j of eq. (2), shape (l + u, 2), columns for y = -1, +1.

    ``K_ul`` (u x l) holds the kernel values k(x_i, x_k) between unlabeled i and labeled k.
    Each labeled point k puts mass 1 on its own label; each of its ``n_neighbors`` unlabeled
    points with the largest kernel value (ties by lower index) gets mass s_ik = k(x_i, x_k)
    on y_k. Rows are labeled points first, then unlabeled; the whole table sums to one.
    """
    K_ul = np.asarray(K_ul, dtype=float)
    u, l = K_ul.shape
    y = np.asarray(y)
    joint = np.zeros((l + u, 2))
    joint[np.arange(l), (y == 1).astype(int)] = 1.0
    k = min(int(n_neighbors), u)
    if k > 0:
        # stable sort of -k: equal kernel values keep the lower unlabeled index first
        neighbours = np.argsort(-K_ul, axis=0, kind="stable")[:k]  # (k, l)
        columns = np.broadcast_to((y == 1).astype(int), neighbours.shape)
        np.add.at(joint, (l + neighbours, columns), np.take_along_axis(K_ul, neighbours, 0))
    return joint / joint.sum()


class _KernelLogisticRegression:
    """Shared machinery: the model of eq. (3) over a projected Gram, two solvers."""

    classes_ = np.array([-1, 1])

    def __init__(self, epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter, rank=None):
        self.epsilon = epsilon
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation
        self.solver = solver
        self.tol = tol
        self.max_iter = max_iter
        self.rank = rank

    def _check_params(self):
        if not self.epsilon > 0:
            raise ValueError(f"epsilon must be positive, got {self.epsilon}")
        if self.solver not in SOLVERS:
            raise ValueError(f"solver must be one of {SOLVERS}, got {self.solver!r}")
        if self.rank is not None:
            if not (isinstance(self.rank, (int, np.integer)) and self.rank >= 1):
                raise ValueError(f"rank must be a positive integer or None, got {self.rank!r}")
            if self.solver != "newton":
                raise ValueError("the low-rank option (rank=) is solved by solver='newton'")

    def _own_gram(self, X, candidates=None):
        """The kernel over the training rows themselves: their projected Gram, or with
        ``rank`` a Nyström factor with landmarks among ``candidates`` (default all)."""
        sigma_s, sigma_r = self.sigma_s, self.sigma_r
        if sigma_s is None or sigma_r is None:
            sigma_s, sigma_r = bandwidths(X, self.rotation)
        if self.rank is not None:
            return LowRankGram.compute(X, sigma_s, sigma_r, self.rotation, self.rank,
                                       candidates)
        K = joint_kernel(X, X, sigma_s, sigma_r, self.rotation)
        return ProjectedGram.from_matrix(X, K, sigma_s, sigma_r, self.rotation, None)

    def _check_gram(self, gram, labeled, y, unlabeled):
        self._check_params()
        if self.rank is not None and not isinstance(gram, LowRankGram):
            raise ValueError("rank= applies to fit on grasp rows; to fit on indices at low "
                             "rank, pass a LowRankGram")
        for name, value in (("sigma_s", self.sigma_s), ("sigma_r", self.sigma_r)):
            if value is not None and not np.isclose(value, getattr(gram, name), rtol=1e-9):
                raise ValueError(f"{name}={value} differs from the Gram's {getattr(gram, name)}")
        if gram.rotation != self.rotation:
            raise ValueError(f"rotation={self.rotation!r} differs from the Gram's "
                             f"{gram.rotation!r}")
        labeled = _as_indices(labeled, len(gram.points), "labeled")
        unlabeled = _as_indices(unlabeled, len(gram.points), "unlabeled")
        if len(np.intersect1d(labeled, unlabeled)):
            raise ValueError("labeled and unlabeled indices overlap")
        if len(np.unique(labeled)) != len(labeled) or len(np.unique(unlabeled)) != len(unlabeled):
            raise ValueError("indices must not repeat")
        return labeled, as_labels(y, len(labeled)), unlabeled

    def _fit(self, gram, train, c, warm_start=None):
        if isinstance(gram, LowRankGram):
            return self._fit_low_rank(gram, train, c, warm_start)
        K = gram.block(train)
        options = {}
        if self.solver == "newton":
            # the preconditioner uses only the eigenpairs above 2 epsilon n (at least one)
            above = np.flatnonzero(gram.head_values > 2 * self.epsilon * len(train))
            above = above if len(above) else np.arange(1)
            options = {"tol": self.tol, "max_iter": self.max_iter,
                       "head": (gram.head_values[above],
                                gram.head_vectors[np.ix_(train, above)])}
            if len(train) > DIRECT_SIZE:
                options["K_single"] = gram.block(train, dtype=np.float32)
            if warm_start is not None:
                options["alpha0"] = warm_start._alpha_on(gram, train)
        solution = solve(K, c, self.epsilon, self.solver, **options)
        alpha = solution.alpha
        if gram.holds_range_basis and len(train) == len(gram.points):
            # the canonical representer: alpha in the span of the kept eigenvectors
            V = gram.head_vectors[train]
            alpha = V @ (V.T @ alpha)
        self.alpha_ = alpha
        return self._fitted(gram, train, c, solution)

    def _fitted(self, gram, train, c, solution):
        # set only now: a model may warm-start from its own previous fit (self-training)
        self.gram_ = gram
        self.train_indices_ = train
        self.c_ = c
        self.objective_ = solution.objective
        self.n_iter_ = solution.iterations
        self.duality_gap_ = solution.gap
        return self

    def _fit_low_rank(self, gram, train, c, warm_start):
        if self.solver != "newton":
            raise ValueError("a LowRankGram is solved by solver='newton'")
        v0 = None
        if warm_start is not None:
            if getattr(warm_start, "gram_", None) is not gram:
                raise ValueError("warm_start must be a model fit on the same Gram")
            v0 = warm_start.weights_
        solution = solve_low_rank(gram.rows(train), c, self.epsilon, v0, self.tol,
                                  self.max_iter)
        self.weights_ = solution.alpha  # the feature-space weights v, s(x) = phi(x) . v
        self.alpha_ = None
        return self._fitted(gram, train, c, solution)

    def _alpha_on(self, gram, train):
        if getattr(self, "gram_", None) is not gram:
            raise ValueError("warm_start must be a model fit on the same Gram")
        full = np.zeros(len(gram.points))
        full[self.train_indices_] = self.alpha_
        return full[train]

    def decision_function(self, X) -> np.ndarray:
        """The score s(x) = sum_i alpha_i k(x_i, x).

        ``X``: grasp rows (m, 7) for a model fit on rows, or integer indices into the
        Gram for a model fit with ``fit_indices`` (then the projected kernel is used).
        """
        if not hasattr(self, "alpha_"):
            raise ValueError("this model is not fitted yet: call fit first")
        X = np.asarray(X)
        low_rank = isinstance(self.gram_, LowRankGram)
        if X.ndim == 1 and np.issubdtype(X.dtype, np.integer):
            index = _as_indices(X, len(self.gram_.points), "X")
            if low_rank:
                return self.gram_.rows(index) @ self.weights_
            return self.gram_.block(index, self.train_indices_) @ self.alpha_
        if self._fit_on_indices:
            raise ValueError("this model was fit on a Gram: pass integer indices into it")
        X = as_grasp_rows(X)
        gram = self.gram_
        if low_rank:
            return gram.features_of(X) @ self.weights_
        K = joint_kernel(X, gram.points, gram.sigma_s, gram.sigma_r, gram.rotation)
        return K @ self.alpha_

    def predict_proba(self, X) -> np.ndarray:
        """p(y | x), columns for ``classes_ = [-1, +1]``: p(+1|x) = e^s / (e^s + e^-s)."""
        p = expit(2 * self.decision_function(X))
        return np.column_stack([1 - p, p])

    def predict(self, X) -> np.ndarray:
        return np.where(self.decision_function(X) > 0, 1, -1)


class KLR(_KernelLogisticRegression):
    """Kernel logistic regression (eq. 1) with the joint kernel: eq. (3) with no unlabeled data.

    ``sigma_s``/``sigma_r`` default to the bandwidths of the training rows (Sec. III-A).
    ``rank``: fit on rows with a Nyström factor of that rank instead of the exact kernel
    (``graspstudy.lowrank``; its ``trace_error`` tells what it leaves out).
    """

    def __init__(self, epsilon=1e-3, sigma_s=None, sigma_r=None, rotation="geodesic",
                 solver="newton", tol=1e-13, max_iter=100, rank=None):
        super().__init__(epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter, rank)

    def fit(self, X, y):
        self._check_params()
        X = as_grasp_rows(X)
        y = as_labels(y, len(X))
        self._fit_on_indices = False
        return self._fit(self._own_gram(X), np.arange(len(X)), y / len(y))

    def fit_indices(self, gram: ProjectedGram, labeled, y, warm_start=None):
        """Fit on rows ``labeled`` of a precomputed projected Gram (no eigendecomposition)."""
        labeled, y, _ = self._check_gram(gram, labeled, y, [])
        self._fit_on_indices = True
        return self._fit(gram, labeled, y / len(y), warm_start)


class SSKLR(_KernelLogisticRegression):
    """Semi-supervised KLR (Sec. III-C): soft labels (eq. 2) for unlabeled grasps, eq. (3).

    ``rank``: as for KLR; the landmarks are then drawn from the unlabeled rows.
    """

    def __init__(self, epsilon=1e-3, n_neighbors=30, sigma_s=None, sigma_r=None,
                 rotation="geodesic", solver="newton", tol=1e-13, max_iter=100, rank=None):
        super().__init__(epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter, rank)
        self.n_neighbors = n_neighbors

    def _check_params(self):
        super()._check_params()
        if not (isinstance(self.n_neighbors, (int, np.integer)) and self.n_neighbors >= 0):
            raise ValueError("n_neighbors must be a non-negative integer, "
                             f"got {self.n_neighbors!r}")

    def fit(self, X_l, y_l, X_u=None):
        self._check_params()
        X_l = as_grasp_rows(X_l, "X_l")
        y_l = as_labels(y_l, len(X_l), "y_l")
        X_u = np.empty((0, 7)) if X_u is None else as_grasp_rows(X_u, "X_u")
        X = np.vstack([X_l, X_u])
        # low rank: landmarks among the unlabeled rows when there are enough of them
        unlabeled = np.arange(len(X_l), len(X))
        gram = self._own_gram(X, unlabeled if self.rank and len(X_u) >= self.rank else None)
        K_ul = joint_kernel(X_u, X_l, gram.sigma_s, gram.sigma_r, self.rotation)  # raw kernel
        self._fit_on_indices = False
        return self._fit(gram, np.arange(len(X)), self._coefficients(K_ul, y_l))

    def fit_indices(self, gram: ProjectedGram, labeled, y, unlabeled=(), warm_start=None):
        """Fit on rows of a precomputed projected Gram: ``labeled`` with labels ``y``, and
        ``unlabeled``. Neighbourhoods use the raw kernel between those rows."""
        labeled, y, unlabeled = self._check_gram(gram, labeled, y, unlabeled)
        points = gram.points
        K_ul = joint_kernel(points[unlabeled], points[labeled], gram.sigma_s, gram.sigma_r,
                            gram.rotation)
        self._fit_on_indices = True
        # unlabeled first: the labeled set grows at the end, so that the Gram block of the
        # next active-learning step extends this one
        c = self._coefficients(K_ul, y)
        return self._fit(gram, np.concatenate([unlabeled, labeled]),
                         np.concatenate([c[len(labeled):], c[:len(labeled)]]), warm_start)

    def _coefficients(self, K_ul, y):
        joint = soft_labels(K_ul, y, self.n_neighbors)
        self.soft_joint_ = joint
        return joint[:, 1] - joint[:, 0]


class SelfTrainingKLR(KLR):
    """Self-training KLR, the semi-supervised baseline of the paper's ref. [20]: fit KLR on
    the labeled grasps, then for ``rounds`` rounds add the ``per_round`` most confident
    unlabeled grasps of each class (with their predicted labels) and refit. Only for fits
    on a Gram (``fit_indices``); the final model is a KLR on labeled plus pseudo-labeled."""

    def __init__(self, epsilon=1e-3, sigma_s=None, sigma_r=None, rotation="geodesic",
                 solver="newton", tol=1e-13, max_iter=100, rounds=5, per_round=10):
        super().__init__(epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter)
        self.rounds = rounds
        self.per_round = per_round

    def fit_indices(self, gram, labeled, y, unlabeled=(), warm_start=None):
        labeled, y, unlabeled = self._check_gram(gram, labeled, y, unlabeled)
        self._fit_on_indices = True
        train, targets = labeled, y
        remaining = unlabeled
        self._fit(gram, train, targets / len(targets), warm_start)
        for _ in range(self.rounds):
            if len(remaining) == 0:
                break
            p = self.predict_proba(remaining)[:, 1]
            chosen = []
            for label, confidence in ((1, p), (-1, 1 - p)):
                order = np.argsort(-confidence, kind="stable")[: self.per_round]
                chosen += [(remaining[i], label) for i in order if confidence[i] > 0.5]
            if not chosen:
                break
            picked = np.array([c[0] for c in chosen])
            train = np.concatenate([train, picked])
            targets = np.concatenate([targets, [c[1] for c in chosen]])
            remaining = np.setdiff1d(remaining, picked)
            self._fit(gram, train, targets / len(targets), self)
        self.pseudo_labeled_ = len(train) - len(labeled)
        return self


def _as_indices(index, size, name) -> np.ndarray:
    index = np.asarray(index)
    if index.size == 0:
        return np.zeros(0, dtype=int)
    if index.ndim != 1 or not np.issubdtype(index.dtype, np.integer):
        raise ValueError(f"{name}: expected a 1-D array of integer indices, got {index.dtype} "
                         f"of shape {index.shape}")
    bad = (index < 0) | (index >= size)
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{name}: index {index[row]} at position {row} is outside 0..{size - 1}")
    return index.astype(int)
