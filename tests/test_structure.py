"""The package's layers hold: import-linter's contract in pyproject.toml."""

import subprocess
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).parents[1]


def test_the_import_contract_holds():
    """lint-imports checks every contract of pyproject.toml (the layers, learn without the
    simulation, nothing importing the CLI); a broken one names the offending import."""
    linter = Path(sys.executable).parent / "lint-imports"
    run = subprocess.run([str(linter)], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-2000:]
    assert "0 broken" in run.stdout


def test_the_contract_names_every_subpackage():
    """Every subpackage of graspstudy is one of the contract's layers (a new folder joins
    the architecture, not a gap in it)."""
    contract = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    layers = contract["contracts"][0]["layers"]
    named = {name.strip() for layer in layers for name in layer.split("|")}
    package = ROOT / "src" / "graspstudy"
    subpackages = {f"graspstudy.{p.parent.name}" for p in package.glob("*/__init__.py")}
    assert subpackages == named


def test_importing_the_package_or_the_config_loads_no_heavy_library():
    code = (
        "import sys, graspstudy.study.config; "
        "print(sorted(m for m in ('sklearn', 'cvxpy', 'sapien', 'rerun', 'matplotlib') "
        "if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_the_benchmarks_import_names_the_library_has():
    """The benchmark scripts are not run by the suite; their imports of graspstudy are
    checked here, so that a moved name moves with them."""
    import ast
    import importlib

    missing = []
    for script in sorted((ROOT / "benchmarks").glob("*.py")):
        for node in ast.walk(ast.parse(script.read_text())):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("graspstudy"):
                module = importlib.import_module(node.module)
                missing += [
                    f"{script.name}: {node.module}.{a.name}"
                    for a in node.names
                    if not hasattr(module, a.name)
                ]
    assert not missing


def test_the_config_check_knows_the_projects_own_paths():
    # a results folder is never one of them: the list the config check refuses is git's
    from graspstudy.study.config import PROJECT_PATHS

    tracked = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True)
    assert tracked.returncode == 0, tracked.stderr
    tops = {line.split("/")[0] for line in tracked.stdout.splitlines()}
    assert tops <= set(PROJECT_PATHS), sorted(tops - set(PROJECT_PATHS))
