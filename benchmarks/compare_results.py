"""Compare two runs of the study: which outputs are byte-identical, and where they are not,
whether every queried grasp is the same and how far the numbers moved.

    python benchmarks/compare_results.py BEFORE/results AFTER/results
    python benchmarks/compare_results.py BEFORE/results AFTER/results --contract [--report R.md]
    python benchmarks/compare_results.py BEFORE/results AFTER/results \
        --renamed-file epsilon=grasp_quality --renamed-column epsilon=ferrari_canny

``--contract`` checks the tolerance contract of a change that may move results within the
solver's precision (docs/speed.md, "Equality across a change") and prints its report:

- labels: per object, the share of grasps whose success and outcome are identical (at least
  99.5 %), every changed grasp, and the held share after within the Wilson 95 % interval of
  before's;
- selections: every chosen hyperparameter identical, or the tie shown (the grid's mean
  errors of both choices);
- curves: every curve's mean at each checkpoint within one standard error (over
  realizations) of before's, for every measure the curve has;
- claims.csv: every verdict identical; summary.csv: every paired estimate (``diff_...``)
  within its standard error (its 95 % interval's half-width over 1.96) of before's.

Tables (Parquet, CSV) that differ are compared column by column: integer and text columns
must be equal, float columns are reported by their largest absolute difference. JSON files
are compared value by value the same way. A change that renames a file or a column says so
(``--renamed-file``, ``--renamed-column OLD=NEW``: a part of before's file names, a part of
before's column names between underscores); such a table counts as identical where its
content is, once renamed. Exit status 1 if a table's shape, an integer or
text column, or a queried grasp differs, or a number moved by more than --tolerance.
"""

import argparse
import json
import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from graspstudy.base.names import CHECKPOINTS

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


LABEL_SHARE = 0.995  # of each object's grasps whose success and outcome must be identical
# curve columns that are measures (their mean over realizations is what the contract holds)
NOT_MEASURES = {"realization", "fold", "step", "round", "n_labeled", "queried", "unlabeled"}


def wilson(successes: int, n: int) -> tuple[float, float]:
    from scipy.stats import binomtest

    interval = binomtest(int(successes), int(n)).proportion_ci(0.95, method="wilson")
    return interval.low, interval.high


def label_contract(before: Path, after: Path, path: Path) -> tuple[list[str], list[str]]:
    """(report lines, failures) for one object's labels."""
    a, b = pd.read_parquet(before / path), pd.read_parquet(after / path)
    both = a.merge(b, on="id", suffixes=("_before", "_after"))
    if len(both) != len(a) or len(both) != len(b):
        return [], [f"{path}: not the same grasps"]
    same = (both["success_before"] == both["success_after"]) & (
        both["outcome_before"] == both["outcome_after"]
    )
    share = float(same.mean())
    held_a, held_b = int(a["success"].sum()), int(b["success"].sum())
    low, high = wilson(held_a, len(a))
    inside = low <= held_b / len(b) <= high
    lines = [
        f"| {path.parent} | {len(a)} | {int(same.sum())} ({share:.2%}) | {held_a / len(a):.4f} "
        f"[{low:.4f}, {high:.4f}] | {held_b / len(b):.4f} |"
    ]
    changed = both[~same]
    failures = []
    if share < LABEL_SHARE:
        failures.append(f"{path}: {share:.2%} of labels identical, under {LABEL_SHARE:.1%}")
    if not inside:
        failures.append(f"{path}: held share {held_b / len(b):.4f} outside [{low:.4f}, {high:.4f}]")
    details = [
        f"  - {path.parent} grasp {row.id}: {row.outcome_before} -> {row.outcome_after}"
        for row in changed.itertuples()
    ]
    return lines + details, failures


def selection_contract(before: Path, after: Path, path: Path) -> tuple[list[str], list[str]]:
    a, b = json.loads((before / path).read_text()), json.loads((after / path).read_text())
    lines, failures = [], []
    for grid in ("paper", "wide"):
        if grid not in a:
            continue
        if a[grid] == b.get(grid):
            lines.append(f"| {path} | {grid} | {a[grid]} | identical |")
            continue
        errors = {}
        for name, doc in (("before", a), ("after", b)):
            table = pd.DataFrame(doc.get("grid", []))
            for label, choice in (("chosen before", a[grid]), ("chosen after", b.get(grid))):
                if choice is None or table.empty:
                    continue
                keys = [k for k in choice if k in table.columns]
                match = table.loc[(table[keys] == pd.Series(choice)[keys]).all(axis=1)]
                if len(match):
                    errors[(name, label)] = float(match["mean_error"].iloc[0])
        tie = errors.get(("after", "chosen before")) == errors.get(("after", "chosen after"))
        lines.append(
            f"| {path} | {grid} | {a[grid]} -> {b.get(grid)} | "
            + ("a tie: " if tie else "")
            + ", ".join(f"{n} run's error at {lab}: {e:.6f}" for (n, lab), e in errors.items())
            + " |"
        )
        if not tie:
            failures.append(f"{path}: {grid} choice {a[grid]} -> {b.get(grid)}, not a tie")
    return lines, failures


def curve_contract(before: Path, after: Path, path: Path) -> tuple[int, int, list[str]]:
    """(checks, held, failures): each measure's mean at each checkpoint within one standard
    error of before's."""
    a, b = pd.read_parquet(before / path), pd.read_parquet(after / path)
    measures = [
        c for c in a.columns if c not in NOT_MEASURES and a[c].dtype.kind == "f" and c in b.columns
    ]
    checks, held, failures = 0, 0, []
    a, b = a.replace([np.inf, -np.inf], np.nan), b.replace([np.inf, -np.inf], np.nan)
    for step in CHECKPOINTS:
        x, y = a[a["step"] == step], b[b["step"] == step]
        if x.empty:
            continue
        if len(x) != len(y):
            failures.append(f"{path}: step {step} has {len(x)} rows before, {len(y)} after")
            continue
        for column in measures:
            mean_a, mean_b = x[column].mean(), y[column].mean()
            if np.isnan(mean_a) and np.isnan(mean_b):
                continue
            se = x[column].std() / np.sqrt(x[column].count())
            checks += 1
            if abs(mean_b - mean_a) <= max(se, 1e-12) or (np.isnan(se) and mean_a == mean_b):
                held += 1
            else:
                failures.append(
                    f"{path}: {column} at {step} moved {mean_b - mean_a:+.4g} (SE {se:.3g})"
                )
    return checks, held, failures


def summary_contract(before: Path, after: Path) -> tuple[int, int, list[str]]:
    """summary.csv's paired estimates (``diff_...@k``, one model or strategy against
    another) within their standard error of before's, the half-width of before's 95 %
    interval over 1.96; its means are the curves' (checked there)."""
    a, b = pd.read_csv(before / "summary.csv"), pd.read_csv(after / "summary.csv")
    keys = [c for c in ("object", "kernel", "model", "strategy") if c in a.columns]
    both = a.merge(b, on=keys, suffixes=("", "_after"), how="left", indicator=True)
    missing = int((both["_merge"] != "both").sum())
    failures = [f"summary.csv: {missing} rows missing after"] if missing else []
    checks = held = 0
    for column in a.columns:
        estimate = re.fullmatch(r"diff_(.*)@(\d+)", column)
        if not estimate:
            continue
        rest, step = estimate.groups()
        se = (both[f"ci_high_{rest}@{step}"] - both[f"ci_low_{rest}@{step}"]) / (2 * 1.96)
        moved = (both[f"{column}_after"] - both[column]).abs()
        absent = both[column].isna() & both[f"{column}_after"].isna()
        ok = absent | (moved <= np.maximum(se.fillna(0), 1e-12))
        checks += int((~absent).sum())
        held += int((ok & ~absent).sum())
        for row in both[~ok].itertuples():
            key = ", ".join(str(getattr(row, k)) for k in keys)
            failures.append(f"summary.csv: {column} of ({key}) moved beyond its SE")
    return checks, held, failures


def claims_contract(before: Path, after: Path) -> tuple[int, list[str]]:
    a, b = pd.read_csv(before / "claims.csv"), pd.read_csv(after / "claims.csv")
    keys = [c for c in ("object", "grid", "claim", "measure", "setting") if c in a.columns]
    both = a.merge(b, on=keys, suffixes=("", "_after"), how="outer", indicator="found")
    changed = both[(both["found"] != "both") | (both["verdict"] != both["verdict_after"])]
    failures = [
        f"claims.csv: ({', '.join(str(row[k]) for k in keys)}) {row['verdict']} -> "
        f"{row['verdict_after']}"
        for _, row in changed.iterrows()
    ]
    return len(both), failures


def contract(before: Path, after: Path) -> tuple[list[str], list[str]]:
    """The tolerance contract's report (markdown lines) and its failures."""
    lines = [
        "## Labels",
        "",
        "| object | grasps | identical | held before [Wilson 95 %] | held after |",
        "|---|---|---|---|---|",
    ]
    failures, details = [], []
    for path in sorted(p.relative_to(before) for p in before.glob("*/labels.parquet")):
        rows, failed = label_contract(before, after, path)
        lines.append(rows[0])
        details += rows[1:]
        failures += failed
    lines += ["", "Changed labels:" if details else "No label changed.", *details]
    lines += ["", "## Selections", "", "| file | grid | choice | |", "|---|---|---|---|"]
    for path in sorted(p.relative_to(before) for p in before.glob("*/selection/*.json")):
        if (after / path).exists():
            rows, failed = selection_contract(before, after, path)
            lines += rows
            failures += failed
    checks = held = 0
    curve_files = sorted(p.relative_to(before) for p in before.glob("*/curves/*.parquet"))
    curve_files = [p for p in curve_files if not p.name.endswith("_test.parquet")]
    for path in curve_files:
        if not (after / path).exists():
            failures.append(f"{path}: missing after")
            continue
        c, h, failed = curve_contract(before, after, path)
        checks, held, failures = checks + c, held + h, failures + failed
    lines += [
        "",
        "## Curves",
        "",
        f"{held} of {checks} checkpoint means (every measure of "
        f"{len(curve_files)} curves) within one standard error of before's.",
    ]
    c, h, failed = summary_contract(before, after)
    failures += failed
    n, failed_claims = claims_contract(before, after)
    failures += failed_claims
    lines += [
        "",
        "## Summary and claims",
        "",
        f"summary.csv: {h} of {c} estimates within their standard error of before's.",
        f"claims.csv: {n - len(failed_claims)} of {n} verdicts identical.",
    ]
    return lines, failures


def renaming(pairs: list[str]) -> list[tuple[str, str]]:
    """``OLD=NEW`` pairs, each a whole part of a name (between ``_``, ``/`` or ``.``)."""
    return [tuple(pair.split("=", 1)) for pair in pairs]


def rename(name: str, renames) -> str:
    for old, new in renames:
        name = re.sub(rf"(?<![A-Za-z0-9]){re.escape(old)}(?![A-Za-z0-9])", new, name)
    return name


def read_renamed(path: Path, columns):
    """A table or JSON document with its columns (keys) renamed."""
    data = read(path)
    if isinstance(data, pd.DataFrame):
        return data.rename(columns=lambda c: rename(c, columns))
    return data


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path)
    parser.add_argument("after", type=Path)
    parser.add_argument("--tolerance", type=float, default=1e-9)
    parser.add_argument("--contract", action="store_true", help="check the tolerance contract")
    parser.add_argument("--report", type=Path, help="write the contract's report here too")
    parser.add_argument("--renamed-file", action="append", default=[], metavar="OLD=NEW")
    parser.add_argument("--renamed-column", action="append", default=[], metavar="OLD=NEW")
    args = parser.parse_args()
    files, columns = renaming(args.renamed_file), renaming(args.renamed_column)
    if args.contract:
        lines, failures = contract(args.before, args.after)
        lines += ["", "## Failures" if failures else "The contract holds.", ""]
        lines += [f"- {f}" for f in failures]
        text = "\n".join(lines) + "\n"
        print(text, end="")
        if args.report is not None:
            args.report.write_text(text)
        sys.exit(1 if failures else 0)
    before = {Path(rename(str(p), files)): p for p in outputs(args.before)}
    after = outputs(args.after)
    missing = sorted(set(before) ^ set(after))
    identical, moved, failed = 0, [], [f"{m}: in one run only" for m in missing]
    renamed = []
    for relative in sorted(set(before) & set(after)):
        a, b = args.before / before[relative], args.after / relative
        if a.read_bytes() == b.read_bytes():
            identical += 1
            continue
        x, y = read_renamed(a, columns), read(b)
        same = x.equals(y) if isinstance(x, pd.DataFrame) else x == y
        if same and (before[relative] != relative or columns):
            identical += 1
            renamed.append(f"  {before[relative]} -> {relative}: identical once renamed")
            continue
        largest, other = (
            json_difference(x, y) if relative.suffix == ".json" else table_difference(x, y)
        )
        moved.append((str(relative), largest, other))
        if other or largest > args.tolerance:
            failed.append(f"{relative}: differs in {other or 'values'} (max |d| {largest:.2e})")
    once = f" ({len(renamed)} of them once renamed)" if renamed else ""
    print(f"{identical} of {len(set(before) & set(after))} outputs byte-identical{once}")
    for line in renamed:
        print(line)
    for name, largest, other in moved:
        note = f"; also {', '.join(other)}" if other else ""
        print(f"  {name}: every number within {largest:.2e}{note}")
    for line in failed:
        print(f"FAIL {line}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
