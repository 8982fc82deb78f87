"""Atomic outputs: every file is written beside its target and renamed into place, so an
interrupted run never leaves a half-written file that looks complete."""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def atomic_output(path):
    """Yield a temporary path next to ``path``; rename it to ``path`` when the block succeeds."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        yield Path(tmp)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_parquet(table, path) -> None:
    with atomic_output(path) as tmp:
        table.to_parquet(tmp, index=False)


def write_json(data, path) -> None:
    with atomic_output(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2) + "\n")


def write_csv(table, path, float_format="%.6g") -> None:
    with atomic_output(path) as tmp:
        table.to_csv(tmp, index=False, float_format=float_format)


def read_table(path, columns):
    """A Parquet table with at least ``columns``; a missing one raises ``ValueError`` naming
    the file and the columns."""
    import pandas as pd

    table = pd.read_parquet(path)
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ValueError(f"{path}: missing columns {', '.join(missing)}")
    return table
