"""Lockstep benchmark: SSKLR fits one at a time vs in lockstep (graspstudy.learn.lockstep), side by
side on one core, on an object of a finished study: time, Newton iterations and the largest
difference of p(success) over all its hypotheses.

    python benchmarks/bench_lockstep.py [results/table_tennis_paddle] [--fits 20] [--labeled 40]

Each fit: a realization's initial set plus its first pool grasps (``--labeled`` in all),
the object's 4000 unlabeled grasps, K = 30, at each epsilon of the paper's grid.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, before numpy loads
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from graspstudy import SSKLR  # noqa: E402
from graspstudy.base.io import write_json  # noqa: E402
from graspstudy.learn.lockstep import fit_many  # noqa: E402
from graspstudy.study.dataset import make_realizations
from graspstudy.study.object_data import StudyData  # noqa: E402
from graspstudy.study.selection import PAPER_EPSILONS  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("object", type=Path, nargs="?", default=Path("results/table_tennis_paddle"))
    parser.add_argument("--fits", type=int, default=20)
    parser.add_argument("--labeled", type=int, default=40)
    parser.add_argument("--out", type=Path, default=Path("benchmarks/out/lockstep.json"))
    args = parser.parse_args()
    folder = args.object
    data = StudyData.load(folder / "gram.npz", folder / "dataset.json", folder / "labels.parquet")
    realizations = make_realizations(data.labels, seed=0)[: args.fits]
    sets = [
        data.labeled[np.r_[r.initial, r.pool[: args.labeled - len(r.initial)]]]
        for r in realizations
    ]
    labels = [data.labels[np.searchsorted(data.labeled, s)] for s in sets]
    everything = np.arange(len(data.gram.points))
    t0 = time.perf_counter()
    shared = data.shared()
    setup = time.perf_counter() - t0
    print(f"{folder.name}: shared block of {len(shared.columns)} rows in {setup:.1f} s")
    results = {"object": folder.name, "fits": len(sets), "setup_seconds": setup, "epsilons": []}
    for epsilon in PAPER_EPSILONS:
        t0 = time.perf_counter()
        alone = [
            SSKLR(epsilon, 30).fit_indices(data.gram, s, y, data.unlabeled)
            for s, y in zip(sets, labels)
        ]
        t1 = time.perf_counter()
        together = fit_many([SSKLR(epsilon, 30) for _ in sets], shared, list(zip(sets, labels)))
        t2 = time.perf_counter()
        at = shared.rows_at(everything)
        difference = max(
            float(np.abs(p[at] - a.predict_proba(everything)[:, 1]).max())
            for a, p in zip(alone, shared.proba(together))
        )
        same_iterations = all(a.n_iter_ == b.n_iter_ for a, b in zip(alone, together))
        row = {
            "epsilon": epsilon,
            "alone_seconds": t1 - t0,
            "lockstep_seconds": t2 - t1,
            "speedup": (t1 - t0) / (t2 - t1),
            "max_probability_difference": difference,
            "same_iterations": same_iterations,
        }
        results["epsilons"].append(row)
        print(
            f"epsilon {epsilon:g}: {len(sets)} fits alone {row['alone_seconds']:.1f} s, in "
            f"lockstep {row['lockstep_seconds']:.1f} s ({row['speedup']:.1f}x); max |dp| "
            f"{difference:.1e}; same Newton iterations: {same_iterations}"
        )
    write_json(results, args.out)


if __name__ == "__main__":
    main()
