"""The joint position/rotation kernel of Sec. III-A and its positive semidefinite projection."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import scipy.linalg
from scipy.spatial.distance import cdist, pdist

from ..base.grasps import as_grasp_rows, standardize_positions
from ..base.io import atomic_output
from ..base.names import ROTATIONS

# Above this many points, bandwidths use a fixed-seed subsample (about 2 million pairs).
BANDWIDTH_SUBSAMPLE = 2000
BANDWIDTH_SEED = 0
# Eigenvalues below this fraction of the largest count as zero in the projection.
PROJECTION_RTOL = 1e-10
# what a saved Gram holds (ProjectedGram.save)
GRAM_KEYS = (
    "points",
    "bandwidths",
    "rotation",
    "matrix",
    "head_values",
    "head_vectors",
    "negative_mass",
    "rank",
)


def _check_rotation(rotation: str) -> None:
    if rotation not in ROTATIONS:
        raise ValueError(f"rotation must be one of {ROTATIONS}, got {rotation!r}")


def quaternion_dots(A, B) -> np.ndarray:
    """|r_a . r_b| for all pairs, clipped to [0, 1]: invariant to q -> -q (double cover)."""
    return np.minimum(1.0, np.abs(A[:, 3:] @ B[:, 3:].T))


def rotation_distance(A, B) -> np.ndarray:
    """f_ab = arccos(min(1, |r_a . r_b|)), the smaller angle over the double cover, in [0, pi/2]."""
    A = as_grasp_rows(A, "A")
    B = as_grasp_rows(B, "B")
    return np.arccos(quaternion_dots(A, B))


def _rotation_exponent(A, B, rotation: str) -> np.ndarray:
    """The squared rotational distance that enters the Gaussian: f^2 or sin^2 f."""
    dots = quaternion_dots(A, B)
    if rotation == "geodesic":
        return np.arccos(dots) ** 2
    return 1.0 - dots**2


def joint_kernel(A, B, sigma_s: float, sigma_r: float, rotation: str = "geodesic") -> np.ndarray:
    """The joint kernel of Sec. III-A between grasp rows ``A`` (m, 7) and ``B`` (k, 7).

    ``exp(-|s_a - s_b|^2 / (2 sigma_s^2) - f_ab^2 / (2 sigma_r^2))`` with the geodesic
    angle ``f_ab`` (the paper's kernel, not positive semidefinite in general), or with
    ``sin^2 f_ab = 1 - (r_a . r_b)^2`` for ``rotation="chordal"``, a Gaussian of the
    chordal distance between rotations that is positive semidefinite.
    """
    _check_rotation(rotation)
    if not (sigma_s > 0 and sigma_r > 0):
        raise ValueError(f"bandwidths must be positive, got sigma_s={sigma_s}, sigma_r={sigma_r}")
    A = as_grasp_rows(A, "A")
    B = as_grasp_rows(B, "B")
    exponent = cdist(A[:, :3], B[:, :3], "sqeuclidean") / (2 * sigma_s**2)
    exponent += _rotation_exponent(A, B, rotation) / (2 * sigma_r**2)
    return np.exp(-exponent)


def bandwidths(X, rotation: str = "geodesic") -> tuple[float, float]:
    """(sigma_s, sigma_r): standard deviations of the pairwise distances over all pairs a < b.

    sigma_s from the position distances |s_a - s_b|, sigma_r from the rotational ones
    (f_ab, or sin f_ab for the chordal kernel), as in Sec. III-A. Sets larger than
    ``BANDWIDTH_SUBSAMPLE`` points use a subsample of that size drawn with seed
    ``BANDWIDTH_SEED``, so the result is deterministic.
    """
    _check_rotation(rotation)
    X = as_grasp_rows(X)
    if len(X) < 3:
        raise ValueError(f"bandwidths need at least 3 grasp rows, got {len(X)}")
    if len(X) > BANDWIDTH_SUBSAMPLE:
        rng = np.random.default_rng(BANDWIDTH_SEED)
        X = X[np.sort(rng.choice(len(X), BANDWIDTH_SUBSAMPLE, replace=False))]
    sigma_s = float(pdist(X[:, :3]).std())
    upper = np.triu_indices(len(X), k=1)
    angles = np.arccos(quaternion_dots(X, X)[upper])
    sigma_r = float((angles if rotation == "geodesic" else np.sin(angles)).std())
    if sigma_s == 0 or sigma_r == 0:
        raise ValueError("bandwidths: all positions or all rotations are identical")
    return sigma_s, sigma_r


RECENT_BLOCKS = 6  # a curve step's: the fit's (and its single-precision copy), validation,
# test and pool predictions, and one to spare
SPARE = 64  # rows and columns of room a block keeps for the grasps queried next


class _GrowingBlock:
    """matrix[rows][:, cols] in a buffer with room to append rows and columns: an active-
    learning curve asks, step after step, for the previous block plus the queried grasp."""

    def __init__(self, matrix, rows, cols, dtype, symmetric=False):
        self.rows, self.cols, self.dtype = rows, cols, dtype
        self.symmetric = symmetric
        self.buffer = np.empty((len(rows) + SPARE, len(cols) + SPARE), dtype=dtype)
        self.buffer[: len(rows), : len(cols)] = gather(matrix, rows, cols, symmetric)

    def view(self):
        view = self.buffer[: len(self.rows), : len(self.cols)]
        view.flags.writeable = False
        return view

    def extend(self, matrix, rows, cols, dtype):
        """The block for ``rows``, ``cols`` if they append at most one entry each to this
        block's and it has room (writing only the new row and column); else None."""
        if dtype != self.dtype or not (_appends(self.rows, rows) and _appends(self.cols, cols)):
            return None
        if len(rows) > self.buffer.shape[0] or len(cols) > self.buffer.shape[1]:
            return None
        if len(rows) > len(self.rows):
            self.buffer[len(rows) - 1, : len(cols)] = matrix[rows[-1], cols]
        if len(cols) > len(self.cols):  # a column of a symmetric matrix is read as its row
            column = matrix[cols[-1], rows] if self.symmetric else matrix[rows, cols[-1]]
            self.buffer[: len(rows), len(cols) - 1] = column
        self.rows, self.cols = rows, cols
        return self.view()


# a block of at least TALL_ROWS rows and TALL times more rows than columns is gathered by
# its columns (below that, element by element is as fast)
TALL, TALL_ROWS = 4, 500


def gather(matrix, rows, cols, symmetric=False) -> np.ndarray:
    """``matrix[np.ix_(rows, cols)]``, the same values. A tall block of a ``symmetric``
    matrix (thousands of grasps scored against a training set of a hundred) is read as the
    transpose of its few long rows: whole rows, not one element at a time, and more than
    ten times faster."""
    if symmetric and len(rows) >= TALL_ROWS and TALL * len(cols) <= len(rows):
        return np.take(matrix.take(cols, axis=0), rows, axis=1).T
    return matrix[np.ix_(rows, cols)]


def _appends(old, new) -> bool:
    """Whether ``new`` is ``old`` or ``old`` with one more entry at the end."""
    return len(new) - len(old) in (0, 1) and len(new) > 1 and np.array_equal(new[: len(old)], old)


def prediction_samples(X, on_gram: bool) -> np.ndarray:
    """The samples a model whose scikit-learn estimator sees Gram indices (one float column)
    when fit on a Gram, or grasp rows otherwise, predicts on: integer indices ``X`` for the
    first, grasp rows (or a frame of them) for the second; the other kind is refused with
    a clear error."""
    if not hasattr(X, "columns"):
        X = np.asarray(X)
    if not hasattr(X, "columns") and X.ndim == 1 and np.issubdtype(X.dtype, np.integer):
        if not on_gram:
            raise ValueError("this model was fit on grasp rows: pass rows, not indices")
        return X.astype(float)[:, None]
    if on_gram:
        raise ValueError("this model was fit on a Gram: pass integer indices into it")
    return as_grasp_rows(X)


@dataclass
class ProjectedGram:
    """The kernel matrix of a point set, projected onto the positive semidefinite cone.

    ``matrix`` is ``K+ = V max(W, 0) V'`` (eigenvalues below ``PROJECTION_RTOL`` times the
    largest count as zero). Every principal block of it is PSD, so every fit on a subset of
    ``points`` is a concave problem. ``head_values``/``head_vectors`` keep the largest
    eigenpairs, largest first: the Newton solver builds its preconditioner from them.
    """

    points: np.ndarray
    sigma_s: float
    sigma_r: float
    rotation: str
    matrix: np.ndarray
    head_values: np.ndarray
    head_vectors: np.ndarray
    negative_mass: float  # sum of |W| over the negative eigenvalues the projection removed
    rank: int
    # the last few blocks taken, grown in place of gathered anew (see `block`)
    _recent: list = field(default_factory=list, init=False, repr=False, compare=False)
    # the raw kernel among the points asked for so far (see `raw_block`)
    _raw: RawKernel | None = field(default=None, init=False, repr=False, compare=False)
    # whether matrix equals its transpose exactly (checked once, by the first block taken)
    _symmetric: bool | None = field(default=None, init=False, repr=False, compare=False)

    def raw_block(self, rows, columns) -> np.ndarray:
        """The raw (unprojected) joint kernel between the points ``rows`` and ``columns``,
        kept and grown as new points are asked for: LabelSpreading's fits on one object
        (every step, realization and grid point) share the unlabeled set, and its kernel
        takes longer than the spreading."""
        if self._raw is None:
            self._raw = RawKernel(self)
        return self._raw.block(rows, columns)

    @classmethod
    def compute(
        cls,
        points,
        sigma_s: float,
        sigma_r: float,
        rotation: str = "geodesic",
        head_size: int | None = 1500,
    ):
        """Kernel matrix of ``points``, its eigendecomposition and projection.

        ``head_size`` eigenpairs are kept (``None``: all that count as nonzero).
        """
        points = as_grasp_rows(points, "points")
        K = joint_kernel(points, points, sigma_s, sigma_r, rotation)
        return cls.from_matrix(points, K, sigma_s, sigma_r, rotation, head_size)

    @classmethod
    def from_matrix(cls, points, K, sigma_s, sigma_r, rotation, head_size=1500):
        """Project the kernel matrix ``K`` of ``points`` (overwritten) onto the PSD cone."""
        # divide and conquer (LAPACK's syevd): 0.87 of the default driver's time at 6000
        # points on one core, the same eigenpairs to rounding; no subset of them is cheaper
        # (the tridiagonal reduction, 0.4 of the whole, is paid either way)
        W, V = scipy.linalg.eigh(K, overwrite_a=True, check_finite=False, driver="evd")
        kept = W > PROJECTION_RTOL * W[-1]
        Vk = V[:, kept]
        matrix = (Vk * W[kept]) @ Vk.T
        matrix = (matrix + matrix.T) / 2
        head = np.flatnonzero(kept)[::-1][:head_size]
        return cls(
            points=points,
            sigma_s=float(sigma_s),
            sigma_r=float(sigma_r),
            rotation=rotation,
            matrix=matrix,
            head_values=W[head].copy(),
            head_vectors=np.ascontiguousarray(V[:, head]),
            negative_mass=float(-W[W < 0].sum()),
            rank=int(kept.sum()),
        )

    @classmethod
    def of_hypotheses(
        cls, rows, rotation: str = "geodesic", name: str = "hypotheses", bandwidth_scale=1.0
    ):
        """The Gram of an object's hypotheses as the study learns on them: positions
        standardized (Sec. V-A), bandwidths from the points (Sec. III-A), both times
        ``bandwidth_scale`` (the wider grid's multiplier; 1 as in the paper)."""
        if not bandwidth_scale > 0:
            raise ValueError(f"bandwidth_scale must be positive, got {bandwidth_scale!r}")
        points = standardize_positions(as_grasp_rows(rows, name))
        sigma_s, sigma_r = bandwidths(points, rotation)
        if bandwidth_scale != 1:
            sigma_s, sigma_r = sigma_s * bandwidth_scale, sigma_r * bandwidth_scale
        return cls.compute(points, sigma_s, sigma_r, rotation)

    def two_hop(self):
        """The two-hop Gram K2 = K+ K+ / n over these n points: k2(x, x') = (1/n) sum_h
        k(x, h) k(h, x'), one kernel step to every point and one on, the smoother kernel that
        spreading labels through unlabeled grasps (SSKLR's soft labels) and fitting on them
        amounts to. The same eigenvectors, each eigenvalue w^2 / n (PSD, none removed)."""
        n = len(self.points)
        matrix = self.matrix @ self.matrix / n
        return ProjectedGram(
            points=self.points,
            sigma_s=self.sigma_s,
            sigma_r=self.sigma_r,
            rotation=self.rotation,
            matrix=(matrix + matrix.T) / 2,
            head_values=self.head_values**2 / n,
            head_vectors=self.head_vectors,
            negative_mass=0.0,
            rank=self.rank,
        )

    def summary(self) -> dict:
        """Size, kernel, bandwidths, rank and the negative spectral mass removed."""
        return {
            "points": len(self.points),
            "rotation": self.rotation,
            "sigma_s": self.sigma_s,
            "sigma_r": self.sigma_r,
            "rank": self.rank,
            "negative_mass": self.negative_mass,
            "negative_mass_fraction": self.negative_mass_fraction,
        }

    @property
    def holds_range_basis(self) -> bool:
        """Whether the kept eigenvectors span the whole range of ``matrix``."""
        return self.head_vectors.shape[1] == self.rank

    @property
    def negative_mass_fraction(self) -> float:
        """The removed negative spectral mass relative to the trace of K (the point count)."""
        return self.negative_mass / len(self.points)

    def block(self, rows, cols=None, dtype=np.float64) -> np.ndarray:
        """``matrix[rows][:, cols]``, read-only. Blocks that extend a recent one by a row
        and a column (an active-learning step) are grown in place, not gathered anew."""
        rows = np.asarray(rows)
        cols = rows if cols is None else np.asarray(cols)
        for k, entry in enumerate(self._recent):
            view = entry.extend(self.matrix, rows, cols, dtype)
            if view is not None:
                self._recent.insert(0, self._recent.pop(k))
                return view
        if self._symmetric is None:
            self._symmetric = bool(np.array_equal(self.matrix, self.matrix.T))
        entry = _GrowingBlock(self.matrix, rows, cols, dtype, self._symmetric)
        self._recent = [entry] + self._recent[: RECENT_BLOCKS - 1]
        return entry.view()

    def save(self, path) -> None:
        """Write atomically (a temporary file renamed into place)."""
        with atomic_output(path) as tmp, open(tmp, "wb") as fh:
            np.savez(
                fh,
                points=self.points,
                bandwidths=np.array([self.sigma_s, self.sigma_r]),
                rotation=np.array(self.rotation),
                matrix=self.matrix,
                head_values=self.head_values,
                head_vectors=self.head_vectors,
                negative_mass=np.array(self.negative_mass),
                rank=np.array(self.rank),
            )

    @classmethod
    def load(cls, path):
        """The Gram saved by :meth:`save`; a missing file, or one that is not such a Gram,
        raises ``ValueError`` naming the file."""
        path = Path(path)
        if not path.is_file():
            raise ValueError(f"{path}: no such file")
        import zipfile

        try:
            f = np.load(path, allow_pickle=False)
        except (OSError, ValueError, EOFError, zipfile.BadZipFile):
            raise ValueError(f"{path}: not a Gram (.npz) file") from None
        with f:
            missing = [k for k in GRAM_KEYS if k not in f.files]
            if missing:
                raise ValueError(f"{path}: not a Gram file, no {missing[0]!r}")
            try:
                return cls._of_file(f)
            except (OSError, ValueError, EOFError, KeyError, IndexError, zipfile.BadZipFile):
                raise ValueError(f"{path}: not a Gram (.npz) file: a part is unreadable") from None

    @classmethod
    def _of_file(cls, f):
        return cls(
            points=f["points"],
            sigma_s=float(f["bandwidths"][0]),
            sigma_r=float(f["bandwidths"][1]),
            rotation=str(f["rotation"]),
            matrix=f["matrix"],
            head_values=f["head_values"],
            head_vectors=f["head_vectors"],
            negative_mass=float(f["negative_mass"]),
            rank=int(f["rank"]),
        )

    def is_of(self, rows) -> bool:
        """Whether this is the Gram of the grasp rows ``rows`` (its points are theirs,
        standardized as :meth:`of_hypotheses` does): the same number of grasps is not enough."""
        points = standardize_positions(as_grasp_rows(rows, "rows"))
        return points.shape == self.points.shape and np.allclose(points, self.points, atol=1e-9)


class RawKernel:
    """The raw joint kernel among the points of one Gram that have been asked for, grown by
    the new ones (:meth:`ProjectedGram.raw_block`)."""

    def __init__(self, gram):
        self.gram, self.members = gram, np.zeros(0, dtype=int)
        self.at, self.matrix = np.full(len(gram.points), -1), np.zeros((0, 0))

    def block(self, rows, columns) -> np.ndarray:
        gram = self.gram
        new = np.setdiff1d(np.union1d(rows, columns), self.members)
        if len(new):
            P, old = gram.points, self.members
            kernel = lambda a, b: joint_kernel(  # noqa: E731
                P[a], P[b], gram.sigma_s, gram.sigma_r, gram.rotation
            )
            across = kernel(new, old)
            self.matrix = np.block([[self.matrix, across.T], [across, kernel(new, new)]])
            self.at[new] = np.arange(len(old), len(old) + len(new))
            self.members = np.concatenate([old, new])
        return self.matrix[np.ix_(self.at[rows], self.at[columns])]
