"""The evaluation protocol of Sec. V-A: folds and realizations, learning curves, model selection.

A *labeled set* is a balanced set of grasps with known labels (200 in the paper), given as
``labeled`` (their row indices in a :class:`ProjectedGram`) and ``y`` (their labels).
Realizations hold *positions* into that set.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np
import pandas as pd

from .active import query_positions
from .grasps import as_labels
from .metrics import (
    balanced_error,
    brier_score,
    cross_entropy_perplexity,
    error_rate,
    perplexity,
)
from .stopping import agreement

# the study's models (learning.STUDY_MODELS)
MODEL_NAMES = (
    "klr",
    "ssklr",
    "selftraining",
    "ssklr_consistent",
    "klr_sum",
    "ssklr_sum",
    "labelspreading",
    "labelspreading_knn",
)
# scikit-learn's LabelSpreading on the joint kernel: its curves use random sampling and are
# evaluated at the summary's checkpoints only (a fit takes about 0.5 s at u = 4000, and
# random queries do not need the model in between); no nested selection
GRAPH_MODELS = ("labelspreading", "labelspreading_knn")
# models whose curves use random sampling, evaluated at the checkpoints only: LabelSpreading,
# and SSKLR with eq. (1)'s sum, whose selected epsilon / l makes each Newton solve at
# u = 4000 take seconds (every step of its 20 curves: about 20 minutes a strategy)
CHECKPOINT_MODELS = (*GRAPH_MODELS, "ssklr_sum")
CHECKPOINTS = (0, 10, 25, 50)  # samples added: the summary's columns
SPREADING_ALPHAS = (0.2, 0.5, 0.8)
# the models of eq. (3), in every reading, that the solver check solves by both solvers
# (self-training is a sequence of KLR fits)
SOLVER_CHECKED = ("klr", "ssklr", "ssklr_consistent", "klr_sum", "ssklr_sum")
STRATEGIES = ("random", "uncertainty")
# beyond the paper: information density (Settles and Craven 2008) and a diverse batch
QUERY_STRATEGIES = (*STRATEGIES, "density", "diverse")
STUDY_STRATEGIES = (*STRATEGIES, "density")  # one grasp a round
BATCH_STRATEGIES = ("random", "uncertainty", "diverse")  # the batch family's (b > 1)
RECORDINGS = ("all", "labeled", "none")  # which executed grasps get a rerun recording
PAPER_NEIGHBORS = (10, 20, 30, 50)
PAPER_EPSILONS = (1e-2, 1e-3, 1e-4)


def batch_strategy(strategy: str) -> tuple[str, int]:
    """(query strategy, batch size) of a curve's strategy name: "uncertainty" is (the
    paper's) one grasp a round, "diverse_b5" a batch of 5 a round."""
    name, _, size = strategy.rpartition("_b")
    if name and size.isdigit() and int(size) > 1 and name in BATCH_STRATEGIES:
        return name, int(size)
    if strategy not in QUERY_STRATEGIES or strategy == "diverse":
        raise ValueError(
            f"strategy must be one of {STUDY_STRATEGIES} or a batch strategy "
            f"({'|'.join(BATCH_STRATEGIES)})_b<size>, got {strategy!r}"
        )
    return strategy, 1


@dataclass(frozen=True)
class Realization:
    """One of the n_folds x n_train_sets training sets, with its validation fold and pool."""

    number: int
    fold: int
    validation: np.ndarray
    initial: np.ndarray
    pool: np.ndarray


def choose_dataset(ids, success, per_class=100, n_unlabeled=4000, seed=0, record="labeled") -> dict:
    """The study's data per object (Sec. V-A): a balanced labeled set (``per_class``
    successes and as many failures, drawn with ``seed``), an unlabeled set of
    ``n_unlabeled`` other hypotheses, the rest as a test set, and the ids to record
    (``record``: all, labeled or none). Ids are sorted."""
    if record not in RECORDINGS:
        raise ValueError(f"record must be one of {RECORDINGS}, got {record!r}")
    ids = np.asarray(ids)
    success = np.asarray(success, dtype=bool)
    positives, negatives = ids[success], ids[~success]
    if min(len(positives), len(negatives)) < per_class:
        raise ValueError(
            f"a balanced labeled set needs {per_class} successes and {per_class} "
            f"failures; the labels have {len(positives)} and {len(negatives)}"
        )
    rng = np.random.default_rng(seed)
    labeled = np.sort(
        np.concatenate(
            [
                rng.choice(positives, per_class, replace=False),
                rng.choice(negatives, per_class, replace=False),
            ]
        )
    )
    others = np.setdiff1d(ids, labeled)
    if len(others) < n_unlabeled:
        raise ValueError(
            f"{n_unlabeled} unlabeled hypotheses asked for, only {len(others)} "
            "remain beside the labeled set"
        )
    unlabeled = np.sort(rng.choice(others, n_unlabeled, replace=False))
    return {
        "labeled": labeled.tolist(),
        "labels": np.where(np.isin(labeled, positives), 1, -1).tolist(),
        "unlabeled": unlabeled.tolist(),
        "test": np.setdiff1d(others, unlabeled).tolist(),
        "recorded": {"all": ids.tolist(), "labeled": labeled.tolist(), "none": []}[record],
    }


def realization_jobs(total: int, per_job: int) -> int:
    """How many jobs run ``total`` realizations, ``per_job`` each (the last may hold fewer)."""
    return -(-total // per_job)


def realization_numbers(total: int, part: int | None = None, per_job: int | None = None):
    """The realizations of job ``part`` when each job runs ``per_job`` of ``total``; all of
    them when ``part`` is None."""
    if part is None:
        return range(total)
    if per_job is None or per_job < 1:
        raise ValueError(f"per_job must be a positive integer, got {per_job!r}")
    jobs = realization_jobs(total, per_job)
    if not 0 <= part < jobs:
        raise ValueError(
            f"part {part} is outside 0..{jobs - 1} ({total} realizations, {per_job} per job)"
        )
    return range(part * per_job, min((part + 1) * per_job, total))


def make_realizations(y, n_folds=4, n_train_sets=5, n_initial=10, seed=0) -> list[Realization]:
    """Balanced, non-overlapping validation folds; from the rest of each fold, ``n_train_sets``
    random balanced initial training sets of ``n_initial``; the remainder is the pool.

    Deterministic for a given ``seed``; realization ``f * n_train_sets + t`` is set t of fold f.
    """
    y = as_labels(y, len(np.asarray(y)), "y")
    positives, negatives = np.flatnonzero(y == 1), np.flatnonzero(y == -1)
    for name, value in (
        ("n_folds", n_folds),
        ("n_train_sets", n_train_sets),
        ("n_initial", n_initial),
    ):
        if not (isinstance(value, (int, np.integer)) and value >= 1):
            raise ValueError(f"{name} must be a positive integer, got {value!r}")
    if n_folds < 2:
        raise ValueError(f"n_folds must be at least 2, got {n_folds}")
    if len(positives) != len(negatives):
        raise ValueError(
            f"the labeled set must be balanced: {len(positives)} successes, "
            f"{len(negatives)} failures"
        )
    if len(positives) % n_folds:
        raise ValueError(f"n_folds={n_folds} does not divide the {len(positives)} grasps per class")
    per_class_train = len(positives) - len(positives) // n_folds
    if n_initial % 2 or n_initial // 2 >= per_class_train:
        raise ValueError(
            f"n_initial={n_initial} must be even and leave a pool "
            f"(at most {2 * per_class_train - 2})"
        )
    rng = np.random.default_rng(seed)
    folds_pos = np.array_split(rng.permutation(positives), n_folds)
    folds_neg = np.array_split(rng.permutation(negatives), n_folds)
    realizations = []
    for fold in range(n_folds):
        validation = np.sort(np.concatenate([folds_pos[fold], folds_neg[fold]]))
        rest_pos = np.sort(np.concatenate([p for f, p in enumerate(folds_pos) if f != fold]))
        rest_neg = np.sort(np.concatenate([p for f, p in enumerate(folds_neg) if f != fold]))
        for _ in range(n_train_sets):
            initial = np.sort(
                np.concatenate(
                    [
                        rng.choice(rest_pos, n_initial // 2, replace=False),
                        rng.choice(rest_neg, n_initial // 2, replace=False),
                    ]
                )
            )
            pool = np.setdiff1d(np.concatenate([rest_pos, rest_neg]), initial)
            realizations.append(Realization(len(realizations), fold, validation, initial, pool))
    return realizations


def _scores(prefix, proba, y) -> dict:
    return {
        f"{prefix}error": error_rate(y, proba),
        f"{prefix}perplexity": perplexity(proba),
        f"{prefix}cross_entropy_perplexity": cross_entropy_perplexity(y, proba),
        f"{prefix}balanced_error": balanced_error(y, proba),
        f"{prefix}brier": brier_score(y, proba),
    }


class Curve:
    """One learning curve in progress: its training set, pool, random stream and rows.

    ``proba(indices)`` (the current model's ``predict_proba`` on Gram indices) is passed to
    :meth:`query` and :meth:`record`, so that the model may be fit alone or with others.
    Each query adds ``batch_size`` grasps (one round, one robot session): ``random``,
    ``uncertainty`` (the most uncertain: top-b), ``density`` (information density with one
    ``density`` per labeled grasp to the power ``beta``, top-b) or ``diverse`` (a kernel
    k-center batch among the most uncertain, :func:`active.diverse_batch`, on ``kernel``).
    ``kernel`` (a Gram matrix on Gram indices) also gives each row ``queried_kernel``: the
    largest kernel value of a queried grasp to the training set it was picked against (mean
    over the batch), and ``pool_kernel``: the median of the same over the pool then.
    ``stop`` (Gram indices of a fixed stop set of unlabeled grasps) gives each row
    ``stop_kappa``: Cohen's kappa between this model's labels of the stop set and the
    previous row's (:mod:`graspstudy.stopping`).
    """

    def __init__(
        self,
        labeled,
        y,
        realization,
        strategy,
        n_added,
        seed,
        test=None,
        density=None,
        beta=1.0,
        batch_size=1,
        kernel=None,
        stop=None,
    ):
        if strategy not in QUERY_STRATEGIES:
            raise ValueError(f"strategy must be one of {QUERY_STRATEGIES}, got {strategy!r}")
        if strategy == "density" and (density is None or len(density) != len(labeled)):
            raise ValueError("the density strategy needs one density per labeled grasp")
        if strategy == "diverse" and kernel is None:
            raise ValueError("the diverse strategy needs the kernel matrix")
        if not (isinstance(batch_size, (int, np.integer)) and batch_size >= 1):
            raise ValueError(f"batch_size must be a positive integer, got {batch_size!r}")
        if n_added % batch_size:
            raise ValueError(f"n_added={n_added} is not a whole number of batches of {batch_size}")
        self.density = None if density is None else np.asarray(density, dtype=float)
        self.beta, self.batch_size = beta, batch_size
        self.kernel, self.stop = kernel, None if stop is None else np.asarray(stop)
        self.labeled = np.asarray(labeled)
        self.y = as_labels(y, len(self.labeled), "y")
        if n_added > len(realization.pool):
            raise ValueError(f"n_added={n_added} exceeds the pool of {len(realization.pool)}")
        self.realization, self.strategy, self.test = realization, strategy, test
        self.rng = np.random.default_rng([seed, realization.number])
        self.train = list(realization.initial)
        self.pool = list(realization.pool)
        self.queried, self.queried_kernel, self.pool_kernel = -1, np.nan, np.nan
        self.rows = []
        self.test_proba = {}  # step -> success probabilities on the test set, at CHECKPOINTS
        self.train_share = {}  # step -> the training set's share of successes there
        self._stop_labels = None

    @property
    def training_set(self):
        """(Gram indices, labels) of the current training set."""
        return self.labeled[self.train], self.y[self.train]

    def query(self, proba) -> None:
        """Move the strategy's picks (one batch) from the pool to the training set."""
        X_pool = self.labeled[self.pool]
        positions = query_positions(
            self.strategy,
            self.batch_size,
            len(X_pool),
            proba=lambda: proba(X_pool),
            rng=self.rng,
            density=None if self.density is None else self.density[self.pool],
            beta=self.beta,
            kernel=lambda at: self.kernel[np.ix_(X_pool[at], X_pool[at])],
        )
        chosen = [self.pool[i] for i in positions]
        if self.kernel is not None:
            nearest = self.kernel[np.ix_(X_pool, self.labeled[self.train])]
            nearest = dict(zip(self.pool, nearest.max(axis=1)))
            self.queried_kernel = float(np.mean([nearest[g] for g in chosen]))
            self.pool_kernel = float(np.median(list(nearest.values())))
        taken = set(chosen)
        self.pool = [g for g in self.pool if g not in taken]
        self.train.extend(chosen)
        self.queried = int(self.labeled[chosen[0]])

    def record(self, step, proba) -> None:
        """The row of ``step``: validation (and test) error and perplexities."""
        realization = self.realization
        row = {
            "realization": realization.number,
            "fold": realization.fold,
            "step": step,
            "round": step // self.batch_size,
            "n_labeled": len(self.train),
            "queried": self.queried,
        }
        if self.kernel is not None:
            row["queried_kernel"] = self.queried_kernel
            row["pool_kernel"] = self.pool_kernel
        validation = realization.validation
        row.update(_scores("", proba(self.labeled[validation]), self.y[validation]))
        if self.test is not None:
            p_test = proba(self.test[0])
            row.update(_scores("test_", p_test, self.test[1]))
            if step in CHECKPOINTS:
                self.test_proba[step] = np.asarray(p_test)[:, 1]
                self.train_share[step] = float(np.mean(self.y[self.train] == 1))
        if self.stop is not None:
            labels = np.where(proba(self.stop)[:, 1] > 0.5, 1, -1)
            row["stop_kappa"] = (
                np.nan if self._stop_labels is None else agreement(self._stop_labels, labels)
            )
            self._stop_labels = labels
        self.rows.append(row)

    def table(self) -> pd.DataFrame:
        return pd.DataFrame(self.rows)

    def predictions(self) -> pd.DataFrame:
        """The model's success probability for each test grasp at each checkpoint reached:
        realization, step, test (the row of the test set), proba, and the training set's
        share of successes then (train_share, the prior the model learnt)."""
        frames = [
            pd.DataFrame(
                {
                    "realization": self.realization.number,
                    "step": step,
                    "test": np.arange(len(p)),
                    "proba": p.astype(np.float32),
                    "train_share": self.train_share[step],
                }
            )
            for step, p in self.test_proba.items()
        ]
        return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()


def learning_curve(
    model,
    gram,
    labeled,
    y,
    realization: Realization,
    strategy="uncertainty",
    n_added=50,
    unlabeled=(),
    seed=0,
    test=None,
    warm_start=True,
    on_step=None,
    record_steps=None,
    predictions=None,
    density=None,
    beta=1.0,
    batch_size=1,
    kernel=None,
    stop=None,
) -> pd.DataFrame:
    """Grow the training set one query (of ``batch_size`` grasps) at a time from the
    realization's pool, refitting after each.

    ``model``: an unfitted model (refit in place); ``unlabeled``: Gram indices of the
    unlabeled set (models without unlabeled data ignore it).
    One row per step 0..n_added: realization, fold, step, n_labeled, queried (the Gram index
    of the grasp added at that step, -1 at step 0), and the validation error, perplexity,
    cross-entropy perplexity, balanced error and Brier score; ``test=(indices, labels)``
    adds the same on a test set (``test_`` columns).
    ``on_step(step, model)`` is called after each fit (for progress or recording).
    ``record_steps``: fit and record at these steps only (random sampling, whose queries do
    not ask the model); None: every step. ``predictions``: a list that receives the test
    predictions at the checkpoints (:meth:`Curve.predictions`). ``strategy="density"``:
    information density with ``density`` (one per labeled grasp, e.g.
    ``active.representativeness`` of its kernel to the unlabeled set) to the power ``beta``;
    ``kernel``, ``stop``: see :class:`Curve` (rows at every ``batch_size`` added, with their
    ``round``).
    """
    if record_steps is not None and strategy != "random":
        raise ValueError("record_steps needs random sampling: other queries ask the model")
    curve = Curve(
        labeled,
        y,
        realization,
        strategy,
        n_added,
        seed,
        test,
        density,
        beta,
        batch_size,
        kernel,
        stop,
    )
    previous = None
    for step in range(0, n_added + 1, batch_size):
        if step:
            curve.query(model.predict_proba)
        if record_steps is not None and step not in record_steps:
            continue
        model.fit_indices(
            gram, *curve.training_set, unlabeled, warm_start=previous if warm_start else None
        )
        previous = model
        curve.record(step, model.predict_proba)
        if on_step is not None:
            on_step(step, model)
    if predictions is not None:
        predictions.append(curve.predictions())
    return curve.table()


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


def select_model(make_model, grid, gram, labeled, y, realizations, unlabeled=(), shared=None):
    """The paper's selection: fit each grid point on every realization's initial set and
    pick the lowest validation error averaged over realizations (ties: first in the grid).

    ``make_model(**params)`` builds an unfitted model. ``shared``: the
    :class:`graspstudy.batch.SharedUnlabeled` of ``gram`` and ``unlabeled``, to fit the
    realizations of a grid point in lockstep. Returns (best params, table).
    """
    errors = grid_errors(make_model, grid, gram, labeled, y, realizations, unlabeled, shared)
    return _best(grid, errors)


def grid_errors(make_model, grid, gram, labeled, y, realizations, unlabeled=(), shared=None):
    """(grid points x realizations): the validation error of each grid point fit on each
    realization's initial set (see :func:`select_model`)."""
    labeled = np.asarray(labeled)
    y = as_labels(y, len(labeled), "y")
    errors = np.zeros((len(grid), len(realizations)))
    # each fit warm-starts from the previous one of its realization with the same soft
    # labels (the grid orders epsilon from large to small within them): the same certified
    # optimum, found in fewer iterations
    previous, previous_labels = [None] * len(realizations), None
    for i, params in enumerate(grid):
        soft = {k: v for k, v in params.items() if k != "epsilon"}
        warm = previous if soft == previous_labels else [None] * len(realizations)
        models = [make_model(**params) for _ in realizations]
        sets = [(labeled[r.initial], y[r.initial]) for r in realizations]
        if shared is not None and _in_lockstep(models[0], unlabeled):
            from .batch import fit_many

            fit_many(models, shared, sets, warm)
            from .batch import proba_functions

            for j, (r, proba) in enumerate(zip(realizations, proba_functions(shared, models))):
                errors[i, j] = error_rate(y[r.validation], proba(labeled[r.validation]))
        else:
            for j, (model, (train, labels), r) in enumerate(zip(models, sets, realizations)):
                model.fit_indices(gram, train, labels, unlabeled, warm_start=warm[j])
                val = r.validation
                errors[i, j] = error_rate(y[val], model.predict_proba(labeled[val]))
        previous, previous_labels = models, soft
    return errors


def _best(grid, errors):
    """(the grid point with the lowest mean error, first on ties; the table)."""
    rows = [
        {**params, "mean_error": float(errors[i].mean()), "std_error": float(errors[i].std())}
        for i, params in enumerate(grid)
    ]
    table = pd.DataFrame(rows)
    best = grid[int(np.argmin(table["mean_error"].to_numpy()))]
    return dict(best), table


def _in_lockstep(model, unlabeled) -> bool:
    from .batch import batchable

    return batchable(model, unlabeled)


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
) -> dict[int, dict]:
    """The honest selection: for each outer fold, choose by the same protocol run inside the
    other folds only (n_folds - 1 inner folds), so the outer validation fold is never seen.

    Returns {fold: params}.
    """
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
    errors = grid_errors(make_model, grid, gram, labeled, y, inner, unlabeled, shared)
    folds = np.array(folds)
    return {fold: _best(grid, errors[:, folds == fold])[0] for fold in range(n_folds)}
