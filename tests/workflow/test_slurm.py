"""Scale-out and determinism: a second run of the smoke study's offline object, from
nothing, through snakemake-executor-plugin-slurm on a real one-node SLURM cluster (started
here, see slurm_cluster.py; where none can start, locally) gives the same labels,
selections, curves and on-policy test as the local run."""

import contextlib
import warnings
from pathlib import Path

import pytest
import yaml
from runner import ROOT, snakemake
from slurm_cluster import SlurmUnavailable, one_node_cluster

pytestmark = pytest.mark.workflow  # Snakemake runs: not in `make test-fast`

SMOKE = str(ROOT / "tests" / "smoke.yaml")
# Each SLURM job starts Snakemake again on the node (seconds each): the stages of an object
# go in two group jobs, its preparation and its learning (the Gram, the selections, the
# curves, the on-policy test), each group with the resources its rules declare. Grouping,
# like any cut of the work into jobs, changes no result.
GROUPS = {
    "prepare": (
        "object",
        "descriptors",
        "hypotheses",
        "hypotheses_overview",
        "label_chunk",
        "labels",
        "outcomes",
        "recordings",
        "dataset",
    ),
    "learn": ("gram", "select", "select_nested", "curves_klr", "curves_ssklr", "onpolicy"),
}
# The smoke study with the paper's two models only (each SLURM job costs seconds to start):
# their outputs do not depend on which other models run beside them.
MODELS = ["klr", "ssklr"]
COMPARED = (
    "table_tennis_paddle/labels.parquet",
    "table_tennis_paddle/selection/ssklr.json",
    "table_tennis_paddle/selection/klr_nested.json",
    "table_tennis_paddle/curves/ssklr_uncertainty.parquet",
    "table_tennis_paddle/curves/klr_random.parquet",
    "table_tennis_paddle/onpolicy.json",
)


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    """A one-node SLURM cluster's environment, or None where none can start here: the second
    run then runs locally, so that determinism is checked either way."""
    with contextlib.ExitStack() as stack:
        try:
            env = stack.enter_context(one_node_cluster(tmp_path_factory.mktemp("slurm")))
        except SlurmUnavailable as error:
            warnings.warn(
                f"no SLURM cluster here ({error}): the second run runs locally", stacklevel=2
            )
            env = None
        yield env


def test_a_second_run_on_slurm_and_in_other_jobs_gives_the_same_results(cluster, request, tmp_path):
    # a second run from nothing, on SLURM where a one-node cluster starts here, with fewer,
    # longer labeling jobs than the local run (one per object): neither where a job runs nor
    # how the grasps are cut into jobs may change any label, selection, curve or on-policy
    # test (the curve jobs stay as they are: the fits of one job are solved in lockstep, and
    # which fits share a job moves the rounding)
    config = yaml.safe_load(Path(SMOKE).read_text())
    config["labels"] |= {"chunks": 1, "robust": None}
    config["study"] |= {
        "models": MODELS,
        "kernel_comparison": [],
        "unlabeled_sizes": [],
        "soft_label_noise": [],
        "replicates": 1,
        "random_at_checkpoints": [],
    }
    cluster_config = tmp_path / "smoke_slurm.yaml"
    cluster_config.write_text(yaml.safe_dump(config))
    # what is compared and what it needs, not the whole study (each SLURM job costs its
    # start); the targets go first: --groups takes every value after it
    targets = [f"results/{relative}" for relative in COMPARED]
    on_slurm = [
        "--workflow-profile",
        str(ROOT / "workflow" / "profiles" / "slurm"),
        # no accounting database on the test cluster: no account, no sacct
        "--slurm-no-account",
        "--slurm-status-command",
        "squeue",
        "--slurm-init-seconds-before-status-checks",
        "1",
        # a one-node test cluster answers squeue at once: poll often, not every 10 s or more
        "--seconds-between-status-checks",
        "2",
        "--groups",
        *(f"{rule}={group}" for group, rules in GROUPS.items() for rule in rules),
    ]
    run = snakemake(
        tmp_path,
        *targets,
        "--configfile",
        str(cluster_config),
        *(on_slurm if cluster is not None else []),
        env=cluster,
        timeout=1500,
    )
    assert run.returncode == 0, run.stderr[-4000:]
    assert cluster is None or "slurm" in run.stderr.lower()
    # the local run asked for only now: the cluster's run goes on beside it, not after it
    smoke_study = request.getfixturevalue("smoke_study")
    for relative in COMPARED:
        assert (tmp_path / "results" / relative).read_bytes() == (
            smoke_study / "results" / relative
        ).read_bytes(), relative
