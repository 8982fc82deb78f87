"""KLR (Sec. III-B), semi-supervised KLR with soft labels (Sec. III-C) and self-training KLR,
as scikit-learn estimators."""

from __future__ import annotations

import warnings

import numpy as np
from scipy.special import expit
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.utils.validation import check_is_fitted

from ..base.grasps import as_grasp_rows
from ..base.names import ROTATIONS, SOLVERS
from .inputs import CLASSES, encode_labels, record_input, split_labeled
from .kernels import bandwidths, joint_kernel
from .lowrank import LowRankGram, solve_low_rank
from .row_grams import ROW_GRAMS
from .soft_labels import soft_labels
from .solvers import DIRECT_SIZE, newton_steps, solve

MARGINALS = ("paper", "consistent", "weighted")  # SSKLR's readings of p_m in eq. (3)
LIKELIHOODS = ("mean", "sum")  # the labeled log-likelihood: averaged (MaxEnt) or eq. (1)'s sum


class _KernelLogisticRegression(ClassifierMixin, BaseEstimator):
    """Shared machinery: the model of eq. (3) over a projected Gram, two solvers.

    One fit contract for every model: ``fit(X, y, X_unlabeled=None)`` on grasp rows, where
    rows of ``X`` whose label is NaN (scikit-activeml's ``MISSING_LABEL``) join the
    unlabeled set, and ``fit_indices(gram, labeled, y, unlabeled=())`` on a precomputed Gram.
    Models that do not use unlabeled grasps (KLR) ignore them.
    """

    uses_unlabeled = False  # whether fits use the unlabeled grasps

    def _check_params(self):
        if not self.epsilon > 0:
            raise ValueError(f"epsilon must be positive, got {self.epsilon}")
        if self.solver not in SOLVERS:
            raise ValueError(f"solver must be one of {SOLVERS}, got {self.solver!r}")
        if self.rotation not in ROTATIONS:
            raise ValueError(f"rotation must be one of {ROTATIONS}, got {self.rotation!r}")
        likelihood = getattr(self, "likelihood", "mean")
        if likelihood not in LIKELIHOODS:
            raise ValueError(f"likelihood must be one of {LIKELIHOODS}, got {likelihood!r}")
        rank = getattr(self, "rank", None)
        if rank is not None:
            if not (isinstance(rank, (int, np.integer)) and rank >= 1):
                raise ValueError(f"rank must be a positive integer or None, got {rank!r}")
            if self.solver != "newton":
                raise ValueError("the low-rank option (rank=) is solved by solver='newton'")

    # --- the two entry points ------------------------------------------------------------

    def fit(self, X, y, X_unlabeled=None):
        """Fit on grasp rows ``X`` (an array, or a frame by its column names) with labels
        ``y`` (any two classes, the second the success; a missing label, NaN or None, marks
        an unlabeled row) and optional unlabeled rows ``X_unlabeled``; bandwidths default to
        those of all rows the model uses."""
        self._check_params()
        classes, X_l, y_l, X_u = split_labeled(X, y, X_unlabeled)
        if not self.uses_unlabeled:
            X_u = X_u[:0]
        rows = np.vstack([X_l, X_u])
        rank = getattr(self, "rank", None)
        if rank is None:
            # the projected Gram of the rows in a canonical order, cached: refits on the same
            # rows (a query loop, a grid search) skip the eigendecomposition
            gram, position = ROW_GRAMS.get(rows, self.sigma_s, self.sigma_r, self.rotation)
            labeled, unlabeled = position[: len(X_l)], position[len(X_l) :]
        else:
            labeled, unlabeled = np.arange(len(X_l)), np.arange(len(X_l), len(rows))
            # low rank: landmarks among the unlabeled rows when there are enough of them
            candidates = unlabeled if len(unlabeled) >= rank else None
            gram = LowRankGram.compute(
                rows, *self._bandwidths(rows), self.rotation, rank, candidates
            )
        self._fit_on_indices = False
        self._fit_gram(gram, labeled, y_l, unlabeled, None)
        self.classes_ = classes
        record_input(self, X)
        return self._keep_for_prediction(gram)

    def fit_indices(self, gram, labeled, y, unlabeled=(), warm_start=None):
        """Fit on rows of a precomputed ``ProjectedGram`` (or ``LowRankGram``): ``labeled``
        with labels ``y``, and ``unlabeled`` (ignored by models without unlabeled data).
        No eigendecomposition per fit; ``warm_start``: a model fit on the same Gram."""
        labeled, (classes, y), unlabeled = self._check_gram(gram, labeled, y, unlabeled)
        self._fit_on_indices = True
        self._fit_gram(
            gram, labeled, y, unlabeled if self.uses_unlabeled else unlabeled[:0], warm_start
        )
        self.classes_ = classes
        return self

    def _fit_gram(self, gram, labeled, y, unlabeled, warm_start):
        raise NotImplementedError

    def _keep_for_prediction(self, gram):
        """After a fit on rows: keep what predicting new rows needs (the training rows and
        bandwidths), not the training rows' Gram, so that a fitted model pickles small."""
        if isinstance(gram, LowRankGram):
            return self  # predictions go through its feature map
        self.X_train_ = gram.points[self.train_indices_]
        self.gram_ = None
        return self

    # --- shared machinery ----------------------------------------------------------------

    def _bandwidths(self, X):
        """The model's bandwidths, by default those of the rows ``X`` (Sec. III-A)."""
        if self.sigma_s is None or self.sigma_r is None:
            return bandwidths(X, self.rotation)
        return self.sigma_s, self.sigma_r

    def _check_gram(self, gram, labeled, y, unlabeled):
        self._check_params()
        if getattr(self, "rank", None) is not None and not isinstance(gram, LowRankGram):
            raise ValueError(
                "rank= applies to fit on grasp rows; to fit on indices at low "
                "rank, pass a LowRankGram"
            )
        for name, value in (("sigma_s", self.sigma_s), ("sigma_r", self.sigma_r)):
            if value is not None and not np.isclose(value, getattr(gram, name), rtol=1e-9):
                raise ValueError(f"{name}={value} differs from the Gram's {getattr(gram, name)}")
        if gram.rotation != self.rotation:
            raise ValueError(
                f"rotation={self.rotation!r} differs from the Gram's {gram.rotation!r}"
            )
        labeled = _as_indices(labeled, len(gram.points), "labeled")
        unlabeled = _as_indices(unlabeled, len(gram.points), "unlabeled")
        if len(np.intersect1d(labeled, unlabeled)):
            raise ValueError("labeled and unlabeled indices overlap")
        if len(np.unique(labeled)) != len(labeled) or len(np.unique(unlabeled)) != len(unlabeled):
            raise ValueError("indices must not repeat")
        return labeled, encode_labels(y, len(labeled)), unlabeled

    def _in_scale(self, c, weights, n_labeled):
        """(c, marginal weights) of the problem as solved: as given for the mean
        log-likelihood; times l for the summed one (``likelihood="sum"``: maximizing
        sum_k log p(y_k | x_k) - epsilon |w|^2, l times the data term of the mean form), so
        that the solvers' tolerances apply to the printed objective itself."""
        if getattr(self, "likelihood", "mean") != "sum":
            return c, weights
        marginal = np.full(len(c), 1.0 / len(c)) if weights is None else weights
        return c * n_labeled, marginal * n_labeled

    def _fit(self, gram, train, c, warm_start=None, weights=None, n_labeled=None):
        c, weights = self._in_scale(c, weights, len(train) if n_labeled is None else n_labeled)
        if isinstance(gram, LowRankGram):
            return self._fit_low_rank(gram, train, c, warm_start, weights)
        K = gram.block(train)
        options = {}
        if self.solver == "newton":
            options = self._newton_options(gram, train, warm_start)
            if len(train) > DIRECT_SIZE:
                options["K_single"] = gram.block(train, dtype=np.float32)
        solution = solve(K, c, self.epsilon, self.solver, weights, **options)
        return self._solved(gram, train, c, solution)

    def _newton_options(self, gram, train, warm_start):
        """The Newton solver's options on ``gram``'s rows ``train``: its stopping rule, the
        preconditioner (only the eigenpairs above 2 epsilon n, at least one), a warm start."""
        # the head is in decreasing order: the eigenpairs above the threshold are its first
        above = max(1, int(np.count_nonzero(gram.head_values > 2 * self.epsilon * len(train))))
        options = {
            "tol": self.tol,
            "max_iter": self.max_iter,
            "head": (gram.head_values[:above], gram.head_vectors[train, :above]),
        }
        if warm_start is not None:
            options["alpha0"] = warm_start._alpha_on(gram, train)
        return options

    def _solved(self, gram, train, c, solution):
        alpha = solution.alpha
        if gram.holds_range_basis and len(train) == len(gram.points):
            # the canonical representer: alpha in the span of the kept eigenvectors
            V = gram.head_vectors[train]
            alpha = V @ (V.T @ alpha)
        self.alpha_ = alpha
        return self._fitted(gram, train, c, solution)

    def _fitted(self, gram, train, c, solution):
        # set only now: a model may warm-start from its own previous fit (self-training)
        self.classes_ = CLASSES.copy()
        self.n_features_in_ = 7
        self.gram_ = gram
        self.sigma_s_, self.sigma_r_ = gram.sigma_s, gram.sigma_r
        self.train_indices_ = train
        self.c_ = c
        self.objective_ = solution.objective
        self.n_iter_ = solution.iterations
        self.duality_gap_ = solution.gap
        return self

    def _fit_low_rank(self, gram, train, c, warm_start, weights):
        if self.solver != "newton":
            raise ValueError("a LowRankGram is solved by solver='newton'")
        v0 = None
        if warm_start is not None:
            if getattr(warm_start, "gram_", None) is not gram:
                raise ValueError("warm_start must be a model fit on the same Gram")
            v0 = warm_start.weights_
        solution = solve_low_rank(
            gram.rows(train), c, self.epsilon, v0, self.tol, self.max_iter, weights
        )
        self.weights_ = solution.alpha  # the feature-space weights v, s(x) = phi(x) . v
        self.alpha_ = None
        return self._fitted(gram, train, c, solution)

    def _alpha_on(self, gram, train):
        if getattr(self, "gram_", None) is not gram:
            raise ValueError("warm_start must be a model fit on the same Gram")
        full = np.zeros(len(gram.points))
        full[self.train_indices_] = self.alpha_
        return full[train]

    # --- prediction ----------------------------------------------------------------------

    def decision_function(self, X) -> np.ndarray:
        """The score s(x) = sum_i alpha_i k(x_i, x).

        ``X``: grasp rows (m, 7) or a frame with their columns for a model fit on rows, or
        integer indices into the Gram for a model fit with ``fit_indices`` (then the
        projected kernel is used).
        """
        check_is_fitted(self, "alpha_")
        X = as_grasp_rows(X) if hasattr(X, "columns") else np.asarray(X)
        gram = self.gram_
        low_rank = isinstance(gram, LowRankGram)
        if X.ndim == 1 and np.issubdtype(X.dtype, np.integer):
            if gram is None:
                raise ValueError("this model was fit on grasp rows: pass rows, not indices")
            index = _as_indices(X, len(gram.points), "X")
            if low_rank:
                return gram.rows(index) @ self.weights_
            return gram.block(index, self.train_indices_) @ self.alpha_
        if self._fit_on_indices:
            raise ValueError("this model was fit on a Gram: pass integer indices into it")
        X = as_grasp_rows(X)
        if low_rank:
            return gram.features_of(X) @ self.weights_
        K = joint_kernel(X, self.X_train_, self.sigma_s_, self.sigma_r_, self.rotation)
        return K @ self.alpha_

    def predict_proba(self, X) -> np.ndarray:
        """p(y | x), columns for ``classes_`` (the second, +1 in eq. (3), is the success):
        p(+1|x) = e^s / (e^s + e^-s)."""
        p = expit(2 * self.decision_function(X))
        return np.column_stack([1 - p, p])

    def predict(self, X) -> np.ndarray:
        score = self.decision_function(X)
        return self.classes_[(score > 0).astype(int)]


class KLR(_KernelLogisticRegression):
    """Kernel logistic regression (eq. 1) with the joint kernel: eq. (3) with no unlabeled data.

    ``likelihood``: ``"mean"`` maximizes (1/l) sum_k log p(y_k | x_k) - epsilon |w|^2, what
    the MaxEnt derivation of Sec. III-B gives (p_m = p_j = 1/l); ``"sum"`` maximizes
    sum_k log p(y_k | x_k) - epsilon |w|^2, eq. (1) as printed (``objective_`` is then its
    value). Same optimum as the mean form at epsilon / l: with epsilon fixed while l grows,
    the sum form regularizes less.
    ``sigma_s``/``sigma_r`` default to the bandwidths of the training rows (Sec. III-A).
    ``rank``: fit on rows with a Nyström factor of that rank instead of the exact kernel
    (``graspstudy.learn.lowrank``; its ``trace_error`` tells what it leaves out). Unlabeled rows
    given to ``fit`` or ``fit_indices`` are ignored.

    Parameters
    ----------
    epsilon : float, default=1e-3
        The regularizer's weight (eq. 1), chosen by the study's grid.
    sigma_s, sigma_r : float or None, default=None
        The joint kernel's position and rotation bandwidths (None: the training rows').
    rotation : {"geodesic", "chordal"}, default="geodesic"
        The kernel's rotation distance.
    solver : {"newton", "clarabel"}, default="newton"
        The certified Newton solver, or cvxpy/Clarabel.
    tol : float, default=1e-13
        The Newton solver's duality-gap tolerance.
    max_iter : int, default=100
        The Newton solver's iterations at most.
    rank : int or None, default=None
        A Nyström factor of this rank in place of the exact kernel (fits on rows).
    likelihood : {"mean", "sum"}, default="mean"
        The data term's form (above).
    """

    def __init__(
        self,
        epsilon=1e-3,
        sigma_s=None,
        sigma_r=None,
        rotation="geodesic",
        solver="newton",
        tol=1e-13,
        max_iter=100,
        rank=None,
        likelihood="mean",
    ):
        self.epsilon = epsilon
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation
        self.solver = solver
        self.tol = tol
        self.max_iter = max_iter
        self.rank = rank
        self.likelihood = likelihood

    def _fit_gram(self, gram, labeled, y, unlabeled, warm_start):
        return self._fit(gram, labeled, y / len(y), warm_start)


class SSKLR(_KernelLogisticRegression):
    """Semi-supervised KLR (Sec. III-C): soft labels (eq. 2) for unlabeled grasps, eq. (3).

    ``n_neighbors`` (K): the unlabeled grasps each labeled grasp gives soft labels to. A K
    larger than the unlabeled set is clipped to its size, with a warning.

    ``marginal``: the empirical marginal p_m of eq. (3), with p_j the soft joint of eq. (2)
    over the n = l + u grasps and s_i = <w, f(x_i)>:

    - ``"paper"``: p_m(x_i) = 1/n, as printed, so the maximized objective is
      R = sum_i [p_j(x_i, +1) - p_j(x_i, -1)] s_i - (1/n) sum_i log(e^s_i + e^-s_i)
      - epsilon |w|^2. The marginal is not that of p_j: a grasp with no soft label still
      pulls its p towards 1/2, and one with much soft mass is pushed past its label.
    - ``"consistent"``: p_m(x_i) = m_i = p_j(x_i, +1) + p_j(x_i, -1), the marginal of p_j,
      so that R = sum_i m_i [t_i s_i - log(e^s_i + e^-s_i)] - epsilon |w|^2 with the soft
      target t_i = (p_j(x_i, +1) - p_j(x_i, -1)) / m_i: a soft-label log-likelihood
      weighted by each grasp's mass (grasps without a soft label drop out).
    - ``"weighted"``: p_m(x_i) proportional to 1 on a labeled grasp and to lambda
      (``unlabeled_weight``) on an unlabeled one, so that lambda weighs the whole unlabeled
      term, its soft labels and its log-partition, and lambda -> 0 is KLR; at lambda = 1 it is
      ``"paper"``. With ``"paper"`` lambda weighs the soft labels' mass in p_j only: as
      lambda -> 0 the log-partition still weighs every grasp at 1/n (an unlabeled one
      pulled towards p = 1/2, a labeled one at 1/n, not KLR's 1/l), so the limit is not KLR.

    ``likelihood``: as for KLR; ``"sum"`` scales the whole data term by l, which is the
    mean form at epsilon / l. It is not eq. (1)'s sum in the labeled term: a labeled grasp's
    weight in p_j is 1 / Z_j (Z_j the joint's total mass, labeled and soft: many times the
    labeled mass, ``soft_labels.csv``'s mass_ratio), so scaled by l it becomes l / Z_j, not 1.
    ``rank``: as for KLR; the landmarks are then drawn from the unlabeled rows.
    ``unlabeled_weight`` (lambda): each soft-label mass of eq. (2) times lambda before the
    joint is normalized, the soft labels' weight against the labeled term (1 as printed; the
    wider grid's axis, ``graspstudy.study.selection.wide_grid``); with ``marginal=
    "weighted"`` the weight of the whole unlabeled term.

    Parameters
    ----------
    epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter, rank, likelihood
        As for :class:`KLR`.
    n_neighbors : int, default=30
        K, the unlabeled grasps each labeled grasp gives soft labels to (eq. 2).
    marginal : {"paper", "consistent"}, default="paper"
        The empirical marginal p_m of eq. (3) (above).
    unlabeled_weight : float, default=1.0
        lambda, the soft labels' weight against the labeled term.
    """

    uses_unlabeled = True

    def __init__(
        self,
        epsilon=1e-3,
        n_neighbors=30,
        sigma_s=None,
        sigma_r=None,
        rotation="geodesic",
        solver="newton",
        tol=1e-13,
        max_iter=100,
        rank=None,
        marginal="paper",
        likelihood="mean",
        unlabeled_weight=1.0,
    ):
        self.epsilon = epsilon
        self.n_neighbors = n_neighbors
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation
        self.solver = solver
        self.tol = tol
        self.max_iter = max_iter
        self.rank = rank
        self.marginal = marginal
        self.likelihood = likelihood
        self.unlabeled_weight = unlabeled_weight

    def _check_params(self):
        super()._check_params()
        if not self.unlabeled_weight > 0:
            raise ValueError(f"unlabeled_weight must be positive, got {self.unlabeled_weight!r}")
        if not (isinstance(self.n_neighbors, (int, np.integer)) and self.n_neighbors >= 0):
            raise ValueError(
                f"n_neighbors must be a non-negative integer, got {self.n_neighbors!r}"
            )
        if self.marginal not in MARGINALS:
            raise ValueError(f"marginal must be one of {MARGINALS}, got {self.marginal!r}")

    def _fit_gram(self, gram, labeled, y, unlabeled, warm_start):
        train, c, weights = self._targets(gram, labeled, y, unlabeled)
        return self._fit(gram, train, c, warm_start, weights, len(labeled))

    def lockstep_problem(self, gram, labeled, y, unlabeled, soft_kernel=None, warm_start=None):
        """The hook of fitting many models in lockstep (:func:`graspstudy.learn.lockstep.
        fit_many`): (training rows, c, this fit's Newton iterations as a generator,
        :func:`graspstudy.learn.solvers.newton_steps`, to run beside other fits').
        ``soft_kernel(unlabeled, labeled, k)``: (the raw kernel between them, their ``k``
        nearest unlabeled rows ranked or None), from a block shared by the fits."""
        labeled, (_, y), unlabeled = self._check_gram(gram, labeled, y, unlabeled)
        K_ul = neighbours = None
        if soft_kernel is not None:
            K_ul, neighbours = soft_kernel(
                unlabeled, labeled, min(self.n_neighbors, len(unlabeled))
            )
        train, c, weights = self._targets(gram, labeled, y, unlabeled, K_ul, neighbours)
        c, weights = self._in_scale(c, weights, len(labeled))
        options = self._newton_options(gram, train, warm_start)
        return train, c, newton_steps(c, self.epsilon, weights=weights, **options)

    def lockstep_solved(self, gram, train, c, solution):
        """Take the solution of :meth:`lockstep_problem`'s iterations: the model is fitted
        on indices of ``gram``."""
        self._fit_on_indices = True
        return self._solved(gram, train, c, solution)

    def _targets(self, gram, labeled, y, unlabeled, K_ul=None, neighbours=None):
        """(training rows, c, marginal weights or None for 1/n) of eq. (3): the soft labels
        of eq. (2) from the raw kernel
        ``K_ul`` between unlabeled and labeled rows (computed unless given, with its
        ``neighbours`` ranked or not). Unlabeled first: the labeled set grows at the end,
        so that the Gram block of the next active-learning step extends this one."""
        if self.n_neighbors > len(unlabeled):
            warnings.warn(
                f"SSKLR: n_neighbors={self.n_neighbors} exceeds the "
                f"{len(unlabeled)} unlabeled grasps; each labeled grasp gives soft "
                f"labels to all {len(unlabeled)}",
                UserWarning,
                stacklevel=4,
            )
        if K_ul is None:
            points = gram.points
            K_ul = joint_kernel(
                points[unlabeled], points[labeled], gram.sigma_s, gram.sigma_r, gram.rotation
            )
        joint = soft_labels(K_ul, y, self.n_neighbors, neighbours, self.unlabeled_weight)
        self.soft_joint_ = joint
        l = len(labeled)
        c = joint[:, 1] - joint[:, 0]
        train = np.concatenate([unlabeled, labeled])
        weights = None
        if self.marginal == "consistent":
            mass = joint.sum(axis=1)
            weights = np.concatenate([mass[l:], mass[:l]])
        elif self.marginal == "weighted":
            u, lam = len(unlabeled), self.unlabeled_weight
            weights = np.r_[np.full(u, lam), np.ones(l)] / (l + lam * u)
        return train, np.concatenate([c[l:], c[:l]]), weights


class SelfTrainingKLR(_KernelLogisticRegression):
    """Self-training KLR, the semi-supervised baseline of the paper's ref. [20]: fit KLR on
    the labeled grasps, then for ``rounds`` rounds add the ``per_round`` most confident
    unlabeled grasps of each class (with their predicted labels) and refit. The final model
    is a KLR on labeled plus pseudo-labeled grasps (``pseudo_labeled_`` of them).

    Parameters
    ----------
    epsilon, sigma_s, sigma_r, rotation, solver, tol, max_iter
        As for :class:`KLR`.
    rounds : int, default=5
        The self-training rounds at most.
    per_round : int, default=10
        The most confident unlabeled grasps of each class added a round.
    """

    uses_unlabeled = True

    def __init__(
        self,
        epsilon=1e-3,
        sigma_s=None,
        sigma_r=None,
        rotation="geodesic",
        solver="newton",
        tol=1e-13,
        max_iter=100,
        rounds=5,
        per_round=10,
    ):
        self.epsilon = epsilon
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation
        self.solver = solver
        self.tol = tol
        self.max_iter = max_iter
        self.rounds = rounds
        self.per_round = per_round

    def _check_params(self):
        super()._check_params()
        for name in ("rounds", "per_round"):
            value = getattr(self, name)
            if not (isinstance(value, (int, np.integer)) and value >= 0):
                raise ValueError(f"{name} must be a non-negative integer, got {value!r}")

    def _fit_gram(self, gram, labeled, y, unlabeled, warm_start):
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
        raise ValueError(
            f"{name}: expected a 1-D array of integer indices, got {index.dtype} "
            f"of shape {index.shape}"
        )
    bad = (index < 0) | (index >= size)
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise ValueError(f"{name}: index {index[row]} at position {row} is outside 0..{size - 1}")
    return index.astype(int)


# what every fitted model of eq. (3) holds, in scikit-learn's style
_FITTED = """
    Attributes
    ----------
    classes_ : ndarray of shape (2,)
        The labels, -1 (failure) and +1 (success).
    alpha_ : ndarray or None
        The dual weights of the training grasps (None for a low-rank fit: ``weights_``).
    weights_ : ndarray
        A low-rank fit's feature-space weights v, s(x) = phi(x) . v.
    gram_ : ProjectedGram or LowRankGram
        The Gram the model was fit on.
    sigma_s_, sigma_r_ : float
        The bandwidths used.
    train_indices_ : ndarray
        The Gram indices of the training grasps, labeled and unlabeled.
    X_train_ : ndarray of shape (n, 7)
        Those grasps' rows, for predictions on new rows (a fit on rows only).
    c_ : ndarray
        The data term's coefficients of those grasps.
    objective_ : float
        The maximized objective R of eq. (3).
    duality_gap_ : float
        The solution's duality gap, its certificate of optimality.
    n_iter_ : int
        The solver's iterations.
    n_features_in_ : int
        7: a grasp row's x, y, z, qw, qx, qy, qz.
"""
KLR.__doc__ += _FITTED
SSKLR.__doc__ += (
    _FITTED
    + """    soft_joint_ : ndarray
        The soft joint p_j of eq. (2) over the training grasps.
"""
)
SelfTrainingKLR.__doc__ += (
    _FITTED
    + """    pseudo_labeled_ : int
        The unlabeled grasps added with their predicted labels.
"""
)
