"""The ``graspstudy`` command line: one subcommand per workflow stage.

Every stage validates its inputs first and writes its outputs atomically; a bad input ends
with one line ``graspstudy STAGE: error: ...`` and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import __version__


def _json(text: str) -> dict:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as error:
        raise argparse.ArgumentTypeError(f"not JSON: {error}") from None
    if not isinstance(value, dict):
        raise argparse.ArgumentTypeError("expected a JSON object")
    return value


def _read_table(path, columns):
    import pandas as pd

    table = pd.read_parquet(path)
    missing = [c for c in columns if c not in table.columns]
    if missing:
        raise ValueError(f"{path}: missing columns {', '.join(missing)}")
    return table


def _object(args) -> None:
    from .objects import check_spec, object_from_spec

    check_spec(args.name, args.spec)
    obj = object_from_spec(args.name, args.spec)
    obj.save(args.output)
    print(f"{obj.name}: {len(obj.parts)} convex parts, {obj.mass:.3f} kg, "
          f"extents {[round(float(e), 3) for e in obj.extents]} m")


def _descriptors(args) -> None:
    from .descriptors import extract_descriptors
    from .io import write_parquet
    from .objects import GraspObject

    obj = GraspObject.load(args.object)
    table = extract_descriptors(obj, seed=args.seed, **args.params)
    write_parquet(table, args.output)
    print(f"{obj.name}: {len(table)} descriptors "
          f"({', '.join(f'{k} {v}' for k, v in table['source'].value_counts().items())})")


def _hypotheses(args) -> None:
    from .descriptors import DESCRIPTOR_COLUMNS
    from .hypotheses import generate_hypotheses
    from .io import write_parquet
    from .objects import GraspObject

    obj = GraspObject.load(args.object)
    descriptors = _read_table(args.descriptors, DESCRIPTOR_COLUMNS)
    table = generate_hypotheses(obj, descriptors, n=args.count, seed=args.seed, **args.params)
    write_parquet(table, args.output)
    print(f"{obj.name}: {len(table)} hypotheses from {len(descriptors)} descriptors")


def _overview(args) -> None:
    from .descriptors import DESCRIPTOR_COLUMNS
    from .figures import plot_hypotheses
    from .grasps import GRASP_COLUMNS
    from .objects import GraspObject
    from .recording import write_hypotheses_recording

    obj = GraspObject.load(args.object)
    descriptors = _read_table(args.descriptors, DESCRIPTOR_COLUMNS)
    hypotheses = _read_table(args.hypotheses, GRASP_COLUMNS)
    plot_hypotheses(obj, descriptors, hypotheses, args.figure)
    write_hypotheses_recording(obj, descriptors, hypotheses, args.recording)


def _gram(args) -> None:
    from .grasps import GRASP_COLUMNS, as_grasp_rows, standardize_positions
    from .io import write_json
    from .kernels import ProjectedGram, bandwidths

    table = _read_table(args.hypotheses, GRASP_COLUMNS)
    rows = standardize_positions(as_grasp_rows(table[list(GRASP_COLUMNS)].to_numpy(),
                                               str(args.hypotheses)))
    sigma_s, sigma_r = bandwidths(rows, args.rotation)
    gram = ProjectedGram.compute(rows, sigma_s, sigma_r, args.rotation)
    gram.save(args.output)
    summary = {"points": len(rows), "rotation": args.rotation, "sigma_s": sigma_s,
               "sigma_r": sigma_r, "rank": gram.rank, "negative_mass": gram.negative_mass,
               "negative_mass_fraction": gram.negative_mass_fraction}
    if args.summary:
        write_json(summary, args.summary)
    print(json.dumps(summary, indent=2))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="graspstudy",
        description="Learning grasp affordances under limited supervision: the study's stages.",
    )
    parser.add_argument("--version", action="version", version=f"graspstudy {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")

    def command(name, run, help_text):
        sub = commands.add_parser(name, help=help_text, description=help_text)
        sub.set_defaults(run=run)
        return sub

    sub = command("object", _object, "build an object (library or mesh) and write its folder")
    sub.add_argument("name", help="the object's name in the study")
    sub.add_argument("output", type=Path, help="folder for object.glb, parts/, object.json")
    sub.add_argument("--spec", type=_json, default={},
                     help='its config entry as JSON, e.g. \'{"type": "box", "extents": '
                          '[0.05, 0.05, 0.05]}\' or \'{"mesh": "mug.stl"}\'')

    sub = command("descriptors", _descriptors, "extract ECV-like edge descriptors")
    sub.add_argument("object", type=Path, help="the object's folder")
    sub.add_argument("output", type=Path, help="descriptors.parquet")
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument("--params", type=_json, default={}, help="descriptor parameters as JSON")

    sub = command("hypotheses", _hypotheses, "grasp hypotheses from co-planar descriptor pairs")
    sub.add_argument("object", type=Path, help="the object's folder")
    sub.add_argument("descriptors", type=Path, help="descriptors.parquet")
    sub.add_argument("output", type=Path, help="hypotheses.parquet")
    sub.add_argument("--count", type=int, default=6000)
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument("--params", type=_json, default={}, help="hypothesis parameters as JSON")

    sub = command("overview", _overview,
                  "the Fig. 2(c) figure and rerun recording of an object's hypotheses")
    sub.add_argument("object", type=Path)
    sub.add_argument("descriptors", type=Path)
    sub.add_argument("hypotheses", type=Path)
    sub.add_argument("--figure", type=Path, required=True, help="PNG to write")
    sub.add_argument("--recording", type=Path, required=True, help=".rrd to write")

    sub = command("gram", _gram,
                  "compute and cache the projected joint-kernel Gram of an object's hypotheses")
    sub.add_argument("hypotheses", type=Path, help="hypotheses.parquet (x, y, z, qw, qx, qy, qz)")
    sub.add_argument("output", type=Path, help="where to write the Gram (.npz)")
    sub.add_argument("--rotation", choices=("geodesic", "chordal"), default="geodesic")
    sub.add_argument("--summary", type=Path, help="also write the summary JSON here")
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


if __name__ == "__main__":
    sys.exit(main())
