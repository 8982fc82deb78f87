"""The comparison of two runs says byte-identical only where it is, and a stated rename of a
file or a column is compared as renamed, not counted as a difference."""

import subprocess
import sys
from pathlib import Path

import pandas as pd

SCRIPT = Path(__file__).parents[2] / "benchmarks" / "compare_results.py"


def compare(before, after, *options):
    command = [sys.executable, str(SCRIPT), str(before), str(after), *options]
    return subprocess.run(command, capture_output=True, text=True)


def test_a_renamed_file_and_column_compare_as_identical_and_a_change_does_not(tmp_path):
    before, after = tmp_path / "before", tmp_path / "after"
    for run in (before, after):
        (run / "paddle").mkdir(parents=True)
    pd.DataFrame({"id": [1, 2], "epsilon": [0.1, 0.0]}).to_csv(before / "epsilon.csv")
    pd.DataFrame({"id": [1, 2], "ferrari_canny": [0.1, 0.0]}).to_csv(after / "grasp_quality.csv")
    pd.DataFrame({"epsilon_1": [0.5]}).to_parquet(before / "paddle" / "engines.parquet")
    pd.DataFrame({"ferrari_canny_1": [0.5]}).to_parquet(after / "paddle" / "engines.parquet")

    plain = compare(before, after)
    assert plain.returncode == 1 and "in one run only" in plain.stdout
    renamed = [
        "--renamed-file",
        "epsilon=grasp_quality",
        "--renamed-column",
        "epsilon=ferrari_canny",
    ]
    result = compare(before, after, *renamed)
    assert result.returncode == 0, result.stdout
    assert "2 of 2 outputs byte-identical (2 of them once renamed)" in result.stdout

    pd.DataFrame({"ferrari_canny_1": [0.6]}).to_parquet(after / "paddle" / "engines.parquet")
    moved = compare(before, after, *renamed)
    assert moved.returncode == 1 and "FAIL paddle/engines.parquet" in moved.stdout
