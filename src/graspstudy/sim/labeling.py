"""The labeling stages on tables: a chunk of the hypotheses executed once each (the
nominal labels), and the labeled and test grasps executed many times under execution
noise (the robust labels)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.grasps import GRASP_COLUMNS
from ..base.seeds import derive_seed
from .trial import check_sim_params, robust_success, simulate_grasps


def chunk_rows(n: int, chunk: int, chunks: int) -> np.ndarray:
    """The row numbers of ``chunk`` (0-based) of ``chunks`` near-equal parts of ``n`` rows."""
    if not (isinstance(chunks, (int, np.integer)) and chunks >= 1):
        raise ValueError(f"chunks must be a positive integer, got {chunks!r}")
    if not 0 <= chunk < chunks:
        raise ValueError(f"chunk {chunk} is outside 0..{chunks - 1}")
    return np.array_split(np.arange(n), chunks)[chunk]


def label_chunk(
    obj, hypotheses: pd.DataFrame, chunk=0, chunks=1, seed=0, progress=False, **params
) -> pd.DataFrame:
    """The nominal labels of one chunk of ``hypotheses`` (id and the grasp columns): one
    row per grasp, ``id`` first, then :func:`simulate_grasps`'s columns."""
    check_sim_params(params)
    if hypotheses.empty:
        raise ValueError("no hypotheses to label")
    part = hypotheses.iloc[chunk_rows(len(hypotheses), chunk, chunks)]
    labels = simulate_grasps(
        obj,
        part[list(GRASP_COLUMNS)].to_numpy(),
        seed=seed,
        ids=part["id"].to_numpy(),
        progress=progress,
        **params,
    )
    labels.insert(0, "id", part["id"].to_numpy())
    return labels


def fixed_grasps(labeled, test, test_subset: int, seed=0) -> tuple[np.ndarray, list]:
    """(ids, roles): the ``labeled`` grasps, then a sorted fixed-seed sample of
    ``test_subset`` of the ``test`` grasps (the label stage's ``seed``): the grasps the
    robust labels and the second engine execute."""
    test = np.asarray(test, dtype=int)
    if not 0 <= test_subset <= len(test):
        raise ValueError(f"test subset {test_subset} is outside 0..{len(test)} (the test set)")
    rng = np.random.default_rng(derive_seed(seed, "test_subset"))
    sample = np.sort(rng.choice(test, test_subset, replace=False))
    labeled = np.asarray(labeled, dtype=int)
    return np.concatenate([labeled, sample]), ["labeled"] * len(labeled) + ["test"] * len(sample)


def _poses(hypotheses: pd.DataFrame, ids) -> np.ndarray:
    rows = hypotheses.set_index("id")
    missing = np.setdiff1d(ids, rows.index.to_numpy())
    if len(missing):
        raise ValueError(f"grasp {missing[0]} is not among the hypotheses")
    return rows.loc[ids, list(GRASP_COLUMNS)].to_numpy()


def engine_labels(
    obj,
    hypotheses: pd.DataFrame,
    labeled,
    test,
    test_subset,
    engine,
    seed=0,
    progress=False,
    **params,
) -> pd.DataFrame:
    """The nominal labels in ``engine`` of the ``labeled`` grasps and the robust labels'
    fixed sample of ``test_subset`` test grasps (:func:`fixed_grasps`), with the label
    stage's ``seed`` (the same shaking phases as the other engine's labels): ``id``,
    ``role``, ``approach`` (``graspstudy.geometry.approach``), ``engine`` and
    :func:`simulate_grasps`'s columns."""
    from ..geometry.approach import approach_class

    params = check_sim_params({**params, "engine": engine})
    ids, roles = fixed_grasps(labeled, test, test_subset, seed)
    poses = _poses(hypotheses, ids)
    table = simulate_grasps(obj, poses, seed=seed, ids=ids, progress=progress, **params)
    table.insert(0, "engine", engine)
    table.insert(0, "approach", approach_class(obj.mesh, poses))
    table.insert(0, "role", roles)
    table.insert(0, "id", ids)
    return table


def robust_labels(
    obj,
    hypotheses: pd.DataFrame,
    labeled,
    test,
    trials: int,
    test_subset=0,
    noise_scale=1.0,
    seed=0,
    progress=False,
    **params,
) -> pd.DataFrame:
    """The ``labeled`` grasps and a fixed-seed sample of ``test_subset`` of the ``test``
    grasps (ids), each executed ``trials`` times under ``simulation.noise`` scaled by
    ``noise_scale`` (:func:`robust_success`): one row per grasp with its ``id``, ``role``
    (labeled or test), the robust columns, and the noise it ran under as constant columns
    (``noise_scale`` and each sigma: the label-stability table reads them). ``seed`` is
    the label stage's: at zero noise the executions repeat the nominal labels exactly."""
    if not (np.isfinite(noise_scale) and noise_scale >= 0):
        raise ValueError(f"noise scale must be a non-negative number, got {noise_scale}")
    params = check_sim_params(params)
    params["noise"] = {key: noise_scale * value for key, value in params["noise"].items()}
    params = check_sim_params(params)
    ids, roles = fixed_grasps(labeled, test, test_subset, seed)
    table = robust_success(
        obj,
        _poses(hypotheses, ids),
        trials,
        seed=seed,
        ids=ids,
        progress=progress,
        **params,
    )
    table.insert(0, "role", roles)
    table.insert(0, "id", ids)
    table["noise_scale"] = noise_scale
    for key, value in sorted(params["noise"].items()):
        table[key] = value
    return table
