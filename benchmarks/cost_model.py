"""A cost model of the study, fit to finished runs: how long a run of N objects with H
hypotheses and U unlabeled grasps takes on C cores, and where a machine's memory runs out.

    python benchmarks/cost_model.py RUN [RUN ...] [--objects N] [--hypotheses H]
        [--unlabeled U] [--cores C] [--memory-gb M]

Each RUN is a folder holding ``results/benchmarks/`` and the ``config.yaml`` it ran with.
Job by job, from Snakemake's benchmark files:

- labeling: seconds per simulated grasp (N H grasps);
- Gram: a + b H^3 seconds per Gram (one per object and kernel), its peak memory
  m0 + k 8 H^2 bytes;
- an SSKLR curve job: a + b R S (u + l)^p seconds for R realizations of S steps on u
  unlabeled and up to l labeled grasps (fits in lockstep over the (u + l)^2 block);
- the rest of the default protocol per offline object (KLR and self-training curves, the
  two selections, solver check, figures) and per on-policy object, scaled by (U / 4000)^p;
- a start-up cost per job.

The prediction is for the default study's shape (config.yaml: one on-policy object, the
rest offline, 20 realizations of 51 steps, the kernel comparison and the unlabeled sizes),
its wall time the job-seconds over C cores.

For any other configuration at the reference's sizes (more objects, replicates, fewer
analyses), job by job from the DAG:

    python benchmarks/cost_model.py --predict CONFIG RUN --reference-config RUN_CONFIG [--measured]

lists the jobs of CONFIG's DAG (``snakemake --dry-run``) and gives each the mean seconds of
the reference run's jobs of the same rule and wildcards other than the object, replicate,
chunk and part (e.g. every ``curves_part_replicate`` job of SSKLR with uncertainty sampling),
or else of the same rule; RUN is a finished run (a clone with its results), RUN_CONFIG the
configuration it ran, e.g. a pilot of CONFIG on one object.
"""

import argparse
import re
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from scipy.optimize import curve_fit

UNLABELED = re.compile(r"_u(\d+)_\d+$")


def jobs(folder: Path) -> pd.DataFrame:
    """One row per benchmarked job: its rule folder, name, seconds, peak MB and sizes."""
    config = yaml.safe_load((folder / "config.yaml").read_text())
    study, dataset = config.get("study", {}), config.get("dataset", {})
    H = config.get("hypotheses", {}).get("count", 6000)
    U = dataset.get("unlabeled", 4000)
    per_job = study.get("realizations_per_job", 20)
    R = min(per_job, study.get("folds", 4) * study.get("train_sets", 5))
    S = study.get("added", 50) + 1
    l = study.get("initial", 10) + S - 1  # noqa: E741
    rows = []
    root = folder / "results" / "benchmarks"
    for path in sorted(root.rglob("*.tsv")):
        table = pd.read_csv(path, sep="\t")
        stage = path.relative_to(root).parts[0].removesuffix(".tsv")
        name = path.stem
        u = int(UNLABELED.search(name).group(1)) if UNLABELED.search(name) else U
        rows.append(
            {
                "run": folder.name,
                "stage": stage,
                "name": name,
                "seconds": float(table["s"].sum()),
                "peak_mb": float(pd.to_numeric(table["max_rss"], errors="coerce").max()),
                "H": H,
                "grasps": H * len(config["objects"]),
                "u": u,
                "U": U,
                "R": R,
                "S": S,
                "l": l,
                "ssklr_curve": stage == "curves"
                and "ssklr" in name
                and bool(re.search(r"_\d+$", name)),
            }
        )
    return pd.DataFrame(rows)


def fit(table: pd.DataFrame) -> dict:
    label = table[table.stage == "label"].groupby("run")
    per_grasp = label["seconds"].sum() / label["grasps"].first()
    grams = table[table.stage == "gram"]
    (g0, g1), _ = curve_fit(lambda H, a, b: a + b * H**3, grams.H, grams.seconds, p0=(1, 1e-10))
    (m0, m1), _ = curve_fit(
        lambda H, a, b: a + b * 8 * H**2 / 1e6, grams.H, grams.peak_mb, p0=(300, 3)
    )
    ssklr = table[table.ssklr_curve]
    size = lambda X, a, b, p: a + b * X[0] * X[1] * ((X[2] + X[3]) / 1000) ** p  # noqa: E731
    X = ssklr[["R", "S", "u", "l"]].to_numpy(float).T
    (c0, c1, power), _ = curve_fit(size, X, ssklr.seconds, p0=(5, 0.01, 2), maxfev=20000)
    return {
        "per_grasp": float(per_grasp.median()),
        "gram": (g0, g1),
        "gram_memory": (m0, m1),
        "curve": (c0, c1, power),
    }


# wildcards that name one instance of a job, not what it computes
INSTANCE = {"object", "replicate", "chunk", "part"}


def dag(config: Path, workdir: Path, forceall=False) -> pd.DataFrame:
    """The jobs of ``config``'s DAG in ``workdir`` (``snakemake --dry-run``): rule, the key of
    what it computes (rule and non-instance wildcards) and its benchmark file."""
    command = ["snakemake", "--dry-run", "--cores", "1", "--configfile", str(config)]
    run = subprocess.run(
        command + (["--forceall"] if forceall else []), cwd=workdir, capture_output=True, text=True
    )
    if run.returncode:
        raise SystemExit(f"snakemake --dry-run of {config} failed:\n{run.stderr[-2000:]}")
    jobs, job = [], None
    for line in run.stdout.splitlines():
        head = re.match(r"^(?:local)?rule (\w+):$", line)
        if head:
            job = {"rule": head.group(1), "wildcards": {}, "benchmark": None}
            jobs.append(job)
        elif job is not None and line.strip().startswith("wildcards:"):
            pairs = line.split(":", 1)[1].split(", ")
            job["wildcards"] = dict(p.strip().split("=", 1) for p in pairs if "=" in p)
        elif job is not None and line.strip().startswith("benchmark:"):
            job["benchmark"] = line.split(":", 1)[1].strip()
    rows = [
        {
            "rule": j["rule"],
            "key": j["rule"]
            + "".join(f" {k}={v}" for k, v in sorted(j["wildcards"].items()) if k not in INSTANCE),
            "object": j["wildcards"].get("object"),
            "benchmark": j["benchmark"],
        }
        for j in jobs
        if j["rule"] != "all"
    ]
    return pd.DataFrame(rows)


def benchmarked(jobs: pd.DataFrame, folder: Path) -> pd.Series:
    """Each job's seconds from its benchmark file under ``folder`` (NaN where none)."""
    return pd.Series(
        [
            float(pd.read_csv(folder / path, sep="\t")["s"].sum())
            if isinstance(path, str) and (folder / path).is_file()
            else np.nan
            for path in jobs["benchmark"]
        ],
        index=jobs.index,
    )


def predict(config: Path, reference: Path, reference_config: Path, cores: int, measured=False):
    """Job-seconds of ``config``'s DAG from the reference run's jobs (module docstring);
    with ``measured``, beside what the run in the working directory took."""
    done = dag(reference_config.resolve(), reference, forceall=True)
    done["seconds"] = benchmarked(done, reference)
    done = done.dropna(subset=["seconds"])
    by_key = done.groupby("key")["seconds"].mean()
    by_rule = done.groupby("rule")["seconds"].mean()
    todo = dag(config.resolve(), Path.cwd(), forceall=True)
    todo["seconds"] = todo["key"].map(by_key).fillna(todo["rule"].map(by_rule))
    unknown = sorted(todo[todo["seconds"].isna()]["rule"].unique())
    columns = {"jobs": ("rule", "size"), "seconds": ("seconds", "sum")}
    shown = ["seconds"]
    if measured:
        todo["measured"] = benchmarked(todo, Path.cwd())
        columns["measured"] = ("measured", "sum")
        shown.append("measured")
    per_rule = todo.groupby("rule").agg(**columns)
    per_object = todo.dropna(subset=["object"]).groupby("object")[shown].sum()
    total = float(todo["seconds"].sum())
    print(per_rule.sort_values("seconds", ascending=False).round(0).to_string())
    print("\nper object (job-seconds):")
    print(per_object.round(0).to_string())
    print(
        f"\n{config}: {len(todo)} jobs, about {total:.0f} job-seconds, {total / cores / 60:.0f} "
        f"min on {cores} cores (from {reference}'s {len(done)} benchmarked jobs)"
        + (f"; no reference for {', '.join(unknown)}" if unknown else "")
    )
    if measured:
        actual = float(todo["measured"].sum())
        print(
            f"measured: {actual:.0f} job-seconds ({actual / total:.2f} of the prediction), "
            f"{int(todo['measured'].notna().sum())} of {len(todo)} jobs benchmarked"
        )


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--predict", type=Path, help="a configuration to predict job by job")
    parser.add_argument(
        "--reference-config", type=Path, help="with --predict: the configuration RUN ran"
    )
    parser.add_argument(
        "--measured",
        action="store_true",
        help="with --predict, run where CONFIG has run: its own job-seconds beside",
    )
    parser.add_argument("runs", type=Path, nargs="+")
    parser.add_argument("--objects", type=int, default=2)
    parser.add_argument("--hypotheses", type=int, default=6000)
    parser.add_argument("--unlabeled", type=int, default=4000)
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--memory-gb", type=float, default=24)
    args = parser.parse_args()
    if args.predict:
        if len(args.runs) != 1 or args.reference_config is None:
            parser.error("--predict takes one RUN and --reference-config")
        predict(args.predict, args.runs[0], args.reference_config, args.cores, args.measured)
        return
    table = pd.concat([jobs(folder) for folder in args.runs], ignore_index=True)
    model = fit(table)
    g0, g1 = model["gram"]
    m0, m1 = model["gram_memory"]
    c0, c1, power = model["curve"]
    print(
        f"labeling {model['per_grasp'] * 1e3:.1f} ms per grasp; a Gram {g0:.1f} s + "
        f"{g1 * 1e9:.3f} s x (H/1000)^3, peak {m0:.0f} MB + {m1:.1f} x 8 H^2 bytes; an SSKLR "
        f"curve job {c0:.1f} s + {c1 * 1e3:.2f} ms x R S ((u + l)/1000)^{power:.2f}"
    )
    # the default study's other jobs, measured on the default run (U = 4000), per object
    default = table[(table.U == 4000) & (table.H == 6000)]
    if default.empty:
        raise SystemExit("one of the runs must be the default study (H = 6000, U = 4000)")
    curve_job = lambda R, S, u, l: c0 + c1 * R * S * ((u + l) / 1000) ** power  # noqa: E731
    known = default.stage.isin(["label", "gram"]) | default.ssklr_curve
    rest = default[~known]
    online = rest[rest.stage == "onpolicy"].seconds.sum()
    offline = rest[rest.stage != "onpolicy"].seconds.sum()

    H, U, N = args.hypotheses, args.unlabeled, args.objects
    n_offline, n_online = max(1, N - 1), 1 if N > 1 else 0
    scale = ((U + 60) / 4060) ** power
    sizes = [250, 500, 1000, 2000]
    parts = {
        "labeling": model["per_grasp"] * N * H,
        "Grams": (N + n_offline) * (g0 + g1 * H**3),
        "SSKLR curves": n_offline
        * (4 * curve_job(20, 51, U, 60) + sum(2 * curve_job(20, 51, u, 60) for u in sizes)),
        "the rest": n_offline * offline * scale + n_online * online * scale,
    }
    total = sum(parts.values())
    print(
        f"{N} objects ({n_offline} offline, {n_online} on-policy) x {H} hypotheses x {U} "
        f"unlabeled: about {total:.0f} job-seconds, {total / args.cores / 60:.0f} min on "
        f"{args.cores} cores (" + ", ".join(f"{k} {v:.0f} s" for k, v in parts.items()) + ")"
    )
    gram_gb = (m0 + m1 * 8 * H**2 / 1e6) / 1e3
    limit = np.sqrt((args.memory_gb * 1e3 - m0) * 1e6 / (8 * m1))
    block_limit = np.sqrt(args.memory_gb * 1e9 / 12) - 200
    print(
        f"memory: the Gram job needs about {gram_gb:.1f} GB at H = {H}; {args.memory_gb:g} GB "
        f"hold H up to about {limit:.0f}; the lockstep block (12 (U + 200)^2 bytes) U up to "
        f"about {block_limit:.0f} (beyond either, the low-rank option: rank=r, LowRankGram)"
    )


if __name__ == "__main__":
    main()
