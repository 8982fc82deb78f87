"""The README's example runs as written."""

from pathlib import Path


def test_readme_examples_run():
    """Every Python block of the README, in order, in one namespace (as a reader pastes them)."""
    text = (Path(__file__).parents[2] / "README.md").read_text()
    blocks = [block.split("```", 1)[0] for block in text.split("```python\n")[1:]]
    assert len(blocks) >= 2
    namespace = {}
    for code in blocks:
        exec(compile(code, "README.md", "exec"), namespace)  # noqa: S102
    assert namespace["model"].predict_proba(namespace["X_u"]).shape == (500, 2)
    assert namespace["search"].best_params_["epsilon"] in (1e-2, 1e-3, 1e-4)


def test_the_functions_the_readme_presents_are_importable_from_graspstudy():
    import re

    import graspstudy

    text = (Path(__file__).parents[2] / "README.md").read_text()
    api = text.split("## Objects, descriptors, hypotheses", 1)[1].split("## Command line")[0]
    names = {n.split(".")[0] for n in re.findall(r"`([A-Za-z_][\w.]*)\(", api)}
    # the library objects' builders are named by make_object, not exported themselves
    names -= {"box", "cylinder", "sphere", "fit", "fit_indices", "exp", "R"}
    assert {"extract_descriptors", "generate_hypotheses", "simulate_grasps"} <= names
    missing = sorted(n for n in names if not hasattr(graspstudy, n))
    assert not missing, f"the README presents {missing}, which graspstudy does not export"
