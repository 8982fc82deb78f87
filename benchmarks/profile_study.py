"""Where a study's time goes: job-seconds and peak memory per stage, from Snakemake's
benchmark files, optionally beside an earlier run's (with the ratio of their job-seconds).

    python benchmarks/profile_study.py [results/benchmarks] [--before OTHER/results/benchmarks]

A stage is a rule's benchmark folder (or file); the curve jobs are split into the main
curves (one family job per model, or one job per curve where a run has no families), the
unlabeled-size curves (``_u<size>``), the kernel comparison (``_chordal``) and
the merges of their parts. Job-seconds are wall seconds summed over a stage's jobs; on C
cores the study's wall time is roughly their total over C (plus the DAG's serial tail).
"""

import argparse
import re
from pathlib import Path

import pandas as pd

CURVE_PART = re.compile(r"_\d+$")


def stage(path: Path, root: Path) -> str:
    """The stage a benchmark file belongs to."""
    parts = path.relative_to(root).parts
    if len(parts) == 1:
        return path.stem
    if parts[0] != "curves":
        return parts[0]
    if path.stem.endswith("_family"):  # one job for a model's main curves
        return "curves"
    if not CURVE_PART.search(path.stem):
        return "curves (merge)"
    if re.search(r"_u\d+_\d+$", path.stem):
        return "curves (unlabeled sizes)"
    if "_chordal_" in path.stem:
        return "curves (chordal)"
    return "curves"


def stages(root: Path) -> pd.DataFrame:
    """Per stage: jobs, job-seconds, CPU seconds and the largest peak resident memory."""
    rows = []
    for path in sorted(root.rglob("*.tsv")):
        table = pd.read_csv(path, sep="\t")
        rows.append(
            {
                "stage": stage(path, root),
                "seconds": table["s"].sum(),
                "cpu": pd.to_numeric(table["cpu_time"], errors="coerce").sum(),
                "peak_mb": pd.to_numeric(table["max_rss"], errors="coerce").max(),
            }
        )
    if not rows:
        raise SystemExit(f"{root}: no benchmark files (run the study first)")
    jobs = pd.DataFrame(rows)
    table = jobs.groupby("stage").agg(
        jobs=("seconds", "size"),
        seconds=("seconds", "sum"),
        cpu=("cpu", "sum"),
        peak_mb=("peak_mb", "max"),
    )
    return table.sort_values("seconds", ascending=False)


def markdown(table: pd.DataFrame) -> str:
    columns = list(table.columns)
    lines = ["| stage | " + " | ".join(columns) + " |", "|---" * (len(columns) + 1) + "|"]
    for name, row in table.iterrows():
        cells = [
            "" if pd.isna(row[c]) else f"{row[c]:.2f}" if "/" in c else f"{row[c]:.0f}"
            for c in columns
        ]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("benchmarks", type=Path, nargs="?", default=Path("results/benchmarks"))
    parser.add_argument("--before", type=Path, help="an earlier run's benchmark folder")
    args = parser.parse_args()
    after = stages(args.benchmarks)
    if args.before is None:
        table = after
    else:
        before = stages(args.before)
        table = pd.concat(
            {
                "before jobs": before["jobs"],
                "after jobs": after["jobs"],
                "before s": before["seconds"],
                "after s": after["seconds"],
                "before MB": before["peak_mb"],
                "after MB": after["peak_mb"],
            },
            axis=1,
        ).sort_values("before s", ascending=False)
    total = table.sum(numeric_only=True)
    for column in table.columns:
        if column.endswith("MB") or column == "peak_mb":
            total[column] = table[column].max()
    table.loc["total"] = total
    if args.before is not None:  # after over before, per stage and in all
        table.insert(4, "after/before", table["after s"] / table["before s"])
    print(markdown(table))


if __name__ == "__main__":
    main()
