import json
import subprocess
import sys

import numpy as np
import pandas as pd
from helpers import random_grasps

from graspstudy import ProjectedGram
from graspstudy.cli import main


def test_help_runs_as_a_command():
    out = subprocess.run(
        [sys.executable, "-m", "graspstudy", "--help"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert "gram" in out.stdout


def test_gram_command_writes_the_projected_gram(tmp_path, capsys):
    X = random_grasps(80, 3)
    X[:, :3] *= 0.05  # metres, as in hypotheses files
    path = tmp_path / "hypotheses.parquet"
    pd.DataFrame(X, columns=["x", "y", "z", "qw", "qx", "qy", "qz"]).to_parquet(path)
    assert (
        main(
            [
                "gram",
                str(path),
                str(tmp_path / "gram.npz"),
                "--summary",
                str(tmp_path / "gram.json"),
            ]
        )
        == 0
    )
    summary = json.loads((tmp_path / "gram.json").read_text())
    gram = ProjectedGram.load(tmp_path / "gram.npz")
    assert summary["points"] == 80 and summary["rank"] == gram.rank
    # positions were standardized before the kernel
    np.testing.assert_allclose(gram.points[:, :3].std(axis=0), 1.0)


def test_gram_command_refuses_a_table_without_grasp_columns(tmp_path, capsys):
    path = tmp_path / "bad.parquet"
    pd.DataFrame({"x": [0.0], "y": [0.0]}).to_parquet(path)
    assert main(["gram", str(path), str(tmp_path / "gram.npz")]) == 2
    err = capsys.readouterr().err
    assert "bad.parquet: missing columns z, qw, qx, qy, qz" in err
    assert not (tmp_path / "gram.npz").exists()


def test_outputs_are_written_atomically(tmp_path):
    from graspstudy.base.io import atomic_output

    target = tmp_path / "table.parquet"
    target.write_text("the previous, complete result")
    try:
        with atomic_output(target) as tmp:
            tmp.write_text("half of the new one")
            raise KeyboardInterrupt  # the job is killed mid-write
    except KeyboardInterrupt:
        pass
    assert target.read_text() == "the previous, complete result"
    assert list(tmp_path.iterdir()) == [target]  # no temporary left behind


def test_choices_come_from_the_library_and_contradictions_are_refused(capsys):
    import argparse

    import pytest

    from graspstudy.cli import build_parser
    from graspstudy.learn.models import MODELS
    from graspstudy.learn.query import PAPER_STRATEGIES as STRATEGIES

    curves = build_parser()._subparsers._group_actions[0].choices["curves"]
    options = {a.dest: a for a in curves._actions}
    assert tuple(options["model"].choices) == tuple(MODELS)  # the classes' names
    # every strategy of the library, and batches of any size, by name; others refused
    for name in (*STRATEGIES, "density", "diverse_b5", "uncertainty_b3", "random_b2"):
        assert options["strategy"].type(name) == name
    for bad in ("diverse", "density_b5", "uncertainty_b1", "top"):
        with pytest.raises(argparse.ArgumentTypeError, match="strategy must be one of"):
            options["strategy"].type(bad)
    with pytest.raises(SystemExit) as stop:
        main(["figures", "stats.parquet", "out", "--kernels", "--objects"])
    assert stop.value.code == 2
    assert "not allowed with argument" in capsys.readouterr().err
    args = [
        "curves",
        "g.npz",
        "d.json",
        "l.parquet",
        "s.json",
        "out.parquet",
        "--model",
        "klr",
        "--strategy",
        "random",
        "--part",
        "1",
    ]
    assert main(args) == 2
    assert "--part and --per-job go together" in capsys.readouterr().err


def test_realization_ranges_of_jobs_cover_every_realization_once():
    import pytest

    from graspstudy.study.dataset import realization_jobs, realization_numbers

    jobs = realization_jobs(20, 6)
    assert jobs == 4
    parts = [list(realization_numbers(20, k, 6)) for k in range(jobs)]
    assert sum(parts, []) == list(range(20)) and parts[-1] == [18, 19]
    assert list(realization_numbers(20)) == list(range(20))
    with pytest.raises(ValueError, match="part 4 is outside 0..3"):
        realization_numbers(20, 4, 6)


def test_every_command_runs_its_own_handler():
    """A helper placed between a command's declaration and its handler would be registered
    in the handler's place: each command runs the function named after it."""
    from graspstudy.cli import COMMANDS

    for name, _, _, _, handler in COMMANDS:
        assert handler.__name__ == "_" + name.replace("-", "_"), name


def test_help_lists_the_subcommands_section_by_section():
    from graspstudy.cli.registry import SECTIONS, ordered_commands

    sections = [handler.__module__.rpartition(".")[2] for *_, handler in ordered_commands()]
    assert sections == sorted(sections, key=SECTIONS.index) and set(sections) == set(SECTIONS)
