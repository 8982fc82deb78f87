"""The on-policy evaluation of Sec. V-C, with the simulator in the loop.

From 20 labeled grasps (10 successes, 10 failures), SSKLR is trained incrementally with 15
more, chosen by random selection (RS) or uncertainty sampling (AS) among the unlabeled
hypotheses; each queried grasp is executed in SAPIEN when it is queried. Then the hypotheses
on which the two final models disagree most are executed, and each model's call is checked.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.stats import binomtest

from .active import random_sampling, uncertainty_sampling
from .grasps import GRASP_COLUMNS
from .learning import SSKLR
from .params import with_defaults
from .simulation import simulate_grasps

DEFAULTS = {
    "initial_per_class": 10,
    "queries": 15,
    "disagreements": 10,
    "seeds": 10,
    "n_neighbors": 30,
    "epsilon": 1e-3,
}


class Oracle:
    """Executes hypotheses in SAPIEN on demand and remembers what it did."""

    def __init__(self, obj, hypotheses, sim_params, seed, record_dir=None):
        self.obj, self.rows = obj, hypotheses[list(GRASP_COLUMNS)].to_numpy()
        self.sim_params, self.seed, self.record_dir = sim_params, seed, record_dir
        self.executed = []

    def __call__(self, ids, purpose):
        ids = np.atleast_1d(ids)
        result = simulate_grasps(
            self.obj,
            self.rows[ids],
            seed=self.seed,
            ids=ids,
            record_dir=self.record_dir,
            **self.sim_params,
        )
        result.insert(0, "id", ids)
        result.insert(1, "purpose", purpose)
        self.executed.append(result)
        return np.where(result["success"].to_numpy(), 1, -1)


def run(obj, hypotheses, labels, gram, unlabeled, seed, params, sim_params, record_dir=None):
    """The whole evaluation: ``params["seeds"]`` repetitions, each with a seed derived from
    ``seed`` (recordings under ``record_dir/repetition_K``). Returns (every executed query
    and test as one table, with ``repetition`` and ``kind``; the summary; the first
    repetition's initial set and its labels, for Fig. 8b)."""
    from pathlib import Path

    from .seeds import derive_seed

    p = with_defaults(params, DEFAULTS, "on-policy")
    queries, tests, first = [], [], None
    for k in range(p["seeds"]):
        folder = Path(record_dir) / f"repetition_{k}" if record_dir is not None else None
        q, t, initial, initial_y = run_seed(
            obj,
            hypotheses,
            labels,
            gram,
            unlabeled,
            derive_seed(seed, "onpolicy", k),
            p,
            sim_params,
            folder,
        )
        queries.append(q.assign(repetition=k))
        tests.append(t.assign(repetition=k))
        first = first or (initial, initial_y)
    tests = pd.concat(tests, ignore_index=True)
    table = pd.concat(
        [
            pd.concat(queries, ignore_index=True).assign(kind="query"),
            tests.assign(kind="disagreement"),
        ],
        ignore_index=True,
    )
    return table, {**summarize(tests), "params": p}, first


def run_seed(obj, hypotheses, labels, gram, unlabeled, seed, params, sim_params, record_dir=None):
    """One repetition: returns (per-query table, per-test table, the initial set's Gram
    indices, their labels) for this seed."""
    p = {**DEFAULTS, **params}
    rng = np.random.default_rng(seed)
    success = labels.set_index("id").loc[hypotheses["id"], "success"].to_numpy(dtype=bool)
    outside = np.setdiff1d(np.arange(len(hypotheses)), unlabeled)
    k = p["initial_per_class"]
    initial = np.concatenate(
        [
            rng.choice(outside[success[outside]], k, replace=False),
            rng.choice(outside[~success[outside]], k, replace=False),
        ]
    )
    initial_y = np.where(success[initial], 1, -1)
    oracle = Oracle(obj, hypotheses, sim_params, seed, record_dir)
    models, queries = {}, []
    for strategy in ("random", "uncertainty"):
        model = SSKLR(p["epsilon"], p["n_neighbors"], rotation=gram.rotation)
        train, y, pool = list(initial), list(initial_y), list(unlabeled)
        pick_rng = np.random.default_rng([seed, 1])
        model.fit_indices(gram, np.array(train), np.array(y), np.array(pool))
        for step in range(1, p["queries"] + 1):
            candidates = np.array(pool)
            position = (
                uncertainty_sampling(model, candidates)
                if strategy == "uncertainty"
                else random_sampling(pick_rng, candidates)
            )
            chosen = pool.pop(position)
            label = int(oracle(chosen, f"query_{strategy}")[0])  # executed now, in SAPIEN
            train.append(chosen)
            y.append(label)
            model.fit_indices(gram, np.array(train), np.array(y), np.array(pool), warm_start=model)
            queries.append(
                {
                    "seed": seed,
                    "strategy": strategy,
                    "step": step,
                    "id": chosen,
                    "success": label == 1,
                }
            )
        models[strategy] = model
    seen = np.union1d(initial, [q["id"] for q in queries])
    candidates = np.setdiff1d(np.arange(len(hypotheses)), seen)
    p_rs = models["random"].predict_proba(candidates)[:, 1]
    p_as = models["uncertainty"].predict_proba(candidates)[:, 1]
    order = np.argsort(-np.abs(p_as - p_rs), kind="stable")[: p["disagreements"]]
    tested = candidates[order]
    truth = oracle(tested, "disagreement")
    test = pd.DataFrame(
        {
            "seed": seed,
            "id": tested,
            "p_random": p_rs[order],
            "p_active": p_as[order],
            "success": truth == 1,
        }
    )
    test["active_right"] = np.where(test["p_active"] > 0.5, 1, -1) == truth
    test["random_right"] = np.where(test["p_random"] > 0.5, 1, -1) == truth
    return pd.DataFrame(queries), test, initial, initial_y


def summarize(tests: pd.DataFrame) -> dict:
    """AS's share of correct calls on the disagreement tests, with a 95% (Clopper-Pearson)
    binomial confidence interval; the paper: AS right on 10 of 10."""
    n = len(tests)
    k = int(tests["active_right"].sum())
    interval = binomtest(k, n).proportion_ci(0.95, method="exact") if n else None
    return {
        "tests": n,
        "seeds": int(tests["seed"].nunique()) if n else 0,
        "active_right": k,
        "random_right": int(tests["random_right"].sum()),
        "active_share": k / n if n else float("nan"),
        "active_share_ci95": [interval.low, interval.high] if n else None,
    }
