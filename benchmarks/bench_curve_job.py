"""Where one curve job's time goes: its products with the shared Gram block (the lockstep
rounds of every fit, by precision and by how many fits shared the round) against the rest.

    python benchmarks/bench_curve_job.py [results] [--object table_tennis_paddle]
        [--model ssklr] [--strategy uncertainty]

Runs the study's curve job for one model and strategy on a finished run (its Gram, dataset,
labels and selection, the protocol of its ``config.yaml``) on one core, writing the curve to a
temporary folder, and checks it against the run's curve byte for byte. The products are the
work that the same results fix: the same fits, Newton iterations and rounds ask for the same
products, and a product summed another way rounds apart.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, as a Snakemake job, before numpy
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from collections import defaultdict  # noqa: E402
from pathlib import Path  # noqa: E402

import yaml  # noqa: E402

from graspstudy.base.seeds import derive_seed  # noqa: E402
from graspstudy.cli import main as graspstudy  # noqa: E402
from graspstudy.learn.lockstep import SharedUnlabeled  # noqa: E402
from graspstudy.study.config import checked_config  # noqa: E402

SCHEMA = Path(__file__).resolve().parents[1] / "workflow" / "schemas" / "config.schema.yaml"


def timed_products(log):
    """SharedUnlabeled.products, timed into ``log[(precision, rows)] = [calls, seconds]``."""
    products = SharedUnlabeled.products

    def timed(self, precision, requests, positions):
        start = time.perf_counter()
        result = products(self, precision, requests, positions)
        entry = log[(precision, len(requests))]
        entry[0] += 1
        entry[1] += time.perf_counter() - start
        return result

    SharedUnlabeled.products = timed


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("results", nargs="?", type=Path, default=Path("results"))
    parser.add_argument("--object", default="table_tennis_paddle")
    parser.add_argument("--model", default="ssklr")
    parser.add_argument("--strategy", default="uncertainty")
    args = parser.parse_args()
    run = args.results.resolve().parent
    config = checked_config(yaml.safe_load((run / "config.yaml").read_text()) or {}, SCHEMA)
    study, o = config["study"], args.results / args.object
    if study["realizations_per_job"] < study["folds"] * study["train_sets"]:
        raise SystemExit("bench_curve_job: the run's curves are cut into parts; pick one job")
    log = defaultdict(lambda: [0, 0.0])
    timed_products(log)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "curve.parquet"
        argv = [
            "curves", str(o / "gram.npz"), str(o / "dataset.json"), str(o / "labels.parquet"),
            str(o / "selection" / f"{args.model}.json"), str(out), "--model", args.model,
            "--strategy", args.strategy, "--part", "0",
            "--per-job", str(study["realizations_per_job"]), "--added", str(study["added"]),
            "--seed", str(derive_seed(config["seed"], args.object, "protocol")),
            "--folds", str(study["folds"]), "--train-sets", str(study["train_sets"]),
            "--initial", str(study["initial"]), "--solver", study["solver"],
            "--predictions", str(Path(tmp) / "test.parquet"),
        ]  # fmt: skip
        if args.strategy == "density":
            argv += ["--beta", str(study["density_beta"])]
        start = time.perf_counter()
        graspstudy(argv)
        total = time.perf_counter() - start
        curve = o / "curves" / f"{args.model}_{args.strategy}.parquet"
        same = curve.is_file() and curve.read_bytes() == out.read_bytes()
    products = sum(seconds for _, seconds in log.values())
    print(f"{args.object} {args.model} {args.strategy}: {total:.1f} s (imports excluded)")
    print(f"products with the shared block: {products:.1f} s ({products / total:.0%}), "
          f"{sum(calls for calls, _ in log.values())} rounds")  # fmt: skip
    for precision in ("single", "double"):
        rows = {r: v for (p, r), v in log.items() if p == precision}
        if rows:
            full = max(rows)
            calls, seconds = rows[full]
            rest = [v for r, v in rows.items() if r != full]
            print(
                f"  {precision}: {calls} rounds of {full} fits {seconds:.1f} s; "
                f"{sum(c for c, _ in rest)} rounds of fewer {sum(s for _, s in rest):.1f} s"
            )
    print(f"the rest (queries, scores, soft labels, preconditioners): {total - products:.1f} s")
    print("curve byte-identical to the run's:", same)


if __name__ == "__main__":
    main()
