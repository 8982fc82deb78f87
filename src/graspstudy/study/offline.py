"""The offline study of Sec. V-B on one object: model selection and learning curves.

Everything works on the object's projected Gram (all its hypotheses, computed once) and its
``dataset.json`` (the balanced labeled set, the unlabeled set, the test set).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
import pandas as pd

from ..base.io import read_json, read_table
from ..base.names import CHECKPOINTS, noise_curve
from ..learn.ablation import OracleSoftLabelSSKLR, flips
from ..learn.gaussian_process import AMPLITUDES
from ..learn.kernels import ProjectedGram, joint_kernel
from ..learn.lockstep import SharedUnlabeled, in_lockstep
from ..learn.models import model_spec, models_where
from ..learn.query import batch_strategy, representativeness, strategy_spec
from ..learn.soft_labels import soft_label_quality
from .curves import learning_curves
from .dataset import make_realizations
from .selection import (
    best_of_grid,
    best_over_bandwidths,
    fit_and_validate,
    grid_errors,
    paper_grid,
    select_model,
    select_model_nested,
    spreading_grid,
    wide_grid,
)


@dataclass
class StudyData:
    """One object's inputs to learning: its Gram, labeled set, unlabeled set, test set."""

    gram: ProjectedGram
    labeled: np.ndarray
    labels: np.ndarray
    unlabeled: np.ndarray
    test: np.ndarray
    test_labels: np.ndarray
    truth: np.ndarray | None = None  # the simulated label (-1/+1) of every hypothesis
    _shared: SharedUnlabeled | None = field(default=None, repr=False, compare=False)

    @classmethod
    def load(cls, gram_path, dataset_path, labels_path):
        gram = ProjectedGram.load(gram_path)
        data = read_json(dataset_path, ("labeled", "labels", "unlabeled", "test"))
        table = read_table(labels_path, ("id", "success")).set_index("id")
        if len(table) != len(gram.points):
            raise ValueError(
                f"{labels_path}: {len(table)} labels for a Gram of {len(gram.points)} hypotheses"
            )
        test = np.asarray(data["test"], dtype=int)
        success = table.loc[np.arange(len(gram.points)), "success"].to_numpy(dtype=bool)
        truth = np.where(success, 1, -1)
        return cls(
            gram,
            np.asarray(data["labeled"], dtype=int),
            np.asarray(data["labels"], dtype=int),
            np.asarray(data["unlabeled"], dtype=int),
            test,
            truth[test],
            truth,
        )

    def shared(self) -> SharedUnlabeled:
        """The Gram blocks that fits on the unlabeled set plus labeled grasps share
        (computed once per data set)."""
        if self._shared is None:
            self._shared = SharedUnlabeled(self.gram, self.unlabeled, self.labeled, self.test)
        return self._shared

    def shared_for(self, model) -> SharedUnlabeled | None:
        """The shared blocks where ``model``'s kind fits in lockstep on this unlabeled set,
        else None (one fit at a time)."""
        return self.shared() if in_lockstep(model, self.unlabeled) else None

    def with_unlabeled(self, size: int, seed: int) -> StudyData:
        """The same data with the first ``size`` unlabeled grasps of a fixed-seed shuffle:
        the sets of different sizes are nested, and nothing else changes."""
        if not 0 < size <= len(self.unlabeled):
            raise ValueError(f"unlabeled size {size} is outside 1..{len(self.unlabeled)}")
        order = np.random.default_rng(seed).permutation(self.unlabeled)
        return replace(self, unlabeled=np.sort(order[:size]), _shared=None)


def model_factory(name: str, gram: ProjectedGram, solver="newton", wide=None):
    """``make(**params)`` for a study model on ``gram``'s kernel; returns (factory, the
    paper's grid for it, or with ``wide`` (the wider grid's axes) the wider grid at
    ``gram``'s bandwidths, whether it uses unlabeled data)."""
    spec = model_spec(name)
    if spec.grid in ("spreading", "spreading_knn"):
        grid = spreading_grid(spec.grid == "spreading_knn")
        fixed = {"rotation": gram.rotation}
    elif spec.grid == "amplitude":
        grid = [{"amplitude": a} for a in AMPLITUDES]
        fixed = {"rotation": gram.rotation}
    else:  # the paper's grid: KLR's, or SSKLR's with lambda and the soft labels' neighbours
        soft = spec.grid == "ssklr"
        grid = paper_grid(soft) if wide is None else wide_grid(soft, wide)
        fixed = {"rotation": gram.rotation, "solver": solver}
    if wide is not None and not spec.wide_grid:
        raise ValueError(
            f"the wider grid is for {', '.join(models_where(wide_grid=True))} (KLR's and "
            f"SSKLR's axes), not {name!r}"
        )
    return lambda **p: spec.make(**{**fixed, **p}), grid, spec.uses_unlabeled


def realizations(data: StudyData, protocol: dict, seed: int):
    return make_realizations(
        data.labels, protocol["folds"], protocol["train_sets"], protocol["initial"], seed
    )


def run_selection(
    data: StudyData,
    model: str,
    protocol: dict,
    seed: int,
    nested: bool = False,
    wide=None,
    bandwidth_scale=1.0,
) -> dict:
    """The paper's selection (validation error at the initial step, averaged over the
    realizations), or with ``nested`` the honest one per fold, which never sees the
    fold it is judged on (it needs at least 3 folds). With ``wide`` (the wider grid's
    axes), the same protocol on the wider grid at the Gram's bandwidths (``bandwidth_scale``
    times the paper's), under the key ``wide`` (:func:`graspstudy.study.selection.
    best_over_bandwidths` merges the multipliers)."""
    make, grid, _ = model_factory(model, data.gram, wide=wide)
    unlabeled = data.unlabeled
    shared = data.shared_for(make(**grid[0]))
    every = realizations(data, protocol, seed)
    if wide is not None:
        if nested:
            raise ValueError("the wider grid has the paper's selection only, not the nested one")
        errors = grid_errors(
            make, grid, data.gram, data.labeled, data.labels, every, unlabeled, shared
        )
        _, table = best_of_grid(grid, errors)
        best, rows = best_over_bandwidths({bandwidth_scale: table.to_dict(orient="records")})
        return {"model": model, "bandwidth_scale": float(bandwidth_scale), "wide": best,
                "grid": rows, "realizations": len(every)}  # fmt: skip
    if not nested:
        best, table = select_model(
            make, grid, data.gram, data.labeled, data.labels, every, unlabeled, shared
        )
        return {"model": model, "paper": best, "grid": table.to_dict(orient="records"),
                "realizations": len(every)}  # fmt: skip
    if protocol["folds"] < 3:
        raise ValueError(f"nested selection needs at least 3 folds, got {protocol['folds']}")
    chosen = select_model_nested(
        make,
        grid,
        data.gram,
        data.labeled,
        data.labels,
        protocol["folds"],
        protocol["train_sets"],
        protocol["initial"],
        seed,
        unlabeled,
        shared,
    )
    # the honest estimate: each outer fold judged with the choice made without it
    outer = realizations(data, protocol, seed)
    models = [make(**chosen[r.fold]) for r in outer]
    errors = fit_and_validate(
        models, data.gram, data.labeled, data.labels, outer, unlabeled, shared
    )
    return {
        "model": model,
        "nested": {str(fold): params for fold, params in chosen.items()},
        "mean_error": float(np.mean(errors)),
        "std_error": float(np.std(errors)),
    }


# Clarabel's time for one SSKLR solve, measured on one core (benchmarks/bench_solvers.py):
# 5.5 s at n = 1060 and 46 min at n = 4060 training points, about n^4.6 between them.
CLARABEL_SECONDS = (1060, 5.5, 4.6)


def clarabel_estimate(n: int, fits: int) -> float:
    """Seconds that ``fits`` Clarabel solves of n training points take, by the law above."""
    n0, seconds, power = CLARABEL_SECONDS
    return fits * seconds * (n / n0) ** power


def clarabel_notice(data: StudyData, model: str, protocol: dict, curves: int) -> str:
    """What solving ``curves`` learning curves with cvxpy/Clarabel will cost, in words."""
    semi = model_spec(model).uses_unlabeled
    n = protocol["initial"] + protocol["added"] + (len(data.unlabeled) if semi else 0)
    fits = curves * (protocol["added"] + 1)
    seconds = clarabel_estimate(n, fits)
    estimate = (
        f"{seconds:.0f} s"
        if seconds < 120
        else f"{seconds / 60:.0f} min"
        if seconds < 7200
        else f"{seconds / 3600:.1f} h"
    )
    return (
        f"solving every step with cvxpy/Clarabel: {fits} fits of up to {n} points, about "
        f"{estimate} on one core (the default solver, newton, gives the same certified "
        "answers in seconds)"
    )


def oracle_factory(data: StudyData, noise_percent: int, seed: int, solver="newton", variant=None):
    """``make(**params)`` for SSKLR whose soft labels are the simulated labels with
    ``noise_percent`` % of them flipped (the same grasps at every step and strategy, and
    nested across rates: see :func:`graspstudy.learn.ablation.flips`), or of the ablation's
    ``variant``."""
    if data.truth is None:
        raise ValueError("the soft-label ablation needs the simulated label of every grasp")
    if not 0 <= noise_percent <= 100:
        raise ValueError(f"soft-label noise must be a percentage, got {noise_percent}")
    draws = flips(len(data.gram.points), seed)
    return lambda **p: OracleSoftLabelSSKLR(
        rotation=data.gram.rotation,
        solver=solver,
        truth=data.truth,
        noise=noise_percent / 100,
        flip_draws=draws,
        variant=variant,
        **p,
    )


def run_curves(
    data: StudyData,
    model: str,
    strategy: str,
    params: dict,
    protocol: dict,
    seed: int,
    numbers,
    progress=False,
    solver="newton",
    soft_label_noise=None,
    soft_label_variant=None,
    checkpoints_only=False,
    predictions=None,
    beta=1.0,
) -> pd.DataFrame:
    """Learning curves of ``model`` with ``strategy`` for the given realization numbers
    (a name of :func:`graspstudy.learn.query.batch_strategy`: "density" with ``beta``,
    "diverse_b5", ...);
    ``soft_label_noise`` (a percentage, for ``model="ssklr"``): the ablation with simulated
    soft labels (model name ``ssklr_noise{percent}`` in the table); ``soft_label_variant``
    (one of ``SOFT_LABEL_VARIANTS``, model name ``ssklr_{variant}``): its variants;
    ``checkpoints_only``
    (random sampling): evaluate at ``CHECKPOINTS`` only, as a model whose spec says
    ``checkpoints_only`` always is
    (the same queries and, at those steps, the same rows as the full curve).
    ``predictions``: a list that receives the test predictions at the checkpoints."""
    make, _, semi = model_factory(model, data.gram, solver)
    record_steps = None
    ablation = soft_label_noise is not None or soft_label_variant is not None
    if checkpoints_only or model_spec(model).checkpoints_only or ablation:
        # evaluated at the checkpoints only: random queries do not need the model between
        if strategy != "random":
            raise ValueError(f"{model} runs with random sampling only")
        record_steps = [step for step in CHECKPOINTS if step <= protocol["added"]]
    if ablation:
        if model != "ssklr":
            raise ValueError(f"the soft-label ablation is of ssklr, not {model}")
        if soft_label_variant is not None:
            make = oracle_factory(data, 0, seed, solver, soft_label_variant)
            model = f"ssklr_{soft_label_variant}"
        else:
            make = oracle_factory(data, soft_label_noise, seed, solver)
            model = noise_curve(soft_label_noise)
    query, size = batch_strategy(strategy)
    every = realizations(data, protocol, seed)
    test = (data.test, data.test_labels) if len(data.test) else None
    options = {"batch_size": size, "kernel": data.gram.matrix, "beta": beta}
    if strategy_spec(query).needs_density:
        # against the unlabeled set (the object's hypotheses at their natural success rate),
        # not the balanced pool the queries come from: how typical a grasp is of the object
        options["density"] = representativeness(data.gram.block(data.labeled, data.unlabeled))
    if record_steps is None:  # the stopping rule's stop set: the unlabeled grasps
        options["stop"] = data.unlabeled
    # all curves at once, in lockstep where they share the unlabeled block
    shared = data.shared_for(make(**params))
    bar = None
    if progress:
        from ..base.progress import progress_bar

        rounds = len(range(0, protocol["added"] + 1, size))
        fits = len(numbers) * (rounds if record_steps is None else len(record_steps))
        bar = progress_bar(total=fits, desc=f"{model} {strategy}", unit="fit")
    frames = learning_curves(
        lambda: make(**params),
        data.gram,
        data.labeled,
        data.labels,
        [(every[number], query) for number in numbers],
        protocol["added"],
        seed,
        data.unlabeled,
        test,
        record_steps,
        predictions,
        shared,
        on_step=None if bar is None else (lambda step, fitted: bar.update()),
        **options,
    )
    if bar is not None:
        bar.close()
    table = pd.concat(frames, ignore_index=True)
    table.insert(0, "unlabeled", len(data.unlabeled) if semi else 0)
    table.insert(0, "strategy", strategy)
    table.insert(0, "model", model)
    table.insert(0, "kernel", data.gram.rotation)
    return table


def prediction_table(data: StudyData, predictions: list, curves: pd.DataFrame, strategy: str):
    """The test predictions that :func:`run_curves` gathered in ``predictions`` as one
    table: model, strategy, realization, step, id (the test grasp's), proba, train_share."""
    kept = pd.concat(predictions, ignore_index=True)
    kept.insert(2, "id", data.test[kept.pop("test").to_numpy()])
    kept.insert(0, "strategy", strategy)
    kept.insert(0, "model", curves["model"].iloc[0])
    return kept


def soft_label_rows(
    data: StudyData,
    curves: pd.DataFrame,
    protocol: dict,
    seed: int,
    neighbours=(10, 20, 30, 50),
    sizes=(),
    steps=(0, 10, 25, 50),
) -> pd.DataFrame:
    """Eq. (2)'s soft labels scored against the simulated labels (``soft_label_quality``)
    for the training set of every realization of ``curves`` (an SSKLR curve table, per
    strategy) at each of ``steps`` reached, for each K of ``neighbours`` and each unlabeled
    set: the study's and its nested subsets of ``sizes``. Soft labels depend only on the
    labeled set, K and the unlabeled set, so no model is fit."""
    if data.truth is None:
        raise ValueError("scoring soft labels needs the simulated label of every grasp")
    every = realizations(data, protocol, seed)
    points, gram = data.gram.points, data.gram
    U = data.unlabeled
    K_UA = joint_kernel(points[U], points[data.labeled], gram.sigma_s, gram.sigma_r, gram.rotation)
    column = {int(g): j for j, g in enumerate(data.labeled)}
    pools = [(len(U), np.arange(len(U)))]
    for size in sorted(set(sizes) - {len(U)}):
        subset = data.with_unlabeled(size, seed).unlabeled
        pools.append((size, np.searchsorted(U, subset)))
    rows = []
    for (strategy, number), curve in curves.groupby(["strategy", "realization"], sort=True):
        queried = curve.sort_values("step")["queried"].to_numpy()
        initial = data.labeled[every[number].initial]
        for step in [t for t in steps if t < len(queried)]:
            train = np.concatenate([initial, queried[1 : step + 1]]).astype(int)
            columns = [column[g] for g in train.tolist()]
            for _, rows_of_pool in pools:
                K_ul = K_UA[np.ix_(rows_of_pool, columns)]
                truth = data.truth[U[rows_of_pool]]
                for k in neighbours:
                    quality = soft_label_quality(K_ul, data.truth[train], truth, k)
                    rows.append(
                        {"strategy": strategy, "realization": number, "step": step} | quality
                    )
    return pd.DataFrame(rows)


def affordance(data: StudyData, params: dict) -> np.ndarray:
    """SSKLR's p(success) of every hypothesis, fit on the whole labeled and unlabeled set."""
    make, _, _ = model_factory("ssklr", data.gram)
    model = make(**params).fit_indices(data.gram, data.labeled, data.labels, data.unlabeled)
    return model.predict_proba(np.arange(len(data.gram.points)))[:, 1]


OBJECTIVE_TOLERANCE = 1e-6  # relative to max(1, |R|)
PROBABILITY_TOLERANCE = 1e-4


def spread(total: int, count: int | None) -> list[int]:
    """``count`` of the realization numbers 0..total-1, evenly spread (so that every fold
    is checked when ``count`` is at least the number of folds); all of them for None."""
    if count is None or count >= total:
        return list(range(total))
    return sorted({int(round(x)) for x in np.linspace(0, total - 1, count)})


def solver_check(
    data: StudyData,
    selections: dict,
    protocol: dict,
    seed: int,
    unlabeled: int,
    realizations_checked=None,
) -> pd.DataFrame:
    """Solve each realization's initial models of eq. (3) (every reading: the specs that say
    ``solver_checked``)
    with both solvers and compare:
    |dR| and the largest difference of p(success) over all hypotheses, on
    ``realizations_checked`` realizations spread over the folds (None: all). SSKLR uses a
    fixed-seed subsample of ``unlabeled`` points of the unlabeled set (Clarabel's cost
    grows steeply with n: see ``clarabel_estimate``)."""
    every = realizations(data, protocol, seed)
    numbers = spread(len(every), realizations_checked)
    rng = np.random.default_rng(seed)
    subset = np.sort(rng.choice(data.unlabeled, min(unlabeled, len(data.unlabeled)), replace=False))
    everything = np.arange(len(data.gram.points))
    rows = []
    for number in numbers:
        r = every[number]
        for model in [m for m in models_where(solver_checked=True) if m in selections]:
            fits = {}
            for solver in ("newton", "clarabel"):
                make, _, _ = model_factory(model, data.gram, solver)
                fits[solver] = make(**selections[model]).fit_indices(
                    data.gram, data.labeled[r.initial], data.labels[r.initial], subset
                )
            R = fits["newton"].objective_
            rows.append(
                {
                    "realization": number,
                    "model": model,
                    "unlabeled": len(subset) if model_spec(model).uses_unlabeled else 0,
                    "objective": R,
                    "objective_difference": abs(R - fits["clarabel"].objective_),
                    "max_probability_difference": float(
                        np.abs(
                            fits["newton"].predict_proba(everything)[:, 1]
                            - fits["clarabel"].predict_proba(everything)[:, 1]
                        ).max()
                    ),
                }
            )
    table = pd.DataFrame(rows)
    table["agree"] = (
        table["objective_difference"]
        <= OBJECTIVE_TOLERANCE * np.maximum(1, table["objective"].abs())
    ) & (table["max_probability_difference"] <= PROBABILITY_TOLERANCE)
    return table


def require_agreement(table: pd.DataFrame) -> None:
    """Raise ``ValueError`` naming the first realization where the solvers disagree."""
    worst = table.loc[~table["agree"]]
    if len(worst):
        first = worst.iloc[0]
        raise ValueError(
            f"newton and clarabel disagree on realization {first.realization} "
            f"({first.model}): |dR| = {first.objective_difference:.2e}, "
            f"max |dp| = {first.max_probability_difference:.2e}"
        )
