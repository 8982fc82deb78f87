"""A robot from its first grasp: learning from zero labels on the object's hypotheses at
their natural success rate, every execution counted.

The pool is every hypothesis but the held-out test set. Until the robot has seen a success
and a failure no model can be fit, and an exploration rule picks the next grasp
(``random``; ``k_center``: the grasp farthest in kernel distance from those executed, the
first one at random); from then on a strategy picks it from the model fit on every grasp
executed so far (``batch`` grasps a round: the model is fit again once they are all
executed, as a robot executing a batch would). The paper's start is one arm beside it
(``start="balanced"``): random executions until 10 successes and 10 failures are in, the
model fit on those 20 (as the paper's initial set), every execution spent finding them
counted.

An execution is the hypothesis's simulated outcome, read from the object's labels (the
simulator's outcome of that grasp, with the study's seed). After each execution: the
successes so far, the held share of the model's top-1 and top-``top`` unexecuted hypotheses
(the grasp it would pick next, and the next ten), its balanced test error and test ROC AUC
(before a model can be fit: a random pick's and a coin's), and whether the stopping rule
(Bloodgood and Vijay-Shanker's stabilizing predictions on the pool, as the on-policy loop
reads them) has fired.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from sklearn.metrics import balanced_accuracy_score, roc_auc_score

from ..learn.models import model_spec
from ..learn.query import QueryPool, representativeness, top_batch
from ..learn.stopping import StabilizingPredictions

EXPLORATIONS = ("random", "k_center")
STARTS = ("cold", "balanced")
# what picks a grasp once a model is fit: the paper's two, density and the diverse batch
# (kernel k-center among the uncertain) as everywhere in the study, and three that exploit
# as they learn, each scoring every unexecuted grasp
EXPLOIT = ("greedy", "ucb", "thompson")
STRATEGIES = ("random", "uncertainty", "density", "diverse", *EXPLOIT)
LATENT = ("ucb", "thompson")  # GP-UCB and Thompson sampling: on the GP's latent posterior
BALANCED_PER_CLASS = 10  # the paper's initial set: 10 successes and 10 failures


def check_arm(model: str, strategy: str, start: str, exploration: str, batch: int = 1) -> None:
    """Refuse an arm that cannot run, naming what is wrong."""
    model_spec(model)  # an unknown model raises, naming it
    if not (isinstance(batch, (int, np.integer)) and batch >= 1):
        raise ValueError(f"batch must be an integer of at least 1, got {batch!r}")
    if strategy not in STRATEGIES:
        raise ValueError(f"strategy must be one of {', '.join(STRATEGIES)}, got {strategy!r}")
    if strategy in LATENT and model != "gaussian_process":
        raise ValueError(f"strategy {strategy}: needs the GP's posterior, not {model}'s")
    if start not in STARTS:
        raise ValueError(f"start must be one of {', '.join(STARTS)}, got {start!r}")
    if exploration not in EXPLORATIONS:
        raise ValueError(
            f"exploration must be one of {', '.join(EXPLORATIONS)}, got {exploration!r}"
        )


def explore(rule: str, candidates, executed, gram, rng) -> int:
    """The exploration rule's next grasp among ``candidates`` (Gram indices): uniform, or
    the one farthest in kernel distance sqrt(k(x,x) + k(e,e) - 2 k(x,e)) from its nearest
    executed grasp ``e`` (the first one uniform)."""
    candidates = np.asarray(candidates, dtype=int)
    if rule == "random" or len(executed) == 0:
        return int(candidates[rng.integers(len(candidates))])
    K = gram.matrix
    executed = np.asarray(executed, dtype=int)
    diagonal = K[candidates, candidates]
    cross = K[np.ix_(candidates, executed)]
    distance = diagonal[:, None] + K[executed, executed][None, :] - 2 * cross
    return int(candidates[np.argmax(distance.min(axis=1))])


def utility(strategy, model, candidates, rng, ucb_beta=4.0):
    """Each candidate's score under an exploiting ``strategy`` (the highest is asked next):
    its success probability (greedy), the GP's upper confidence bound on the latent function
    (mean + sqrt(ucb_beta) std, Srinivas et al. 2010) or one draw of it (Thompson sampling,
    each candidate's marginal)."""
    if strategy == "greedy":
        return model.predict_proba(candidates)[:, 1]
    mean, variance = model.latent_mean_and_variance(candidates)
    std = np.sqrt(np.maximum(variance, 0.0))
    if strategy == "ucb":
        return mean + np.sqrt(ucb_beta) * std
    return mean + std * rng.standard_normal(len(candidates))


def picks(strategy, size, model, candidates, rng, density=None, beta=1.0, ucb_beta=4.0,
          gram=None):  # fmt: skip
    """The positions among ``candidates`` (Gram indices) of the next ``size`` grasps by
    ``strategy`` on ``model``: the paper's and the study's strategies as the offline curves
    and the on-policy loop pick (:class:`graspstudy.learn.query.QueryPool`; the diverse
    batch on ``gram``'s kernel), the exploiting ones by their :func:`utility`,
    highest first (ties: the first)."""
    if strategy in EXPLOIT:
        return top_batch(utility(strategy, model, candidates, rng, ucb_beta), size).tolist()
    kernel = None if gram is None else gram.matrix
    return QueryPool(candidates, strategy, size, rng, kernel, density, beta).pick(
        model.predict_proba
    )


def explorations(rule, size, candidates, executed, gram, rng) -> list[int]:
    """The positions among ``candidates`` of ``size`` grasps by the exploration rule, one
    after another (each one counts as executed for the next k-center pick)."""
    executed, chosen = list(executed), []
    left = np.asarray(candidates, dtype=int)
    for _ in range(size):
        remaining = np.delete(left, chosen) if chosen else left
        pick = explore(rule, remaining, executed, gram, rng)
        chosen.append(int(np.flatnonzero(left == pick)[0]))
        executed.append(pick)
    return chosen


def run_arm(
    data,
    model: str,
    params: dict,
    strategy: str,
    seed: int,
    executions: int,
    start: str = "cold",
    exploration: str = "random",
    top: int = 10,
    beta: float = 1.0,
    ucb_beta: float = 4.0,
    batch: int = 1,
    stop_threshold: float = 0.99,
    stop_window: int = 3,
) -> pd.DataFrame:
    """One robot from its first grasp to ``executions``: a row per execution (see the
    module's docstring). ``data``: a :class:`~graspstudy.study.object_data.StudyData` (its
    ``truth`` the outcome of every hypothesis, its test set held out); ``params``: the
    model's hyperparameters. With ``batch`` above 1 the strategy picks that many grasps at
    once; they are executed one after another (each read after its execution on the model
    that picked it), and the model is fit again, and the stopping rule read, once the last
    of them is."""
    check_arm(model, strategy, start, exploration, batch)
    rng = np.random.default_rng([int(seed), 1])  # suggest's draws: it queries as this does
    truth, gram, test = data.truth, data.gram, np.asarray(data.test, dtype=int)
    left = np.ones(len(truth), dtype=bool)
    left[test] = False
    pool = np.flatnonzero(left)
    if executions > len(pool):
        raise ValueError(f"executions: {executions} exceed the pool of {len(pool)} grasps")
    spec = model_spec(model)
    density = None
    if strategy == "density":
        density = pd.Series(representativeness(gram.matrix[np.ix_(pool, pool)]), index=pool)
    executed, rows, fitted = [], [], None
    training = [] if start == "balanced" else None  # the paper's arm: the 20, then its picks
    stop, stopped_at = StabilizingPredictions(stop_threshold, stop_window), None
    queued = []  # a batch's grasps not yet executed
    for t in range(1, executions + 1):
        candidates = np.flatnonzero(left)
        if fitted is None:  # no model yet: the exploration rule (the paper's arm: random)
            rule = "random" if start == "balanced" else exploration
            pick = explore(rule, candidates, executed, gram, rng)
        else:
            if not queued:
                at = None if density is None else density.loc[candidates].to_numpy()
                size = min(batch, executions - t + 1, len(candidates))
                queued = candidates[picks(strategy, size, fitted, candidates, rng, at, beta,
                                          ucb_beta, gram)].tolist()  # fmt: skip
            pick = int(queued.pop(0))
        explored = fitted is None
        executed.append(pick)
        left[pick] = False
        labeled = _labeled(executed, training, truth, explored)
        refit = not queued  # one at a time, or the batch's last
        if refit:
            fitted = None if labeled is None else _fit(spec, params, gram, labeled, truth, left)
            fitted = None if fitted is None else _Predicted(fitted, len(truth))
        row = {"execution": t, "picked": pick, "held": bool(truth[pick] == 1),
               "successes": int((truth[executed] == 1).sum()), "explored": explored,
               "labeled": 0 if labeled is None else len(labeled)}  # fmt: skip
        row.update(_readings(fitted, truth, left, test, top))
        row["fitted"] = fitted is not None
        if fitted is not None and refit:
            calls = np.where(fitted.predict_proba(pool)[:, 1] > 0.5, 1, -1)
            if stop.update(calls) and stopped_at is None:
                stopped_at = t
        row["stopped"] = stopped_at is not None
        rows.append(row)
    return pd.DataFrame(rows)


class _Predicted:
    """A fit model's probabilities of every hypothesis, computed once: the pick, the
    readings and the stopping rule all read them (the GP's latent posterior is asked of the
    model itself)."""

    def __init__(self, model, n):
        self.model, self.proba = model, model.predict_proba(np.arange(n))

    def predict_proba(self, rows):
        return self.proba[np.asarray(rows, dtype=int)]

    def latent_mean_and_variance(self, rows):
        return self.model.latent_mean_and_variance(rows)


def _labeled(executed, training, truth, explored):
    """The grasps the model is fit on after this execution, or None while it cannot be:
    every execution (a cold start, once both classes are in); the paper's arm: its first
    10 successes and 10 failures, once both are complete, then each grasp its strategy
    asked for."""
    executed = np.asarray(executed, dtype=int)
    if training is None:
        outcomes = truth[executed]
        return executed if (outcomes == 1).any() and (outcomes == -1).any() else None
    if not explored:
        training.append(int(executed[-1]))
        return np.asarray(training)
    successes = executed[truth[executed] == 1][:BALANCED_PER_CLASS]
    failures = executed[truth[executed] == -1][:BALANCED_PER_CLASS]
    if min(len(successes), len(failures)) < BALANCED_PER_CLASS:
        return None
    training.extend(sorted(np.concatenate([successes, failures]).tolist()))
    return np.asarray(training)


def _fit(spec, params, gram, labeled, truth, left):
    """The model fit on ``labeled`` (SSKLR's unlabeled set: every grasp not executed)."""
    model = spec.make(**params)
    unlabeled = np.flatnonzero(left) if spec.uses_unlabeled else ()
    return model.fit_indices(gram, labeled, truth[labeled], unlabeled)


def _readings(model, truth, left, test, top):
    """What the robot user reads after this execution. Before a model can be fit the robot
    knows nothing: the grasp it would pick is a random one (the top-1 and top-k read the
    unexecuted pool's success share, what a random pick holds in expectation) and its calls
    are a coin's (balanced test error and AUC 1/2)."""
    candidates = np.flatnonzero(left)
    if model is None:
        share = float((truth[candidates] == 1).mean())
        return {"top1_held": share, "top_held": share, "test_balanced_error": 0.5,
                "test_auc": 0.5}  # fmt: skip
    ranked = candidates[np.argsort(-model.predict_proba(candidates)[:, 1], kind="stable")]
    p_test = model.predict_proba(test)[:, 1]
    calls = np.where(p_test > 0.5, 1, -1)
    return {
        "top1_held": float(truth[ranked[0]] == 1),
        "top_held": float((truth[ranked[:top]] == 1).mean()),
        "test_balanced_error": float(1 - balanced_accuracy_score(truth[test], calls)),
        "test_auc": float(roc_auc_score(truth[test], p_test)),
    }


ARM_KEYS = ("model", "strategy", "start", "exploration", "beta", "ucb_beta", "batch")


def run_arms(data, arms: dict, params: dict, seeds: int, executions: int, seed: int, **options):
    """Every arm (name -> model, strategy and optionally start, exploration, beta, ucb_beta,
    batch)
    over ``seeds`` seeds, each arm's model on ``params[model]`` (its hyperparameters): one
    table, a row per arm, seed and execution. Seed k is the same for every arm (the same
    first draws where the arms explore alike), derived from ``seed``."""
    from ..base.progress import progress_bar
    from ..base.seeds import derive_seed

    for name, arm in arms.items():
        unknown = set(arm) - set(ARM_KEYS)
        if unknown or "model" not in arm or "strategy" not in arm:
            raise ValueError(f"arm {name}: needs model and strategy, may have {ARM_KEYS[2:]}; "
                             f"got {sorted(arm)}")  # fmt: skip
        if arm["model"] not in params:
            raise ValueError(f"arm {name}: no hyperparameters for {arm['model']}")
        check_arm(arm["model"], arm["strategy"], arm.get("start", "cold"),
                  arm.get("exploration", "random"), arm.get("batch", 1))  # fmt: skip
    tables = []
    jobs = [(name, k) for name in arms for k in range(seeds)]
    for name, k in progress_bar(jobs, desc="cold start", unit="robot"):
        arm = dict(arms[name])
        model = arm.pop("model")
        robot_seed = derive_seed(seed, "cold_start", k)
        table = run_arm(data, model, params[model], arm.pop("strategy"), robot_seed,
                        executions, **arm, **options)  # fmt: skip
        table.insert(0, "seed", k)
        table.insert(0, "arm", name)
        tables.append(table)
    return pd.concat(tables, ignore_index=True)
