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
from pathlib import Path

import pandas as pd

from graspstudy.study.costs import stages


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
