"""Query strategies (Sec. III-D): small pure functions ``(model, X_pool) -> index``."""

from __future__ import annotations

import numpy as np

from .metrics import binary_entropy


def uncertainty_sampling(model, X_pool) -> int:
    """The pool position with the largest binary entropy H(p(y|x)); ties by lower position.

    ``X_pool`` is whatever ``model.predict_proba`` takes: grasp rows, or Gram indices.
    """
    if len(X_pool) == 0:
        raise ValueError("X_pool is empty: nothing left to query")
    return most_uncertain(model.predict_proba(X_pool))


def most_uncertain(proba) -> int:
    """The row of ``proba`` (columns for -1, +1) with the largest entropy; ties by lower row."""
    return int(np.argmax(binary_entropy(proba)))


def random_sampling(rng: np.random.Generator, X_pool) -> int:
    """A pool position drawn uniformly with ``rng``."""
    if len(X_pool) == 0:
        raise ValueError("X_pool is empty: nothing left to query")
    return int(rng.integers(len(X_pool)))


def representativeness(K_pool_unlabeled) -> np.ndarray:
    """Each pool grasp's mean kernel similarity to the unlabeled pool (rows: the pool,
    columns: the unlabeled grasps), the density of information-density sampling."""
    return np.asarray(K_pool_unlabeled, dtype=float).mean(axis=1)


def information_density(proba, density, beta=1.0) -> int:
    """Settles and Craven's (2008) information density: the row with the largest entropy
    times its density to the power ``beta`` (0: uncertainty sampling); ties by lower row.
    Densities are clipped at 0 (a projected kernel can dip just below)."""
    return int(np.argmax(density_weighted_entropy(proba, density, beta)))


def density_weighted_entropy(proba, density, beta=1.0) -> np.ndarray:
    """Each row's entropy times its density to the power ``beta`` (information density's
    utility)."""
    if beta < 0:
        raise ValueError(f"beta must be >= 0, got {beta}")
    weight = np.maximum(np.asarray(density, dtype=float), 0.0) ** beta
    return binary_entropy(proba) * weight


def top_batch(utility, size) -> np.ndarray:
    """The ``size`` rows of largest ``utility``, largest first; ties by lower row (size 1:
    the argmax)."""
    utility = np.asarray(utility, dtype=float)
    if not (isinstance(size, (int, np.integer)) and 1 <= size <= len(utility)):
        raise ValueError(f"size must be an integer in 1..{len(utility)}, got {size!r}")
    return np.argsort(-utility, kind="stable")[:size]


def diverse_batch(proba, K_candidates, size, top=None) -> np.ndarray:
    """A batch of ``size`` rows that are uncertain and unlike each other: among the ``top``
    most uncertain rows (default 10 x size), the most uncertain first, then greedily the
    one farthest (kernel distance sqrt(k(x,x) + k(y,y) - 2 k(x,y))) from those chosen: a
    kernel k-center selection. ``K_candidates``: the kernel among all rows of ``proba``.
    With ``size`` 1 it is uncertainty sampling."""
    proba = np.asarray(proba)
    n = len(proba)
    if not (isinstance(size, (int, np.integer)) and 1 <= size <= n):
        raise ValueError(f"size must be an integer in 1..{n}, got {size!r}")
    top = min(n, 10 * size if top is None else top)
    order = top_batch(binary_entropy(proba), top)  # most uncertain first, ties by row
    K = np.asarray(K_candidates, dtype=float)[np.ix_(order, order)]
    diagonal = np.diag(K)
    chosen = [0]
    distance = np.sqrt(np.maximum(diagonal + diagonal[0] - 2 * K[0], 0.0))
    for _ in range(size - 1):
        distance[chosen] = -np.inf
        pick = int(np.argmax(distance))
        chosen.append(pick)
        distance = np.minimum(
            distance, np.sqrt(np.maximum(diagonal + diagonal[pick] - 2 * K[pick], 0.0))
        )
    return order[chosen]


def query_positions(strategy, size, n, proba=None, rng=None, density=None, beta=1.0, kernel=None):
    """The positions among ``n`` candidates of one round's ``size`` queries.

    ``strategy``: ``random`` (``size`` uniform draws without replacement with ``rng``, one
    after another: a round of b is b single queries), ``uncertainty`` (the most uncertain,
    top-b), ``density`` (information density with one ``density`` per candidate to the power
    ``beta``, top-b) or ``diverse`` (:func:`diverse_batch`). ``proba()`` gives the model's
    probabilities of every candidate (not asked for random queries); ``kernel(positions)``
    the kernel among those candidates (for ``diverse``)."""
    if strategy == "random":
        remaining = list(range(n))
        return [remaining.pop(random_sampling(rng, remaining)) for _ in range(size)]
    p = proba()
    if strategy == "uncertainty":
        return top_batch(binary_entropy(p), size).tolist()
    if strategy == "density":
        return top_batch(density_weighted_entropy(p, density, beta), size).tolist()
    if strategy == "diverse":
        # the k-center search looks at the 10 b most uncertain only: their kernel is enough
        top = top_batch(binary_entropy(p), min(n, 10 * size))
        return top[diverse_batch(p[top], kernel(top), size, top=len(top))].tolist()
    raise ValueError(f"unknown query strategy {strategy!r}")


class QueryPool:
    """The candidates a learner may still query, and one round's pick among them: the
    query round of the offline curves and of the on-policy loop alike.

    ``indices``: the candidates' Gram indices, in order; ``keys``: what the caller calls
    them (default the indices; a curve uses positions in its labeled set). ``density``:
    one per candidate (the density strategy's); ``kernel``: a Gram matrix on Gram indices
    (the diverse strategy's). Each round takes ``batch_size`` candidates by ``strategy``
    (:func:`query_positions`), random draws from ``rng``.
    """

    def __init__(
        self, indices, strategy, batch_size, rng, kernel=None, density=None, beta=1.0, keys=None
    ):
        self.indices = np.asarray(indices, dtype=int)
        self.keys = list(self.indices.tolist() if keys is None else keys)
        if len(self.keys) != len(self.indices):
            raise ValueError(f"{len(self.keys)} keys for {len(self.indices)} candidates")
        self.strategy, self.batch_size, self.rng = strategy, batch_size, rng
        self.kernel, self.beta = kernel, beta
        self.density = None if density is None else np.asarray(density, dtype=float)

    def __len__(self) -> int:
        return len(self.indices)

    def pick(self, proba) -> list[int]:
        """The positions among the candidates left of this round's queries; ``proba`` is
        the model's predict_proba on Gram indices (not asked for random queries)."""
        X = self.indices
        return query_positions(
            self.strategy,
            self.batch_size,
            len(X),
            proba=lambda: proba(X),
            rng=self.rng,
            density=self.density,
            beta=self.beta,
            kernel=lambda at: self.kernel[np.ix_(X[at], X[at])],
        )

    def take(self, positions) -> list:
        """Remove the candidates at ``positions`` (from :meth:`pick`); their keys, in the
        order picked."""
        chosen = [self.keys[i] for i in positions]
        keep = np.ones(len(self.indices), dtype=bool)
        keep[list(positions)] = False
        self.indices = self.indices[keep]
        self.keys = [k for k, kept in zip(self.keys, keep) if kept]
        if self.density is not None:
            self.density = self.density[keep]
        return chosen
