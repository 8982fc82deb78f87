"""KLR (Sec. III-B) and semi-supervised KLR with soft labels (Sec. III-C), scikit-learn style."""

from __future__ import annotations

import numpy as np
from scipy.special import expit

from .grasps import as_grasp_rows, as_labels
from .kernels import ProjectedGram, bandwidths, joint_kernel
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

    def __init__(self, epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter):
        self.epsilon = epsilon
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation
        self.solver = solver
        self.tol = tol
        self.max_iter = max_iter

    def _check_params(self):
        if not self.epsilon > 0:
            raise ValueError(f"epsilon must be positive, got {self.epsilon}")
        if self.solver not in SOLVERS:
            raise ValueError(f"solver must be one of {SOLVERS}, got {self.solver!r}")

    def _own_gram(self, X):
        """A projected Gram over the training rows themselves (the default point set)."""
        sigma_s, sigma_r = self.sigma_s, self.sigma_r
        if sigma_s is None or sigma_r is None:
            sigma_s, sigma_r = bandwidths(X, self.rotation)
        K = joint_kernel(X, X, sigma_s, sigma_r, self.rotation)
        return K, lambda: ProjectedGram.from_matrix(X, K, sigma_s, sigma_r, self.rotation, None)

    def _check_gram(self, gram, labeled, y, unlabeled):
        self._check_params()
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
        self.gram_ = gram
        self.train_indices_ = train
        self.alpha_ = alpha
        self.objective_ = solution.objective
        self.n_iter_ = solution.iterations
        self.duality_gap_ = solution.gap
        self.c_ = c
        return self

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
        if X.ndim == 1 and np.issubdtype(X.dtype, np.integer):
            index = _as_indices(X, len(self.gram_.points), "X")
            return self.gram_.block(index, self.train_indices_) @ self.alpha_
        if self._fit_on_indices:
            raise ValueError("this model was fit on a Gram: pass integer indices into it")
        X = as_grasp_rows(X)
        gram = self.gram_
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
    """

    def __init__(self, epsilon=1e-3, sigma_s=None, sigma_r=None, rotation="geodesic",
                 solver="newton", tol=1e-13, max_iter=100):
        super().__init__(epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter)

    def fit(self, X, y):
        self._check_params()
        X = as_grasp_rows(X)
        y = as_labels(y, len(X))
        _, project = self._own_gram(X)
        self._fit_on_indices = False
        return self._fit(project(), np.arange(len(X)), y / len(y))

    def fit_indices(self, gram: ProjectedGram, labeled, y, warm_start=None):
        """Fit on rows ``labeled`` of a precomputed projected Gram (no eigendecomposition)."""
        labeled, y, _ = self._check_gram(gram, labeled, y, [])
        self._fit_on_indices = True
        return self._fit(gram, labeled, y / len(y), warm_start)


class SSKLR(_KernelLogisticRegression):
    """Semi-supervised KLR (Sec. III-C): soft labels (eq. 2) for unlabeled grasps, eq. (3)."""

    def __init__(self, epsilon=1e-3, n_neighbors=30, sigma_s=None, sigma_r=None,
                 rotation="geodesic", solver="newton", tol=1e-13, max_iter=100):
        super().__init__(epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter)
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
        K, project = self._own_gram(X)
        c = self._coefficients(K[len(X_l):, : len(X_l)], y_l)  # the raw kernel, before projection
        self._fit_on_indices = False
        return self._fit(project(), np.arange(len(X)), c)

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
