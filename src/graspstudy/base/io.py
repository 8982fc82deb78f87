"""Atomic outputs: every file is written beside its target and renamed into place, so an
interrupted run never leaves a half-written file that looks complete."""

from __future__ import annotations

import json
import os
import socket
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


def _exists(path) -> Path:
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such file")
    return path


def read_table(path, columns=()):
    """A Parquet table (or a CSV one, by its ``.csv`` suffix) with at least ``columns``; a
    missing file, a file that is not such a table or a missing column raises
    ``ValueError`` naming the file (and the columns)."""
    import pandas as pd

    path = _exists(path)
    kind = "CSV" if path.suffix == ".csv" else "Parquet"
    try:
        table = pd.read_csv(path) if kind == "CSV" else pd.read_parquet(path)
    except Exception as error:  # pyarrow's errors have no common base beyond this
        raise ValueError(f"{path}: not a {kind} table ({_first_line(error)})") from None
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ValueError(f"{path}: missing columns {', '.join(missing)}")
    return table


def read_json(path, keys=()) -> dict | list:
    """A JSON document; with ``keys``, an object holding each of them. A missing file,
    text that is not JSON or a missing key raises ``ValueError`` naming the file (and the
    key)."""
    path = _exists(path)
    try:
        data = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as error:
        raise ValueError(f"{path}: not JSON ({error})") from None
    if keys and not isinstance(data, dict):
        raise ValueError(f"{path}: expected a JSON object with {', '.join(keys)}")
    missing = [k for k in keys if k not in data]
    if missing:
        raise ValueError(f"{path}: missing key {missing[0]!r}")
    return data


def _first_line(error) -> str:
    text = str(error).strip().splitlines()
    return text[0][:200] if text else type(error).__name__


def merge_tables(tables: dict, keys) -> pd.DataFrame:  # noqa: F821
    """One table of the chunk tables ``tables`` (path -> table), ordered by ``keys``: every
    chunk must have the first one's columns, and no row's keys may appear twice (each
    failure raises ``ValueError`` naming the chunk, or the keys)."""
    import pandas as pd

    paths = list(tables)
    columns = list(tables[paths[0]].columns)
    for path in paths[1:]:
        if list(tables[path].columns) != columns:
            extra = sorted(set(tables[path].columns) ^ set(columns))
            raise ValueError(
                f"{path}: its columns differ from {paths[0]}'s"
                + (f" ({', '.join(map(str, extra[:5]))})" if extra else " (their order)")
            )
    table = pd.concat(list(tables.values()), ignore_index=True)
    table = table.sort_values(list(keys), kind="stable").reset_index(drop=True)
    if table.duplicated(list(keys)).any():
        raise ValueError(f"chunks overlap: a row's {', '.join(keys)} appears twice")
    return table


FOLDER_LOCK = ".graspstudy.lock"
_HELD = []  # the locks this process holds: open files, closed (and released) at its end


def lock_folder(folder) -> None:
    """Hold an exclusive lock on ``folder`` (a run's results folder) for the rest of this
    process's life, however it ends, so that a second run writing there, from another
    working directory, stops instead of mixing its outputs with this one's. ``ValueError``
    naming the holder where another process holds it."""
    import fcntl

    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    handle = open(folder / FOLDER_LOCK, "a+")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        handle.seek(0)
        holder = handle.read().strip() or "another run"
        handle.close()
        raise ValueError(
            f"results: {folder} is in use by {holder}: wait for it to end, or give another folder"
        ) from None
    handle.seek(0)
    handle.truncate()
    handle.write(f"process {os.getpid()} on {socket.gethostname()} in {os.getcwd()}\n")
    handle.flush()
    _HELD.append(handle)


def outputs_apart(outputs: dict, inputs: dict) -> None:
    """Each output a file of its own: never an input, never another output, never a folder
    (checked before any work, so nothing a user keeps is written over)."""
    taken = {Path(path).resolve(): name for name, path in inputs.items() if path is not None}
    for name, path in outputs.items():
        if Path(path).is_dir():
            raise ValueError(f"{name}: {path} is a folder, not a file")
        key = Path(path).resolve()
        if key in taken:
            raise ValueError(f"{name}: {path} is {taken[key]} too: an output never replaces it")
        taken[key] = name
