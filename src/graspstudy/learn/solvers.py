"""Solvers for the (SS)KLR problem of eq. (3) in representer form.

Maximize over alpha::

    R(alpha) = c's - sum_i m_i log(exp(s_i) + exp(-s_i)) - epsilon alpha' K alpha,  s = K alpha

with K positive semidefinite (n x n), c_i = p_j(x_i, +1) - p_j(x_i, -1) and m_i = p_m(x_i)
the empirical marginal: m_i = 1/n unless ``weights`` gives another (non-negative) m. R is
concave and its maximizer is the fixed point alpha = (c - m tanh(s)) / (2 epsilon).

Both solvers return a :class:`Solution`; ``newton`` also certifies its answer with the
duality gap of the MaxEnt dual (Sec. III-B), ``D(mu) - R(alpha) >= R* - R(alpha)``.
"""

from __future__ import annotations

import hashlib
import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg
import scipy.sparse.linalg
from scipy.special import expit, xlogy

from ..base.names import SOLVERS

# Above this size the Newton system is solved by preconditioned conjugate gradients.
DIRECT_SIZE = 1200


@dataclass
class Solution:
    alpha: np.ndarray
    s: np.ndarray
    objective: float
    iterations: int
    gap: float = float("nan")


def log2cosh(s):
    """log(exp(s) + exp(-s)), stable for large |s|."""
    return np.logaddexp(s, -s)


def _marginal_sum(values, weights):
    """sum_i m_i values_i: the mean for the uniform marginal (``weights`` None)."""
    return values.mean() if weights is None else weights @ values


def _marginal_times(values, weights):
    """m_i values_i for each i."""
    return values / len(values) if weights is None else weights * values


def objective(c, s, alpha_K_alpha, epsilon, weights=None) -> float:
    """R of eq. (3) from the scores s = K alpha and the penalty alpha' K alpha."""
    return float(c @ s - _marginal_sum(log2cosh(s), weights) - epsilon * alpha_K_alpha)


def dual_objective(c, s, Kv, epsilon, weights=None) -> float:
    """The MaxEnt dual at mu = tanh(s): an upper bound on max R.

    ``Kv`` is K (c - m mu). The dual is sum m_i g*(mu_i) + v'Kv / (4 epsilon) with
    g*(mu) = p log p + (1 - p) log(1 - p), p = (1 + mu)/2, the negative binary entropy.
    """
    p, q = expit(2 * s), expit(-2 * s)
    v = c - _marginal_times(p - q, weights)
    entropy = _marginal_sum(xlogy(p, p) + xlogy(q, q), weights)
    return float(entropy + v @ Kv / (4 * epsilon))


def gradient_residual(c, s, alpha, epsilon, weights=None):
    """r with grad R = K r: zero exactly at the fixed point."""
    return c - _marginal_times(np.tanh(s), weights) - 2 * epsilon * alpha


class _NewtonSystem:
    """Solves (a I + S K S) w = b, a = 2 epsilon n, S = diag(sqrt(n m) sech s): the Newton
    step's core (S = diag(sech s) for the uniform marginal m = 1/n, ``weights`` None).

    Directly (Cholesky of the dense block ``K``) for small systems, else by preconditioned
    conjugate gradients whose products with K are requested from the caller (see
    :func:`newton_steps`): ``("single", v)`` asks for K v in single precision.
    """

    def __init__(self, K, s, a, head, weights=None):
        self.a = a
        self.S = 1.0 / np.cosh(np.clip(s, -350, 350))
        if weights is not None:
            self.S *= np.sqrt(len(s) * weights)
        n = len(s)
        if K is not None:
            M = (self.S[:, None] * K) * self.S[None, :]
            M[np.diag_indices(n)] += a
            self.factor = scipy.linalg.cho_factor(M, lower=True, check_finite=False)
            return
        self.factor = None
        values, vectors = head
        # Eigenpairs above a dominate the spectrum; the rest is within a of zero, so
        # a I + S (head part) S leaves the preconditioned system with condition <= 2.
        keep = values > a
        if not keep.any():  # the whole spectrum is within a of zero: a I alone is close
            keep[:1] = True
        if not keep.all():  # (all kept, the usual case: no copy of the vectors)
            values, vectors = values[keep], vectors[:, keep]
        # column-major: the products with Y sum in that order (another layout rounds apart)
        self.Y = np.multiply(self.S[:, None], vectors, order="F")
        inner = np.diag(a / values) + self.Y.T @ self.Y
        self.inner = scipy.linalg.cho_factor(inner, lower=True, check_finite=False)

    def _matvec(self, x):
        # in single precision: these products only steer the Newton direction (the line
        # search and the stopping gap use K itself), and on large K they are memory-bound
        v = (self.S * x).astype(np.float32)
        v[np.abs(v) < 1e-30] = 0  # no subnormals: they make single precision crawl
        Kv = yield "single", v
        return self.a * x + self.S * Kv

    def _precondition(self, x):
        # Woodbury: (a I + Y Y')^-1 with Y = S V_head W_head^(1/2) folded into `inner`.
        return (x - self.Y @ scipy.linalg.cho_solve(self.inner, self.Y.T @ x)) / self.a

    def solve(self, b, rtol, maxiter=200):
        """w with (a I + S K S) w = b (a generator: ``yield from``); conjugate gradients stop
        when |residual| < rtol |b|, as scipy.sparse.linalg.cg does."""
        if self.factor is not None:
            return scipy.linalg.cho_solve(self.factor, b, check_finite=False)
        b_norm = np.linalg.norm(b)
        if b_norm == 0:
            return b
        atol = rtol * b_norm
        x = np.zeros(len(b))
        r = b.copy()
        rho_prev, p = None, None
        for iteration in range(maxiter):
            if np.linalg.norm(r) < atol:
                break
            z = self._precondition(r)
            rho = np.dot(r, z)
            if iteration:
                p *= rho / rho_prev
                p += z
            else:
                p = z.copy()
            q = yield from self._matvec(p)
            step = rho / np.dot(p, q)
            x += step * p
            r -= step * q
            rho_prev = rho
        return x


def newton_steps(c, epsilon, K=None, head=None, alpha0=None, tol=1e-13, max_iter=100, weights=None):
    """Damped Newton on R as a generator: it yields ``(precision, x)`` for each product
    K x it needs (``"double"``, or ``"single"`` inside conjugate gradients) and is sent the
    product back; it returns the :class:`Solution`. Drive one with :func:`solve_newton`, or
    many in lockstep with :func:`solve_newton_many`, so that their products share one pass
    over a common block of K.

    ``K``: the dense matrix, needed only for direct Newton systems (n <= ``DIRECT_SIZE`` or
    no ``head``); otherwise the systems are solved by conjugate gradients. ``weights``: the
    marginal m (None: 1/n each).
    """
    m = weights
    n = len(c)
    a = 2 * epsilon * n
    direct = n <= DIRECT_SIZE or head is None
    alpha = np.zeros(n)
    s = np.zeros(n)
    R = objective(c, s, 0.0, epsilon, m)
    if alpha0 is not None:  # keep the warm start only where it beats the origin
        s0 = yield "double", alpha0
        R0 = objective(c, s0, alpha0 @ s0, epsilon, m)
        if R0 > R:
            alpha, s, R = np.array(alpha0, dtype=float), s0, R0
    gap = np.inf
    exact = True  # whether s and R were computed from alpha (not updated along the steps)
    for iteration in range(1, max_iter + 1):
        r = gradient_residual(c, s, alpha, epsilon, m)
        Kr = yield "double", r
        gap = dual_objective(c, s, Kr + 2 * epsilon * s, epsilon, m) - R
        if gap <= tol * max(1.0, abs(R)):
            if exact:
                return Solution(alpha, s, R, iteration - 1, gap)
            # certify on s = K alpha itself, so that rounding along the steps cannot count
            s = yield "double", alpha
            R = objective(c, s, alpha @ s, epsilon, m)
            exact = True
            r = gradient_residual(c, s, alpha, epsilon, m)
            Kr = yield "double", r
            gap = dual_objective(c, s, Kr + 2 * epsilon * s, epsilon, m) - R
            if gap <= tol * max(1.0, abs(R)):
                return Solution(alpha, s, R, iteration - 1, gap)
        system = _NewtonSystem(K if direct else None, s, a, head, m)
        w = yield from system.solve(system.S * Kr, rtol=min(1e-3, max(1e-10, gap)))
        step = (r - system.S * w) / (2 * epsilon)
        q = yield "double", step
        slope = r @ q
        if slope <= 0:  # inexact direction not ascending: fall back to the preconditioned gradient
            step, q = r / (2 * epsilon), Kr / (2 * epsilon)
            slope = r @ q
        t = 1.0
        while True:
            s_t = s + t * q
            penalty = alpha @ s + 2 * t * (step @ s) + t * t * (step @ q)
            R_t = objective(c, s_t, penalty, epsilon, m)
            if R_t >= R + 1e-4 * t * slope or t < 1e-10:
                break
            t /= 2
        alpha = alpha + t * step
        s, R, exact = s_t, R_t, False  # s + t K step: one product with K per step
    warnings.warn(
        f"Newton stopped after {max_iter} iterations with duality gap {gap:.3g}", stacklevel=4
    )
    return Solution(alpha, s, R, max_iter, gap)


def solve_newton(
    K, c, epsilon, alpha0=None, head=None, tol=1e-13, max_iter=100, K_single=None, weights=None
) -> Solution:
    """Damped Newton on R, stopping when the duality gap is below ``tol * max(1, |R|)``.

    The default is tight because at small epsilon R is flat along some directions: a gap of
    4e-10 still left p(success) 1.4e-4 away from the optimum on a paddle realization, one
    iteration more (gap 1e-14) brought it within 4e-5 of Clarabel's solution.

    ``head`` = (values, vectors): the largest eigenpairs of a PSD matrix whose principal
    block K is (for example the object's projected Gram restricted to these rows); it only
    preconditions the linear algebra, the answer is exact either way. ``alpha0`` warm-starts.
    ``K_single``: K in single precision, if the caller has it (used inside CG only).
    ``weights``: the marginal m of eq. (3) (None: 1/n each).
    """
    if K_single is None and len(c) > DIRECT_SIZE and head is not None:
        K_single = K.astype(np.float32)
    products = {"double": K, "single": K_single}
    steps = newton_steps(c, epsilon, K, head, alpha0, tol, max_iter, weights)
    request = next(steps)
    while True:
        precision, x = request
        try:
            request = steps.send(products[precision] @ x)
        except StopIteration as done:
            return done.value


def solve_newton_many(problems, products) -> list[Solution]:
    """Run several :func:`newton_steps` generators in lockstep: each round, the pending
    requests of one precision go to ``products(precision, [(problem, x), ...])`` together,
    which returns their products in order (for example one matrix-matrix product over the
    block of K the problems share). Returns the solutions in the order of ``problems``."""
    solutions = [None] * len(problems)
    pending = {i: next(steps) for i, steps in enumerate(problems)}
    while pending:
        # the cheap single-precision products first: problems waiting for a double one
        # wait until every problem does, so that one pass over K serves them all
        waiting = {kind for kind, _ in pending.values()}
        precision = "single" if "single" in waiting else "double"
        requests = [(i, x) for i, (kind, x) in pending.items() if kind == precision]
        for (i, _), product in zip(requests, products(precision, requests)):
            try:
                pending[i] = problems[i].send(product)
            except StopIteration as done:
                solutions[i] = done.value
                del pending[i]
    return solutions


def psd_factor(K):
    """(V, sqrt W) over the eigenvalues that count as nonzero: K = L L' with L = V diag(sqrt W)."""
    W, V = scipy.linalg.eigh(K, check_finite=False)
    kept = W > 1e-10 * max(W[-1], 1e-300)
    return V[:, kept], np.sqrt(W[kept])


class ClarabelProblem:
    """Eq. (3) in cvxpy with the factored kernel (s = L z, penalty |z|^2), solved by Clarabel.

    The plain form ``quad_form(alpha, K)`` fails on numerically singular Gram matrices, so
    K = L L' is factored once per Gram block. The problem is canonicalized once per block,
    with c and epsilon as parameters (cvxpy's DPP): re-solving it for another soft labeling
    or regularization (the model-selection grid) skips canonicalization. L is a constant:
    as a parameter, cvxpy's canonicalization grows with its n x rank entries.
    """

    _cache: dict = {}
    threads = 0  # Clarabel's threads (0: all cores); the benchmark sets 1
    verbose = False  # Clarabel's per-iteration log, for long solves
    # Interior-point iterations at most. Large problems (u = 4000) stall at a relative gap of
    # about 3e-7, short of the 1e-9 asked for: the answer is then kept, with a warning, and
    # judged by its agreement with the certified Newton solution.
    max_iter = 60

    def __init__(self, K, weighted=False):
        import cvxpy as cp

        n = len(K)
        self.V, self.root_w = psd_factor(K)
        self.c = cp.Parameter(n)
        self.epsilon = cp.Parameter(nonneg=True)
        self.weights = cp.Parameter(n, nonneg=True) if weighted else None
        self.s = cp.Variable(n)
        self.z = cp.Variable(len(self.root_w))
        # log(e^s + e^-s) = logistic(2 s) - s
        log_partition = cp.logistic(2 * self.s) - self.s
        if weighted:
            fit = self.c @ self.s - self.weights @ log_partition
        else:
            fit = self.c @ self.s - cp.sum(log_partition) / n
        self.problem = cp.Problem(
            cp.Maximize(fit - self.epsilon * cp.sum_squares(self.z)),
            [self.s == (self.V * self.root_w) @ self.z],
        )

    @classmethod
    def for_matrix(cls, K, weighted=False) -> ClarabelProblem:
        key = (K.shape, hashlib.sha1(np.ascontiguousarray(K).data).hexdigest(), weighted)
        if key not in cls._cache:
            cls._cache.clear()  # one block at a time: each holds a dense factor of K
            cls._cache[key] = cls(K, weighted)
        return cls._cache[key]

    def solve(self, c, epsilon, weights=None):
        self.c.value, self.epsilon.value = c, epsilon
        if self.weights is not None:
            self.weights.value = weights
        # faer's supernodal LDL: the KKT system holds the dense factor L, where it is
        # several times faster than the default QDLDL (benchmarks/bench_solvers.py).
        self.problem.solve(
            solver="CLARABEL",
            tol_gap_abs=1e-9,
            tol_gap_rel=1e-9,
            tol_feas=1e-9,
            max_iter=self.max_iter,
            direct_solve_method="faer",
            max_threads=self.threads,
            verbose=self.verbose,
        )
        status = self.problem.status
        if status not in ("optimal", "optimal_inaccurate", "user_limit") or self.s.value is None:
            raise RuntimeError(f"Clarabel did not solve the (SS)KLR problem: status {status}")
        if status != "optimal":
            warnings.warn(
                f"Clarabel stopped with status {status}: the solution may be inaccurate",
                stacklevel=3,
            )
        return self.s.value, self.z.value, self.problem.solver_stats.num_iters


CLARABEL_RESCALES = 3  # scales tried: scale, 10 scale, 100 scale


def solve_clarabel(K, c, epsilon, weights=None, scale=1.0) -> Solution:
    """Eq. (3) by cvxpy/Clarabel. ``scale``: the interior-point method solves R / scale,
    which has the same maximizer; the objective returned is R itself. Where Clarabel stops
    short (InsufficientProgress: met on eq. (1)'s summed form, whose data term is l times
    the mean form's, at l = 10, u = 500, epsilon = 1e-4), R / (10 scale) and R / (100 scale)
    are tried before giving up; the solver check judges the answer against Newton's."""
    from cvxpy.error import SolverError

    for attempt in range(CLARABEL_RESCALES):
        t = scale * 10.0**attempt
        try:
            if t == 1.0:
                problem = ClarabelProblem.for_matrix(K, weighted=weights is not None)
                s, z, iterations = problem.solve(c, epsilon, weights)
            else:  # every term of R / t: the marginal too (1/n each when not given)
                marginal = np.full(len(c), 1.0 / len(c)) if weights is None else weights
                problem = ClarabelProblem.for_matrix(K, weighted=True)
                s, z, iterations = problem.solve(c / t, epsilon / t, marginal / t)
            break
        except (SolverError, RuntimeError):
            if attempt == CLARABEL_RESCALES - 1:
                raise
            warnings.warn(f"Clarabel did not solve R / {t:g}; trying R / {10 * t:g}", stacklevel=2)
    # alpha = V W^(-1/2) z reproduces the solver's s = K alpha and penalty |z|^2 exactly.
    alpha = problem.V @ (z / problem.root_w)
    return Solution(alpha, K @ alpha, objective(c, s, z @ z, epsilon, weights), iterations)


def solve(K, c, epsilon, solver="newton", weights=None, **options) -> Solution:
    """Maximize R of eq. (3) by ``solver``; ``weights``: the marginal m (None: 1/n each)."""
    if solver == "newton":
        return solve_newton(K, c, epsilon, weights=weights, **options)
    if solver == "clarabel":
        return solve_clarabel(K, c, epsilon, weights, **options)
    raise ValueError(f"solver must be one of {SOLVERS}, got {solver!r}")
