"""Run the workflow in a scratch directory, as a user would from the command line."""

import os
import subprocess
import sys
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
