"""The on-policy evaluation of Sec. V-C, with the simulator in the loop.

From 20 labeled grasps (10 successes, 10 failures), SSKLR is trained incrementally with 15
more, chosen by random selection (RS) or uncertainty sampling (AS) among the unlabeled
hypotheses; each queried grasp is executed in SAPIEN when it is queried. Then the hypotheses
on which the two final models disagree most are executed, and each model's call is checked.
Beyond the paper, a ``challenger`` strategy (e.g. ``diverse_b5``: a diverse batch of 5 a
round, each batch executed in SAPIEN when it is asked for) runs beside them from the same
initial set, and the same test pits it against RS.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..base.grasps import GRASP_COLUMNS
from ..base.params import with_defaults
from ..learn.estimators import SSKLR
from ..learn.kernels import joint_kernel
from ..learn.lockstep import fit_all, predictors, shared_for
from ..learn.query import (
    QueryPool,
    batch_strategy,
    onpolicy_strategies,
    representativeness,
    strategy_spec,
)
from ..sim.trial import simulate_grasps

DEFAULTS = {
    "initial_per_class": 10,
    "queries": 15,
    "disagreements": 10,
    "seeds": 10,
    "n_neighbors": 30,
    "epsilon": 1e-3,
    "challenger": None,  # a strategy name of learn.query.batch_strategy, tested against RS
    "beta": 0.25,  # the challenger's density power, if it is "density" (the study's beta)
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

    def write_index(self) -> None:
        """The recordings folder's ``index.csv``, as every recordings folder has: one row per
        recording (a grasp executed twice is one trial, one file), its first purpose, its
        outcome and measures, and its file."""
        from ..base.io import write_csv
        from ..sim.recording import recordings_index

        if self.record_dir is None or not self.executed:
            return
        done = pd.concat(self.executed, ignore_index=True).drop_duplicates("id")
        index = recordings_index(done["id"], done.drop(columns="id"))
        write_csv(index, Path(self.record_dir) / "index.csv")


def run(obj, hypotheses, labels, gram, unlabeled, seed, params, sim_params, record_dir=None):
    """The whole evaluation: ``params["seeds"]`` repetitions, each with a seed derived from
    ``seed`` (recordings under ``record_dir/repetition_K``), as an :class:`OnPolicyRun`.

    The repetitions run side by side: after each round of queries (each executed in SAPIEN
    as it is asked for) the models of every repetition and strategy are refit together,
    in lockstep over the Gram block of the unlabeled set that they share.
    """
    from ..base.seeds import derive_seed

    p = check_onpolicy_params(params)
    order = strategy_order(p)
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
    density = None
    if (
        p["challenger"] is not None
        and strategy_spec(batch_strategy(p["challenger"])[0]).needs_density
    ):
        density = representativeness(gram.matrix[np.ix_(unlabeled, unlabeled)])
    learners = [_Learner(r, strategy, p, gram, density) for r in repetitions for strategy in order]
    initial = np.concatenate([r.initial for r in repetitions])
    shared = shared_for(learners[0].model, gram, unlabeled, initial, np.arange(len(hypotheses)))
    _fit(learners, gram, shared, warm=False)
    for step in range(1, p["queries"] + 1):
        for learner, proba in zip(
            learners, predictors([learner.model for learner in learners], shared)
        ):
            learner.query(step, proba)  # executed now, in SAPIEN
        _fit(learners, gram, shared, warm=True)
    finals = predictors([learner.model for learner in learners], shared)
    queries, tests, scores = [], [], {}
    for k, repetition in enumerate(repetitions):
        mine = {
            learner.strategy: (learner, finals[i])
            for i, learner in enumerate(learners)
            if learner.repetition is repetition
        }
        queries.append(
            pd.DataFrame([q for learner, _ in mine.values() for q in learner.queries]).assign(
                repetition=k
            )
        )
        # each challenger against RS, on the hypotheses neither of the two has seen
        (random, p_random) = mine["random"]
        for strategy in order[1:]:
            challenger, p_challenger = mine[strategy]
            seen = np.union1d(random.seen, challenger.seen)
            test, score = repetition.test(p_random, p_challenger, seen)
            tests.append(test.assign(repetition=k, strategy=strategy))
            scores.setdefault(strategy, []).append(score)
    for repetition in repetitions:
        repetition.oracle.write_index()
    tests = pd.concat(tests, ignore_index=True)
    queries = pd.concat(queries, ignore_index=True)
    table = pd.concat(
        [queries.assign(kind="query"), tests.rename(columns={"test": "kind"})],
        ignore_index=True,
    )
    scores = {strategy: pd.DataFrame(rows) for strategy, rows in scores.items()}
    initial = (repetitions[0].initial, repetitions[0].initial_y)
    return OnPolicyRun(table, tests, queries, scores, order, p, initial)


@dataclass
class OnPolicyRun:
    """What the on-policy evaluation did: ``table``, every executed query and test (with
    ``repetition`` and ``kind``); ``tests`` and ``queries``, the same apart; ``scores``, per
    challenger of RS (AS first), each repetition's scores over every unseen hypothesis;
    ``order``, the strategies; ``params``; ``initial``, the first repetition's initial set
    and its labels (for Fig. 8b). :func:`graspstudy.analysis.onpolicy.summarize_run`
    gives its statistics."""

    table: pd.DataFrame
    tests: pd.DataFrame
    queries: pd.DataFrame
    scores: dict
    order: tuple
    params: dict
    initial: tuple


def strategy_order(p) -> tuple:
    """RS, AS and the challenger, if any (:func:`graspstudy.learn.query.onpolicy_strategies`)."""
    return onpolicy_strategies(p["challenger"], p["queries"])


def load_inputs(object_path, hypotheses_path, labels_path, gram_path, dataset_path):
    """The on-policy run's inputs from the workflow's files: (the object, its hypotheses,
    their stored labels, the Gram, the unlabeled set's Gram indices), each file checked."""
    from ..base.io import read_json, read_table
    from ..geometry.objects import GraspObject
    from ..learn.kernels import ProjectedGram

    obj = GraspObject.load(object_path)
    hypotheses = read_table(hypotheses_path, ("id", *GRASP_COLUMNS))
    labels = read_table(labels_path, ("id", "success"))
    gram = ProjectedGram.load(gram_path)
    unlabeled = np.asarray(read_json(dataset_path, ("unlabeled",))["unlabeled"], dtype=int)
    return obj, hypotheses, labels, gram, unlabeled


def check_onpolicy_params(params: dict) -> dict:
    """The on-policy parameters completed from ``DEFAULTS``; an unknown key or a challenger
    that is no strategy, or does not fit the queries in whole rounds, raises
    ``ValueError`` naming it."""
    p = with_defaults(params, DEFAULTS, "on-policy")
    strategy_order(p)
    return p


class _Repetition:
    """One repetition: its initial set of labeled grasps outside the unlabeled set, and its
    oracle (recording under its own folder)."""

    def __init__(self, obj, hypotheses, labels, unlabeled, seed, p, sim_params, record_dir):
        self.seed, self.p, self.unlabeled = seed, p, np.asarray(unlabeled)
        rng = np.random.default_rng(seed)
        success = labels.set_index("id").loc[hypotheses["id"], "success"].to_numpy(dtype=bool)
        self.truth = np.where(success, 1, -1)  # the stored simulated label of every hypothesis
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

    def test(self, proba_random, proba_active, seen) -> tuple[pd.DataFrame, dict]:
        """Execute the hypotheses the two final models disagree on most (never ``seen`` by
        either; the paper's test) and a balanced set of disagreements (half where AS says
        success, half where RS does), and check each model's call. Returns (the executed
        tests, this repetition's scores over every unseen hypothesis from the stored labels).
        ``proba_active``: AS's model, or a challenger's in its place."""
        candidates = np.setdiff1d(np.arange(self.n_hypotheses), seen)
        p_rs = proba_random(candidates)[:, 1]
        p_as = proba_active(candidates)[:, 1]
        k = self.p["disagreements"]
        gap = np.abs(p_as - p_rs)
        top = np.argsort(-gap, kind="stable")[:k]
        says_as, says_rs = (p_as > 0.5) & (p_rs <= 0.5), (p_rs > 0.5) & (p_as <= 0.5)
        half = []
        for says in (says_as, says_rs):
            mine = np.flatnonzero(says)
            half.append(mine[np.argsort(-gap[mine], kind="stable")][: k // 2])
        tests = []
        for kind, order in (("disagreement", top), ("balanced_disagreement", np.concatenate(half))):
            tested = candidates[order]
            truth = self.oracle(tested, kind) if len(tested) else np.zeros(0, dtype=int)
            test = pd.DataFrame(
                {
                    "seed": self.seed,
                    "test": kind,
                    "id": tested,
                    "p_random": p_rs[order],
                    "p_active": p_as[order],
                    "success": truth == 1,
                }
            )
            test["active_right"] = np.where(test["p_active"] > 0.5, 1, -1) == truth
            test["random_right"] = np.where(test["p_random"] > 0.5, 1, -1) == truth
            test["active_says_success"] = test["p_active"] > 0.5
            tests.append(test)
        return pd.concat(tests, ignore_index=True), self._scores(candidates, p_rs, p_as)

    def _scores(self, candidates, p_rs, p_as) -> dict:
        """Accuracy and balanced accuracy of RS and AS over every unseen hypothesis and over
        every sign disagreement, from the stored simulated labels."""
        truth = self.truth[candidates]
        disagree = (p_as > 0.5) != (p_rs > 0.5)
        scores = {"seed": self.seed, "unseen": len(candidates), "sign_disagreements": 0}
        scores["sign_disagreements"] = int(disagree.sum())
        for where, mask in (("unseen", np.ones(len(truth), dtype=bool)), ("disagree", disagree)):
            for name, p in (("random", p_rs), ("active", p_as)):
                call = np.where(p[mask] > 0.5, 1, -1)
                right = call == truth[mask]
                scores[f"{name}_accuracy_{where}"] = float(right.mean()) if mask.any() else np.nan
                recalls = [
                    right[truth[mask] == c].mean() for c in (1, -1) if (truth[mask] == c).any()
                ]
                scores[f"{name}_balanced_accuracy_{where}"] = (
                    float(np.mean(recalls)) if recalls else np.nan
                )
        return scores


class _Learner:
    """One strategy of one repetition: its SSKLR, training set and pool of queries."""

    def __init__(self, repetition, strategy, p, gram, density=None):
        self.repetition, self.strategy, self.gram = repetition, strategy, gram
        query_strategy, self.batch_size = batch_strategy(strategy)
        self.model = SSKLR(p["epsilon"], p["n_neighbors"], rotation=gram.rotation)
        self.train, self.y = list(repetition.initial), list(repetition.initial_y)
        # density: the representativeness of each unlabeled grasp (row of repetition.unlabeled)
        self.pool = QueryPool(
            repetition.unlabeled,
            query_strategy,
            self.batch_size,
            np.random.default_rng([repetition.seed, 1]),
            gram.matrix,
            density,
            p["beta"],
        )
        self.queries = []

    @property
    def seen(self) -> np.ndarray:
        return np.asarray(self.train)

    def query(self, step, proba) -> None:
        """At the first step of each round, pick a batch from the pool (``proba``: the
        current model's predict_proba on Gram indices), execute it in SAPIEN and add it with
        its labels; between rounds, nothing (the model keeps its training set)."""
        if (step - 1) % self.batch_size:
            return
        positions = self.pool.pick(proba)
        nearness = self._nearness(self.pool.indices)  # before the pick: the training set it saw
        chosen = self.pool.take(positions)
        labels = self.repetition.oracle(np.array(chosen), f"query_{self.strategy}")
        for position, grasp, label in zip(positions, chosen, labels.tolist()):
            self.train.append(grasp)
            self.y.append(int(label))
            self.queries.append(
                {
                    "seed": self.repetition.seed,
                    "strategy": self.strategy,
                    "step": step,
                    "id": grasp,
                    "success": label == 1,
                    # the largest (raw) kernel value to the labeled grasps: near 0, nothing
                    # known is like it; beside the pool's median of the same
                    "max_kernel_to_labeled": float(nearness[position]),
                    "pool_median_max_kernel": float(np.median(nearness)),
                }
            )

    def _nearness(self, candidates) -> np.ndarray:
        gram, points = self.gram, self.gram.points
        K = joint_kernel(
            points[candidates], points[self.train], gram.sigma_s, gram.sigma_r, gram.rotation
        )
        return K.max(axis=1)


def _fit(learners, gram, shared, warm):
    models = [learner.model for learner in learners]
    sets = [(np.array(learner.train), np.array(learner.y)) for learner in learners]
    pools = [learner.pool.indices for learner in learners]
    fit_all(models, gram, sets, shared=shared, warm_starts=models if warm else None, pools=pools)
