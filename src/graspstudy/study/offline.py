"""The offline study of Sec. V-B on one object: model selection and learning curves, the
predictions, the soft labels' quality and the learned affordance."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.names import CHECKPOINTS, noise_curve
from ..learn.kernels import joint_kernel
from ..learn.models import model_spec
from ..learn.query import batch_strategy, representativeness, strategy_spec
from ..learn.soft_labels import soft_label_quality
from .curves import learning_curves
from .factories import model_factory, oracle_factory
from .object_data import StudyData, realizations
from .selection import (
    SCORES,
    best_of_grid,
    best_over_bandwidths,
    fit_and_validate,
    grid_scores,
    nested_choices,
)


def run_selection(
    data: StudyData,
    model: str,
    protocol: dict,
    seed: int,
    nested: bool = False,
    wide=None,
    bandwidth_scale=1.0,
    score="error",
) -> dict:
    """The paper's selection (validation error at the initial step, averaged over the
    realizations; ``score``: or another of ``selection.SCORES``, a proper scoring rule), or
    with ``nested`` the honest one per fold, which never sees the fold it is judged on (it
    needs at least 3 folds). With ``wide`` (the wider grid's axes), the same protocol on the
    wider grid at the Gram's bandwidths (``bandwidth_scale`` times the paper's), under the
    key ``wide`` (:func:`graspstudy.study.selection.best_over_bandwidths` merges the
    multipliers), or with ``nested`` too the nested one at those bandwidths (merged by
    :func:`graspstudy.study.selection.nested_over_bandwidths`). The grid table has every
    score; ``choices`` what each would choose."""
    make, grid, _ = model_factory(model, data.gram, wide=wide)
    unlabeled = data.unlabeled
    shared = data.shared_for(make(**grid[0]))
    every = realizations(data, protocol, seed)
    if wide is not None and not nested:
        scores = grid_scores(
            make, grid, data.gram, data.labeled, data.labels, every, unlabeled, shared
        )
        _, table = best_of_grid(grid, scores)
        best, rows = best_over_bandwidths({bandwidth_scale: table.to_dict(orient="records")})
        return {"model": model, "bandwidth_scale": float(bandwidth_scale), "wide": best,
                "grid": rows, "realizations": len(every)}  # fmt: skip
    if not nested:
        scores = grid_scores(
            make, grid, data.gram, data.labeled, data.labels, every, unlabeled, shared
        )
        best, table = best_of_grid(grid, scores, score)
        document = {"model": model, "paper": best}
        if score != "error":  # the paper's selection's files stay as they were
            document["score"] = score
            document["choices"] = {name: best_of_grid(grid, scores, name)[0] for name in SCORES}
        return {**document, "grid": table.to_dict(orient="records"), "realizations": len(every)}
    if protocol["folds"] < 3:
        raise ValueError(f"nested selection needs at least 3 folds, got {protocol['folds']}")
    choices = nested_choices(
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
        score,
    )
    # the honest estimate: each outer fold judged with the choice made without it
    models = [make(**choices[r.fold][0]) for r in every]
    outer = fit_and_validate(models, data.gram, data.labeled, data.labels, every, unlabeled, shared)
    document = {
        "model": model,
        "nested": {str(fold): params for fold, (params, _) in choices.items()},
        **({"score": score} if score != "error" else {}),
        "mean_error": float(np.mean(outer["error"])),
        "std_error": float(np.std(outer["error"])),
    }
    if wide is None:
        return document
    # a part of the nested choice over bandwidths: what the merge needs to judge each fold
    return {
        **document,
        "bandwidth_scale": float(bandwidth_scale),
        "inner": {str(fold): inner for fold, (_, inner) in choices.items()},
        "outer": {"fold": [r.fold for r in every], **{k: v.tolist() for k, v in outer.items()}},
    }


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
