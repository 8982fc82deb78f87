"""One object's inputs to learning: its projected Gram (all its hypotheses, computed once)
and its ``dataset.json`` (the balanced labeled set, the unlabeled set, the test set), and
the realizations of the protocol on them."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from ..base.io import read_json, read_table
from ..learn.kernels import ProjectedGram
from ..learn.lockstep import SharedUnlabeled, in_lockstep
from .dataset import make_realizations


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


def realizations(data: StudyData, protocol: dict, seed: int):
    return make_realizations(
        data.labels, protocol["folds"], protocol["train_sets"], protocol["initial"], seed
    )
