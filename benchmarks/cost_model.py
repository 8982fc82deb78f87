"""A cost model of the study, fit to finished runs: how long a run of N objects with H
hypotheses and U unlabeled grasps takes on C cores, and where a machine's memory runs out.

    python benchmarks/cost_model.py RUN [RUN ...] [--objects N --hypotheses H --unlabeled U
                                                    --realizations R --cores C --memory-gb M]

Each RUN is a folder holding ``results/benchmarks/`` and the ``config.yaml`` it ran with.
The job-seconds of every run are split into four parts, each proportional to what drives
it (the exponents are the algorithms', the coefficients are fit by least squares):

- labeling: simulated grasps, N H;
- Grams: the eigendecomposition of each H x H kernel matrix, H^3 per Gram;
- learning: SSKLR fit-steps times (U + labeled)^2, the size of the shared Gram block
  (learning curves, model selection, the on-policy refits, the solver check);
- per job: a fixed start-up cost (Python, imports, loading inputs) per Snakemake job.

Wall time on C cores is about the total over C. Memory: the Gram job holds about five
H x H float64 matrices (8 H^2 bytes each); the largest peak of the runs is fit the same way.
"""

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

sys.path.insert(0, str(Path(__file__).parent))
from profile_study import stages  # noqa: E402

PARTS = ("labeling", "Grams", "learning", "per job")
LEARNING = ("curves", "curves (chordal)", "curves (unlabeled sizes)", "select", "select_nested",
            "onpolicy", "solver_check", "affordance")
GRID = 12  # the paper's SSKLR grid: 4 K x 3 epsilon


def sizes(config: dict) -> dict:
    """The sizes that drive the cost, from a run's config (the schema's defaults where a key
    is left out)."""
    study, dataset = config.get("study", {}), config.get("dataset", {})
    onpolicy = config.get("onpolicy", {})
    objects = list(config["objects"])
    offline = study.get("offline", objects[:1])
    online = onpolicy.get("objects", [])
    kernels = study.get("kernel_comparison", ["klr", "ssklr"])
    R = study.get("folds", 4) * study.get("train_sets", 5)
    steps = study.get("added", 50) + 1
    strategies = len(study.get("strategies", ["random", "uncertainty"]))
    labeled = 2 * dataset.get("per_class", 100)
    U = dataset.get("unlabeled", 4000)
    H = config.get("hypotheses", {}).get("count", 6000)
    grams = len(set(offline) | set(online)) + (len(offline) if kernels else 0)
    curves = strategies * (1 + ("ssklr" in kernels))
    params = {"seeds": 10, "queries": 15, **onpolicy.get("params", {})}
    # SSKLR fit-steps, each weighed by its shared block (u + labeled)^2
    block = lambda u: (u + labeled) ** 2  # noqa: E731
    fits = len(offline) * (
        R * steps * curves * block(U)
        + sum(R * steps * strategies * block(u) for u in study.get("unlabeled_sizes", []))
        + GRID * R * 4 * block(U)  # the paper's selection and the nested one (3 R inner)
    ) + len(online) * params["seeds"] * 2 * (params["queries"] + 1) * block(U)
    return {"grasps": len(objects) * H, "gram_work": grams * H**3, "fit_work": fits, "H": H}


def run_table(folder: Path) -> dict:
    config = yaml.safe_load((folder / "config.yaml").read_text())
    table = stages(folder / "results" / "benchmarks")
    seconds = table["seconds"]
    row = {
        "run": folder.name,
        **sizes(config),
        "jobs": int(table["jobs"].sum()),
        "labeling": float(seconds.get("label", 0)),
        "Grams": float(seconds.get("gram", 0)),
        "learning": float(sum(seconds.get(s, 0) for s in LEARNING)),
        "total": float(seconds.sum()),
        "gram_peak_mb": float(table["peak_mb"].get("gram", np.nan)),
    }
    row["other"] = row["total"] - row["labeling"] - row["Grams"] - row["learning"]
    return row


def fit(runs: pd.DataFrame) -> dict:
    """Coefficients: seconds per grasp, per H^3, per unit of fit work, per job."""
    X = runs[["grasps", "gram_work", "fit_work", "jobs"]].to_numpy(float)
    y = runs["total"].to_numpy(float)
    # each part's own measurement fixes its coefficient; the per-job cost takes the rest
    per_grasp = (runs["labeling"] / runs["grasps"]).median()
    per_gram = (runs["Grams"] / runs["gram_work"]).median()
    per_fit = np.linalg.lstsq(X[:, 2:3], runs["learning"].to_numpy(float), rcond=None)[0][0]
    rest = y - X[:, :3] @ [per_grasp, per_gram, per_fit]
    per_job = float(np.median(rest / X[:, 3]))
    peak = (runs["gram_peak_mb"] * 1e6 / (8 * runs["H"] ** 2)).max()
    return {"per_grasp": per_grasp, "per_gram": per_gram, "per_fit": per_fit,
            "per_job": per_job, "gram_matrices": peak}


def predict(model: dict, config: dict, jobs: int) -> dict:
    s = sizes(config)
    parts = {
        "labeling": model["per_grasp"] * s["grasps"],
        "Grams": model["per_gram"] * s["gram_work"],
        "learning": model["per_fit"] * s["fit_work"],
        "per job": model["per_job"] * jobs,
    }
    return parts


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", type=Path, nargs="+")
    parser.add_argument("--objects", type=int, default=2)
    parser.add_argument("--hypotheses", type=int, default=6000)
    parser.add_argument("--unlabeled", type=int, default=4000)
    parser.add_argument("--realizations", type=int, default=20)
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--memory-gb", type=float, default=24)
    args = parser.parse_args()
    runs = pd.DataFrame([run_table(folder) for folder in args.runs])
    model = fit(runs)
    print(runs[["run", "grasps", "H", "jobs", "labeling", "Grams", "learning", "other",
                "total"]].round(0).to_string(index=False))
    print(
        f"\nfit: {model['per_grasp'] * 1e3:.1f} ms per simulated grasp; "
        f"{model['per_gram'] * 1e12:.2f} s per Gram per (1000 hypotheses)^3; "
        f"{model['per_fit'] * 1e9:.3g} s per 1e9 units of fit work (fit-steps x (u + l)^2); "
        f"{model['per_job']:.1f} s per job; the Gram job peaks at "
        f"{model['gram_matrices']:.1f} x 8 H^2 bytes"
    )
    for _, run in runs.iterrows():
        config = yaml.safe_load((Path(args.runs[int(_)]) / "config.yaml").read_text())
        predicted = sum(predict(model, config, run["jobs"]).values())
        print(f"  {run['run']}: measured {run['total']:.0f} job-s, model {predicted:.0f}")
    # the asked-for run: the default study's shape at these sizes
    config = yaml.safe_load(Path("config.yaml").read_text())
    objects = {f"object_{k}": {} for k in range(args.objects)}
    config.update(objects=objects, hypotheses={"count": args.hypotheses})
    config["dataset"]["unlabeled"] = args.unlabeled
    config["study"]["offline"] = list(objects)[: max(1, args.objects - 1)]
    config["onpolicy"]["objects"] = list(objects)[-1:] if args.objects > 1 else []
    config["study"]["folds"], config["study"]["train_sets"] = 4, max(1, args.realizations // 4)
    jobs = int(runs["jobs"].max() * args.objects / 2)
    parts = predict(model, config, jobs)
    total = sum(parts.values())
    print(
        f"\n{args.objects} objects x {args.hypotheses} hypotheses x {args.unlabeled} "
        f"unlabeled, {args.realizations} realizations: about {total:.0f} job-seconds, "
        f"{total / args.cores / 60:.0f} min on {args.cores} cores ("
        + ", ".join(f"{k} {v / total:.0%}" for k, v in parts.items())
        + ")"
    )
    limit = np.sqrt(args.memory_gb * 1e9 / (8 * model["gram_matrices"]))
    print(
        f"memory: the Gram job needs about {model['gram_matrices'] * 8 * args.hypotheses**2 / 1e9:.1f} GB "
        f"at H = {args.hypotheses}; {args.memory_gb:g} GB hold H up to about {limit:.0f} "
        "(beyond that, the low-rank option: KLR/SSKLR(rank=r), LowRankGram)"
    )


if __name__ == "__main__":
    main()
