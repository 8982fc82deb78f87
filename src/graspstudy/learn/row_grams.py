"""The process-wide cache of the projected Gram a model fit on grasp rows needs: the last
row set's, reused by the next fit on the same rows (an active-learning loop refits on one
pool every query)."""

from __future__ import annotations

import hashlib

import numpy as np

from .kernels import ProjectedGram, bandwidths, joint_kernel


class RowGrams:
    """The projected Gram of the last row set a model was fit on, for the next fit.

    The rows are put in a canonical (lexicographic) order first, and the default bandwidths
    are those of that order: a fit depends on the set of rows and which of them are
    labeled, not on the order they come in, and a refit on the same rows in any order (an
    active-learning loop passes the same pool every query, with one more label) reuses the
    eigendecomposition instead of repeating it (seconds at a few thousand rows).
    """

    def __init__(self):
        self.key, self.gram = None, None

    def get(self, rows, sigma_s, sigma_r, rotation):
        """(the Gram of ``rows`` in canonical order, each row's position in it)."""
        order = np.lexsort(rows.T[::-1])
        canonical = np.ascontiguousarray(rows[order])
        position = np.empty(len(rows), dtype=int)
        position[order] = np.arange(len(rows))
        if sigma_s is None or sigma_r is None:
            sigma_s, sigma_r = bandwidths(canonical, rotation)
        digest = hashlib.sha256(canonical.tobytes()).hexdigest()
        key = (digest, float(sigma_s), float(sigma_r), rotation)
        if key != self.key:
            self.key, self.gram = None, None  # one Gram at a time: it is n x n
            K = joint_kernel(canonical, canonical, sigma_s, sigma_r, rotation)
            self.gram = ProjectedGram.from_matrix(canonical, K, sigma_s, sigma_r, rotation, None)
            self.key = key
        return self.gram, position


ROW_GRAMS = RowGrams()  # one per process: fits on grasp rows share it
