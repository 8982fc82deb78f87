"""Subcommands: the object, its edge descriptors, its grasp hypotheses and their overview."""

from __future__ import annotations

from pathlib import Path

from .registry import DESCRIPTORS, FIGURE, HYPOTHESES, OBJECT, RECORDING, SEED, _json, arg, command


@command(
    "object",
    "build an object (library or mesh) and write its folder",
    arg("name", help="the object's name in the study"),
    arg("output", type=Path, help="folder for object.glb, parts/, object.json"),
    arg(
        "--spec",
        type=_json,
        default={},
        help='its config entry as JSON, e.g. \'{"type": "box", "extents": '
        '[0.05, 0.05, 0.05]}\' or \'{"mesh": "mug.stl"}\'',
    ),
)
def _object(args) -> None:
    from ..geometry.objects import check_spec, object_from_spec

    check_spec(args.name, args.spec)
    obj = object_from_spec(args.name, args.spec)
    obj.save(args.output)
    print(
        f"{obj.name}: {len(obj.parts)} convex parts, {obj.mass:.3f} kg, "
        f"extents {[round(float(e), 3) for e in obj.extents]} m"
    )


@command(
    "descriptors",
    "extract ECV-like edge descriptors",
    OBJECT,
    arg("output", type=Path, help="descriptors.parquet"),
    SEED,
    arg("--params", type=_json, default={}, help="descriptor parameters as JSON"),
)
def _descriptors(args) -> None:
    from ..base.io import write_parquet
    from ..geometry.descriptors import extract_descriptors
    from ..geometry.objects import GraspObject

    obj = GraspObject.load(args.object)
    table = extract_descriptors(obj, seed=args.seed, **args.params)
    write_parquet(table, args.output)
    print(
        f"{obj.name}: {len(table)} descriptors "
        f"({', '.join(f'{k} {v}' for k, v in table['source'].value_counts().items())})"
    )


@command(
    "hypotheses",
    "grasp hypotheses from co-planar descriptor pairs, or from a file of another sampler's",
    OBJECT,
    DESCRIPTORS,
    arg("output", type=Path, help="hypotheses.parquet"),
    arg("--count", type=int, default=6000),
    SEED,
    arg("--params", type=_json, default={}, help="hypothesis parameters as JSON"),
    arg(
        "--file",
        type=Path,
        default=None,
        help="take the hypotheses from this Parquet or CSV file of poses (x, y, z, qw, qx, "
        "qy, qz in the object frame; a seeded sample of --count rows) instead of the pairs",
    ),
)
def _hypotheses(args) -> None:
    from ..base.io import read_table, write_parquet
    from ..geometry.descriptors import DESCRIPTOR_COLUMNS
    from ..geometry.grasp_files import hypotheses_from_file
    from ..geometry.hypotheses import generate_hypotheses
    from ..geometry.objects import GraspObject

    obj = GraspObject.load(args.object)
    if args.file is not None:
        table = hypotheses_from_file(args.file, args.count, seed=args.seed)
        write_parquet(table, args.output)
        print(f"{obj.name}: {len(table)} hypotheses from {args.file}")
        return
    descriptors = read_table(args.descriptors, DESCRIPTOR_COLUMNS)
    table = generate_hypotheses(obj, descriptors, n=args.count, seed=args.seed, **args.params)
    write_parquet(table, args.output)
    print(f"{obj.name}: {len(table)} hypotheses from {len(descriptors)} descriptors")


@command(
    "overview",
    "the Fig. 2(c) figure and rerun recording of an object's hypotheses",
    OBJECT,
    DESCRIPTORS,
    HYPOTHESES,
    FIGURE,
    RECORDING,
)
def _overview(args) -> None:
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_table
    from ..geometry.descriptors import DESCRIPTOR_COLUMNS
    from ..geometry.objects import GraspObject
    from ..plots.grasps import plot_hypotheses
    from ..sim.recording import write_hypotheses_recording

    obj = GraspObject.load(args.object)
    descriptors = read_table(args.descriptors, DESCRIPTOR_COLUMNS)
    hypotheses = read_table(args.hypotheses, GRASP_COLUMNS)
    plot_hypotheses(obj, descriptors, hypotheses, args.figure)
    write_hypotheses_recording(obj, descriptors, hypotheses, args.recording)
