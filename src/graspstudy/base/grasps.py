"""Grasp rows ``x, y, z, qw, qx, qy, qz`` (object frame, metres, unit quaternion scalar first).

Validation lives here, at the boundary, so the numerical core can assume clean input: rows
come as arrays in that column order or as frames read by their column names.
"""

from __future__ import annotations

import numpy as np

from .params import shown

GRASP_COLUMNS = ("x", "y", "z", "qw", "qx", "qy", "qz")
QUATERNION_TOLERANCE = 1e-3
# m from the object's origin: a grasp farther away is a unit or frame mistake (positions
# of 1e300 would standardize to 0 and pass for the object's centre)
MAX_POSITION = 10.0
ARROW_LENGTH = 0.03  # m: approach arrows (figures, recordings) end at the grasp position


def as_grasp_rows(X, name: str = "X", other_columns=()) -> np.ndarray:
    """Return ``X`` as a float (n, 7) array, or raise ``ValueError`` naming the bad row.

    A frame (anything with ``columns``: pandas, polars) is read by its column names, so a
    scalar-last one (``qx, qy, qz, qw``: scipy's and ROS's order) is reordered; columns
    neither of the seven nor among ``other_columns`` (a caller's known extras, ignored) are
    refused, as are missing ones.
    """
    if hasattr(X, "columns"):
        X = _frame_rows(X, name, other_columns)
    X = np.asarray(X, dtype=float)
    if X.ndim != 2:
        raise ValueError(
            f"{name}: expected grasp rows of shape (n, 7) with columns "
            f"{', '.join(GRASP_COLUMNS)}; got shape {X.shape}"
        )
    bad = ~np.isfinite(X).all(axis=1)
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"{name}: row {row} has a non-finite value (NaN or inf): {X[row].tolist()}"
        )
    if X.shape[1] != 7:
        raise ValueError(
            f"{name}: got {X.shape[1]} feature(s) (shape {X.shape}); grasp rows have 7: "
            f"{', '.join(GRASP_COLUMNS)}"
        )
    norms = np.linalg.norm(X[:, 3:], axis=1)
    off = np.abs(norms - 1.0) > QUATERNION_TOLERANCE
    if off.any():
        row = int(np.flatnonzero(off)[0])
        raise ValueError(
            f"{name}: row {row} has a quaternion of norm {norms[row]:.6g}; "
            f"unit quaternions (qw, qx, qy, qz) must be within {QUATERNION_TOLERANCE} of norm 1"
        )
    return X


def _frame_rows(frame, name, other_columns) -> np.ndarray:
    columns = [str(column) for column in frame.columns]
    repeated = sorted({column for column in columns if columns.count(column) > 1})
    if repeated:
        raise ValueError(f"{name}: column {shown(repeated[0])} appears more than once")
    expected = f"expected columns {', '.join(GRASP_COLUMNS)} (in any order)"
    missing = [column for column in GRASP_COLUMNS if column not in columns]
    if missing:
        raise ValueError(f"{name}: no column {', '.join(missing)}; {expected}")
    unknown = [c for c in columns if c not in GRASP_COLUMNS and c not in other_columns]
    if unknown:
        raise ValueError(f"{name}: unknown column {shown(unknown[0])}; {expected}")
    return np.column_stack([_numbers(frame[column], column, name) for column in GRASP_COLUMNS])


def _numbers(values, column, name) -> np.ndarray:
    """A column as floats; a value that is no number raises ``ValueError`` naming its row."""
    try:
        return np.asarray(values, dtype=float)
    except (TypeError, ValueError):
        import pandas as pd

        bad = pd.to_numeric(pd.Series(values), errors="coerce").isna() & pd.Series(values).notna()
        row = int(np.flatnonzero(bad.to_numpy())[0])
        raise ValueError(
            f"{name}: row {row} has {column} {shown(pd.Series(values).iloc[row])}, not a number"
        ) from None


def check_positions(rows: np.ndarray, name: str) -> None:
    """Refuse a grasp row whose position lies over :data:`MAX_POSITION` m from the origin
    along an axis."""
    far = np.abs(rows[:, :3]).max(axis=1) > MAX_POSITION
    if far.any():
        row = int(np.flatnonzero(far)[0])
        raise ValueError(
            f"{name}: row {row}'s position {rows[row, :3].tolist()} lies over {MAX_POSITION:g} m "
            "from the object's origin: positions are in m, in the object frame"
        )


def as_labels(y, n: int, name: str = "y", both_classes: bool = True) -> np.ndarray:
    """Return labels as an int array of -1/+1 of length ``n``, or raise ``ValueError``."""
    y = np.asarray(y)
    if y.ndim != 1 or len(y) != n:
        raise ValueError(f"{name}: expected {n} labels, got shape {y.shape}")
    bad = ~((y == 1) | (y == -1))  # np.isin's sort costs more than the fit at this size
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        label = np.asarray(y[row]).tolist()
        raise ValueError(f"{name}: row {row} has label {label!r}; labels must be -1 or +1")
    y = y.astype(int)
    if both_classes and not ((y == 1).any() and (y == -1).any()):
        raise ValueError(f"{name}: both classes (-1 and +1) must be present, got only {y[0]:+d}")
    return y


def standardize_positions(X, reference=None) -> np.ndarray:
    """Positions to zero mean and unit variance per axis (Sec. V-A), quaternions unchanged.

    The statistics come from ``reference`` (default ``X`` itself), so an object's hypotheses
    and any subset of them share one scaling.
    """
    X = as_grasp_rows(X)
    ref = X if reference is None else as_grasp_rows(reference, "reference")
    mean = ref[:, :3].mean(axis=0)
    std = ref[:, :3].std(axis=0)
    std[std == 0] = 1.0
    out = X.copy()
    out[:, :3] = (X[:, :3] - mean) / std
    return out


def approach_arrows(rows, length=ARROW_LENGTH):
    """(tails, vectors) of arrows along each grasp's approach axis z ending at its position."""
    from scipy.spatial.transform import Rotation

    rows = np.asarray(rows, dtype=float)
    z = Rotation.from_quat(rows[:, 3:], scalar_first=True).as_matrix()[:, :, 2]
    return rows[:, :3] - length * z, length * z


def check_ids(ids, name: str) -> None:
    """A column of grasp ids: 64-bit integers (a larger one would wrap negative), each once."""
    import pandas as pd

    if not pd.api.types.is_integer_dtype(ids):
        raise ValueError(f"{name}: column id holds {ids.dtype} values, not integers")
    out = ids > np.iinfo(np.int64).max
    if out.any():
        row = int(np.flatnonzero(out.to_numpy())[0])
        raise ValueError(f"{name}: row {row} has id {ids.iloc[row]}, above 2^63 - 1 (a 64-bit id)")
    repeated = ids[ids.duplicated()]
    if len(repeated):
        raise ValueError(f"{name}: id {repeated.iloc[0]} appears more than once")
