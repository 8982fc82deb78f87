"""Learning curves (Sec. V-B): a training set grown one query round at a time from a
realization's pool, the model refit after each round and scored on the validation fold
(and the test set). One loop grows many curves at once, their models fit in lockstep
where they share an unlabeled set (:mod:`graspstudy.learn.lockstep`), else one by one."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.grasps import as_labels
from ..base.names import CHECKPOINTS
from ..learn.lockstep import fit_all, fit_groups, predictors
from ..learn.metrics import scores
from ..learn.query import QueryPool, strategy_spec
from ..learn.stopping import agreement
from .dataset import Realization


class Curve:
    """One learning curve in progress: its training set, pool, random stream and rows.

    ``proba(indices)`` (the current model's ``predict_proba`` on Gram indices) is passed to
    :meth:`query` and :meth:`record`, so that the model may be fit alone or with others.
    Each query adds ``batch_size`` grasps (one round, one robot session): ``random``,
    ``uncertainty`` (the most uncertain: top-b), ``density`` (information density with one
    ``density`` per labeled grasp to the power ``beta``, top-b) or ``diverse`` (a kernel
    k-center batch among the most uncertain, :func:`graspstudy.learn.query.diverse_batch`,
    on ``kernel``).
    ``kernel`` (a Gram matrix on Gram indices) also gives each row ``queried_kernel``: the
    largest kernel value of a queried grasp to the training set it was picked against (mean
    over the batch), and ``pool_kernel``: the median of the same over the pool then.
    ``stop`` (Gram indices of a fixed stop set of unlabeled grasps) gives each row
    ``stop_kappa``: Cohen's kappa between this model's labels of the stop set and the
    previous row's (:mod:`graspstudy.learn.stopping`).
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
        spec = strategy_spec(strategy)
        if spec.needs_density and (density is None or len(density) != len(labeled)):
            raise ValueError(f"the {strategy} strategy needs one density per labeled grasp")
        if spec.needs_kernel and kernel is None:
            raise ValueError(f"the {strategy} strategy needs the kernel matrix")
        if not (isinstance(batch_size, (int, np.integer)) and batch_size >= 1):
            raise ValueError(f"batch_size must be a positive integer, got {batch_size!r}")
        if n_added % batch_size:
            raise ValueError(f"n_added={n_added} is not a whole number of batches of {batch_size}")
        self.kernel, self.stop = kernel, None if stop is None else np.asarray(stop)
        self.labeled = np.asarray(labeled)
        self.y = as_labels(y, len(self.labeled), "y")
        if n_added > len(realization.pool):
            raise ValueError(f"n_added={n_added} exceeds the pool of {len(realization.pool)}")
        self.realization, self.strategy, self.test = realization, strategy, test
        self.batch_size = batch_size
        self.train = list(realization.initial)
        self.pool = QueryPool(
            self.labeled[realization.pool],
            strategy,
            batch_size,
            np.random.default_rng([seed, realization.number]),
            kernel,
            None if density is None else np.asarray(density, dtype=float)[realization.pool],
            beta,
            keys=list(realization.pool),
        )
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
        """Move the strategy's picks (one round) from the pool to the training set."""
        pool = self.pool
        positions = pool.pick(proba)
        if self.kernel is not None:
            nearest = self.kernel[np.ix_(pool.indices, self.labeled[self.train])].max(axis=1)
            self.queried_kernel = float(np.mean(nearest[positions]))
            self.pool_kernel = float(np.median(nearest))
        chosen = pool.take(positions)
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
            # the prior a constant predictor would learn from this training set
            "train_share": float(np.mean(self.y[self.train] == 1)),
        }
        if self.kernel is not None:
            row["queried_kernel"] = self.queried_kernel
            row["pool_kernel"] = self.pool_kernel
        validation = realization.validation
        row.update(scores("", proba(self.labeled[validation]), self.y[validation]))
        if self.test is not None:
            p_test = proba(self.test[0])
            row.update(scores("test_", p_test, self.test[1]))
            if step in CHECKPOINTS:
                self.test_proba[step] = np.asarray(p_test)[:, 1]
                self.train_share[step] = row["train_share"]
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
    **options,
) -> pd.DataFrame:
    """One learning curve of ``model`` (unfitted, refit in place): :func:`learning_curves`
    for one realization. One row per round 0..n_added: realization, fold, step, round,
    n_labeled, queried (the Gram index of the first grasp added in that round, -1 at step
    0), train_share (the training set's share of successes), and the validation error,
    perplexity, cross-entropy perplexity, balanced error, Brier score, log loss and ROC AUC
    (``test_`` columns on a test set)."""
    models = iter([model])
    (table,) = learning_curves(
        lambda: next(models),
        gram,
        labeled,
        y,
        [(realization, strategy)],
        n_added,
        seed,
        unlabeled,
        **options,
    )
    return table


def learning_curves(
    make_model,
    gram,
    labeled,
    y,
    curves_of,
    n_added,
    seed,
    unlabeled=(),
    test=None,
    record_steps=None,
    predictions=None,
    shared=None,
    warm_start=True,
    on_step=None,
    **options,
) -> list[pd.DataFrame]:
    """Grow one curve per (realization, strategy) of ``curves_of`` one query round (of
    ``batch_size`` grasps) at a time from the realization's pool, refitting every curve's
    model (``make_model()``, one each) after each round. Returns one table per curve.

    ``unlabeled``: Gram indices of the unlabeled set (models without unlabeled data ignore
    it); ``shared``: the :class:`graspstudy.learn.lockstep.SharedUnlabeled` of ``gram`` and
    ``unlabeled``, to fit the models in lockstep (None: one at a time). ``test=(indices,
    labels)`` adds the scores on a test set. ``record_steps``: fit and record at these steps
    only (random sampling, whose queries do not ask the model); None: every round.
    ``predictions``: a list that receives each curve's test predictions at the checkpoints
    (:meth:`Curve.predictions`). ``warm_start``: each fit starts from the model's previous
    solution. ``on_step(step, model)`` is called after each fit. ``options``: the
    :class:`Curve`'s (density, beta, batch_size, kernel, stop).
    """
    if record_steps is not None and any(strategy != "random" for _, strategy in curves_of):
        raise ValueError("record_steps needs random sampling: other queries ask the model")
    curves = [
        Curve(labeled, y, r, strategy, n_added, seed, test, **options) for r, strategy in curves_of
    ]
    models = [make_model() for _ in curves]
    for group in fit_groups(len(curves), shared):  # one curve after another unless in lockstep
        _grow(
            [curves[i] for i in group],
            [models[i] for i in group],
            gram,
            unlabeled,
            shared,
            range(0, n_added + 1, options.get("batch_size", 1)),
            record_steps,
            warm_start,
            on_step,
        )
    if predictions is not None:
        predictions.extend(curve.predictions() for curve in curves)
    return [curve.table() for curve in curves]


def _grow(curves, models, gram, unlabeled, shared, steps, record_steps, warm_start, on_step):
    """The curve loop: at each step after the first, each curve queries one round with its
    model; at each recorded step, every model is refit (in lockstep over ``shared`` where
    given) and each curve records its row."""
    fitted = False
    latest = None  # the predictors of the models as last fit: the next round queries with them
    for step in steps:
        if step:
            asked = latest if record_steps is None else [None] * len(curves)
            for curve, proba in zip(curves, asked):
                curve.query(proba)
        if record_steps is not None and step not in record_steps:
            continue
        warm = models if fitted and warm_start else None
        fit_all(models, gram, [curve.training_set for curve in curves], unlabeled, shared, warm)
        fitted = True
        latest = predictors(models, shared)
        for curve, model, proba in zip(curves, models, latest):
            curve.record(step, proba)
            if on_step is not None:
                on_step(step, model)
