"""Execution noise: the executed wrist pose and friction, and noisy executions in SAPIEN."""

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from graspstudy import make_object, simulate_grasps
from graspstudy.sim.noise import NOISE_DEFAULTS, check_noise, noisy_execution
from graspstudy.sim.trial import ROBUST_COLUMNS, check_sim_params, robust_success

POSE = np.array(
    [0.01, -0.02, 0.03, *Rotation.from_euler("xyz", [0.3, -1.0, 2.0]).as_quat(scalar_first=True)]
)


def test_no_noise_executes_the_plan_bit_for_bit():
    pose, friction = noisy_execution(POSE, 0.8, dict(NOISE_DEFAULTS), np.random.default_rng(0))
    assert pose.tobytes() == POSE.tobytes() and friction == 0.8


def test_the_executed_pose_scatters_with_the_given_sigmas():
    noise = check_noise({"position_sigma": 0.004, "rotation_sigma": 0.05, "friction_sigma": 0.2})
    rng = np.random.default_rng(1)
    draws = [noisy_execution(POSE, 1.0, noise, rng) for _ in range(4000)]
    poses = np.array([d[0] for d in draws])
    offsets = poses[:, :3] - POSE[:3]
    assert offsets.std(axis=0) == pytest.approx([0.004] * 3, rel=0.05)
    assert np.abs(offsets.mean(axis=0)).max() < 0.0003
    # the turn about the tool frame's own axes: planned^-1 * executed
    planned = Rotation.from_quat(POSE[3:], scalar_first=True)
    turns = (planned.inv() * Rotation.from_quat(poses[:, 3:], scalar_first=True)).as_rotvec()
    assert turns.std(axis=0) == pytest.approx([0.05] * 3, rel=0.05)
    assert (poses[:, 3:] @ POSE[3:] > 0).all()  # the planned quaternion's hemisphere
    assert np.allclose(np.linalg.norm(poses[:, 3:], axis=1), 1.0)
    log_friction = np.log([d[1] for d in draws])
    assert log_friction.std() == pytest.approx(0.2, rel=0.05)
    assert np.median(log_friction) == pytest.approx(0.0, abs=0.02)


@pytest.mark.parametrize(
    "noise, message",
    [
        (
            {"position_sigma": -0.001},
            r"simulation.noise.position_sigma must be a number in \[0, 0.1\] m",
        ),
        (
            {"rotation_sigma": 4.0},
            r"simulation.noise.rotation_sigma must be a number in \[0, 3.14159\] rad",
        ),
        (
            {"friction_sigma": float("inf")},
            r"simulation.noise.friction_sigma must be a number in \[0, 2\] \(log-sd\), got inf",
        ),
        ({"position_sgima": 0.1}, "unknown simulation.noise parameter 'position_sgima'"),
    ],
)
def test_bad_noise_is_refused_naming_the_key(noise, message):
    with pytest.raises(ValueError, match=message):
        check_sim_params({"noise": noise})


@pytest.fixture(scope="module")
def box():
    return make_object("box", extents=(0.05, 0.05, 0.05))


def test_a_noisy_execution_without_noise_is_the_nominal_label(box):
    poses = np.array([[0.0, 0, 0, 1, 0, 0, 0], [0.02, 0.01, 0, 1, 0, 0, 0]])
    nominal = simulate_grasps(box, poses, seed=2)
    noisy = simulate_grasps(box, poses, seed=2, execution=3)
    # the same trial, bit for bit; only the Ferrari-Canny quality is left out of noisy executions
    assert noisy.drop(columns="ferrari_canny").equals(nominal.drop(columns="ferrari_canny"))
    assert noisy["ferrari_canny"].isna().all()


def test_noisy_executions_differ_and_repeat(box):
    poses = np.array([[0.0, 0, 0, 1, 0, 0, 0]])
    noise = {"position_sigma": 0.01, "rotation_sigma": 0.1, "friction_sigma": 0.3}
    first = simulate_grasps(box, poses, seed=2, execution=1, noise=noise)
    again = simulate_grasps(box, poses, seed=2, execution=1, noise=noise)
    other = simulate_grasps(box, poses, seed=2, execution=2, noise=noise)
    nominal = simulate_grasps(box, poses, seed=2, noise=noise)  # execution 0: as planned
    assert first.equals(again)
    assert not first.equals(other) and not first.equals(nominal)
    assert nominal.equals(simulate_grasps(box, poses, seed=2))


NOISE = {"position_sigma": 0.005, "rotation_sigma": 0.05, "friction_sigma": 0.1}


def _study_noise():
    """The default study's execution noise, as config.yaml sets it."""
    import yaml

    config = yaml.safe_load((Path(__file__).parents[2] / "config.yaml").read_text())
    return config["simulation"]["noise"]


@pytest.mark.parametrize("engine", ["sapien", "mujoco"])
@pytest.mark.parametrize("noise", [_study_noise(), NOISE], ids=["study default", "5 mm"])
def test_robust_success_of_a_far_grasp_is_zero_and_of_a_firm_one_near_one(box, noise, engine):
    from_above = Rotation.from_euler("x", np.pi).as_quat(scalar_first=True)
    poses = np.array([[0.3, 0, 0, 1, 0, 0, 0], [0, 0, 0, *from_above]])
    table = robust_success(box, poses, trials=10, seed=1, noise=noise, engine=engine)
    assert list(table.columns) == list(ROBUST_COLUMNS)
    assert (table["trials"] == 10).all()
    far, firm = table.iloc[0], table.iloc[1]
    assert far["p_success"] == 0 and far["p_success_se"] == 0
    assert firm["p_success"] >= 0.9
    share = firm["p_success"]
    assert firm["p_success_se"] == pytest.approx(np.sqrt(share * (1 - share) / 10))


@pytest.mark.parametrize("engine", ["sapien", "mujoco"])
def test_robust_success_without_noise_is_the_nominal_label(box, engine):
    poses = np.array([[0.0, 0, 0, 1, 0, 0, 0], [0.3, 0, 0, 1, 0, 0, 0]])
    nominal = simulate_grasps(box, poses, seed=4, engine=engine)["success"].to_numpy(dtype=float)
    table = robust_success(box, poses, trials=3, seed=4, engine=engine)
    assert table["p_success"].tolist() == nominal.tolist()
    assert (table["p_success_se"] == 0).all()


@pytest.mark.parametrize("trials", [0, -2, 1.5, True])
def test_robust_success_needs_a_positive_number_of_trials(box, trials):
    with pytest.raises(ValueError, match="trials must be a positive integer"):
        robust_success(box, np.array([[0.0, 0, 0, 1, 0, 0, 0]]), trials=trials)
