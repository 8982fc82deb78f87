"""The data people have: any two class labels, grasp rows as frames read by column name,
and scikit-learn's own estimator checks."""

import numpy as np
import pandas as pd
import pytest
from helpers import random_grasps, smooth_labels
from sklearn.base import clone
from sklearn.utils.estimator_checks import parametrize_with_checks

from graspstudy import GRASP_COLUMNS, KLR, SSKLR, SelfTrainingKLR
from graspstudy.learn.gaussian_process import JointGaussianProcess
from graspstudy.learn.spreading import JointLabelSpreading

MODELS = [
    KLR(epsilon=1e-2),
    SSKLR(epsilon=1e-2, n_neighbors=10),
    SelfTrainingKLR(epsilon=1e-2, rounds=2, per_round=3),
    JointLabelSpreading(),
    JointGaussianProcess(),
]
IDS = [type(model).__name__ for model in MODELS]


def _problem(n=60, seed=0):
    X = random_grasps(n, seed)
    return X, smooth_labels(X)  # -1/+1, both classes


@pytest.mark.parametrize("model", MODELS, ids=IDS)
@pytest.mark.parametrize(
    "failure, success",
    [(0, 1), (False, True), ("failure", "success"), (-1.0, 1.0), ("dropped", "held")],
)
def test_any_two_labels_give_the_same_model(model, failure, success):
    X, y = _problem()
    U = random_grasps(40, 9)
    test = random_grasps(30, 4)
    reference = clone(model).fit(X, y, U)
    labels = np.where(y == 1, success, failure)
    fitted = clone(model).fit(X, labels, U)
    np.testing.assert_array_equal(fitted.classes_, sorted([failure, success]))
    np.testing.assert_allclose(fitted.predict_proba(test), reference.predict_proba(test))
    predicted = fitted.predict(test)
    expected = np.where(reference.predict(test) == 1, success, failure)
    assert predicted.dtype == fitted.classes_.dtype
    np.testing.assert_array_equal(predicted, expected)


def test_the_labels_parquet_success_column_works_as_it_is():
    X, y = _problem()
    # labels.parquet's columns, as the labeling rule writes them
    labels = pd.DataFrame({"id": np.arange(len(y)), "success": y == 1})
    frame = pd.DataFrame(X, columns=GRASP_COLUMNS)
    fitted = KLR(epsilon=1e-2).fit(frame, labels["success"])
    reference = KLR(epsilon=1e-2).fit(X, y)
    np.testing.assert_array_equal(fitted.classes_, [False, True])
    np.testing.assert_allclose(fitted.predict_proba(X), reference.predict_proba(X))
    assert fitted.predict(frame).dtype == bool


@pytest.mark.parametrize("missing", [np.nan, None])
def test_a_missing_label_marks_an_unlabeled_row_of_any_label_type(missing):
    X, y = _problem()
    labels = np.where(y == 1, "success", "failure").astype(object)
    labels[40:] = missing
    fitted = SSKLR(epsilon=1e-2, n_neighbors=10).fit(X, labels)
    reference = SSKLR(epsilon=1e-2, n_neighbors=10).fit(X[:40], y[:40], X[40:])
    np.testing.assert_array_equal(fitted.classes_, ["failure", "success"])
    np.testing.assert_allclose(fitted.predict_proba(X), reference.predict_proba(X))


@pytest.mark.parametrize("model", MODELS, ids=IDS)
def test_a_frame_is_read_by_its_column_names_and_scalar_last_is_reordered(model):
    X, y = _problem()
    U, test = random_grasps(40, 9), random_grasps(30, 4)
    reference = clone(model).fit(X, y, U)
    scalar_last = ["x", "y", "z", "qx", "qy", "qz", "qw"]
    frame = pd.DataFrame(X, columns=GRASP_COLUMNS)[scalar_last]
    fitted = clone(model).fit(frame, y, pd.DataFrame(U, columns=GRASP_COLUMNS))
    np.testing.assert_array_equal(fitted.feature_names_in_, GRASP_COLUMNS)
    test_frame = pd.DataFrame(test, columns=GRASP_COLUMNS)[scalar_last[::-1]]
    np.testing.assert_allclose(fitted.predict_proba(test_frame), reference.predict_proba(test))
    # an array refit forgets the names, as scikit-learn's estimators do
    assert not hasattr(fitted.fit(X, y, U), "feature_names_in_")


def test_a_frame_with_unknown_or_missing_columns_is_refused_by_name():
    X, y = _problem()
    frame = pd.DataFrame(X, columns=GRASP_COLUMNS)
    with pytest.raises(ValueError, match="X: unknown column 'score'; expected columns x, y"):
        KLR().fit(frame.assign(score=1.0), y)
    with pytest.raises(ValueError, match="X: no column qw; expected columns"):
        KLR().fit(frame.drop(columns="qw"), y)
    with pytest.raises(ValueError, match="X: no column qw, qx, qy, qz"):
        KLR().fit(frame.rename(columns={"qw": "q0", "qx": "q1", "qy": "q2", "qz": "q3"}), y)
    fitted = KLR().fit(frame, y)
    with pytest.raises(ValueError, match="X: unknown column 'id'"):
        fitted.predict(frame.assign(id=0))


# --- scikit-learn's checks --------------------------------------------------------------

# The checks below draw random feature matrices (2 to 10 columns of uniform or Gaussian
# values) and would test our behaviour on them; a grasp model's rows are 7-D poses with a
# unit quaternion, so those matrices are refused at the door (the same behaviours are tested
# on grasp rows in this file, tests/learn/test_estimators.py and test_validation.py).
NOT_GRASP_ROWS = "draws random feature matrices, not 7-D grasp rows with a unit quaternion"
ON_OTHER_FEATURES = (
    "check_classifier_data_not_an_array",
    "check_classifiers_classes",
    "check_classifiers_one_label",
    "check_classifiers_regression_target",
    "check_classifiers_train",
    "check_decision_proba_consistency",
    "check_dict_unchanged",
    "check_dont_overwrite_parameters",
    "check_dtype_object",
    "check_estimators_dtypes",
    "check_estimators_fit_returns_self",
    "check_estimators_nan_inf",
    "check_estimators_overwrite_params",
    "check_estimators_pickle",
    "check_f_contiguous_array_estimator",
    "check_fit2d_1sample",
    "check_fit2d_predict1d",
    "check_fit_check_is_fitted",
    "check_fit_idempotent",
    "check_fit_score_takes_y",
    "check_methods_sample_order_invariance",
    "check_methods_subset_invariance",
    "check_n_features_in",
    "check_n_features_in_after_fitting",
    "check_non_transformer_estimators_n_iter",
    "check_pipeline_consistency",
    "check_positive_only_tag_during_fit",
    "check_readonly_memmap_input",
    "check_supervised_y_2d",
)


def _not_applicable(estimator):
    checks = set(ON_OTHER_FEATURES)
    if not hasattr(estimator, "decision_function"):
        checks.discard("check_decision_proba_consistency")  # nothing to compare: it passes
    if "max_iter" not in estimator.get_params():
        checks.discard("check_non_transformer_estimators_n_iter")  # no iterations: it passes
    return {check: NOT_GRASP_ROWS for check in sorted(checks)}


@parametrize_with_checks(
    [
        KLR(),
        SSKLR(n_neighbors=5),
        SelfTrainingKLR(rounds=1, per_round=2),
        JointLabelSpreading(),
        JointGaussianProcess(),
    ],
    expected_failed_checks=_not_applicable,
)
def test_scikit_learn_estimator_checks(estimator, check):
    check(estimator)
