"""The pooling across objects at the study's replicate count, on simulated objects where the
truth is known: the random-effects model on the replicates (graspstudy.analysis.across_objects)
beside the inverse-variance meta-analysis of each object's mean (statsmodels'
combine_effects, Paule-Mandel tau^2, a t interval on k - 1 df; objects with zero spread
left out), which weighs each object by a variance estimated from its own few replicates.

    python benchmarks/meta_coverage.py --output meta_coverage.csv

Per scenario (objects k, replicates n, between-object spread tau, within-object spread
sigma): how often each 95 % interval covers the true mean, its mean width, and how often
each heterogeneity test rejects at 5 % (Cochran's Q against chi^2(k - 1); the permutation
F test) where tau = 0 (its false-positive rate) and where tau > 0 (its power).
"""

import argparse
import warnings

import numpy as np
import pandas as pd
from scipy.stats import chi2, t

from graspstudy.analysis.across_objects import pool
from graspstudy.base.io import write_csv

SCENARIOS = [  # (objects, replicates, tau, sigma): the study's 9 objects at 3 replicates
    (9, 3, 0.0, 0.02),
    (9, 3, 0.01, 0.02),
    (9, 3, 0.02, 0.02),
    (10, 3, 0.0, 0.01),
    (9, 10, 0.0, 0.02),
    (9, 10, 0.01, 0.02),
]


def inverse_variance(rows: pd.DataFrame) -> dict:
    """The inverse-variance random-effects pooling of the objects' means (each object's
    standard error from its own replicates), its interval and Cochran's Q test."""
    from statsmodels.stats.meta_analysis import combine_effects

    by = rows.groupby("object")["diff"]
    means, se = by.mean(), by.std(ddof=1) / np.sqrt(by.size())
    usable = se > 0
    k = int(usable.sum())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = combine_effects(
            means[usable].to_numpy(), se[usable].to_numpy() ** 2, method_re="iterated", use_t=True
        )
        frame = result.summary_frame().loc["random effect"]
    return {
        "ci_low": float(frame["ci_low"]),
        "ci_high": float(frame["ci_upp"]),
        "p_het": float(chi2.sf(float(result.q), k - 1)),
    }


def unweighted(rows: pd.DataFrame) -> dict:
    means = rows.groupby("object")["diff"].mean()
    half = t.ppf(0.975, len(means) - 1) * means.std(ddof=1) / np.sqrt(len(means))
    return {"ci_low": means.mean() - half, "ci_high": means.mean() + half, "p_het": np.nan}


def simulate(objects, replicates, tau, sigma, studies, resamples, seed, truth=0.02):
    rng = np.random.default_rng(seed)
    rows = []
    for _ in range(studies):
        effects = truth + rng.normal(0, tau, objects)
        data = pd.DataFrame(
            [
                {"object": f"o{i}", "diff": effects[i] + rng.normal(0, sigma)}
                for i in range(objects)
                for _ in range(replicates)
            ]
        )
        model = pool(data, resamples)
        results = {
            "random effects on the replicates (MixedLM); permutation F": model,
            "unweighted mean over objects": unweighted(data),
            "inverse-variance (combine_effects); Cochran's Q": inverse_variance(data),
        }
        for method, r in results.items():
            rows.append(
                {
                    "method": method,
                    "covers": r["ci_low"] <= truth <= r["ci_high"],
                    "width": r["ci_high"] - r["ci_low"],
                    "rejects": r["p_het"] <= 0.05 if np.isfinite(r["p_het"]) else np.nan,
                }
            )
    table = pd.DataFrame(rows).groupby("method", sort=False).mean().reset_index()
    scenario = {"objects": objects, "replicates": replicates, "tau": tau, "sigma": sigma}
    return table.assign(**scenario, studies=studies)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--studies", type=int, default=1000, help="simulated studies each")
    parser.add_argument("--resamples", type=int, default=999, help="permutations per test")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--output", help="also write the table here (CSV)")
    args = parser.parse_args()
    table = pd.concat(
        [
            simulate(*scenario, args.studies, args.resamples, args.seed + number)
            for number, scenario in enumerate(SCENARIOS)
        ],
        ignore_index=True,
    )
    table = table[["objects", "replicates", "tau", "sigma", "studies", "method", "covers",
                   "width", "rejects"]]  # fmt: skip
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if args.output:
        write_csv(table, args.output)


if __name__ == "__main__":
    main()
