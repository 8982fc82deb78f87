"""A robot from its first grasp: exploration until both classes, every execution counted."""

import numpy as np
import pytest

from graspstudy.learn.kernels import ProjectedGram
from graspstudy.study.cold_start import explore, run_arm
from graspstudy.study.object_data import StudyData


@pytest.fixture(scope="module")
def data():
    """300 grasps, about one in five a success: those near one corner of the workspace."""
    rng = np.random.default_rng(0)
    positions = rng.uniform(-1, 1, (300, 3))
    quaternions = rng.normal(size=(300, 4))
    quaternions /= np.linalg.norm(quaternions, axis=1, keepdims=True)
    rows = np.hstack([positions, quaternions])
    gram = ProjectedGram.compute(rows, sigma_s=0.5, sigma_r=2.0)
    truth = np.where(positions[:, 0] + positions[:, 1] > 0.9, 1, -1)
    test = np.arange(200, 300)
    return StudyData(gram, np.arange(0), truth[:0], np.arange(0, 200), test, truth[test], truth)


def test_a_cold_start_explores_until_both_classes_then_its_strategy_picks(data):
    arm = run_arm(data, "klr", {"epsilon": 1e-2}, "uncertainty", seed=1, executions=40)
    assert arm["execution"].tolist() == list(range(1, 41))
    assert arm["picked"].is_unique and (arm["picked"] < 200).all()  # the test set held out
    held = data.truth[arm["picked"]] == 1
    both = int(np.flatnonzero(np.maximum.accumulate(held) & np.maximum.accumulate(~held))[0])
    # explored up to and with the execution that brought the second class, then the model
    assert arm["explored"].tolist() == [True] * (both + 1) + [False] * (39 - both)
    # no model yet: a random pick (the pool's success share) and a coin's calls
    share = [(data.truth[np.setdiff1d(np.arange(200), arm["picked"][: t + 1])] == 1).mean()
             for t in range(both)]  # fmt: skip
    assert np.allclose(arm.loc[: both - 1, "top1_held"], share)
    assert (arm.loc[: both - 1, "test_auc"] == 0.5).all() and not arm.loc[
        : both - 1, "fitted"
    ].any()
    assert arm.loc[both:, "fitted"].all()
    assert (arm["successes"] == np.cumsum(held)).all()
    assert (arm.loc[both:, "labeled"] == arm.loc[both:, "execution"]).all()  # every one counts


def test_greedy_holds_more_grasps_while_learning_than_random_draws(data):
    def successes(strategy):
        return [run_arm(data, "klr", {"epsilon": 1e-2}, strategy, seed=s, executions=40)
                ["successes"].iloc[-1] for s in range(3)]  # fmt: skip

    assert np.mean(successes("greedy")) > 2 * np.mean(successes("random"))


def test_the_papers_start_fits_on_its_first_ten_and_ten_and_counts_the_search(data):
    arm = run_arm(data, "klr", {"epsilon": 1e-2}, "uncertainty", 2, 120, start="balanced")
    first = int(arm["labeled"].to_numpy().nonzero()[0][0])
    assert arm.loc[first, "labeled"] == 20 and arm.loc[first, "execution"] > 20
    assert arm.loc[:first, "explored"].all()  # the search for the 20 is random draws
    assert (arm.loc[first:, "labeled"] == 20 + arm.loc[first:, "execution"] - first - 1).all()


def test_the_gp_scores_ucb_and_thompson_and_other_models_are_refused_them(data):
    arm = run_arm(data, "gaussian_process", {"amplitude": 10.0}, "ucb", 3, 30)
    assert arm["top1_held"].notna().iloc[-1]
    with pytest.raises(ValueError, match="strategy thompson: needs the GP's posterior"):
        run_arm(data, "klr", {"epsilon": 1e-2}, "thompson", 3, 30)


def test_k_center_explores_the_grasp_farthest_from_those_executed(data):
    rng = np.random.default_rng(0)
    candidates = np.arange(1, 200)
    pick = explore("k_center", candidates, [0], data.gram, rng)
    K = data.gram.matrix
    distance = K[candidates, candidates] + K[0, 0] - 2 * K[candidates, 0]
    assert pick == candidates[np.argmax(distance)]


def test_a_diverse_batch_is_picked_at_once_on_one_model_and_executed_before_the_next_fit(data):
    from graspstudy.learn.models import model_spec
    from graspstudy.learn.query import query_positions

    params = {"epsilon": 1e-2}
    arm = run_arm(data, "klr", params, "diverse", seed=3, executions=30, batch=5)
    first = int(np.flatnonzero(arm["fitted"])[0])  # the execution that made the first model
    executed = arm["picked"].to_numpy()
    # the five after it: the diverse batch of the model fit on every grasp up to it, picked
    # at once (kernel k-center among the 50 most uncertain), not one model a grasp
    model = model_spec("klr").make(**params)
    model.fit_indices(data.gram, executed[: first + 1], data.truth[executed[: first + 1]], ())
    left = np.setdiff1d(np.arange(200), executed[: first + 1])

    def kernel(rows):
        return data.gram.matrix[np.ix_(left[rows], left[rows])]

    at = query_positions("diverse", 5, len(left), proba=lambda: model.predict_proba(left),
                         kernel=kernel)  # fmt: skip
    batch = left[at]
    assert executed[first + 1 : first + 6].tolist() == batch.tolist()
    assert len(set(batch)) == 5
    with pytest.raises(ValueError, match="batch must be an integer"):
        run_arm(data, "klr", params, "diverse", seed=3, executions=5, batch=0)
