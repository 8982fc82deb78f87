"""Defaults live once: the workflow schema's, which the CLI and the library's DEFAULTS
repeat only where they must work without the workflow, and then equal."""

import argparse
import json
from pathlib import Path

import pytest
import yaml

from graspstudy.cli import build_parser

SCHEMA = Path(__file__).parents[2] / "workflow" / "schemas" / "config.schema.yaml"

# (subcommand, option's dest) -> the schema key the workflow passes it from
CLI_KEYS = {
    ("hypotheses", "count"): "hypotheses.count",
    ("dataset", "per_class"): "dataset.per_class",
    ("dataset", "unlabeled"): "dataset.unlabeled",
    ("dataset", "record"): "recordings",
    ("curves", "beta"): "study.density_beta",
    ("curves", "added"): "study.added",
    ("curves", "solver"): "study.solver",
    ("stopping", "thresholds"): "study.stopping.thresholds",
    ("stopping", "window"): "study.stopping.window",
    ("solver-check", "unlabeled"): "solver_check.unlabeled",
    ("solver-check", "realizations"): "solver_check.realizations",
    **{
        (command, key): f"study.{key}"
        for command in ("select", "curves", "soft-labels", "solver-check")
        for key in ("folds", "train_sets", "initial")
    },
}


def schema_default(key):
    node = yaml.safe_load(SCHEMA.read_text())
    for part in key.split("."):
        node = node["properties"][part]
    return node["default"]


def subcommands():
    parser = build_parser()
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return action.choices


@pytest.mark.parametrize("command, dest", sorted(CLI_KEYS))
def test_a_cli_default_is_the_study_default(command, dest):
    sub = subcommands()[command]
    default = next(a.default for a in sub._actions if a.dest == dest)
    assert default == schema_default(CLI_KEYS[(command, dest)])


@pytest.mark.parametrize(
    "module, section",
    [
        ("graspstudy.study.onpolicy", "onpolicy.params"),
        ("graspstudy.geometry.hypotheses", "hypotheses"),
        ("graspstudy.geometry.descriptors", "descriptors"),
    ],
)
def test_the_library_defaults_are_the_schema_defaults(module, section):
    import importlib

    defaults = importlib.import_module(module).DEFAULTS
    node = yaml.safe_load(SCHEMA.read_text())
    for part in section.split("."):
        node = node["properties"][part]
    schema = {k: v["default"] for k, v in node["properties"].items() if "default" in v}
    shared = sorted(set(defaults) & set(schema))
    assert shared, f"{module}.DEFAULTS and the schema's {section} share no key"
    as_lists = json.loads(json.dumps({k: defaults[k] for k in shared}))  # tuples as lists
    assert as_lists == {k: schema[k] for k in shared}


def _ranges():
    from graspstudy.sim.hand import OVERRIDES
    from graspstudy.sim.hand import RANGES as HAND
    from graspstudy.sim.mujoco_scene import MUJOCO_RANGES
    from graspstudy.sim.noise import NOISE_RANGES
    from graspstudy.sim.trial import RANGES

    yield from ((f"simulation.{k}", r) for k, r in RANGES.items())
    yield from ((f"simulation.noise.{k}", r) for k, r in NOISE_RANGES.items())
    yield from ((f"simulation.mujoco.{k}", r) for k, r in MUJOCO_RANGES.items())
    # the hand block's overrides: the description's key each one sets
    for key, where in OVERRIDES.items():
        yield f"hand.{key}", HAND[where[-1] if where[-1] != "value" else "preshape"]


@pytest.mark.parametrize("key, bounds", list(_ranges()), ids=lambda v: str(v))
def test_every_numeric_setting_states_the_range_the_library_checks(key, bounds):
    node = yaml.safe_load(SCHEMA.read_text())
    for part in key.split("."):
        node = node["properties"][part]
    assert (node["minimum"], node["maximum"]) == (bounds.low, bounds.high)
    assert node["type"] == ("integer" if bounds.integer else "number")
