"""Query strategies (Sec. III-D) and beyond: small pure functions ``(model, X_pool) ->
index``, and the registry of the strategies a curve or the on-policy loop queries by
(:data:`STRATEGIES`, one :class:`StrategySpec` each: the one place a strategy is added)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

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
    """The positions among ``n`` candidates of one round's ``size`` queries by ``strategy``
    (a name of :data:`STRATEGIES`). ``proba()`` gives the model's probabilities of every
    candidate (not asked for where the strategy needs no model); ``density`` one per
    candidate, to the power ``beta``; ``kernel(positions)`` the kernel among those
    candidates."""
    return strategy_spec(strategy).pick(size, n, proba, rng, density, beta, kernel)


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


def _random(size, n, proba, rng, density, beta, kernel):
    # size uniform draws without replacement, one after another: a round of b is b queries
    remaining = list(range(n))
    return [remaining.pop(random_sampling(rng, remaining)) for _ in range(size)]


def _uncertainty(size, n, proba, rng, density, beta, kernel):
    return top_batch(binary_entropy(proba()), size).tolist()


def _density(size, n, proba, rng, density, beta, kernel):
    return top_batch(density_weighted_entropy(proba(), density, beta), size).tolist()


def _diverse(size, n, proba, rng, density, beta, kernel):
    # the k-center search looks at the 10 b most uncertain only: their kernel is enough
    p = proba()
    top = top_batch(binary_entropy(p), min(n, 10 * size))
    return top[diverse_batch(p[top], kernel(top), size, top=len(top))].tolist()


@dataclass(frozen=True)
class StrategySpec:
    """A query strategy: how it picks a round's ``size`` of ``n`` candidates
    (``pick(size, n, proba, rng, density, beta, kernel)``, as :func:`query_positions`
    passes them) and what it needs (the model's probabilities, the candidates' density, the
    kernel among them); ``single``: it runs one grasp a round (a main curve); ``batch``: it
    runs as a batch family (``{name}_b{size}``, b > 1); ``paper``: one of the paper's two."""

    name: str
    pick: Callable
    description: str
    needs_model: bool = True
    needs_density: bool = False
    needs_kernel: bool = False
    single: bool = True
    batch: bool = True
    paper: bool = False


STRATEGIES: dict[str, StrategySpec] = {}


def register_strategy(spec: StrategySpec, registry: dict | None = None) -> StrategySpec:
    """Add ``spec`` to ``registry`` (default :data:`STRATEGIES`); a name taken is refused."""
    registry = STRATEGIES if registry is None else registry
    if spec.name in registry or "_b" in spec.name:
        raise ValueError(f"a strategy {spec.name!r} is registered already or reads as a batch")
    registry[spec.name] = spec
    return spec


for _spec in (
    StrategySpec("random", _random, "uniform draws", needs_model=False, paper=True),
    StrategySpec("uncertainty", _uncertainty, "the most uncertain (top-b)", paper=True),
    # Settles and Craven (2008): uncertainty times representativeness to the power beta
    StrategySpec("density", _density, "information density", needs_density=True, batch=False),
    # a kernel k-center batch among the 10 b most uncertain: a batch only
    StrategySpec("diverse", _diverse, "diverse batch", needs_kernel=True, single=False),
):
    register_strategy(_spec)


def strategy_spec(name: str) -> StrategySpec:
    if name not in STRATEGIES:
        raise ValueError(f"unknown query strategy {name!r}")
    return STRATEGIES[name]


def strategies_where(**flags) -> tuple:
    """The names of the strategies whose spec has each of ``flags``, in registration order."""
    return tuple(
        n for n, s in STRATEGIES.items() if all(getattr(s, k) == v for k, v in flags.items())
    )


def batch_name(strategy: str, size: int) -> str:
    """A curve's strategy name: ``strategy`` one grasp a round, or a batch of ``size``."""
    return strategy if size == 1 else f"{strategy}_b{size}"


def batch_strategy(strategy: str) -> tuple[str, int]:
    """(query strategy, batch size) of a curve's strategy name (:func:`batch_name`'s):
    "uncertainty" is (the paper's) one grasp a round, "diverse_b5" a batch of 5 a round."""
    name, _, size = strategy.rpartition("_b")
    if name in STRATEGIES and STRATEGIES[name].batch and size.isdigit() and int(size) > 1:
        return name, int(size)
    if strategy not in strategies_where(single=True):
        raise ValueError(
            f"strategy must be one of {strategies_where(single=True)} or a batch strategy "
            f"({'|'.join(strategies_where(batch=True))})_b<size>, got {strategy!r}"
        )
    return strategy, 1


def strategy_pattern() -> str:
    """A regular expression of every curve strategy name (the workflow's wildcard)."""
    singles, batches = strategies_where(single=True), strategies_where(batch=True)
    return f"{'|'.join(singles)}|({'|'.join(batches)})_b\\d+"


PAPER_STRATEGIES = strategies_where(paper=True)  # random and uncertainty sampling (Sec. III-D)
ONPOLICY_ORDER = PAPER_STRATEGIES  # RS and AS, in the order of the on-policy output


def onpolicy_strategies(challenger, queries: int) -> tuple:
    """RS, AS and the on-policy ``challenger``, if any: a strategy name of
    :func:`batch_strategy` other than those two whose rounds fit ``queries`` (each failure
    raises ``ValueError`` naming ``challenger``)."""
    if challenger is None:
        return ONPOLICY_ORDER
    try:
        _, size = batch_strategy(challenger)
    except ValueError as error:
        raise ValueError(f"challenger: {error}") from None
    if queries % size:
        raise ValueError(
            f"challenger: {queries} queries (queries) are not whole rounds of {size} ({challenger})"
        )
    if challenger in ONPOLICY_ORDER:
        raise ValueError(f"challenger: {challenger} is already one of {ONPOLICY_ORDER}")
    return (*ONPOLICY_ORDER, challenger)
