"""The off-the-shelf semi-supervised baseline: scikit-learn's LabelSpreading on the joint
kernel of Sec. III-A, with the study's fit contract (rows or Gram indices)."""

from __future__ import annotations

import numpy as np
import scipy.sparse
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.semi_supervised import LabelSpreading
from sklearn.utils.validation import check_is_fitted

from ..base.names import ROTATIONS
from .inputs import encode_labels, record_input, split_labeled
from .kernels import bandwidths, joint_kernel, prediction_samples


class JointLabelSpreading(ClassifierMixin, BaseEstimator):
    """LabelSpreading (Zhou et al. 2004, as scikit-learn implements it) whose affinity is
    the raw joint kernel between grasps: the graph-based semi-supervised learner a reader
    would try first, on the same similarity SSKLR's soft labels use.

    ``n_neighbors``: None for the dense kernel graph, or k for its kNN variant (each grasp
    keeps its k largest kernel values, the graph symmetrized by the larger of the two).
    ``alpha``: LabelSpreading's clamping factor (the share of a label taken from the
    neighbours). Bandwidths default to those of the training rows; on a Gram, to its own.
    """

    uses_unlabeled = True

    def __init__(
        self,
        alpha=0.2,
        n_neighbors=None,
        sigma_s=None,
        sigma_r=None,
        rotation="geodesic",
        max_iter=1000,
        tol=1e-3,
    ):
        self.alpha = alpha
        self.n_neighbors = n_neighbors
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation
        self.max_iter = max_iter
        self.tol = tol

    def _check_params(self):
        if not 0 < self.alpha < 1:
            raise ValueError(f"alpha must be in (0, 1), got {self.alpha!r}")
        k = self.n_neighbors
        if k is not None and not (isinstance(k, (int, np.integer)) and k >= 1):
            raise ValueError(f"n_neighbors must be a positive integer or None, got {k!r}")
        if self.rotation not in ROTATIONS:
            raise ValueError(f"rotation must be one of {ROTATIONS}, got {self.rotation!r}")

    def _affinity(self, A, B):
        if self.gram_ is not None:  # A, B: columns of Gram indices (see fit_indices)
            K = self.gram_.raw_block(A[:, 0].astype(int), B[:, 0].astype(int))
        else:
            K = joint_kernel(A, B, self.sigma_s_, self.sigma_r_, self.rotation)
        if self.n_neighbors is None or A.shape != B.shape or not np.array_equal(A, B):
            return K  # predictions: the kernel to the training grasps, as scikit-learn's rbf
        k = min(int(self.n_neighbors) + 1, len(K))  # +1: each grasp is its own neighbour
        keep = np.argpartition(-K, k - 1, axis=1)[:, :k]
        rows = np.repeat(np.arange(len(K)), k)
        graph = scipy.sparse.csr_matrix(
            (K[rows, keep.ravel()], (rows, keep.ravel())), shape=K.shape
        )
        return graph.maximum(graph.T).tocsr()

    def _fit_rows(self, samples, y_l, n_labeled):
        self._check_params()
        classes, labels = encode_labels(y_l, n_labeled)
        targets = np.full(len(samples), -1)  # scikit-learn's mark of an unlabeled sample
        targets[:n_labeled] = (labels == 1).astype(int)
        self.spreading_ = LabelSpreading(
            kernel=self._affinity, alpha=self.alpha, max_iter=self.max_iter, tol=self.tol
        ).fit(samples, targets)
        self.classes_ = classes
        self.n_features_in_ = 7
        return self

    def fit(self, X, y, X_unlabeled=None):
        """Fit on grasp rows ``X`` with labels ``y`` (any two classes; a missing label marks
        an unlabeled row) and unlabeled rows ``X_unlabeled``."""
        self._check_params()
        classes, X_l, y, X_u = split_labeled(X, y, X_unlabeled)
        rows = np.vstack([X_l, X_u])
        if self.sigma_s is None or self.sigma_r is None:
            self.sigma_s_, self.sigma_r_ = bandwidths(rows, self.rotation)
        else:
            self.sigma_s_, self.sigma_r_ = self.sigma_s, self.sigma_r
        self.gram_ = None
        self._fit_rows(rows, y, len(X_l))
        self.classes_ = classes  # the user's: the fit saw them as -1/+1
        record_input(self, X)
        return self

    def fit_indices(self, gram, labeled, y, unlabeled=(), warm_start=None):
        """Fit on the grasps of a ``ProjectedGram`` (its points and bandwidths; the raw
        kernel, not the projected one: spreading needs non-negative affinities)."""
        labeled = np.asarray(labeled, dtype=int)
        unlabeled = np.asarray(unlabeled, dtype=int)
        if gram.rotation != self.rotation:
            raise ValueError(
                f"rotation={self.rotation!r} differs from the Gram's {gram.rotation!r}"
            )
        self.sigma_s_, self.sigma_r_ = gram.sigma_s, gram.sigma_r
        self.gram_ = gram
        # the samples LabelSpreading sees are the grasps' Gram indices: the affinity looks
        # them up in the object's raw kernel, computed once for all fits (_RawKernel)
        index = np.concatenate([labeled, unlabeled]).astype(float)[:, None]
        return self._fit_rows(index, y, len(labeled))

    def predict_proba(self, X) -> np.ndarray:
        """p(y | x), columns for ``classes_``; ``X``: grasp rows (or a frame of them), or
        integer indices into the Gram for a model fit with ``fit_indices``."""
        check_is_fitted(self, "spreading_")
        samples = prediction_samples(X, self.gram_ is not None)
        with np.errstate(invalid="ignore", divide="ignore"):
            proba = self.spreading_.predict_proba(samples)
        # classes 0 (failure) and 1 (success); a class spreading never reached stays 0
        out = np.zeros((len(samples), 2))
        out[:, self.spreading_.classes_.astype(int)] = proba
        # a grasp whose kernel to every training grasp underflows to 0 gets no label: 1/2
        out[~np.isfinite(out).all(axis=1)] = 0.5
        return out

    def predict(self, X) -> np.ndarray:
        success = self.predict_proba(X)[:, 1] > 0.5
        return self.classes_[success.astype(int)]
