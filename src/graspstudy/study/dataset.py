"""The data of the protocol of Sec. V-A: the balanced labeled set, folds and realizations.

A *labeled set* is a balanced set of grasps with known labels (200 in the paper), given as
``labeled`` (their row indices in a :class:`ProjectedGram`) and ``y`` (their labels).
Realizations hold *positions* into that set.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..base.grasps import as_labels
from ..base.names import RECORDINGS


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
