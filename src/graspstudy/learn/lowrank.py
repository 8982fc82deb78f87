"""The explicit low-rank option: a Nyström factor K ~ Phi Phi' of the joint kernel, and the
(SS)KLR problem of eq. (3) solved in its r-dimensional feature space.

For unlabeled sets far beyond 4000 the projected Gram (n x n) no longer fits, and the exact
solver is cubic in n. Here r landmarks are chosen deterministically by greedy pivoted
Cholesky (each step takes the candidate with the largest residual diagonal, ties to the
lowest index); with C = k(X, landmarks) and W = k(landmarks, landmarks) = U diag(w) U',
Phi = C U diag(w)^(-1/2) over W's eigenvalues above 1e-10 w_max (W projected onto the PSD
cone, as the full Gram is). Phi Phi' is the Nyström approximation C W+^-1 C', positive
semidefinite by construction. Its error is reported: ``trace_error``, the mass sum_i
(k(x_i, x_i) - |phi_i|^2) it leaves out over the points.

With s = Phi v the problem is  max_v  c's - sum m_i log(e^s + e^-s) - epsilon |v|^2,  the
representer problem with K replaced by Phi Phi' (v = Phi' alpha); Newton on v costs n r^2
per iteration, and the MaxEnt duality gap certifies the optimum of the approximate problem.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg

from ..base.grasps import as_grasp_rows
from .kernels import PROJECTION_RTOL, joint_kernel
from .solvers import Solution, dual_objective, gradient_residual, objective

CHUNK = 4096  # kernel rows computed at a time, to bound memory


def pivoted_landmarks(points, candidates, rank, sigma_s, sigma_r, rotation) -> np.ndarray:
    """Indices (into ``points``) of ``rank`` landmarks among ``candidates`` by greedy pivoted
    Cholesky on the kernel: stops early when the residual diagonal vanishes."""
    X = points[candidates]
    residual = np.ones(len(X))  # the joint kernel has a unit diagonal
    factor = np.zeros((len(X), rank))
    chosen = []
    for k in range(min(rank, len(X))):
        p = int(np.argmax(residual))
        if residual[p] <= 1e-10:
            break
        column = joint_kernel(X, X[p : p + 1], sigma_s, sigma_r, rotation)[:, 0]
        factor[:, k] = (column - factor[:, :k] @ factor[p, :k]) / np.sqrt(residual[p])
        residual = np.maximum(residual - factor[:, k] ** 2, 0.0)
        residual[p] = 0.0
        chosen.append(p)
    return np.asarray(candidates)[chosen]


@dataclass
class LowRankGram:
    """A Nyström factor of the joint kernel over ``points``: ``features`` (N x r), rows phi_i
    with phi_i . phi_j ~ k(x_i, x_j). Used like a ProjectedGram, by index."""

    points: np.ndarray
    sigma_s: float
    sigma_r: float
    rotation: str
    landmarks: np.ndarray  # indices into points
    projection: np.ndarray  # phi(x) = k(x, landmarks) @ projection
    features: np.ndarray
    trace_error: float  # sum over points of k(x, x) - |phi(x)|^2

    @classmethod
    def compute(cls, points, sigma_s, sigma_r, rotation="geodesic", rank=200, candidates=None):
        """Landmarks among ``candidates`` (indices, default all points), then the factor of
        every point."""
        points = as_grasp_rows(points, "points")
        if not (isinstance(rank, (int, np.integer)) and rank >= 1):
            raise ValueError(f"rank must be a positive integer, got {rank!r}")
        candidates = np.arange(len(points)) if candidates is None else np.asarray(candidates)
        landmarks = pivoted_landmarks(points, candidates, int(rank), sigma_s, sigma_r, rotation)
        L = points[landmarks]
        w, U = scipy.linalg.eigh(joint_kernel(L, L, sigma_s, sigma_r, rotation), check_finite=False)
        kept = w > PROJECTION_RTOL * w[-1]
        gram = cls(
            points,
            float(sigma_s),
            float(sigma_r),
            rotation,
            landmarks,
            U[:, kept] / np.sqrt(w[kept]),
            np.empty((0, 0)),
            0.0,
        )
        gram.features = gram.features_of(points)
        gram.trace_error = float(np.maximum(1.0 - (gram.features**2).sum(axis=1), 0.0).sum())
        return gram

    def features_of(self, X) -> np.ndarray:
        """phi(x) for grasp rows ``X``, in chunks."""
        X = as_grasp_rows(X)
        L = self.points[self.landmarks]
        out = np.empty((len(X), self.projection.shape[1]))
        for start in range(0, len(X), CHUNK):
            out[start : start + CHUNK] = (
                joint_kernel(X[start : start + CHUNK], L, self.sigma_s, self.sigma_r, self.rotation)
                @ self.projection
            )
        return out

    @property
    def rank(self) -> int:
        return self.features.shape[1]

    def rows(self, index) -> np.ndarray:
        return self.features[np.asarray(index)]


def solve_low_rank(Phi, c, epsilon, v0=None, tol=1e-13, max_iter=100, weights=None) -> Solution:
    """Damped Newton on v for s = Phi v, stopping on the duality gap (relative to
    max(1, |R|)) of the problem with K = Phi Phi'. ``Solution.alpha`` holds v.
    ``weights``: the marginal m of eq. (3) (None: 1/n each)."""
    n, r = Phi.shape
    w = weights
    v = np.zeros(r)
    s = np.zeros(n)
    R = objective(c, s, 0.0, epsilon, w)
    if v0 is not None and len(v0) == r:
        s0 = Phi @ v0
        R0 = objective(c, s0, v0 @ v0, epsilon, w)
        if R0 > R:
            v, s, R = np.array(v0, dtype=float), s0, R0
    gap = np.inf
    for iteration in range(1, max_iter + 1):
        residual = gradient_residual(c, s, 0.0, epsilon, w)  # c - m tanh(s)
        Pr = Phi.T @ residual
        # grad R = Phi' (c - m tanh(s)) - 2 epsilon v;  the dual needs K v_d = Phi Phi' v_d
        gap = dual_objective(c, s, Phi @ Pr, epsilon, w) - R
        if gap <= tol * max(1.0, abs(R)):
            return Solution(v, s, R, iteration - 1, gap)
        gradient = Pr - 2 * epsilon * v
        sech = 1.0 / np.cosh(np.clip(s, -350, 350))
        scaled = Phi * (sech / np.sqrt(n) if w is None else sech * np.sqrt(w))[:, None]
        hessian = scaled.T @ scaled
        hessian[np.diag_indices(r)] += 2 * epsilon
        step = scipy.linalg.solve(hessian, gradient, assume_a="pos", check_finite=False)
        q = Phi @ step
        slope = gradient @ step
        t = 1.0
        while True:
            s_t = s + t * q
            v_t = v + t * step
            R_t = objective(c, s_t, v_t @ v_t, epsilon, w)
            if R_t >= R + 1e-4 * t * slope or t < 1e-10:
                break
            t /= 2
        v = v_t
        s = Phi @ v  # recomputed, not carried, so rounding cannot drift
        R = objective(c, s, v @ v, epsilon, w)
    warnings.warn(
        f"low-rank Newton stopped after {max_iter} iterations with duality gap {gap:.3g}",
        stacklevel=3,
    )
    return Solution(v, s, R, max_iter, gap)
