"""Solver benchmark (learning core): Newton vs cvxpy/Clarabel on one SSKLR problem, and one
51-step active-learning curve, all on one core.

    python benchmarks/bench_solvers.py [--hypotheses 6000] [--unlabeled 4000] [--labeled 60]

Problem: l labeled + u unlabeled paddle-like hypotheses, n_neighbors = 30, epsilon = 1e-3.
Targets: newton >= 100x faster than clarabel with |dR| <= 1e-6; the 51-step SSKLR curve at
u = 4000 within 30 s once the object's projected Gram is cached.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, before numpy loads
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent))
from synthetic import paddle_like_hypotheses  # noqa: E402

from graspstudy import SSKLR, ProjectedGram, bandwidths, standardize_positions  # noqa: E402
from graspstudy.io import write_json  # noqa: E402
from graspstudy.protocol import learning_curve, make_realizations  # noqa: E402
from graspstudy.solvers import ClarabelProblem  # noqa: E402

ClarabelProblem.threads = 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hypotheses", type=int, default=6000)
    parser.add_argument("--unlabeled", type=int, default=4000)
    parser.add_argument("--labeled", type=int, default=60)
    parser.add_argument("--skip-clarabel", action="store_true")
    parser.add_argument("--verbose", action="store_true", help="Clarabel's iteration log")
    parser.add_argument(
        "--clarabel-iterations",
        type=int,
        default=ClarabelProblem.max_iter,
        help="Clarabel's iteration limit (at u = 4000 it stalls near 3e-7)",
    )
    parser.add_argument("--out", type=Path, default=Path("benchmarks/out/solvers.json"))
    args = parser.parse_args()
    ClarabelProblem.verbose = args.verbose
    ClarabelProblem.max_iter = args.clarabel_iterations

    X, y = paddle_like_hypotheses(args.hypotheses, seed=0)
    X = standardize_positions(X)
    t0 = time.perf_counter()
    sigma_s, sigma_r = bandwidths(X)
    gram = ProjectedGram.compute(X, sigma_s, sigma_r)
    gram_seconds = time.perf_counter() - t0
    print(
        f"projected Gram of {len(X)} hypotheses: {gram_seconds:.1f} s "
        f"(rank {gram.rank}, negative mass {gram.negative_mass:.3g})"
    )

    rng = np.random.default_rng(1)
    half = args.labeled // 2
    labeled = np.r_[
        rng.choice(np.flatnonzero(y == 1), half, replace=False),
        rng.choice(np.flatnonzero(y == -1), args.labeled - half, replace=False),
    ]
    unlabeled = rng.choice(np.setdiff1d(np.arange(len(X)), labeled), args.unlabeled, replace=False)
    results = {
        "hypotheses": len(X),
        "labeled": args.labeled,
        "unlabeled": args.unlabeled,
        "gram_seconds": gram_seconds,
        "rank": gram.rank,
        "negative_mass": gram.negative_mass,
    }
    fits = {}
    for solver in ("newton",) if args.skip_clarabel else ("newton", "clarabel"):
        t0 = time.perf_counter()
        fits[solver] = SSKLR(1e-3, 30, solver=solver).fit_indices(
            gram, labeled, y[labeled], unlabeled
        )
        results[f"{solver}_seconds"] = time.perf_counter() - t0
        results[f"{solver}_iterations"] = int(fits[solver].n_iter_)
        print(
            f"{solver:>8}: {results[f'{solver}_seconds']:8.2f} s, "
            f"R = {fits[solver].objective_:.12f}"
        )
    if "clarabel" in fits:
        everything = np.arange(len(X))
        results["speedup"] = results["clarabel_seconds"] / results["newton_seconds"]
        results["objective_difference"] = abs(
            fits["newton"].objective_ - fits["clarabel"].objective_
        )
        results["max_probability_difference"] = float(
            np.abs(
                fits["newton"].predict_proba(everything)
                - fits["clarabel"].predict_proba(everything)
            ).max()
        )
        print(
            f"newton is {results['speedup']:.0f}x faster; |dR| = "
            f"{results['objective_difference']:.2e}, max |dp| = "
            f"{results['max_probability_difference']:.2e}"
        )

    # One 51-step curve (10 initial + 50 queries) from a balanced labeled set of 200.
    pool = np.setdiff1d(np.arange(len(X)), unlabeled)
    labeled_set = np.sort(
        np.r_[
            rng.choice(pool[y[pool] == 1], 100, replace=False),
            rng.choice(pool[y[pool] == -1], 100, replace=False),
        ]
    )
    realization = make_realizations(y[labeled_set], seed=2)[0]
    t0 = time.perf_counter()
    curve = learning_curve(
        SSKLR(1e-3, 30),
        gram,
        labeled_set,
        y[labeled_set],
        realization,
        "uncertainty",
        n_added=50,
        unlabeled=unlabeled,
    )
    results["curve_seconds"] = time.perf_counter() - t0
    results["curve_final_error"] = float(curve["error"].iloc[-1])
    print(
        f"51-step SSKLR curve (u = {args.unlabeled}, uncertainty, warm starts): "
        f"{results['curve_seconds']:.1f} s; error {curve['error'].iloc[0]:.2f} -> "
        f"{curve['error'].iloc[-1]:.2f}"
    )
    write_json(results, args.out)


if __name__ == "__main__":
    main()
