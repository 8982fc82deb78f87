import fcntl

import numpy as np
import pytest
from runner import ROOT, snakemake
from scipy.spatial.transform import Rotation


def random_grasps(n, seed=0, spread=1.0):
    """Grasp rows with normal positions and uniformly random unit quaternions (qw >= 0)."""
    rng = np.random.default_rng(seed)
    q = Rotation.random(n, random_state=seed).as_quat(scalar_first=True)
    q[q[:, 0] < 0] *= -1
    return np.column_stack([spread * rng.normal(size=(n, 3)), q])


def smooth_labels(X):
    """A nonlinear but learnable rule on position and rotation, both classes present."""
    score = X[:, 0] + 0.8 * np.sin(2 * X[:, 1]) + 1.5 * (X[:, 3] ** 2 - 0.5)
    return np.where(score > np.median(score), 1, -1)


@pytest.fixture
def grasps():
    return random_grasps


@pytest.fixture(scope="session")
def smoke_study(tmp_path_factory, worker_id):
    """The smoke configuration run once, locally, with its report: the outputs every
    end-to-end test (local and on SLURM) checks or compares against. Under pytest-xdist the
    workers share one run: the first to ask runs it, the others wait for it (a file lock in
    the session's common temporary folder)."""
    if worker_id == "master":  # no xdist: this process alone
        return _run_smoke_study(tmp_path_factory.mktemp("smoke"))
    common = tmp_path_factory.getbasetemp().parent
    workdir, done = common / "smoke", common / "smoke.done"
    with open(common / "smoke.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
        if not done.exists():
            workdir.mkdir(exist_ok=True)
            _run_smoke_study(workdir)
            done.touch()
    return workdir


def _run_smoke_study(workdir):
    config = str(ROOT / "tests" / "smoke.yaml")
    run = snakemake(workdir, "--configfile", config)
    assert run.returncode == 0, run.stderr[-4000:]
    report = snakemake(workdir, "--configfile", config, "--report", "results/report.html")
    assert report.returncode == 0, report.stderr[-4000:]
    return workdir
