"""The command line's frame: how a subcommand is declared (``command``, ``arg``), the
arguments many share, the small readers they use, the parser built from every registered
subcommand and ``main``, which ends a bad input with one line and exit status 2."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from .. import __version__
from ..learn.models import MODELS

COMMANDS = []  # (name, help, arguments, handler), in the order each section declares them
# the sections (modules of graspstudy.cli), in the order --help lists their subcommands
SECTIONS = ("objects", "labels", "engines", "learning", "reports")


def arg(*flags, **options):
    """One ``add_argument`` call, declared beside its command."""
    return flags, options


def command(name, help_text, *arguments, exclusive=()):
    """Register the decorated handler as subcommand ``name`` with ``arguments``;
    ``exclusive``: groups of arguments of which at most one may be given."""

    def register(handler):
        COMMANDS.append((name, help_text, arguments, exclusive, handler))
        return handler

    return register


def _json(text: str) -> dict:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as error:
        raise argparse.ArgumentTypeError(f"not JSON: {error}") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError("expected a JSON object")
    return value


SEED = arg("--seed", type=int, default=0, help="the stage's seed")

PROGRESS = arg("--progress", action="store_true", help="show a progress bar")

OBJECT = arg("object", type=Path, help="the object's folder (or its object.json)")

HYPOTHESES = arg("hypotheses", type=Path, help="hypotheses.parquet")

DESCRIPTORS = arg("descriptors", type=Path, help="descriptors.parquet")

FIGURE = arg("--figure", type=Path, required=True, help="PNG to write")

RECORDING = arg("--recording", type=Path, required=True, help=".rrd to write")

SIM_PARAMS = arg("--params", type=_json, default={}, help="simulation parameters as JSON")

STUDY_INPUTS = (
    arg("gram", type=Path, help="the object's gram.npz"),
    arg("dataset", type=Path, help="its dataset.json"),
    arg("labels", type=Path, help="its labels.parquet"),
)

PROTOCOL = (
    arg("--folds", type=int, default=4),
    arg("--train-sets", type=int, default=5),
    arg("--initial", type=int, default=10),
)

MODEL = arg("--model", choices=MODELS, required=True)  # the registry: read when parsing


def _protocol(args) -> dict:
    return {
        "folds": args.folds,
        "train_sets": args.train_sets,
        "initial": args.initial,
        "added": getattr(args, "added", 50),
    }


def _study_data(args, unlabeled_size=None):
    """The object's study data; with ``unlabeled_size``, its nested unlabeled subset."""
    from ..study.object_data import StudyData

    data = StudyData.load(args.gram, args.dataset, args.labels)
    return data if unlabeled_size is None else data.with_unlabeled(unlabeled_size, args.seed)


def _fixed_grasp_inputs(args):
    """(object, hypotheses, dataset) of the stages that execute the labeled and test grasps."""
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_json, read_table
    from ..geometry.objects import GraspObject

    data = read_json(args.dataset, ("labeled", "test"))
    hypotheses = read_table(args.hypotheses, ("id", *GRASP_COLUMNS))
    return GraspObject.load(args.object), hypotheses, data


def _read_ids(path, key="recorded"):
    """A JSON list of ids, or the list under ``key`` of a JSON object."""
    from ..base.io import read_json

    data = read_json(path)
    ids = data.get(key) if isinstance(data, dict) else data
    if not isinstance(ids, list):
        raise ValueError(f"{path}: expected a list of ids or an object with {key!r}")
    return np.asarray(ids, dtype=int)


def ordered_commands() -> list:
    """Every registered subcommand, section by section (:data:`SECTIONS`)."""
    section = {name: k for k, name in enumerate(SECTIONS)}
    return sorted(COMMANDS, key=lambda c: section[c[4].__module__.rpartition(".")[2]])


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="graspstudy",
        description="Learning grasp affordances under limited supervision: the study's stages.",
    )
    parser.add_argument("--version", action="version", version=f"graspstudy {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, help_text, arguments, exclusive, handler in ordered_commands():
        sub = commands.add_parser(name, help=help_text, description=help_text)
        sub.set_defaults(run=handler)
        grouped = {flag: group for group in exclusive for flag in group}
        groups = {group: sub.add_mutually_exclusive_group() for group in exclusive}
        for flags, options in arguments:
            target = groups[grouped[flags[0]]] if flags[0] in grouped else sub
            target.add_argument(*flags, **options)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    try:
        args.run(args)
    except (ValueError, FileNotFoundError) as error:
        print(f"graspstudy {args.command}: error: {error}", file=sys.stderr)
        return 2
    return 0
