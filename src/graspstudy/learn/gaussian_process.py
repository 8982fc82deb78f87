"""The probabilistic kernel baseline: Gaussian-process classification (scikit-learn's
``GaussianProcessClassifier``, Laplace approximation) with the study's joint kernel.

The paper's title claims "probabilistic discriminative models"; GP classification is the
reference probabilistic kernel classifier. Its kernel is the joint position/rotation kernel
of Sec. III-A as a scikit-learn ``Kernel`` (``JointKernel`` on grasp rows), or, on an
object's Gram, the projected Gram's entries (``GramKernel`` on Gram indices: positive
semidefinite, as a GP's covariance must be), scaled by the prior variance ``amplitude`` of
the latent function (the GP's counterpart of KLR's 1 / epsilon). The bandwidths are fixed,
as the other models' are; the amplitude is selected on the paper's folds.
"""

from __future__ import annotations

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process.kernels import ConstantKernel, Kernel
from sklearn.utils.validation import check_is_fitted

from ..base.names import ROTATIONS
from .inputs import CLASSES, encode_labels, record_input, split_labeled
from .kernels import bandwidths, joint_kernel, prediction_samples

AMPLITUDES = (1.0, 3.0, 10.0, 30.0, 100.0)  # the selection grid of the prior variance


class _FixedKernel(Kernel):
    """A kernel without hyperparameters to fit: its gradient is empty, and cloning it (as
    the classifier does at every fit) returns it, not a copy of what it holds."""

    def __sklearn_clone__(self):
        return self

    def is_stationary(self):
        return False

    def _with_gradient(self, K, eval_gradient):
        return (K, np.empty((*K.shape, 0))) if eval_gradient else K


class JointKernel(_FixedKernel):
    """The joint kernel of Sec. III-A between grasp rows (x, y, z, qw, qx, qy, qz):
    ``graspstudy.learn.kernels.joint_kernel`` with bandwidths ``sigma_s``, ``sigma_r``."""

    def __init__(self, sigma_s=1.0, sigma_r=1.0, rotation="geodesic"):
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation

    def __call__(self, X, Y=None, eval_gradient=False):
        X = np.asarray(X, dtype=float)
        Y = X if Y is None else np.asarray(Y, dtype=float)
        K = joint_kernel(X, Y, self.sigma_s, self.sigma_r, self.rotation)
        return self._with_gradient(K, eval_gradient)

    def diag(self, X):
        return np.ones(len(X))  # k(x, x) = 1 for both factors


class GramKernel(_FixedKernel):
    """The projected Gram's entries between Gram indices (one column of them)."""

    def __init__(self, gram=None):
        self.gram = gram

    def __call__(self, X, Y=None, eval_gradient=False):
        rows = np.asarray(X)[:, 0].astype(int)
        columns = rows if Y is None else np.asarray(Y)[:, 0].astype(int)
        K = self.gram.matrix[np.ix_(rows, columns)]
        return self._with_gradient(K, eval_gradient)

    def diag(self, X):
        rows = np.asarray(X)[:, 0].astype(int)
        return self.gram.matrix[rows, rows].copy()


class JointGaussianProcess(ClassifierMixin, BaseEstimator):
    """GP classification on the joint kernel, with the study's fit contract (grasp rows, or
    Gram indices through ``fit_indices``). ``amplitude``: the latent function's prior
    variance. Bandwidths default to those of the training rows; on a Gram, to its own."""

    uses_unlabeled = False

    def __init__(self, amplitude=10.0, sigma_s=None, sigma_r=None, rotation="geodesic"):
        self.amplitude = amplitude
        self.sigma_s = sigma_s
        self.sigma_r = sigma_r
        self.rotation = rotation

    def _fit(self, kernel, samples, y):
        if not self.amplitude > 0:
            raise ValueError(f"amplitude must be positive, got {self.amplitude!r}")
        if self.rotation not in ROTATIONS:
            raise ValueError(f"rotation must be one of {ROTATIONS}, got {self.rotation!r}")
        classes, labels = encode_labels(y, len(samples))
        covariance = ConstantKernel(self.amplitude, "fixed") * kernel
        self.gp_ = GaussianProcessClassifier(covariance, optimizer=None).fit(samples, labels)
        self.classes_ = classes
        self.n_features_in_ = 7
        return self

    def fit(self, X, y, X_unlabeled=None):
        """Fit on grasp rows ``X`` with labels ``y`` (any two classes; rows with a missing
        label, and ``X_unlabeled``, are not used)."""
        classes, rows, y, _ = split_labeled(X, y, X_unlabeled)
        if self.sigma_s is None or self.sigma_r is None:
            sigma_s, sigma_r = bandwidths(rows, self.rotation)
        else:
            sigma_s, sigma_r = self.sigma_s, self.sigma_r
        self.gram_ = None
        self._fit(JointKernel(sigma_s, sigma_r, self.rotation), rows, y)
        self.classes_ = classes  # the user's: the fit saw them as -1/+1
        record_input(self, X)
        return self

    def fit_indices(self, gram, labeled, y, unlabeled=(), warm_start=None):
        """Fit on the grasps ``labeled`` of a ``ProjectedGram`` (its projected kernel)."""
        if gram.rotation != self.rotation:
            raise ValueError(
                f"rotation={self.rotation!r} differs from the Gram's {gram.rotation!r}"
            )
        self.gram_ = gram
        index = np.asarray(labeled, dtype=int).astype(float)[:, None]
        return self._fit(GramKernel(gram), index, y)

    def predict_proba(self, X) -> np.ndarray:
        """p(y | x), columns for ``classes_``; ``X``: grasp rows (or a frame of them), or
        integer indices into the Gram for a model fit with ``fit_indices``."""
        check_is_fitted(self, "gp_")
        samples = prediction_samples(X, self.gram_ is not None)
        proba = self.gp_.predict_proba(samples)  # columns in the order of gp_.classes_
        out = np.zeros((len(samples), 2))
        out[:, np.searchsorted(CLASSES, self.gp_.classes_)] = proba
        return out

    def latent_mean_and_variance(self, X) -> tuple[np.ndarray, np.ndarray]:
        """The Laplace posterior's mean and variance of the latent function at ``X`` (as
        :meth:`predict_proba` takes it), the success class positive: what GP-UCB and
        Thompson sampling score."""
        check_is_fitted(self, "gp_")
        mean, variance = self.gp_.latent_mean_and_variance(
            prediction_samples(X, self.gram_ is not None)
        )
        sign = 1.0 if self.gp_.classes_[-1] == CLASSES[-1] else -1.0
        return sign * mean, variance

    def predict(self, X) -> np.ndarray:
        proba = self.predict_proba(X)
        return self.classes_[(proba[:, 1] > proba[:, 0]).astype(int)]
