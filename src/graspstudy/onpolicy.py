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

from .active import most_uncertain, random_sampling
from .batch import SharedUnlabeled, batchable, fit_many, proba_functions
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
    repetition's initial set and its labels, for Fig. 8b).

    The repetitions run side by side: after each round of queries (each executed in SAPIEN
    as it is asked for) the models of every repetition and strategy are refit together,
    in lockstep over the Gram block of the unlabeled set that they share.
    """
    from pathlib import Path

    from .seeds import derive_seed

    p = with_defaults(params, DEFAULTS, "on-policy")
    repetitions = [
        _Repetition(
            obj,
            hypotheses,
            labels,
            unlabeled,
            derive_seed(seed, "onpolicy", k),
            p,
            sim_params,
            Path(record_dir) / f"repetition_{k}" if record_dir is not None else None,
        )
        for k in range(p["seeds"])
    ]
    learners = [_Learner(r, strategy, p, gram.rotation) for r in repetitions for strategy in ORDER]
    shared = None
    if batchable(learners[0].model, unlabeled):
        initial = np.concatenate([r.initial for r in repetitions])
        shared = SharedUnlabeled(gram, unlabeled, initial, np.arange(len(hypotheses)))
    _fit(learners, gram, shared, warm=False)
    for step in range(1, p["queries"] + 1):
        for learner, proba in zip(learners, _proba_functions(learners, shared)):
            learner.query(step, proba)  # executed now, in SAPIEN
        _fit(learners, gram, shared, warm=True)
    finals = _proba_functions(learners, shared)
    queries, tests = [], []
    for k, repetition in enumerate(repetitions):
        mine = [i for i, learner in enumerate(learners) if learner.repetition is repetition]
        test = repetition.test(*(finals[i] for i in mine))
        queries.append(
            pd.DataFrame([q for i in mine for q in learners[i].queries]).assign(repetition=k)
        )
        tests.append(test.assign(repetition=k))
    tests = pd.concat(tests, ignore_index=True)
    table = pd.concat(
        [
            pd.concat(queries, ignore_index=True).assign(kind="query"),
            tests.assign(kind="disagreement"),
        ],
        ignore_index=True,
    )
    first = (repetitions[0].initial, repetitions[0].initial_y)
    return table, {**summarize(tests), "params": p}, first


ORDER = ("random", "uncertainty")  # RS and AS, in the order of the output


class _Repetition:
    """One repetition: its initial set of labeled grasps outside the unlabeled set, and its
    oracle (recording under its own folder)."""

    def __init__(self, obj, hypotheses, labels, unlabeled, seed, p, sim_params, record_dir):
        self.seed, self.p, self.unlabeled = seed, p, np.asarray(unlabeled)
        rng = np.random.default_rng(seed)
        success = labels.set_index("id").loc[hypotheses["id"], "success"].to_numpy(dtype=bool)
        outside = np.setdiff1d(np.arange(len(hypotheses)), unlabeled)
        k = p["initial_per_class"]
        self.initial = np.concatenate(
            [
                rng.choice(outside[success[outside]], k, replace=False),
                rng.choice(outside[~success[outside]], k, replace=False),
            ]
        )
        self.initial_y = np.where(success[self.initial], 1, -1)
        self.n_hypotheses = len(hypotheses)
        self.oracle = Oracle(obj, hypotheses, sim_params, seed, record_dir)
        self.queried = []

    def test(self, proba_random, proba_active) -> pd.DataFrame:
        """Execute the hypotheses the two final models disagree on most (never seen by
        either) and check each model's call."""
        seen = np.union1d(self.initial, self.queried)
        candidates = np.setdiff1d(np.arange(self.n_hypotheses), seen)
        p_rs = proba_random(candidates)[:, 1]
        p_as = proba_active(candidates)[:, 1]
        order = np.argsort(-np.abs(p_as - p_rs), kind="stable")[: self.p["disagreements"]]
        tested = candidates[order]
        truth = self.oracle(tested, "disagreement")
        test = pd.DataFrame(
            {
                "seed": self.seed,
                "id": tested,
                "p_random": p_rs[order],
                "p_active": p_as[order],
                "success": truth == 1,
            }
        )
        test["active_right"] = np.where(test["p_active"] > 0.5, 1, -1) == truth
        test["random_right"] = np.where(test["p_random"] > 0.5, 1, -1) == truth
        return test


class _Learner:
    """One strategy of one repetition: its SSKLR, training set and pool of queries."""

    def __init__(self, repetition, strategy, p, rotation):
        self.repetition, self.strategy = repetition, strategy
        self.model = SSKLR(p["epsilon"], p["n_neighbors"], rotation=rotation)
        self.train, self.y = list(repetition.initial), list(repetition.initial_y)
        self.pool = list(repetition.unlabeled)
        self.pick_rng = np.random.default_rng([repetition.seed, 1])
        self.queries = []

    def query(self, step, proba) -> None:
        """Pick a grasp from the pool (``proba``: the current model's predict_proba on Gram
        indices), execute it in SAPIEN and add it with its label."""
        candidates = np.array(self.pool)
        position = (
            most_uncertain(proba(candidates))
            if self.strategy == "uncertainty"
            else random_sampling(self.pick_rng, candidates)
        )
        chosen = self.pool.pop(position)
        label = int(self.repetition.oracle(chosen, f"query_{self.strategy}")[0])
        self.train.append(chosen)
        self.y.append(label)
        self.repetition.queried.append(chosen)
        self.queries.append(
            {
                "seed": self.repetition.seed,
                "strategy": self.strategy,
                "step": step,
                "id": chosen,
                "success": label == 1,
            }
        )


def _fit(learners, gram, shared, warm):
    models = [learner.model for learner in learners]
    sets = [(np.array(learner.train), np.array(learner.y)) for learner in learners]
    pools = [np.array(learner.pool) for learner in learners]
    if shared is not None:
        fit_many(models, shared, sets, models if warm else None, pools)
        return
    for model, (train, y), pool in zip(models, sets, pools):
        model.fit_indices(gram, train, y, pool, warm_start=model if warm else None)


def _proba_functions(learners, shared):
    """Each learner's predict_proba on Gram indices (one product for all where shared)."""
    if shared is None:
        return [learner.model.predict_proba for learner in learners]
    return proba_functions(shared, [learner.model for learner in learners])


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
