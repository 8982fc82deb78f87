import numpy as np
import pytest
from helpers import random_grasps, smooth_labels

from graspstudy import SSKLR, ProjectedGram, bandwidths
from graspstudy.learn.ablation import OracleSoftLabelSSKLR, flips
from graspstudy.learn.soft_labels import soft_label_quality


def test_soft_label_quality_counts_pairs_grasps_and_mass():
    # two labeled grasps (success, failure), three unlabeled: truths +1, -1, -1
    K_ul = np.array([[0.9, 0.1], [0.8, 0.7], [0.1, 0.6]])
    row = soft_label_quality(K_ul, np.array([1, -1]), np.array([1, -1, -1]), n_neighbors=2)
    # pairs: success -> rows 0 (right), 1 (wrong); failure -> rows 1 (right), 2 (right)
    assert row["pair_accuracy"] == pytest.approx(3 / 4)
    assert row["pair_accuracy_success"] == pytest.approx(1 / 2)
    assert row["pair_accuracy_failure"] == pytest.approx(1.0)
    assert row["mass_accuracy"] == pytest.approx((0.9 + 0.7 + 0.6) / (0.9 + 0.8 + 0.7 + 0.6))
    # net labels: row 0 +0.9 (right), row 1 +0.8 - 0.7 (wrong), row 2 -0.6 (right)
    assert row["accuracy"] == pytest.approx(2 / 3)
    assert row["mass_ratio"] == pytest.approx(3.0 / 2)
    assert row["soft_labeled"] == 3 and row["success_share_unlabeled"] == pytest.approx(1 / 3)
    # prior correction: successes are 1/3 of the unlabeled, 1/2 of the labeled grasps, so
    # success mass x 2/3 and failure mass x 4/3: row 1 becomes 0.53 - 0.93 (right)
    assert row["accuracy_prior_corrected"] == pytest.approx(1.0)
    right = 0.9 * 2 / 3 + (0.7 + 0.6) * 4 / 3
    assert row["mass_accuracy_prior_corrected"] == pytest.approx(right / (right + 0.8 * 2 / 3))


@pytest.fixture(scope="module")
def problem():
    X = random_grasps(260, 3)
    truth = smooth_labels(X)
    labeled = np.r_[np.flatnonzero(truth == 1)[:6], np.flatnonzero(truth == -1)[:6]]
    unlabeled = np.setdiff1d(np.arange(len(X)), labeled)
    gram = ProjectedGram.compute(X, *bandwidths(X))
    return gram, labeled, truth, unlabeled


def test_oracle_soft_labels_put_each_grasps_mass_on_its_true_label(problem):
    gram, labeled, truth, unlabeled = problem
    plain = SSKLR(1e-2, 10).fit_indices(gram, labeled, truth[labeled], unlabeled)
    oracle = OracleSoftLabelSSKLR(1e-2, 10, truth=truth).fit_indices(
        gram, labeled, truth[labeled], unlabeled
    )
    l = len(labeled)
    mass = plain.soft_joint_[l:].sum(axis=1)
    np.testing.assert_allclose(oracle.soft_joint_[l:].sum(axis=1), mass)  # same masses
    held = mass > 0
    side = np.where(oracle.soft_joint_[l:][held, 1] > 0, 1, -1)
    np.testing.assert_array_equal(side, truth[unlabeled][held])
    np.testing.assert_array_equal(oracle.soft_joint_[:l], plain.soft_joint_[:l])


def test_noise_flips_the_chosen_share_and_zero_noise_is_the_oracle(problem):
    gram, labeled, truth, unlabeled = problem
    draws = flips(len(truth), seed=1)
    y = truth[labeled]
    oracle = OracleSoftLabelSSKLR(1e-2, 10, truth=truth).fit_indices(gram, labeled, y, unlabeled)
    zero = OracleSoftLabelSSKLR(1e-2, 10, truth=truth, noise=0.0, flip_draws=draws)
    zero.fit_indices(gram, labeled, y, unlabeled)
    np.testing.assert_array_equal(zero.alpha_, oracle.alpha_)
    noisy = OracleSoftLabelSSKLR(1e-2, 10, truth=truth, noise=0.3, flip_draws=draws)
    noisy.fit_indices(gram, labeled, y, unlabeled)
    l = len(labeled)
    held = oracle.soft_joint_[l:].sum(axis=1) > 0
    flipped = (noisy.soft_joint_[l:, 1] > 0) != (oracle.soft_joint_[l:, 1] > 0)
    np.testing.assert_array_equal(flipped[held], draws[unlabeled][held] < 0.3)


def test_class_flips_hit_one_anchored_class_at_its_real_error_rate(problem):
    gram, labeled, truth, unlabeled = problem
    draws, y, l = flips(len(truth), seed=2), truth[labeled], len(labeled)
    real = SSKLR(1e-2, 10).fit_indices(gram, labeled, y, unlabeled).soft_joint_[l:]
    anchored = np.sign(real[:, 1] - real[:, 0])
    t = truth[unlabeled]
    fitted = {}
    for variant in ("success_flips", "failure_flips", "class_flips"):
        model = OracleSoftLabelSSKLR(1e-2, 10, truth=truth, flip_draws=draws, variant=variant)
        side = model.fit_indices(gram, labeled, y, unlabeled).soft_joint_[l:]
        fitted[variant] = np.where(side[:, 1] > side[:, 0], 1, -1) != t  # flipped
    for name, sign in (("success", 1), ("failure", -1)):
        group = anchored == sign
        rate = np.mean(t[group] != sign)
        assert 0 < rate < 1  # the real soft labels err in both groups here
        expected = group & (draws[unlabeled] < rate)
        np.testing.assert_array_equal(
            fitted[f"{name}_flips"][anchored != 0], expected[anchored != 0]
        )
    both = fitted["success_flips"] | fitted["failure_flips"]
    np.testing.assert_array_equal(fitted["class_flips"], both)


def test_prior_corrected_soft_labels_scale_each_class_mass(problem):
    gram, labeled, truth, unlabeled = problem
    y, l = truth[labeled], len(labeled)
    real = SSKLR(1e-2, 10).fit_indices(gram, labeled, y, unlabeled).soft_joint_[l:]
    model = OracleSoftLabelSSKLR(1e-2, 10, truth=truth, variant="prior_corrected")
    corrected = model.fit_indices(gram, labeled, y, unlabeled).soft_joint_[l:]
    prior = np.mean(truth[unlabeled] == 1)  # the labeled set is balanced: 1/2
    np.testing.assert_allclose(corrected[:, 1], real[:, 1] * prior / 0.5)
    np.testing.assert_allclose(corrected[:, 0], real[:, 0] * (1 - prior) / 0.5)
    with pytest.raises(ValueError, match="variant must be one of"):
        OracleSoftLabelSSKLR(truth=truth, variant="other").fit_indices(gram, labeled, y, unlabeled)


def test_oracle_model_needs_its_truth(problem):
    gram, labeled, truth, unlabeled = problem
    with pytest.raises(ValueError, match="needs truth"):
        OracleSoftLabelSSKLR().fit_indices(gram, labeled, truth[labeled], unlabeled)
    with pytest.raises(ValueError, match="flip_draws"):
        OracleSoftLabelSSKLR(truth=truth, noise=0.1).fit_indices(
            gram, labeled, truth[labeled], unlabeled
        )


@pytest.mark.parametrize("k", [1, 7, 50, 120])
def test_nearest_unlabeled_ranks_as_a_stable_sort_of_every_column(k):
    from graspstudy.learn.soft_labels import nearest_unlabeled

    rng = np.random.default_rng(k)
    # coarse values: many ties, also at the k-th value, that must keep the lower row first
    K_ul = np.round(rng.random((600, 9)), 2)
    K_ul[:, 0] = 0.5  # a column of ties only
    expected = np.argsort(-K_ul, axis=0, kind="stable")[:k]
    assert np.array_equal(nearest_unlabeled(K_ul, k), expected)
