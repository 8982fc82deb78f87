"""Atomic outputs and the results folder's lock."""

import subprocess
import sys

import pytest

from graspstudy.base.io import FOLDER_LOCK, atomic_output, lock_folder, read_json


def test_an_interrupted_write_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "table.csv"
    path.write_text("before\n")
    with pytest.raises(RuntimeError):
        with atomic_output(path) as tmp:
            tmp.write_text("half")
            raise RuntimeError("killed")
    assert path.read_text() == "before\n" and sorted(tmp_path.iterdir()) == [path]


def test_a_folder_held_by_another_process_is_refused_and_free_once_it_ends(tmp_path):
    code = (
        "import sys\nfrom graspstudy.base.io import lock_folder\n"
        f"lock_folder({str(tmp_path)!r})\nprint('held', flush=True)\nsys.stdin.read()\n"
    )
    holder = subprocess.Popen(
        [sys.executable, "-c", code], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    )
    assert holder.stdout.readline().strip() == "held"
    with pytest.raises(ValueError, match=f"is in use by process {holder.pid} on "):
        lock_folder(tmp_path)
    holder.communicate("")  # it ends: the lock goes with it
    lock_folder(tmp_path)  # this process holds it now
    assert (tmp_path / FOLDER_LOCK).read_text().startswith("process ")


def test_json_with_missing_keys_or_not_an_object_is_named(tmp_path):
    path = tmp_path / "state.json"
    path.write_text("[1, 2]")
    with pytest.raises(ValueError, match="state.json: expected a JSON object with model"):
        read_json(path, ("model",))
    path.write_text("{")
    with pytest.raises(ValueError, match="state.json: not JSON"):
        read_json(path)
