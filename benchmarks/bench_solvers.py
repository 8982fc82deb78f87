"""Solver benchmark (learning core), all on one core: Newton vs cvxpy/Clarabel on one SSKLR
problem, the estimators fit on raw rows (refits reuse the projected Gram) and a 20-query
scikit-activeml loop, the off-the-shelf alternatives (scikit-learn's Nystroem features with
LogisticRegression, LabelSpreading with the same joint kernel), and one 51-step curve.

    python benchmarks/bench_solvers.py [--hypotheses 6000] [--unlabeled 4000] [--labeled 60]

Problem: l labeled + u unlabeled paddle-like hypotheses, n_neighbors = 30, epsilon = 1e-3;
validation on 1000 other hypotheses.
Targets: newton >= 100x faster than clarabel with |dR| <= 1e-6; SSKLR.fit on rows at
l = 60, u = 4000 within 2 s when its rows come back (an active-learning loop's refits); the
51-step SSKLR curve at u = 4000 within 30 s once the object's projected Gram is cached.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core, before numpy loads
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from graspstudy import (  # noqa: E402
    KLR,
    SSKLR,
    ProjectedGram,
    bandwidths,
    joint_kernel,
    standardize_positions,
)
from graspstudy.base.io import write_json  # noqa: E402
from graspstudy.learn.solvers import ClarabelProblem  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))  # the tests' data
from helpers import paddle_like_hypotheses  # noqa: E402

from graspstudy.study.curves import learning_curve  # noqa: E402
from graspstudy.study.dataset import make_realizations

ClarabelProblem.threads = 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hypotheses", type=int, default=6000)
    parser.add_argument("--unlabeled", type=int, default=4000)
    parser.add_argument("--labeled", type=int, default=60)
    parser.add_argument("--skip-clarabel", action="store_true")
    parser.add_argument("--queries", type=int, default=20, help="of the scikit-activeml loop")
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

    others = np.setdiff1d(np.arange(len(X)), np.r_[labeled, unlabeled])
    validation = rng.choice(others, min(1000, len(others)), replace=False)
    results.update(row_fits(X, y, labeled, unlabeled, validation, fits["newton"], args.queries))
    results.update(anchors(X, y, labeled, unlabeled, validation, fits["newton"]))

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


def _error(y, p):
    return float(np.mean(np.where(p > 0.5, 1, -1) != y))


def row_fits(X, y, labeled, unlabeled, validation, on_gram, queries):
    """SSKLR.fit on raw rows, as a user or scikit-activeml calls it: the first fit, a refit
    on the same rows, and a query loop through scikit-activeml's UncertaintySampling."""
    from skactiveml.classifier import SklearnClassifier
    from skactiveml.pool import UncertaintySampling

    X_l, y_l, X_u = X[labeled], y[labeled], X[unlabeled]
    out = {}
    for name in ("first", "refit"):
        t0 = time.perf_counter()
        model = SSKLR(1e-3, 30).fit(X_l, y_l, X_u)
        out[f"row_fit_{name}_seconds"] = time.perf_counter() - t0
    p_rows = model.predict_proba(X[validation])[:, 1]
    out["row_fit_validation_error"] = _error(y[validation], p_rows)
    on_gram_error = _error(y[validation], on_gram.predict_proba(validation)[:, 1])
    print(
        f"SSKLR.fit on rows (l = {len(X_l)}, u = {len(X_u)}): first "
        f"{out['row_fit_first_seconds']:.2f} s (projected Gram), refit on the same rows "
        f"{out['row_fit_refit_seconds']:.2f} s; validation error "
        f"{out['row_fit_validation_error']:.3f} (on the object's Gram: {on_gram_error:.3f})"
    )
    # the loop: one pool of rows, NaN for the unlabeled, one query and one label at a time
    rows = np.vstack([X_l, X_u])
    partial = np.r_[y_l, np.full(len(X_u), np.nan)].astype(float)
    truth = np.r_[y_l, y[unlabeled]]
    clf = SklearnClassifier(SSKLR(1e-3, 30), classes=[-1, 1], include_unlabeled_samples=True)
    strategy = UncertaintySampling(method="entropy", random_state=0)
    t0 = time.perf_counter()
    for _ in range(queries):
        (query,) = strategy.query(rows, partial, clf)
        partial[query] = truth[query]
    loop = time.perf_counter() - t0
    clf.fit(rows, partial)
    out.update(
        skactiveml_queries=queries,
        skactiveml_seconds_per_query=loop / queries,
        skactiveml_validation_error=_error(y[validation], clf.predict_proba(X[validation])[:, 1]),
    )
    print(
        f"scikit-activeml UncertaintySampling, {queries} queries at u = {len(X_u)}: "
        f"{loop / queries:.2f} s per query (fit and predict); validation error after them "
        f"{out['skactiveml_validation_error']:.3f}"
    )
    return out


def anchors(X, y, labeled, unlabeled, validation, ssklr):
    """What a user would otherwise pick, on the same rows: scikit-learn's Nystroem features
    with LogisticRegression for KLR, LabelSpreading with the joint kernel for SSKLR."""
    from sklearn.kernel_approximation import Nystroem
    from sklearn.linear_model import LogisticRegression
    from sklearn.semi_supervised import LabelSpreading

    epsilon = 1e-3
    X_l, y_l, X_u, X_v = X[labeled], y[labeled], X[unlabeled], X[validation]
    sigma_s, sigma_r = bandwidths(np.vstack([X_l, X_u]), "chordal")
    out = {}

    # the chordal kernel is an RBF of (position / sigma_s, vec(q q') / (sqrt 2 sigma_r)):
    # |q q' - r r'|_F^2 = 2 (1 - (q . r)^2), so Nystroem's rbf is exactly our chordal kernel
    def embed(rows):
        q = rows[:, 3:]
        outer = (q[:, :, None] * q[:, None, :]).reshape(len(rows), 16)
        return np.hstack([rows[:, :3] / sigma_s, outer / (np.sqrt(2) * sigma_r)])

    t0 = time.perf_counter()
    ours = KLR(epsilon, sigma_s, sigma_r, rotation="chordal").fit(X_l, y_l)
    out["klr_seconds"] = time.perf_counter() - t0
    p_ours = ours.predict_proba(X_v)[:, 1]
    # our R is log-likelihood / n - epsilon |v|^2 with p = sigmoid(2 s): LogisticRegression's
    # C = 2 / (epsilon n), no intercept, is the same problem
    C = 2 / (epsilon * len(X_l))
    for name, features in (("exact", len(X_l)), ("default", 100)):
        t0 = time.perf_counter()
        nystroem = Nystroem(kernel="rbf", gamma=0.5, n_components=features, random_state=0)
        basis = X_l if name == "exact" else np.vstack([X_l, X_u])
        Phi = nystroem.fit(embed(basis)).transform(embed(X_l))
        logistic = LogisticRegression(C=C, fit_intercept=False, tol=1e-10, max_iter=10000)
        logistic.fit(Phi, y_l)
        p = logistic.predict_proba(nystroem.transform(embed(X_v)))[:, 1]
        out[f"nystroem_{name}_seconds"] = time.perf_counter() - t0
        out[f"nystroem_{name}_max_probability_difference"] = float(np.abs(p - p_ours).max())
        out[f"nystroem_{name}_validation_error"] = _error(y[validation], p)
    out["klr_validation_error"] = _error(y[validation], p_ours)
    print(
        f"KLR (chordal kernel, l = {len(X_l)}): ours {out['klr_seconds']:.3f} s, validation "
        f"error {out['klr_validation_error']:.3f}; Nystroem + LogisticRegression with "
        f"{len(X_l)} exact components {out['nystroem_exact_seconds']:.3f} s, max |dp| to ours "
        f"{out['nystroem_exact_max_probability_difference']:.1e}; with 100 components on all "
        f"rows {out['nystroem_default_seconds']:.2f} s, error "
        f"{out['nystroem_default_validation_error']:.3f}"
    )

    sigma_s, sigma_r = ssklr.sigma_s_, ssklr.sigma_r_
    rows = np.vstack([X_l, X_u])
    spread_labels = np.r_[np.where(y_l == 1, 1, 0), np.full(len(X_u), -1)]
    t0 = time.perf_counter()
    spreading = LabelSpreading(
        kernel=lambda A, B: joint_kernel(A, B, sigma_s, sigma_r), max_iter=1000
    ).fit(rows, spread_labels)
    out["label_spreading_seconds"] = time.perf_counter() - t0
    p = spreading.predict_proba(X_v)[:, 1]
    out["label_spreading_validation_error"] = _error(y[validation], p)
    out["ssklr_validation_error"] = _error(y[validation], ssklr.predict_proba(validation)[:, 1])
    print(
        f"LabelSpreading (joint kernel, l = {len(X_l)}, u = {len(X_u)}): "
        f"{out['label_spreading_seconds']:.2f} s, validation error "
        f"{out['label_spreading_validation_error']:.3f}; SSKLR (Newton) "
        f"{out['ssklr_validation_error']:.3f}"
    )
    return out


if __name__ == "__main__":
    main()
