"""The ``graspstudy`` command line: one subcommand per workflow stage."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import __version__


def _gram(args) -> None:
    import pandas as pd

    from .grasps import GRASP_COLUMNS, as_grasp_rows, standardize_positions
    from .kernels import ProjectedGram, bandwidths

    table = pd.read_parquet(args.hypotheses)
    missing = [c for c in GRASP_COLUMNS if c not in table.columns]
    if missing:
        raise ValueError(f"{args.hypotheses}: missing columns {', '.join(missing)}")
    rows = standardize_positions(as_grasp_rows(table[list(GRASP_COLUMNS)].to_numpy(),
                                               str(args.hypotheses)))
    sigma_s, sigma_r = bandwidths(rows, args.rotation)
    gram = ProjectedGram.compute(rows, sigma_s, sigma_r, args.rotation)
    gram.save(args.output)
    summary = {"points": len(rows), "rotation": args.rotation, "sigma_s": sigma_s,
               "sigma_r": sigma_r, "rank": gram.rank, "negative_mass": gram.negative_mass,
               "negative_mass_fraction": gram.negative_mass_fraction}
    text = json.dumps(summary, indent=2)
    if args.summary:
        Path(args.summary).write_text(text + "\n")
    print(text)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="graspstudy",
        description="Learning grasp affordances under limited supervision: the study's stages.",
    )
    parser.add_argument("--version", action="version", version=f"graspstudy {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")

    gram = commands.add_parser(
        "gram", help="compute and cache the projected joint-kernel Gram of an object's hypotheses",
        description="Standardize positions, take the bandwidths of Sec. III-A, build the joint "
                    "kernel matrix of all hypotheses and project it onto the PSD cone.")
    gram.add_argument("hypotheses", type=Path, help="hypotheses.parquet (x, y, z, qw, qx, qy, qz)")
    gram.add_argument("output", type=Path, help="where to write the Gram (.npz)")
    gram.add_argument("--rotation", choices=("geodesic", "chordal"), default="geodesic")
    gram.add_argument("--summary", type=Path, help="also write the summary JSON here")
    gram.set_defaults(run=_gram)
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
