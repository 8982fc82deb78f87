"""Where a run's time goes: job-seconds, CPU seconds and peak memory per stage, from the
benchmark files Snakemake writes for every job (``results/benchmarks``).

A stage is a rule's benchmark folder (or file); the curve jobs are split into the main
curves (one family job per model, or one job per curve where a run has no families), the
unlabeled-size curves (``_u<size>``), the kernel comparison (``_chordal``) and the merges of
their parts. Job-seconds are wall seconds summed over a stage's jobs; on C cores the study's
wall time is roughly their total over C (plus the DAG's serial tail).
"""

from __future__ import annotations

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
        raise ValueError(f"{root}: no benchmark files (run the study first)")
    jobs = pd.DataFrame(rows)
    table = jobs.groupby("stage").agg(
        jobs=("seconds", "size"),
        seconds=("seconds", "sum"),
        cpu=("cpu", "sum"),
        peak_mb=("peak_mb", "max"),
    )
    return table.sort_values("seconds", ascending=False)
