import fcntl
import json
import threading
import time

import pytest
from runner import ROOT, snakemake

SMOKE_USERS = "smoke_study"  # the fixture whose tests wait for the shared smoke study


def pytest_collection_modifyitems(items):
    """The longest end-to-end test (the second run on SLURM) first, so that it runs beside
    the rest rather than after it; the tests that read the smoke study last, so that the
    workers have other tests to run while it runs."""

    def order(item):
        if item.get_closest_marker("workflow") and "slurm" in item.nodeid:
            return 0
        return 2 if SMOKE_USERS in getattr(item, "fixturenames", ()) else 1

    items.sort(key=order)  # stable: each group keeps its order


class SmokeStudy:
    """The smoke configuration run once per session, in the background: the first worker to
    start it runs it in a thread (a file lock in the session's common temporary folder
    says who), every worker waits for its result file."""

    def __init__(self, common):
        self.workdir = common / "smoke"
        self.result = common / "smoke.json"
        self.lock = common / "smoke.lock"
        self.thread = None

    def start(self):
        with open(self.lock, "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)  # released when the file closes
            if self.workdir.exists():  # started by another worker
                return self
            self.workdir.mkdir()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()
        return self

    def _run(self):
        error = ""
        try:
            _run_smoke_study(self.workdir)
        except BaseException as failure:  # noqa: BLE001 (reported to every waiting test)
            error = str(failure) or type(failure).__name__
        partial = self.result.with_suffix(".partial")
        partial.write_text(json.dumps({"error": error}))
        partial.rename(self.result)

    def wait(self):
        while not self.result.exists():
            time.sleep(1)
        error = json.loads(self.result.read_text())["error"]
        if error:
            pytest.fail(f"the smoke study failed: {error}", pytrace=False)
        return self.workdir


def _common(tmp_path_factory, worker_id):
    """The folder every worker of the session shares (the session's own without xdist)."""
    base = tmp_path_factory.getbasetemp()
    return base if worker_id == "master" else base.parent


@pytest.fixture(scope="session", autouse=True)
def _smoke_study_started(request, tmp_path_factory, worker_id):
    """Start the smoke study at the session's start where a collected test reads it."""
    needed = any(SMOKE_USERS in getattr(i, "fixturenames", ()) for i in request.session.items)
    run = SmokeStudy(_common(tmp_path_factory, worker_id)).start() if needed else None
    yield run
    if run is not None and run.thread is not None:
        run.thread.join()


@pytest.fixture(scope="session")
def smoke_study(tmp_path_factory, worker_id):
    """The smoke configuration run once, locally, with its report: the outputs every
    end-to-end test (local and on SLURM) checks or compares against. Under pytest-xdist the
    workers share one run (:class:`SmokeStudy`)."""
    return SmokeStudy(_common(tmp_path_factory, worker_id)).start().wait()


def _run_smoke_study(workdir):
    config = str(ROOT / "tests" / "smoke.yaml")
    run = snakemake(workdir, "--configfile", config)
    assert run.returncode == 0, run.stderr[-4000:]
    report = snakemake(workdir, "--configfile", config, "--report", "results/report.html")
    assert report.returncode == 0, report.stderr[-4000:]
    return workdir
