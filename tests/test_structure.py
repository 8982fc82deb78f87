"""Which library modules may import which: the layers the README's layout describes."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).parents[1] / "src" / "graspstudy"


def _imports(module):
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            found.add(node.module.split(".")[0] if node.module else "")
    return found


@pytest.mark.parametrize(
    "module, forbidden",
    [
        ("recording", {"figures", "simulation", "scene"}),  # reads a TrialTrace, nothing else
        ("figures", {"summary", "study"}),
        ("outcomes", {"scene", "simulation", "recording"}),  # pure
        ("learning", {"study", "cli"}),
        ("config", {"cli", "study"}),
    ],
)
def test_module_does_not_import(module, forbidden):
    assert not _imports(module) & forbidden


def test_importing_the_package_or_the_config_loads_no_heavy_library():
    import subprocess
    import sys

    code = (
        "import sys, graspstudy.config; "
        "print(sorted(m for m in ('sklearn', 'cvxpy', 'sapien', 'rerun') if m in sys.modules))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
