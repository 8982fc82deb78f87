import fcntl

import pytest
from runner import ROOT, snakemake


def pytest_collection_modifyitems(items):
    """The Snakemake runs (marked ``workflow``) first: they are the suite's longest tests, so
    under pytest-xdist they start at once and the short tests fill the other workers around
    them (the smoke study's group goes first anyway: xdist sends its largest group first)."""
    items.sort(key=lambda item: item.get_closest_marker("workflow") is None)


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
