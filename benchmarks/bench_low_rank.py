"""Low-rank benchmark (scale-out): one SSKLR fit and one 51-step active-learning curve at
u = 1k, 4k, 16k and 64k unlabeled paddle-like hypotheses, all on one core; exact where it
fits (u <= 4000), the Nyström low-rank option everywhere; and the approximation at u = 4000.

    python benchmarks/bench_low_rank.py [--rank 300] [--sizes 1000 4000 16000 64000]

Problem: a balanced labeled set of 200 (60 of them the fit's labeled points; the curve starts
from 10 of them and queries 50), n_neighbors = 30, epsilon = 1e-3. Target: near-linear growth
in u for the low-rank solver, and its 51-step curve at u = 64k within 2 minutes.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, before numpy loads
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from graspstudy import (  # noqa: E402
    SSKLR,
    LowRankGram,
    ProjectedGram,
    bandwidths,
    learning_curve,
    make_realizations,
    standardize_positions,
)
from graspstudy.base.io import write_json  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the tests' data
from helpers import paddle_like_hypotheses  # noqa: E402

EXACT_LIMIT = 4000  # above this the projected Gram (and its eigendecomposition) is too big


def problem(u, seed=0):
    """Hypotheses: 200 labeled (balanced) first, then u unlabeled."""
    X, y = paddle_like_hypotheses(u + 2000, seed=seed)
    X = standardize_positions(X)
    rng = np.random.default_rng(seed)
    labeled = np.r_[
        rng.choice(np.flatnonzero(y == 1), 100, replace=False),
        rng.choice(np.flatnonzero(y == -1), 100, replace=False),
    ]
    rest = np.setdiff1d(np.arange(len(X)), labeled)
    unlabeled = np.sort(rng.choice(rest, u, replace=False))
    keep = np.r_[labeled, unlabeled]
    return X[keep], y[keep], np.arange(200), np.arange(200, 200 + u)


def timed(function, *args, **kwargs):
    start = time.perf_counter()
    value = function(*args, **kwargs)
    return value, time.perf_counter() - start


def run_size(u, rank, sigma):
    X, y, labeled, unlabeled = problem(u)
    fit_labeled = np.r_[labeled[:30], labeled[100:130]]  # 30 + 30
    realization = make_realizations(y[labeled], seed=2)[0]
    row = {"unlabeled": u, "rank": rank}
    grams = {}
    grams["low_rank"], row["low_rank_factor_seconds"] = timed(
        LowRankGram.compute, X, *sigma, rank=rank, candidates=unlabeled
    )
    row["trace_error_per_point"] = grams["low_rank"].trace_error / len(X)
    if u <= EXACT_LIMIT:
        grams["exact"], row["exact_gram_seconds"] = timed(ProjectedGram.compute, X, *sigma)
    fits = {}
    for name, gram in grams.items():
        model = SSKLR(1e-3, 30, sigma_s=sigma[0], sigma_r=sigma[1])
        fits[name], row[f"{name}_fit_seconds"] = timed(
            model.fit_indices, gram, fit_labeled, y[fit_labeled], unlabeled
        )
        curve, row[f"{name}_curve_seconds"] = timed(
            learning_curve,
            SSKLR(1e-3, 30, sigma_s=sigma[0], sigma_r=sigma[1]),
            gram,
            labeled,
            y[labeled],
            realization,
            "uncertainty",
            n_added=50,
            unlabeled=unlabeled,
        )
        row[f"{name}_final_error"] = float(curve["error"].iloc[-1])
    if "exact" in fits:
        everything = np.arange(len(X))
        difference = np.abs(
            fits["exact"].predict_proba(everything)[:, 1]
            - fits["low_rank"].predict_proba(everything)[:, 1]
        )
        row["max_probability_difference"] = float(difference.max())
        row["mean_probability_difference"] = float(difference.mean())
        row["objective_difference"] = abs(fits["exact"].objective_ - fits["low_rank"].objective_)
        train = np.r_[fit_labeled, unlabeled]
        exact_block = grams["exact"].block(train)
        features = grams["low_rank"].rows(train)
        error = exact_block - features @ features.T
        row["trace_error_vs_projected"] = float(np.trace(error) / len(train))
        row["spectral_error_vs_projected"] = float(np.linalg.norm(error, 2))
    return row


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rank", type=int, default=300)
    parser.add_argument("--sizes", type=int, nargs="+", default=[1000, 4000, 16000, 64000])
    parser.add_argument("--out", type=Path, default=Path("benchmarks/out/low_rank.json"))
    args = parser.parse_args()
    X, _, _, _ = problem(4000)
    sigma = bandwidths(X)  # one kernel for every size
    rows = []
    for u in args.sizes:
        row = run_size(u, args.rank, sigma)
        rows.append(row)
        print(json.dumps(row), flush=True)
    print(
        f"{'u':>7} {'low fit s':>9} {'low curve s':>11} {'exact fit s':>11} "
        f"{'exact curve s':>13} {'max |dp|':>9} {'trace err/pt':>12}"
    )
    for row in rows:
        print(
            f"{row['unlabeled']:>7} {row['low_rank_fit_seconds']:>9.2f} "
            f"{row['low_rank_curve_seconds']:>11.1f} "
            f"{row.get('exact_fit_seconds', float('nan')):>11.2f} "
            f"{row.get('exact_curve_seconds', float('nan')):>13.1f} "
            f"{row.get('max_probability_difference', float('nan')):>9.3g} "
            f"{row['trace_error_per_point']:>12.3g}"
        )
    write_json(rows, args.out)


if __name__ == "__main__":
    main()
