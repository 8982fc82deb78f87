"""Hypotheses from a file: grasps of any sampler (antipodal, a learned sampler, another
hand's planner) as a Parquet or CSV table of 7-D poses in the object frame, read by column
name (``x, y, z, qw, qx, qy, qz``, scalar first; a scalar-last table is reordered), in place
of the paper's ECV pairs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ..base.grasps import GRASP_COLUMNS, as_grasp_rows, check_ids, check_positions
from ..base.io import read_table
from .hypotheses import PAIR_COLUMNS

KNOWN_COLUMNS = ("id", *PAIR_COLUMNS)  # beside the grasp columns; anything else is refused
# a file's grasps are checked by every Snakemake invocation and held by the hypotheses job:
# a million is some hundred times a study's hypotheses, and checked in seconds
MAX_GRASPS = 1_000_000


def _row_count(path) -> int:
    """The rows of a grasp file, counted without reading it (a CSV's lines, less its header)."""
    if path.suffix == ".parquet":
        import pyarrow.parquet as pq

        try:
            return pq.ParquetFile(path).metadata.num_rows
        except Exception:  # not Parquet: read_table names it
            return 0
    with open(path, "rb") as handle:
        return max(
            0, sum(block.count(b"\n") for block in iter(lambda: handle.read(1 << 20), b"")) - 1
        )


def read_grasp_file(path) -> pd.DataFrame:
    """The grasps of ``path`` (``.parquet``, or ``.csv``): ``source_id`` (the file's ``id``
    column, else the row number), the seven grasp columns (quaternions to the sign qw >= 0),
    and the ECV pair columns where the file has them all. A bad column, row or id raises
    ``ValueError`` naming the file."""
    path = Path(path)
    if path.suffix not in (".parquet", ".csv"):
        raise ValueError(f"{path}: a grasp file is .parquet or .csv, not {path.suffix or 'none'!r}")
    rows = _row_count(path)
    if rows > MAX_GRASPS:
        raise ValueError(f"{path}: {rows} grasps, more than {MAX_GRASPS}: give a sample of them")
    table = read_table(path)
    rows = as_grasp_rows(table, str(path), other_columns=KNOWN_COLUMNS)
    check_positions(rows, str(path))
    if len(rows) < 2:
        raise ValueError(f"{path}: {len(rows)} grasps, need at least 2")
    rows[rows[:, 3] < 0, 3:] *= -1  # q and -q are one rotation: the canonical sign qw >= 0
    grasps = pd.DataFrame(rows, columns=list(GRASP_COLUMNS))
    if "id" in table.columns:
        ids = table["id"]
        check_ids(ids, str(path))
        grasps.insert(0, "source_id", ids.to_numpy(dtype=np.int64))
    else:
        grasps.insert(0, "source_id", np.arange(len(rows), dtype=np.int64))
    if all(column in table.columns for column in PAIR_COLUMNS):
        for column in PAIR_COLUMNS:
            grasps[column] = table[column].to_numpy()
    return grasps


def hypotheses_from_file(path, n: int, seed=0) -> pd.DataFrame:
    """``n`` hypotheses from the grasp file ``path``: a seeded sample of its rows (all of them
    when it holds ``n``) in file order, ``id`` 0..n-1 as every hypotheses table has, and
    ``source_id`` naming each row of the file."""
    grasps = read_grasp_file(path)
    if len(grasps) < n:
        raise ValueError(
            f"{path}: {len(grasps)} grasps, hypotheses.count asks for {n} (set it to at most "
            f"{len(grasps)})"
        )
    if len(grasps) > n:
        keep = np.sort(np.random.default_rng(seed).choice(len(grasps), n, replace=False))
        grasps = grasps.iloc[keep]
    table = grasps.reset_index(drop=True)
    table.insert(0, "id", np.arange(n))
    return table
