"""Run the workflow in a scratch directory, as a user would from the command line."""

import os
import shutil
import subprocess
import sys
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def snakemake(workdir, *args, timeout=900, env=None):
    env = dict(os.environ if env is None else env)
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "snakemake",
            "-s",
            str(ROOT / "Snakefile"),
            "-d",
            str(workdir),
            *([] if "--workflow-profile" in args else ["--cores", "2"]),
            *args,
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=timeout,
    )


@contextmanager
def put_back(path, folder):
    """``path`` as it is now, put back on leaving (with its modification time, so that
    Snakemake finds it up to date again): a test may remove or edit an input or an output to
    see what the workflow plans, without running it."""
    kept = shutil.copy2(path, folder)
    try:
        yield path
    finally:
        shutil.copy2(kept, path)
