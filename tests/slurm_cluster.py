"""A real one-node SLURM cluster on this machine, for the scale-out test.

``one_node_cluster(folder)`` installs Debian's ``slurm-wlm`` and ``munge`` when they are
missing (root only), writes a ``slurm.conf`` for this machine (``select/cons_tres``, its core
count and memory, every state, spool, log and socket file under ``folder``), starts
``munged``, ``slurmctld`` and ``slurmd`` in the foreground as child processes, waits for the
node to be idle, and yields the environment for SLURM's commands. On exit it stops exactly
the daemons it started and removes the configuration it wrote. There is no accounting
database, so ``sacct`` does not work: clients query job states with ``squeue``.

The configuration goes where SLURM looks by default, ``/etc/slurm/slurm.conf``, as on a real
cluster: the Snakemake job-step executor strips ``SLURM_CONF`` from the environment of the
``srun`` it starts inside a job. A machine that already has that file is left alone (the
test is skipped).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import socket
import subprocess
import time
from pathlib import Path

DAEMONS = ("munged", "slurmctld", "slurmd")
PACKAGES = ("slurm-wlm", "munge")
SBIN = ("/usr/sbin", "/usr/bin", "/sbin")
CONFIG = Path("/etc/slurm/slurm.conf")


class SlurmUnavailable(RuntimeError):
    """SLURM is not installed and cannot be installed here."""


def _which(name):
    path = os.pathsep.join([os.environ.get("PATH", ""), *SBIN])
    return shutil.which(name, path=path)


def ensure_installed() -> None:
    """apt-get install slurm-wlm and munge when a daemon is missing (needs root)."""
    if all(_which(d) for d in DAEMONS):
        return
    if os.geteuid() != 0 or not _which("apt-get"):
        raise SlurmUnavailable(
            "slurm-wlm and munge are not installed, and installing them needs root and apt-get"
        )
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    for command in (
        ["apt-get", "update", "-qq"],
        ["apt-get", "install", "-y", "-qq", "--no-install-recommends", *PACKAGES],
    ):
        done = subprocess.run(command, capture_output=True, text=True, env=env)
        if done.returncode:
            raise SlurmUnavailable(f"{' '.join(command)} failed: {done.stderr[-500:]}")


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _memory_mb() -> int:
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(line.split()[1]) // 1024
    raise RuntimeError("no MemTotal in /proc/meminfo")


# Job slots per core of the test node: the smoke study's jobs are short (seconds), and the
# executor polls their status less often while none finishes, so more jobs at once keep it
# polling every second. Their memory stays bounded by the node's.
SLOTS_PER_CORE = 4


def write_config(config: Path, folder: Path, host: str) -> Path:
    """slurm.conf for one node: SLOTS_PER_CORE job slots per core of this machine (slurmd
    takes the configured count over the detected one) and (most of) its memory."""
    for sub in ("state", "spool", "log", "munge"):
        (folder / sub).mkdir(parents=True, exist_ok=True)
    memory = int(_memory_mb() * 0.9)  # below the detected size, or slurmd drains the node
    config.parent.mkdir(parents=True, exist_ok=True)
    config.write_text(f"""\
ClusterName=graspstudy-test
SlurmctldHost={host}
SlurmUser=root
SlurmdUser=root
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={folder / "munge" / "munge.socket"}
StateSaveLocation={folder / "state"}
SlurmdSpoolDir={folder / "spool"}
SlurmctldPidFile={folder / "slurmctld.pid"}
SlurmdPidFile={folder / "slurmd.pid"}
SlurmctldLogFile={folder / "log" / "slurmctld.log"}
SlurmdLogFile={folder / "log" / "slurmd.log"}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
MinJobAge=600
SlurmdParameters=config_overrides
NodeName={host} CPUs={SLOTS_PER_CORE * os.cpu_count()} RealMemory={memory} State=UNKNOWN
PartitionName=test Nodes={host} Default=YES MaxTime=INFINITE State=UP
""")
    return config


def _start(command, log: Path, env) -> subprocess.Popen:
    return subprocess.Popen(
        command, stdout=log.open("w"), stderr=subprocess.STDOUT, env=env, start_new_session=True
    )


def _wait_idle(env, timeout=60.0) -> None:
    deadline = time.monotonic() + timeout
    state = ""
    while time.monotonic() < deadline:
        done = subprocess.run(
            [_which("sinfo"), "-h", "-o", "%T"], capture_output=True, text=True, env=env
        )
        state = done.stdout.strip()
        if done.returncode == 0 and state.startswith("idle"):
            return
        time.sleep(0.5)
    raise RuntimeError(
        f"the SLURM node did not become idle within {timeout:.0f} s (state {state!r})"
    )


@contextlib.contextmanager
def one_node_cluster(folder: Path, config: Path = CONFIG):
    ensure_installed()
    if config.exists():
        raise SlurmUnavailable(
            f"{config} exists: this machine has a SLURM configuration of "
            "its own, which the test does not touch"
        )
    folder = Path(folder)
    host = socket.gethostname().split(".")[0]
    env = {
        **{k: v for k, v in os.environ.items() if k != "SLURM_CONF"},
        "PATH": os.pathsep.join([os.environ.get("PATH", ""), *SBIN]),
    }
    munge = folder / "munge"
    key = munge / "munge.key"
    started = []
    try:
        write_config(config, folder, host)
        key.write_bytes(os.urandom(1024))
        key.chmod(0o400)
        started.append(
            _start(
                [
                    _which("munged"),
                    "--foreground",
                    "--force",
                    f"--key-file={key}",
                    f"--socket={munge / 'munge.socket'}",
                    f"--pid-file={munge / 'munged.pid'}",
                    f"--log-file={munge / 'munged.log'}",
                    f"--seed-file={munge / 'munged.seed'}",
                ],
                folder / "log" / "munged.out",
                env,
            )
        )
        deadline = time.monotonic() + 10
        while not (munge / "munge.socket").exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        started.append(
            _start(
                [_which("slurmctld"), "-D", "-i", "-f", str(config)],
                folder / "log" / "slurmctld.out",
                env,
            )
        )
        started.append(
            _start(
                [_which("slurmd"), "-D", "-N", host, "-f", str(config)],
                folder / "log" / "slurmd.out",
                env,
            )
        )
        _wait_idle(env)
        yield env
    finally:
        for process in reversed(started):
            process.terminate()
        for process in reversed(started):
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()
        config.unlink(missing_ok=True)
