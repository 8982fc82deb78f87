"""Compare two runs of the study: which outputs are byte-identical, and where they are not,
whether every queried grasp is the same and how far the numbers moved.

    python benchmarks/compare_results.py BEFORE/results AFTER/results

Tables (Parquet, CSV) that differ are compared column by column: integer and text columns
must be equal, float columns are reported by their largest absolute difference. JSON files
are compared value by value the same way. Exit status 1 if a table's shape, an integer or
text column, or a queried grasp differs, or a number moved by more than --tolerance.
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

SKIP = ("logs", "benchmarks", "parts")  # parts: how curves were cut into jobs


def outputs(root: Path) -> list[Path]:
    return sorted(
        p.relative_to(root)
        for p in root.rglob("*")
        if p.suffix in (".parquet", ".csv", ".json")
        and p.is_file()
        and not set(p.relative_to(root).parts) & set(SKIP)
    )


def read(path: Path):
    if path.suffix == ".parquet":
        return pd.read_parquet(path)
    if path.suffix == ".csv":
        return pd.read_csv(path)
    return json.loads(path.read_text())


def table_difference(a: pd.DataFrame, b: pd.DataFrame) -> tuple[float, list[str]]:
    """(largest float difference, the columns that differ otherwise)."""
    if list(a.columns) != list(b.columns) or len(a) != len(b):
        return np.inf, ["shape or columns"]
    largest, other = 0.0, []
    for column in a.columns:
        x, y = a[column], b[column]
        if x.dtype.kind == "f" and y.dtype.kind == "f":
            both = x.isna() & y.isna()
            if (x.isna() != y.isna()).any():
                other.append(column)
            largest = max(largest, float(np.abs(x[~both] - y[~both]).max() or 0.0))
        elif not x.equals(y):
            other.append(column)
    return largest, other


def json_difference(a, b, at="") -> tuple[float, list[str]]:
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            return np.inf, [at or "keys"]
        parts = [json_difference(a[k], b[k], f"{at}.{k}") for k in a]
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return np.inf, [at]
        parts = [json_difference(x, y, f"{at}[{i}]") for i, (x, y) in enumerate(zip(a, b))]
    elif isinstance(a, float) and isinstance(b, (int, float)):
        return abs(a - b), []
    else:
        return 0.0, [] if a == b else [at]
    return max([0.0] + [p[0] for p in parts]), [c for p in parts for c in p[1]]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--tolerance", type=float, default=1e-9)
    args = parser.parse_args()
    before, after = outputs(args.before), outputs(args.after)
    missing = sorted(set(before) ^ set(after))
    identical, moved, failed = 0, [], [f"{m}: in one run only" for m in missing]
    for relative in sorted(set(before) & set(after)):
        a, b = args.before / relative, args.after / relative
        if a.read_bytes() == b.read_bytes():
            identical += 1
            continue
        x, y = read(a), read(b)
        largest, other = (
            json_difference(x, y) if relative.suffix == ".json" else table_difference(x, y)
        )
        moved.append((str(relative), largest, other))
        if other or largest > args.tolerance:
            failed.append(f"{relative}: differs in {other or 'values'} (max |d| {largest:.2e})")
    print(f"{identical} of {len(set(before) & set(after))} outputs byte-identical")
    for name, largest, other in moved:
        note = f"; also {', '.join(other)}" if other else ""
        print(f"  {name}: every number within {largest:.2e}{note}")
    for line in failed:
        print(f"FAIL {line}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
