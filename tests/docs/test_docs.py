"""The documents a newcomer reads hold what they show: every code block runs on its own,
every link resolves, every rendered document is its rendering (the command reference the
CLI's, the numbers the named runs'), the README fits a screenful or so."""

import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).parents[2]
DOCUMENTS = [
    ROOT / "README.md",
    *sorted((ROOT / "docs").glob("*.md")),
    ROOT / "benchmarks" / "README.md",
]


def blocks(language):
    for path in DOCUMENTS:
        found = re.findall(rf"```{language}\n(.*?)```", path.read_text(), re.S)
        for k, code in enumerate(found):
            yield pytest.param(code, id=f"{path.relative_to(ROOT)}-{k}")


@pytest.mark.parametrize("code", list(blocks("python")))
def test_every_python_block_runs_on_its_own(code):
    exec(compile(code, "block", "exec"), {})  # noqa: S102 (a fresh namespace each)


@pytest.mark.parametrize("code", list(blocks("yaml")))
def test_every_config_block_is_a_valid_config(code):
    from graspstudy.study.config import schema_errors

    schema = ROOT / "workflow" / "schemas" / "config.schema.yaml"
    assert schema_errors(yaml.safe_load(code), schema) == []


def test_every_local_link_resolves():
    missing = []
    for path in DOCUMENTS:
        for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", path.read_text()):
            if not target.startswith("http") and not (path.parent / target).exists():
                missing.append(f"{path.relative_to(ROOT)}: {target}")
    assert not missing


def test_every_rendered_document_is_its_rendering_from_the_named_runs():
    """README.md and docs/ from their templates and docs/runs, the command reference from
    the CLI: what is committed is what ``make docs`` writes."""
    from pathlib import Path

    from graspstudy.cli import command_reference
    from graspstudy.study.documents import stale_documents

    extra = {Path("docs") / "commands.md": command_reference()}
    assert stale_documents(ROOT, extra) == [], "run make docs"


def test_the_readme_is_short_and_opens_on_what_the_study_does():
    text = (ROOT / "README.md").read_text()
    assert len(text.splitlines()) <= 200
    first_screen = "\n".join(text.splitlines()[:40])
    for needle in ("make study", "make test", "Erkan", "SSKLR", "docs/runs/default/figures/"):
        assert needle in first_screen


def test_the_names_the_documents_present_are_importable_from_graspstudy():
    import graspstudy

    text = (ROOT / "docs" / "learning.md").read_text() + (ROOT / "README.md").read_text()
    names = set(re.findall(r"`([A-Za-z_]\w*)\(", text))
    methods = {"fit", "fit_indices", "compute", "exp", "arccos", "sin", "min", "max", "query"}
    methods |= {"lockstep_problem", "lockstep_solved", "save", "load", "R"}
    missing = sorted(n for n in names - methods if not hasattr(graspstudy, n))
    assert not missing, f"the documents present {missing}, which graspstudy does not export"


def test_the_runs_pooled_across_objects_are_the_pooling_of_their_runs():
    """docs/runs/across_objects (``graspstudy objects-forest`` over two named runs' tables)
    is what the command makes of those runs' objects.csv now: it cannot go stale."""
    import pandas as pd

    from graspstudy.analysis.across_objects import merged_effects

    runs = ROOT / "docs" / "runs"
    info = yaml.safe_load((runs / "across_objects" / "run.yaml").read_text())
    sources = [
        name
        for name in re.findall(r"docs/runs/(\w+)/objects\.csv", info["command"])
        if name != "across_objects"
    ]  # fmt: skip (its own table, the --output)
    assert len(sources) >= 2
    # the permutation p aside (a few resamples here: its 9999 cost seconds), every column is
    # what the command makes of the runs' tables now
    merged = merged_effects(
        [pd.read_csv(runs / name / "objects.csv") for name in sources],
        [pd.read_csv(runs / name / "objects_replicates.csv") for name in sources],
        resamples=9,
    ).drop(columns="p_het")
    kept = pd.read_csv(runs / "across_objects" / "objects.csv").drop(columns="p_het")
    # as the table is written: six significant digits
    pd.testing.assert_frame_equal(kept, merged, check_dtype=False, rtol=1e-5)
