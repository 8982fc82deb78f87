"""The ``graspstudy`` command line: one subcommand per workflow stage.

Each subcommand is its handler with its arguments declared just above it; the handlers
only read inputs, call the library and write outputs. Every stage validates its inputs
first and writes its outputs atomically; a bad input ends with one line
``graspstudy STAGE: error: ...`` and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from . import __version__
from .base.names import RECORDINGS, ROTATIONS, SOFT_LABEL_VARIANTS, SOLVERS
from .learn.models import MODELS
from .sim.engines import ENGINES

COMMANDS = []  # (name, help, arguments, handler), in the order of --help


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
    from .study.offline import StudyData

    data = StudyData.load(args.gram, args.dataset, args.labels)
    return data if unlabeled_size is None else data.with_unlabeled(unlabeled_size, args.seed)


# --- objects, descriptors, hypotheses ---------------------------------------------------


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
    from .geometry.objects import check_spec, object_from_spec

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
    from .base.io import write_parquet
    from .geometry.descriptors import extract_descriptors
    from .geometry.objects import GraspObject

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
    from .base.io import read_table, write_parquet
    from .geometry.descriptors import DESCRIPTOR_COLUMNS
    from .geometry.grasp_files import hypotheses_from_file
    from .geometry.hypotheses import generate_hypotheses
    from .geometry.objects import GraspObject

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
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_table
    from .geometry.descriptors import DESCRIPTOR_COLUMNS
    from .geometry.objects import GraspObject
    from .plots.figures import plot_hypotheses
    from .sim.recording import write_hypotheses_recording

    obj = GraspObject.load(args.object)
    descriptors = read_table(args.descriptors, DESCRIPTOR_COLUMNS)
    hypotheses = read_table(args.hypotheses, GRASP_COLUMNS)
    plot_hypotheses(obj, descriptors, hypotheses, args.figure)
    write_hypotheses_recording(obj, descriptors, hypotheses, args.recording)


# --- labels -------------------------------------------------------------------------------


@command(
    "label",
    "execute grasp hypotheses in SAPIEN and label them",
    OBJECT,
    HYPOTHESES,
    arg("output", type=Path, help="labels (parquet) for this chunk"),
    arg("--chunk", type=int, default=0, help="which chunk (0-based)"),
    arg("--chunks", type=int, default=1, help="how many chunks in all"),
    SEED,
    SIM_PARAMS,
    PROGRESS,
)
def _label(args) -> None:
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_table, write_parquet
    from .geometry.objects import GraspObject
    from .sim.labeling import chunk_rows, label_chunk

    hypotheses = read_table(args.hypotheses, ("id", *GRASP_COLUMNS))
    if hypotheses.empty:
        raise ValueError(f"{args.hypotheses}: no hypotheses to label")
    chunk_rows(len(hypotheses), args.chunk, args.chunks)  # before any work
    obj = GraspObject.load(args.object)
    labels = label_chunk(
        obj, hypotheses, args.chunk, args.chunks, args.seed, args.progress, **args.params
    )
    write_parquet(labels, args.output)
    counts = labels["outcome"].value_counts()
    print(f"{obj.name}: {len(labels)} grasps, " + ", ".join(f"{k} {v}" for k, v in counts.items()))


def _fixed_grasp_inputs(args):
    """(object, hypotheses, dataset) of the stages that execute the labeled and test grasps."""
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_json, read_table
    from .geometry.objects import GraspObject

    data = read_json(args.dataset, ("labeled", "test"))
    hypotheses = read_table(args.hypotheses, ("id", *GRASP_COLUMNS))
    return GraspObject.load(args.object), hypotheses, data


@command(
    "robust-labels",
    "execute the labeled and a sample of the test hypotheses many times under execution noise",
    OBJECT,
    HYPOTHESES,
    arg("dataset", type=Path, help="dataset.json (its labeled and test sets)"),
    arg("output", type=Path, help="robust labels (parquet)"),
    arg("--trials", type=int, required=True, help="noisy executions per grasp"),
    arg("--test-subset", type=int, default=0, help="test hypotheses to execute (fixed seed)"),
    arg(
        "--noise-scale",
        type=float,
        default=1.0,
        help="multiply every sigma of simulation.noise by this (the label-stability sweep)",
    ),
    SEED,
    SIM_PARAMS,
    PROGRESS,
)
def _robust_labels(args) -> None:
    from .base.io import write_parquet
    from .sim.labeling import robust_labels

    obj, hypotheses, data = _fixed_grasp_inputs(args)
    table = robust_labels(
        obj,
        hypotheses,
        data["labeled"],
        data["test"],
        args.trials,
        args.test_subset,
        args.noise_scale,
        args.seed,
        args.progress,
        **args.params,
    )
    write_parquet(table, args.output)
    print(
        f"{obj.name}: {len(table)} grasps x {args.trials} noisy executions, "
        f"mean p_success {table['p_success'].mean():.3f}"
    )


@command(
    "engine-labels",
    "label the labeled and the robust labels' test grasps in a second physics engine",
    OBJECT,
    HYPOTHESES,
    arg("dataset", type=Path, help="dataset.json (its labeled and test sets)"),
    arg("output", type=Path, help="the second engine's labels (parquet)"),
    # checked with the simulation's parameters: an unknown engine is one line, as theirs are
    arg("--engine", required=True, help=f"the engine to label in: {', '.join(ENGINES)}"),
    arg("--test-subset", type=int, default=0, help="test hypotheses to execute (fixed seed)"),
    SEED,
    SIM_PARAMS,
    PROGRESS,
)
def _engine_labels(args) -> None:
    from .base.io import write_parquet
    from .sim.labeling import engine_labels
    from .sim.trial import check_sim_params

    check_sim_params({**args.params, "engine": args.engine})
    obj, hypotheses, data = _fixed_grasp_inputs(args)
    table = engine_labels(
        obj,
        hypotheses,
        data["labeled"],
        data["test"],
        args.test_subset,
        args.engine,
        args.seed,
        args.progress,
        **args.params,
    )
    write_parquet(table, args.output)
    counts = table["outcome"].value_counts()
    print(
        f"{obj.name} in {args.engine}: {len(table)} grasps, "
        + ", ".join(f"{k} {v}" for k, v in counts.items())
    )


ENGINE_PAIRS = (
    arg("--labels", type=Path, nargs="+", required=True, help="each object's labels.parquet"),
    arg(
        "--engine-labels",
        type=Path,
        nargs="+",
        required=True,
        help="each object's engine_labels.parquet, in the order of --labels",
    ),
)


def _engine_pairs(args):
    """(object, first engine, second engine, paired labels) per object of the arguments."""
    from .analysis.engines import LABEL_COLUMNS, paired_labels
    from .base.io import read_table

    if len(args.labels) != len(args.engine_labels):
        raise ValueError(
            f"--labels has {len(args.labels)} tables, --engine-labels {len(args.engine_labels)}"
        )
    first_engine = args.params.get("engine", "sapien")
    for first, second in zip(args.labels, args.engine_labels):
        name = first.parent.name
        if second.parent.name != name:
            raise ValueError(f"{second}: not the labels of {name} (the order of --labels)")
        columns = ("role", "approach", "engine", *LABEL_COLUMNS)
        other = read_table(second, columns)
        engines = (first_engine, str(other["engine"].iloc[0]))
        yield name, engines, paired_labels(read_table(first, LABEL_COLUMNS), other)


@command(
    "engine-agreement",
    "how far two engines agree on the same grasps: agreement, kappa, confusion, mechanisms",
    arg("output", type=Path, help="engine_agreement.csv"),
    *ENGINE_PAIRS,
    arg("--confusion", type=Path, required=True, help="engine_confusion.csv to write"),
    arg("--mechanisms", type=Path, required=True, help="engine_disagreements.csv to write"),
    arg("--figure", type=Path, help="the agreement figure (png, and pdf beside it)"),
    SEED,
    SIM_PARAMS,
)
def _engine_agreement(args) -> None:
    import pandas as pd

    from .analysis.engines import disagreement_mechanisms, engine_agreement, engine_confusion
    from .base.io import write_csv
    from .sim.trial import check_sim_params

    params = check_sim_params(args.params)
    agreement, confusion, mechanisms = [], [], []
    for name, engines, pairs in _engine_pairs(args):
        agreement.append(engine_agreement(pairs, name, engines, args.seed))
        confusion.append(engine_confusion(pairs, name))
        mechanisms.append(disagreement_mechanisms(pairs, name, engines, params))
        row = agreement[-1].iloc[0]
        print(
            f"{name}: {engines[0]} and {engines[1]} agree on {row.agreement:.1%} of "
            f"{row.grasps} grasps, kappa {row.kappa:.2f} "
            f"[{row.kappa_low:.2f}, {row.kappa_high:.2f}]"
        )
    agreement, confusion = pd.concat(agreement), pd.concat(confusion)
    write_csv(confusion, args.confusion)
    write_csv(pd.concat(mechanisms), args.mechanisms)
    if args.figure:
        from .plots.engines import plot_engine_agreement

        plot_engine_agreement(agreement, confusion, args.figure)
    write_csv(agreement, args.output)


@command(
    "engine-replays",
    "record a sample of the engines' disagreements in both engines, as pairs of files",
    OBJECT,
    HYPOTHESES,
    arg("output", type=Path, help="folder: {engine}/{id}.rrd and index.csv"),
    *ENGINE_PAIRS,
    arg("--per-kind", type=int, default=2, help="grasps held in one engine only, per engine"),
    SEED,
    SIM_PARAMS,
)
def _engine_replays(args) -> None:
    from .analysis.engines import mechanism, replay_sample
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_table, write_csv
    from .geometry.objects import GraspObject
    from .sim.trial import check_sim_params, simulate_grasps

    params = check_sim_params(args.params)
    obj = GraspObject.load(args.object)
    hypotheses = read_table(args.hypotheses, ("id", *GRASP_COLUMNS)).set_index("id")
    (name, engines, pairs), *rest = _engine_pairs(args)
    if rest or name != obj.name:
        raise ValueError(f"engine-replays takes the labels of {obj.name} alone")
    sample = replay_sample(pairs, args.per_kind)
    poses = hypotheses.loc[sample["id"], list(GRASP_COLUMNS)].to_numpy()
    args.output.mkdir(parents=True, exist_ok=True)
    for engine in engines:
        folder = args.output / engine
        folder.mkdir(exist_ok=True)
        simulate_grasps(
            obj, poses, args.seed, folder, sample["id"].to_numpy(), **{**params, "engine": engine}
        )
    index = sample[["id", "role", "approach", "outcome_1", "outcome_2", "epsilon_1"]].copy()
    index["mechanism"] = [mechanism(row, engines, params) for _, row in sample.iterrows()]
    for k, engine in enumerate(engines, start=1):
        index[f"recording_{k}"] = [f"{engine}/{i}.rrd" for i in sample["id"]]
    write_csv(index, args.output / "index.csv")
    print(f"{name}: {len(sample)} disagreements recorded in {', '.join(engines)}")


@command(
    "label-stability",
    "how often nominal labels disagree with the majority of noisy executions, per noise level",
    arg("output", type=Path, help="label_stability.csv"),
    arg("labels", type=Path, nargs="+", help="each object's labels.parquet"),
    arg("--robust", type=Path, nargs="+", required=True, help="robust label tables"),
)
def _label_stability(args) -> None:
    from .analysis.calibration import label_stability_table
    from .base.io import read_table, write_csv

    nominal = {p.parent.name: read_table(p, ("id", "success", "outcome")) for p in args.labels}
    columns = ("id", "role", "trials", "p_success", "noise_scale")
    robust = [(p.parent.name, read_table(p, columns)) for p in args.robust]
    result = label_stability_table(nominal, robust)
    write_csv(result, args.output)
    overall = result[result["outcome"] == "all"]
    for row in overall.itertuples():
        print(f"{row.object} x{row.noise_scale}: {row.disagreement:.1%} of {row.grasps} disagree")


@command(
    "calibration",
    "score the models' test probabilities against robust success probabilities",
    arg("robust", type=Path, help="robust_labels.parquet of the object"),
    arg("output", type=Path, help="calibration.csv (per model, strategy, step, realization)"),
    arg("reliability", type=Path, help="reliability.csv (the diagram's points)"),
    arg("predictions", type=Path, nargs="+", help="test predictions of the curve jobs"),
    arg("--figure", type=Path, help="the reliability diagrams (png)"),
)
def _calibration(args) -> None:
    import pandas as pd

    from .analysis.calibration import calibration_rows, reliability_rows, scored_predictions
    from .base.io import read_table, write_csv

    robust = read_table(args.robust, ("id", "role", "trials", "p_success"))
    columns = ("model", "strategy", "realization", "step", "id", "proba", "train_share")
    predictions = pd.concat([read_table(p, columns) for p in args.predictions], ignore_index=True)
    rows = calibration_rows(predictions, robust)
    if rows.empty:
        raise ValueError(f"{args.robust}: none of its test grasps is among the predictions")
    diagram = reliability_rows(scored_predictions(predictions, robust))
    write_csv(rows, args.output)
    write_csv(diagram, args.reliability)
    if args.figure:
        from .plots.figures import plot_calibration

        plot_calibration(rows, diagram, args.figure, title=args.robust.parent.name)
    summary = rows.groupby(["model", "strategy", "step"])[["brier_to_p", "ece"]].mean()
    print(summary.round(3).to_string())


@command(
    "query-strategies",
    "labels and rounds each query strategy needs to reach random sampling's final error",
    arg("output", type=Path, help="strategies.csv (one row per object, model and strategy)"),
    arg("curves", type=Path, nargs="+", help="main curve tables (results/{object}/curves)"),
    arg("--figures", type=Path, help="folder for {object}_strategies.png and .pdf"),
)
def _query_strategies(args) -> None:
    from .analysis.strategies import strategy_table
    from .analysis.summary import read_curves
    from .base.io import write_csv

    curves = read_curves(args.curves)
    table = strategy_table(curves)
    if table.empty:
        raise ValueError("no model has a random-sampling curve to set the target error")
    write_csv(table, args.output)
    if args.figures:
        from .plots.strategies import plot_strategies

        for obj in sorted(curves["object"].unique()):
            plot_strategies(curves, obj, args.figures / f"{obj}_strategies.png")
    print(table[["model", "strategy", "labels_mean", "rounds_mean", "reached"]].to_string())


@command(
    "stopping",
    "the stabilizing-predictions stopping rule applied to learning curves",
    arg("output", type=Path, help="stopping.csv (per object, model and strategy)"),
    arg("realizations", type=Path, help="stopping_realizations.csv (one row per curve)"),
    arg("curves", type=Path, nargs="+", help="curve tables evaluated at every round"),
    arg(
        "--thresholds",
        type=float,
        nargs="+",
        default=[0.99, 0.95, 0.9],
        help="kappa to stay at or above (the first is the figure's; the others a sweep)",
    ),
    arg("--window", type=int, default=3, help="the last rounds the rule looks at"),
    arg(
        "--form",
        choices=("mean", "all"),
        default="mean",
        help="stop when the mean of the last --window kappas reaches the threshold (the rule "
        "as published), or each of them (stricter)",
    ),
    arg("--figures", type=Path, help="folder for {object}_stopping.png and .pdf"),
)
def _stopping(args) -> None:
    import pandas as pd

    from .analysis.strategies import stopping_rows, stopping_summary
    from .analysis.summary import read_curves
    from .base.io import write_csv

    curves = read_curves(args.curves)
    if "stop_kappa" not in curves.columns:
        raise ValueError(f"{args.curves[0]}: the curves carry no stop_kappa column")
    rows = pd.concat(
        [stopping_rows(curves, t, args.window, form=args.form) for t in args.thresholds],
        ignore_index=True,
    )
    summary = stopping_summary(rows)
    write_csv(rows, args.realizations)
    write_csv(summary, args.output)
    if args.figures:
        from .plots.strategies import plot_stopping

        first = summary[summary["threshold"] == args.thresholds[0]]
        for obj in sorted(curves["object"].unique()):
            plot_stopping(curves, first, obj, args.figures / f"{obj}_stopping.png")
    columns = ["model", "strategy", "threshold", "stop_added_mean", "excess_over_best_mean"]
    print(summary[columns].to_string())


@command(
    "epsilon",
    "how well the Ferrari-Canny epsilon predicts the simulated outcomes, per object",
    arg("output", type=Path, help="epsilon.csv (one row per object)"),
    arg("disagreements", type=Path, help="epsilon_disagreements.csv (recorded grasps)"),
    arg("labels", type=Path, nargs="+", help="each object's labels.parquet"),
    arg(
        "--datasets",
        type=Path,
        nargs="+",
        help="each object's dataset.json: its recorded grasps come first among the disagreements",
    ),
    arg("--figure", type=Path, help="ROC curves and epsilon by outcome (png)"),
)
def _epsilon(args) -> None:
    from .analysis.epsilon import epsilon_tables
    from .base.io import read_json, read_table, write_csv

    if args.datasets and len(args.datasets) != len(args.labels):
        raise ValueError(f"{len(args.labels)} labels but {len(args.datasets)} datasets given")
    columns = ("id", "success", "outcome", "epsilon", "contact_links")
    labels = {p.parent.name: read_table(p, columns) for p in args.labels}
    recorded = {p.parent.name: read_json(p, ("recorded",))["recorded"] for p in args.datasets or []}
    table, picks = epsilon_tables(labels, recorded)
    write_csv(table, args.output)
    write_csv(picks, args.disagreements)
    if args.figure:
        from .plots.figures import plot_epsilon

        plot_epsilon(labels, table, args.figure)
    shown = ["object", "auc", "auc_touched", "held_without_closure", "dropped_with_large_epsilon"]
    print(table[shown].round(3).to_string(index=False))


@command(
    "merge",
    "merge chunk tables into one, ordered by id",
    arg("output", type=Path),
    arg("chunks", type=Path, nargs="+"),
    arg("--by", default="id", help="comma-separated columns to order by"),
)
def _merge(args) -> None:
    from .base.io import merge_tables, read_table, write_parquet

    keys = args.by.split(",")
    table = merge_tables({p: read_table(p, keys) for p in args.chunks}, keys)
    write_parquet(table, args.output)
    print(f"{len(table)} rows from {len(args.chunks)} chunks")


@command(
    "record",
    "re-run grasps with a rerun recording of each",
    OBJECT,
    HYPOTHESES,
    arg("output", type=Path, help="folder for {id}.rrd"),
    arg(
        "--ids",
        type=Path,
        help="JSON list of ids, or {'recorded': [...]}; default: every hypothesis",
    ),
    SEED,
    SIM_PARAMS,
    PROGRESS,
)
def _record(args) -> None:
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_table, write_csv
    from .geometry.objects import GraspObject
    from .sim.recording import recordings_index
    from .sim.trial import check_sim_params, simulate_grasps

    check_sim_params(args.params)
    obj = GraspObject.load(args.object)
    hypotheses = read_table(args.hypotheses, GRASP_COLUMNS).set_index("id", drop=False)
    ids = _read_ids(args.ids) if args.ids else hypotheses["id"].to_numpy()
    missing = sorted(set(ids) - set(hypotheses.index))
    if missing:
        raise ValueError(f"{args.ids}: id {missing[0]} is not a hypothesis of {obj.name}")
    chosen = hypotheses.loc[ids]
    args.output.mkdir(parents=True, exist_ok=True)
    results = simulate_grasps(
        obj,
        chosen[list(GRASP_COLUMNS)].to_numpy(),
        seed=args.seed,
        ids=ids,
        record_dir=args.output,
        progress=args.progress,
        **args.params,
    )
    write_csv(recordings_index(ids, results), args.output / "index.csv")
    print(f"{obj.name}: {len(ids)} recordings in {args.output} (index.csv)")


def _read_ids(path, key="recorded"):
    """A JSON list of ids, or the list under ``key`` of a JSON object."""
    from .base.io import read_json

    data = read_json(path)
    ids = data.get(key) if isinstance(data, dict) else data
    if not isinstance(ids, list):
        raise ValueError(f"{path}: expected a list of ids or an object with {key!r}")
    return np.asarray(ids, dtype=int)


@command(
    "outcomes",
    "figure and rerun overview of every hypothesis coloured by its outcome",
    OBJECT,
    DESCRIPTORS,
    HYPOTHESES,
    arg("labels", type=Path),
    FIGURE,
    RECORDING,
)
def _outcomes(args) -> None:
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_table
    from .geometry.descriptors import DESCRIPTOR_COLUMNS
    from .geometry.objects import GraspObject
    from .plots.figures import plot_outcomes
    from .sim.recording import write_hypotheses_recording

    obj = GraspObject.load(args.object)
    descriptors = read_table(args.descriptors, DESCRIPTOR_COLUMNS)
    hypotheses = read_table(args.hypotheses, GRASP_COLUMNS)
    labels = read_table(args.labels, ("id", "success", "outcome"))
    if not np.array_equal(labels["id"].to_numpy(), hypotheses["id"].to_numpy()):
        raise ValueError(f"{args.labels}: ids do not match {args.hypotheses}")
    plot_outcomes(obj, hypotheses, labels, args.figure)
    write_hypotheses_recording(
        obj, descriptors, hypotheses, args.recording, outcomes=labels["outcome"].to_numpy()
    )


@command(
    "dataset",
    "choose the balanced labeled set, the unlabeled set and the test set",
    arg("labels", type=Path, help="labels.parquet"),
    arg("output", type=Path, help="dataset.json"),
    arg("--per-class", type=int, default=100),
    arg("--unlabeled", type=int, default=4000),
    SEED,
    arg(
        "--record", choices=RECORDINGS, default="labeled", help="which grasps get a rerun recording"
    ),
)
def _dataset(args) -> None:
    from .base.io import read_table, write_json
    from .study.dataset import choose_dataset

    labels = read_table(args.labels, ("id", "success"))
    data = choose_dataset(
        labels["id"].to_numpy(),
        labels["success"].to_numpy(),
        args.per_class,
        args.unlabeled,
        args.seed,
        args.record,
    )
    write_json(data, args.output)
    print(
        f"{len(data['labeled'])} labeled, {len(data['unlabeled'])} unlabeled, "
        f"{len(data['test'])} test, {len(data['recorded'])} to record"
    )


# --- the offline study --------------------------------------------------------------------


@command(
    "gram",
    "compute and cache the projected joint-kernel Gram of an object's hypotheses",
    arg("hypotheses", type=Path, help="hypotheses.parquet (x, y, z, qw, qx, qy, qz)"),
    arg("output", type=Path, help="where to write the Gram (.npz)"),
    arg("--rotation", choices=ROTATIONS, default="geodesic"),
    arg(
        "--bandwidth-scale",
        type=float,
        default=1.0,
        help="both bandwidths times this (the wider grid's multiplier; default 1)",
    ),
    arg("--summary", type=Path, help="also write the summary JSON here"),
)
def _gram(args) -> None:
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_table, write_json
    from .learn.kernels import ProjectedGram

    table = read_table(args.hypotheses, GRASP_COLUMNS)
    if len(table) < 3:
        raise ValueError(f"{args.hypotheses}: {len(table)} hypotheses; a Gram needs at least 3")
    gram = ProjectedGram.of_hypotheses(
        table[list(GRASP_COLUMNS)].to_numpy(),
        args.rotation,
        str(args.hypotheses),
        args.bandwidth_scale,
    )
    gram.save(args.output)
    summary = gram.summary()
    if args.bandwidth_scale != 1:
        summary["bandwidth_scale"] = args.bandwidth_scale
    if args.summary:
        write_json(summary, args.summary)
    print(json.dumps(summary, indent=2))


@command(
    "select",
    "model selection on the paper's grid at the initial step (and nested)",
    *STUDY_INPUTS,
    arg("output", type=Path, help="selection JSON"),
    MODEL,
    SEED,
    arg(
        "--nested",
        action="store_true",
        help="the honest nested selection (one choice per fold) instead",
    ),
    arg(
        "--wide",
        type=_json,
        help='the wider grid\'s axes for this model as JSON (e.g. {"epsilon": [10, 1, 0.1]}) '
        "instead of the paper's grid, at the Gram's bandwidths",
    ),
    arg(
        "--bandwidth-scale",
        type=float,
        default=1.0,
        help="with --wide: the multiplier the Gram's bandwidths were computed with",
    ),
    *PROTOCOL,
)
def _select(args) -> None:
    from .base.io import write_json
    from .study.offline import run_selection

    result = run_selection(
        _study_data(args), args.model, _protocol(args), args.seed, args.nested, args.wide,
        args.bandwidth_scale,
    )  # fmt: skip
    write_json(result, args.output)
    print(f"{args.model}: {result.get('paper') or result.get('wide') or result.get('nested')}")


@command(
    "select-wide",
    "one model's wider-grid choice over its selections at each bandwidth multiplier",
    arg("output", type=Path, help="selection JSON ({model}_wide.json)"),
    arg("parts", type=Path, nargs="+", help="the model's `select --wide` JSON, one per multiplier"),
)
def _select_wide(args) -> None:
    from .base.io import read_json, write_json
    from .study.selection import best_over_bandwidths

    parts = [read_json(p, ("model", "bandwidth_scale", "grid")) for p in args.parts]
    models = sorted({part["model"] for part in parts})
    if len(models) != 1:
        raise ValueError(f"{args.parts[0]}: the parts are of several models: {', '.join(models)}")
    scales = [part["bandwidth_scale"] for part in parts]
    if len(set(scales)) != len(scales):
        raise ValueError(f"{args.parts[0]}: a bandwidth multiplier repeats among the parts")
    best, rows = best_over_bandwidths({part["bandwidth_scale"]: part["grid"] for part in parts})
    document = {"model": models[0], "wide": best, "grid": rows}
    if "realizations" in parts[0]:
        document["realizations"] = parts[0]["realizations"]
    write_json(document, args.output)
    print(f"{models[0]}: {best}")


@command(
    "wide-grid-figure",
    "the wider grid's selection landscape: the validation error along each axis",
    arg("figures", type=Path, help="folder for {object}_wide_grid.png/pdf"),
    arg(
        "selections",
        type=Path,
        nargs="+",
        help="results/{object}/selection/{model}_wide.json and the paper's {model}.json",
    ),
)
def _wide_grid_figure(args) -> None:
    from .base.io import read_json
    from .plots.selection import plot_wide_grid

    wide, paper = {}, {}
    for path in args.selections:
        document = read_json(path, ("model", "grid"))
        obj = path.parent.parent.name
        kind = wide if "wide" in document else paper
        kind.setdefault(obj, {})[document["model"]] = document
    if not wide:
        raise ValueError(f"{args.selections[0]}: no wider-grid selection ({{model}}_wide.json)")
    for obj, documents in sorted(wide.items()):
        plot_wide_grid(documents, paper.get(obj, {}), obj, args.figures / f"{obj}_wide_grid.png")
    print(f"figures in {args.figures}")


def _strategy(name: str) -> str:
    """A curve's strategy name, checked (argparse shows the message)."""
    from .learn.query import batch_strategy

    try:
        batch_strategy(name)
    except ValueError as error:
        raise argparse.ArgumentTypeError(str(error)) from None
    return name


@command(
    "curves",
    "learning curves for the realizations of one job (default: all)",
    *STUDY_INPUTS,
    arg("selection", type=Path),
    arg("output", type=Path, help="curves (parquet)"),
    MODEL,
    arg(
        "--strategy",
        type=_strategy,
        required=True,
        help="random, uncertainty, density, or a batch of b a round: random_b5, "
        "uncertainty_b5 (top-b), diverse_b5 (kernel k-center among the uncertain)",
    ),
    arg(
        "--beta",
        type=float,
        default=0.25,
        help="the density strategy's power of representativeness (0: uncertainty sampling)",
    ),
    arg("--part", type=int, help="which job (0-based) of --per-job realizations each"),
    arg("--per-job", type=int, help="realizations per job"),
    arg("--added", type=int, default=50, help="samples added per curve"),
    arg(
        "--solver",
        choices=SOLVERS,
        default="newton",
        help="the solver of every step (clarabel: slow at paper scale)",
    ),
    arg(
        "--unlabeled-size",
        type=int,
        help="use this many of the unlabeled grasps (a nested fixed-seed subset)",
    ),
    arg(
        "--soft-label-noise",
        type=int,
        help="the ablation (--model ssklr): simulated soft labels, this percentage flipped",
    ),
    arg(
        "--soft-label-variant",
        choices=SOFT_LABEL_VARIANTS,
        help="the ablation's variant (--model ssklr): flips in one anchored class at the real "
        "soft labels' error rate there, or the real soft labels prior-corrected",
    ),
    arg(
        "--checkpoints-only",
        action="store_true",
        help="evaluate at 0, 10, 25 and 50 added only (random sampling)",
    ),
    arg(
        "--predictions",
        type=Path,
        help="also write the test grasps' success probabilities at 0/10/25/50 added here "
        "(parquet: realization, step, id, proba)",
    ),
    SEED,
    PROGRESS,
    *PROTOCOL,
)
def _curves(args) -> None:
    from .base.io import read_json, write_parquet
    from .study.dataset import realization_numbers
    from .study.offline import clarabel_notice, prediction_table, run_curves
    from .study.selection import chosen_params

    if (args.part is None) != (args.per_job is None):
        raise ValueError("--part and --per-job go together")
    params = chosen_params(read_json(args.selection), args.selection)
    numbers = realization_numbers(args.folds * args.train_sets, args.part, args.per_job)
    data = _study_data(args, args.unlabeled_size)
    if args.solver == "clarabel":
        notice = clarabel_notice(data, args.model, _protocol(args), len(numbers))
        print(f"graspstudy curves: {notice}", file=sys.stderr, flush=True)
    options = (
        "progress",
        "solver",
        "soft_label_noise",
        "soft_label_variant",
        "checkpoints_only",
        "beta",
    )
    predictions = [] if args.predictions else None
    table = run_curves(
        data, args.model, args.strategy, params, _protocol(args), args.seed, numbers,
        predictions=predictions, **{key: getattr(args, key) for key in options},
    )  # fmt: skip
    if args.predictions:
        write_parquet(prediction_table(data, predictions, table, args.strategy), args.predictions)
    write_parquet(table, args.output)
    last = table[table["step"] == table["step"].max()]
    print(f"{table['model'].iloc[0]} {args.strategy}: {len(numbers)} curves, final validation "
          f"error {last['error'].mean():.3f}")  # fmt: skip


@command(
    "soft-labels",
    "score eq. (2)'s soft labels against the simulated labels along SSKLR's curves",
    *STUDY_INPUTS,
    arg("output", type=Path, help="soft_labels.parquet"),
    arg("curves", type=Path, nargs="+", help="SSKLR curve tables (their training sets)"),
    arg("--neighbours", type=int, nargs="+", default=[10, 20, 30, 50], help="the K to score"),
    arg("--sizes", type=int, nargs="*", default=[], help="smaller unlabeled sets (nested)"),
    SEED,
    *PROTOCOL,
)
def _soft_labels(args) -> None:
    import pandas as pd

    from .base.io import read_table, write_parquet
    from .study.offline import soft_label_rows

    columns = ("strategy", "realization", "step", "queried")
    curves = pd.concat([read_table(p, columns) for p in args.curves], ignore_index=True)
    table = soft_label_rows(
        _study_data(args), curves, _protocol(args), args.seed, args.neighbours, args.sizes
    )
    write_parquet(table, args.output)
    full = table[table["n_unlabeled"] == table["n_unlabeled"].max()]
    print(
        f"{len(table)} soft labelings: {full['accuracy'].mean():.3f} of soft-labeled grasps "
        f"right at u = {full['n_unlabeled'].max()}, from successes "
        f"{full['pair_accuracy_success'].mean():.3f}, from failures "
        f"{full['pair_accuracy_failure'].mean():.3f}"
    )


@command(
    "soft-label-figures",
    "one soft-label table of every object, and its figure with the ablation curves",
    arg("output", type=Path, help="soft_labels.csv"),
    arg("statistics", type=Path, help="curve_statistics.parquet (the ablation curves)"),
    arg("figures", type=Path, help="folder for {object}_soft_labels.png/pdf"),
    arg("tables", type=Path, nargs="+", help="results/{object}/soft_labels.parquet"),
)
def _soft_label_figures(args) -> None:
    from .analysis.summary import stack_objects
    from .base.io import read_table, write_csv
    from .plots.figures import plot_soft_labels

    table = stack_objects({p.parent.name: read_table(p, ("accuracy",)) for p in args.tables})
    write_csv(table, args.output)
    stats = read_table(args.statistics, ("object", "model", "strategy", "step"))
    for obj in sorted(table["object"].unique()):
        plot_soft_labels(table, stats, obj, args.figures / f"{obj}_soft_labels.png")
    print(f"{len(table)} rows; figures in {args.figures}")


@command(
    "solver-check",
    "certify the fast solver against cvxpy/Clarabel on each realization",
    *STUDY_INPUTS,
    arg("output", type=Path, help="solver_check.csv"),
    arg("selections", type=Path, nargs="+", help="selection JSON files"),
    arg("--unlabeled", type=int, default=500, help="unlabeled points in the SSKLR check"),
    arg(
        "--realizations",
        type=int,
        default=-1,
        help="how many realizations to check, spread over the folds (-1: all)",
    ),
    SEED,
    *PROTOCOL,
)
def _solver_check(args) -> None:
    from .base.io import read_json, write_csv
    from .study.offline import require_agreement, solver_check

    documents = [read_json(p, ("model", "paper")) for p in args.selections]
    selections = {document["model"]: document["paper"] for document in documents}
    numbers = None if args.realizations < 0 else args.realizations
    table = solver_check(
        _study_data(args), selections, _protocol(args), args.seed, args.unlabeled, numbers
    )
    write_csv(table, args.output, float_format="%.3e")
    print(table.to_string(index=False))
    require_agreement(table)


@command(
    "affordance",
    "figure and rerun recording of the learned affordance of every hypothesis",
    *STUDY_INPUTS,
    arg("selection", type=Path, help="the SSKLR selection JSON"),
    OBJECT,
    HYPOTHESES,
    FIGURE,
    RECORDING,
)
def _affordance(args) -> None:
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_json, read_table
    from .geometry.objects import GraspObject
    from .plots.figures import plot_affordance
    from .sim.recording import write_affordance_recording
    from .study.offline import affordance

    params = read_json(args.selection, ("paper",))["paper"]
    probability = affordance(_study_data(args), params)
    obj = GraspObject.load(args.object)
    hypotheses = read_table(args.hypotheses, GRASP_COLUMNS)
    plot_affordance(obj, hypotheses, probability, args.figure)
    write_affordance_recording(obj, hypotheses, probability, args.recording)


@command(
    "onpolicy",
    "the on-policy evaluation (Sec. V-C) with SAPIEN executing each query",
    OBJECT,
    HYPOTHESES,
    arg("labels", type=Path, help="labels.parquet (initial set only)"),
    arg("gram", type=Path),
    arg("dataset", type=Path, help="dataset.json (its unlabeled set)"),
    arg("output", type=Path, help="onpolicy.csv: every query and test"),
    arg("summary", type=Path, help="onpolicy.json"),
    arg("--figure", type=Path, required=True, help="Fig. 8(b): the initial set"),
    arg("--recordings", type=Path, help="folder for the executed grasps' .rrd"),
    arg("--params", type=_json, default={}, help="on-policy parameters as JSON"),
    arg("--sim-params", type=_json, default={}, help="simulation parameters"),
    SEED,
)
def _onpolicy(args) -> None:
    from .analysis.onpolicy import summarize_run
    from .base.io import write_csv, write_json
    from .plots.figures import plot_initial_set
    from .sim.trial import check_sim_params
    from .study.onpolicy import check_onpolicy_params, load_inputs, run

    check_onpolicy_params(args.params)  # before any work
    check_sim_params(args.sim_params)
    obj, hypotheses, labels, gram, unlabeled = load_inputs(
        args.object, args.hypotheses, args.labels, args.gram, args.dataset
    )
    result = run(
        obj, hypotheses, labels, gram, unlabeled, args.seed, args.params, args.sim_params,
        args.recordings,
    )  # fmt: skip
    summary = summarize_run(result)
    plot_initial_set(obj, hypotheses, *result.initial, args.figure)
    write_csv(result.table, args.output)
    write_json(summary, args.summary)
    print(json.dumps({k: v for k, v in summary.items() if k != "params"}))


def _outputs_apart(outputs: dict, inputs: dict) -> None:
    """Each output a file of its own: never an input, never another output, never a folder
    (checked before any work, so nothing a user keeps is written over)."""
    taken = {Path(path).resolve(): name for name, path in inputs.items() if path is not None}
    for name, path in outputs.items():
        if Path(path).is_dir():
            raise ValueError(f"{name}: {path} is a folder, not a file")
        key = Path(path).resolve()
        if key in taken:
            raise ValueError(f"{name}: {path} is {taken[key]} too: an output never replaces it")
        taken[key] = name


@command(
    "suggest",
    "the next grasps to try, from the labels executed so far (a person or a robot the oracle)",
    arg("hypotheses", type=Path, help="hypotheses.parquet or a grasp file (id, x, y, z, qw, ...)"),
    arg(
        "labels",
        type=Path,
        help="CSV or Parquet of the grasps executed so far, in the order executed: id (or the "
        "pose x, y, z, qw, qx, qy, qz) and success or outcome (success/failure, 1/0, true/false)",
    ),
    arg("output", type=Path, help="suggestions.csv: rank, id, pose, p_success, round"),
    arg("--model", choices=MODELS, default="ssklr"),
    arg(
        "--strategy",
        default="uncertainty",
        help="random, uncertainty, density or a batch (random|uncertainty|diverse)_b<size>",
    ),
    arg("--gram", type=Path, help="the hypotheses' gram.npz (default: computed here)"),
    arg("--pool", type=Path, help="dataset.json (its unlabeled set) or a JSON list of ids"),
    arg("--params", type=_json, default={}, help="the model's parameters as JSON"),
    arg("--beta", type=float, default=0.25, help="the density strategy's power"),
    arg("--state", type=Path, help="the loop's state (default: OUTPUT with .state.json)"),
    arg("--position-tolerance", type=float, default=1e-3, help="m, to match label poses"),
    arg("--rotation-tolerance", type=float, default=0.01, help="rad, to match label poses"),
    SEED,
)
def _suggest(args) -> None:
    from .base.grasps import GRASP_COLUMNS
    from .base.io import read_json, read_table, write_csv, write_json
    from .learn.kernels import ProjectedGram
    from .learn.query import batch_strategy
    from .learn.stopping import stop_round
    from .study.suggest import (
        check_hypotheses,
        check_model_params,
        check_state,
        labeled_so_far,
        suggest,
    )

    tolerances = {
        "position_tolerance": args.position_tolerance,
        "rotation_tolerance": args.rotation_tolerance,
    }
    batch_strategy(args.strategy)  # everything checked before any work
    stop_round([])
    check_model_params(args.model, args.params)
    state_path = args.state or args.output.with_suffix(".state.json")
    _outputs_apart(
        {"OUTPUT": args.output, "--state": state_path},
        {"HYPOTHESES": args.hypotheses, "LABELS": args.labels, "--gram": args.gram,
         "--pool": args.pool},
    )  # fmt: skip
    hypotheses = read_table(args.hypotheses, GRASP_COLUMNS)
    if "id" not in hypotheses.columns:
        hypotheses.insert(0, "id", np.arange(len(hypotheses)))
    check_hypotheses(hypotheses, str(args.hypotheses))
    labels = read_table(args.labels)
    labeled_so_far(labels, hypotheses, str(args.labels), **tolerances)
    state = read_json(state_path) if state_path.exists() else None
    if state is not None:
        check_state(state, str(state_path))
    pool = None if args.pool is None else _read_ids(args.pool, "unlabeled")
    if pool is not None and not np.isin(pool, hypotheses["id"]).all():
        unknown = pool[~np.isin(pool, hypotheses["id"])][0]
        raise ValueError(f"--pool: {args.pool}: id {unknown} is not a hypothesis id")
    if args.gram is not None:
        gram = ProjectedGram.load(args.gram)
        if not gram.is_of(hypotheses[list(GRASP_COLUMNS)]):
            raise ValueError(
                f"--gram: {args.gram} is the Gram of other grasps than {args.hypotheses}'s "
                f"({len(gram.points)} grasps, {len(hypotheses)} hypotheses)"
            )
    else:
        print(f"computing the Gram of {len(hypotheses)} hypotheses (--gram reuses one)")
        rows = hypotheses[list(GRASP_COLUMNS)]
        gram = ProjectedGram.of_hypotheses(rows, name=str(args.hypotheses))
    result = suggest(
        hypotheses, labels, gram, args.model, args.strategy, args.seed, pool, state,
        args.params, args.beta, source=str(args.labels), **tolerances,
    )  # fmt: skip
    write_csv(result.table, args.output, float_format="%.9g")
    write_json(result.state, state_path)
    round_ = int(result.table["round"].iloc[0])
    print(f"round {round_}: try {len(result.table)} grasp(s) ({args.model}, {args.strategy})")
    print(result.table.to_string(index=False, float_format=lambda v: f"{v:.4f}"))
    if np.isnan(result.kappa):
        reading = "no kappa yet (the first round)"
    else:
        reading = f"kappa with the last round {result.kappa:.3f}"
    verdict = "continue" if result.stop_round is None else f"stop (since round {result.stop_round})"
    print(f"stopping rule (stabilizing predictions, mean kappa >= 0.99 over 3 rounds): "
          f"{reading}; {verdict}")  # fmt: skip
    print(f"wrote {args.output} and {state_path}; add the outcomes to {args.labels} and rerun")


# --- the whole study ----------------------------------------------------------------------


@command(
    "aggregate",
    "statistics over realizations and the summary table",
    arg("statistics", type=Path, help="curve statistics (parquet)"),
    arg("summary", type=Path, help="summary.csv"),
    arg("curves", type=Path, nargs="+", help="results/{object}/curves/*.parquet"),
    arg(
        "--selections",
        type=Path,
        nargs="*",
        default=[],
        help="selection JSON files (paper and nested) for the summary",
    ),
    arg(
        "--datasets",
        type=Path,
        nargs="*",
        default=[],
        help="each object's dataset.json: the constant predictors' reference rows",
    ),
    arg("--labels", type=Path, nargs="*", default=[], help="each object's labels.parquet"),
)
def _aggregate(args) -> None:
    import pandas as pd

    from .analysis.summary import (
        add_selections,
        constant_predictors,
        curve_statistics,
        read_curves,
        summary_table,
    )
    from .base.io import write_csv, write_parquet

    curves = read_curves(args.curves)
    stats = curve_statistics(curves)
    if args.datasets:
        steps = sorted(stats["step"].unique())
        constants = constant_predictors(args.datasets, args.labels, steps)
        stats = pd.concat([stats, constants], ignore_index=True)
    write_parquet(stats, args.statistics)
    write_csv(add_selections(summary_table(stats, curves), args.selections), args.summary)
    print(f"{len(curves)} curve rows from {len(args.curves)} files")


@command(
    "figures",
    "the paper's Fig. 3-7 from the curve statistics",
    arg("statistics", type=Path),
    arg("output", type=Path, help="folder for the PNG and PDF files"),
    arg(
        "--kernels",
        action="store_true",
        help="the kernel comparison ({object}_kernels) instead of Fig. 3-7",
    ),
    arg(
        "--objects",
        action="store_true",
        help="the objects side by side (objects.png) instead of Fig. 3-7",
    ),
    arg(
        "--readings",
        action="store_true",
        help="the readings of eq. (1) and (3) ({object}_readings) instead of Fig. 3-7",
    ),
    exclusive=[("--kernels", "--objects", "--readings")],
)
def _figures(args) -> None:
    from .base.io import read_table
    from .plots.figures import plot_statistics

    kinds = {"objects": args.objects, "readings": args.readings, "kernels": args.kernels}
    kind = next((name for name, chosen in kinds.items() if chosen), "paper")
    stats = read_table(args.statistics, ("object", "model", "strategy", "step"))
    plot_statistics(stats, args.output, kind)
    print(f"figures in {args.output}")


@command(
    "unlabeled-size",
    "SSKLR's error against the unlabeled-set size: table and figure",
    arg("output", type=Path, help="unlabeled_size.csv"),
    arg("figures", type=Path, help="folder for {object}_unlabeled_size.png/pdf"),
    arg("curves", type=Path, nargs="+", help="SSKLR curves at several sizes"),
)
def _unlabeled_size(args) -> None:
    from .analysis.summary import read_curves, unlabeled_size_table
    from .base.io import write_csv
    from .plots.figures import plot_unlabeled_size

    table = unlabeled_size_table(read_curves(args.curves))
    write_csv(table, args.output)
    for obj in sorted(table["object"].unique()):
        plot_unlabeled_size(table, obj, args.figures / f"{obj}_unlabeled_size.png")
    print(table.to_string(index=False))


# the curves of independent replicates (replicates, objects-summary)
REPLICATE_CURVES = arg(
    "curves",
    type=Path,
    nargs="+",
    help="results/{object}/curves/*.parquet (replicate 0) and "
    "results/{object}/replicates/{k}/curves/*.parquet",
)


@command(
    "replicates",
    "the headline comparisons paired over independent replicates: table and figures",
    arg("output", type=Path, help="replicates.csv"),
    arg("figures", type=Path, help="folder for {object}_replicates.png/pdf"),
    REPLICATE_CURVES,
)
def _replicates(args) -> None:
    from .analysis.replicates import (
        read_replicate_curves,
        replicate_bands,
        replicate_means,
        replicate_tests,
    )
    from .base.io import write_csv
    from .plots.figures import plot_replicates

    means = replicate_means(read_replicate_curves(args.curves))
    table = replicate_tests(means)
    bands = replicate_bands(means)
    write_csv(table, args.output)
    for obj in sorted(means["object"].unique()):
        plot_replicates(means, bands, obj, args.figures / f"{obj}_replicates.png")
    shown = table[table["metric"] == "test_error"]
    print(shown.drop(columns="method").to_string(index=False))


@command(
    "objects-summary",
    "the headline comparisons per object over its replicates and pooled over the objects "
    "(random effects): objects.csv and the forest plot",
    arg("output", type=Path, help="objects.csv"),
    arg("figure", type=Path, help="the forest plot, objects_forest.png (and .pdf)"),
    REPLICATE_CURVES,
    arg(
        "--groups",
        type=_json,
        default={},
        help="JSON: each object's group, e.g. "
        '{"mug": "library", "pybullet_random_017": "pybullet_random"} (default library)',
    ),
)
def _objects_summary(args) -> None:
    from .analysis.objects import METRICS, object_effects, objects_table
    from .analysis.replicates import read_replicate_curves, replicate_means
    from .base.io import write_csv
    from .plots.objects import plot_objects_forest

    means = replicate_means(read_replicate_curves(args.curves), METRICS)
    table = objects_table(object_effects(means, args.groups))
    write_csv(table, args.output)
    plot_objects_forest(table, args.figure)
    print(table.drop(columns="method").to_string(index=False))


@command(
    "objects-forest",
    "one forest plot from the objects.csv of several runs (their objects pooled again, per "
    "group and over all)",
    arg("figure", type=Path, help="the forest plot (.png, and .pdf beside it)"),
    arg("tables", type=Path, nargs="+", help="objects.csv of each run"),
    arg("--output", type=Path, help="also write the merged table here"),
    arg("--markdown", type=Path, help="also write the tables as a Markdown page here"),
    arg(
        "--learnability",
        type=Path,
        nargs="*",
        default=[],
        help="learnability.csv of surveys, appended to the page",
    ),
    arg(
        "--runs",
        nargs="*",
        default=[],
        help="how the page names each table's run (its summary's too, in the same order), "
        "then each survey's, e.g. 'workflow/configs/objects.yaml at 318f62c'; default the paths",
    ),
    arg(
        "--summaries",
        type=Path,
        nargs="*",
        default=[],
        help="summary.csv of the runs: each object's headline metrics on the page",
    ),
    arg(
        "--soft-labels",
        type=Path,
        nargs="*",
        default=[],
        help="soft_labels.csv of the runs: the soft labels' mass against SSKLR - KLR per object",
    ),
)
def _objects_forest(args) -> None:
    import pandas as pd

    from .analysis.objects import (
        EFFECT_COLUMNS,
        POOLED,
        headline_markdown,
        objects_markdown,
        objects_table,
    )
    from .base.io import atomic_output, read_table, write_csv
    from .plots.objects import plot_objects_forest

    tables = [read_table(path, EFFECT_COLUMNS) for path in args.tables]
    effects = pd.concat([t[t["object"] != POOLED] for t in tables], ignore_index=True)
    duplicated = effects.duplicated(["object", "metric", "comparison", "added"])
    if duplicated.any():
        raise ValueError(f"object {effects['object'][duplicated].iloc[0]!r} is in two tables")
    table = objects_table(effects)
    if args.output:
        write_csv(table, args.output)
    if args.markdown:
        from .analysis.learnability import learnability_markdown

        def named(paths, offset=0):
            return [
                args.runs[offset + k] if offset + k < len(args.runs) else str(p)
                for k, p in enumerate(paths)
            ]

        page = objects_markdown(table, named(args.tables))
        for path, name in zip(args.summaries, named(args.summaries)):
            page += "\n" + headline_markdown(read_table(path, ("object", "model")), name)
        if args.soft_labels:
            from .analysis.objects import soft_label_markdown, soft_label_mass

            soft = pd.concat(
                [read_table(path, ("object", "step", "mass_ratio")) for path in args.soft_labels]
            )
            page += "\n" + soft_label_markdown(
                soft_label_mass(soft, table), named(args.soft_labels)
            )
        for path, name in zip(args.learnability, named(args.learnability, len(args.tables))):
            page += "\n" + learnability_markdown(read_table(path, ("object", "learnable")), name)
        with atomic_output(args.markdown) as tmp:
            tmp.write_text(page)
    plot_objects_forest(table, args.figure)


@command(
    "learnability",
    "which objects the hypotheses and the hand can learn on: learnability.csv and its figure",
    arg("output", type=Path, help="learnability.csv"),
    arg("figure", type=Path, help="learnability.png (and .pdf)"),
    arg(
        "objects",
        type=Path,
        nargs="+",
        help="results/{object} folders (descriptors, hypotheses and labels)",
    ),
    arg("--per-class", type=int, required=True, help="the labeled grasps per class"),
    arg(
        "--study-hypotheses",
        type=int,
        required=True,
        help="the hypotheses per object of the study the shares are judged for",
    ),
    arg("--groups", type=_json, default={}, help="JSON: each object's group"),
)
def _learnability(args) -> None:
    from .analysis.learnability import learnability_row, learnability_table
    from .base.io import read_table, write_csv
    from .plots.learnability import plot_learnability

    rows = []
    for folder in args.objects:
        rows.append(
            learnability_row(
                folder.name,
                args.groups.get(folder.name, "library"),
                read_table(folder / "descriptors.parquet"),
                read_table(folder / "hypotheses.parquet"),
                read_table(folder / "labels.parquet", ("success", "outcome")),
                args.per_class,
                args.study_hypotheses,
            )
        )
    table = learnability_table(rows)
    write_csv(table, args.output)
    plot_learnability(table, args.per_class, args.figure)
    print(table.to_string(index=False))


@command(
    "findings",
    "the headline written from the result files: the report's landing page (rst)",
    arg("output", type=Path, help="findings.rst"),
    arg("summary", type=Path, help="summary.csv"),
    arg("--onpolicy", type=Path, nargs="*", default=[], help="results/{object}/onpolicy.json"),
    arg("--claims", type=Path, help="claims.csv: the paper's claims and their verdicts"),
    arg("--engine", choices=ENGINES, default="sapien", help="the labels' engine"),
    arg("--objects", type=Path, help="objects.csv: the comparisons pooled across objects"),
)
def _findings(args) -> None:
    import pandas as pd

    from .analysis.headline import headline_rst
    from .base.io import atomic_output, read_json, read_table

    if not args.summary.is_file():
        raise ValueError(f"{args.summary}: no such file")
    summary = pd.read_csv(args.summary)
    onpolicy = {p.parent.name: read_json(p, ("tests",)) for p in args.onpolicy}
    claims = None if args.claims is None else read_table(args.claims, ("claim", "verdict"))
    objects = None if args.objects is None else read_table(args.objects, ("object", "i2"))
    text = headline_rst(summary, onpolicy, claims, args.engine, objects)
    with atomic_output(args.output) as tmp:
        tmp.write_text(text)
    print(text)


@command(
    "claims",
    "the paper's claims judged by stated rules from the curves and the on-policy tests",
    arg("output", type=Path, help="claims.csv"),
    arg("curves", type=Path, nargs="+", help="results/{object}/curves/*.parquet"),
    arg("--onpolicy", type=Path, nargs="*", default=[], help="results/{object}/onpolicy.json"),
    arg(
        "--wide-curves",
        type=Path,
        nargs="*",
        default=[],
        help="the same curves with the wider grid's selection (results/{object}/curves_wide)",
    ),
    arg(
        "--replicates",
        action="store_true",
        help="the curves are of independent replicates (results/{object}/replicates/*/"
        "curves and the main curves as replicate 0): the replicate is the unit",
    ),
    arg("--markdown", type=Path, help="also write the claims as a Markdown page here"),
)
def _claims(args) -> None:
    import pandas as pd

    from .analysis.claims import claims_markdown, claims_table
    from .analysis.replicates import read_replicate_curves
    from .analysis.summary import read_curves
    from .base.io import atomic_output, read_json, write_csv

    onpolicy = {p.parent.name: read_json(p, ("tests",)) for p in args.onpolicy}
    read = read_replicate_curves if args.replicates else read_curves
    table = claims_table(read(args.curves), onpolicy)
    if args.wide_curves:
        wide = claims_table(read(args.wide_curves), grid="wide")
        # each object's rows: the paper grid's, the on-policy test's, the wider grid's
        table = pd.concat([table, wide], ignore_index=True).sort_values("object", kind="stable")
    write_csv(table, args.output)
    if args.markdown:
        with atomic_output(args.markdown) as tmp:
            tmp.write_text(claims_markdown(table))
    print(table[["object", "claim", "measure", "setting", "verdict"]].to_string(index=False))


def _named_path(text: str):
    name, sep, path = text.partition("=")
    if not sep or not name or not path:
        raise argparse.ArgumentTypeError(f"expected NAME=PATH, got {text!r}")
    return name, Path(path)


@command(
    "claims-compare",
    "several runs' claims verdicts side by side (e.g. the same study on two engines)",
    arg("output", type=Path, help="the Markdown page to write"),
    arg(
        "--claims",
        type=_named_path,
        nargs="+",
        required=True,
        help="NAME=claims.csv per run, in the order of the columns",
    ),
    arg("--grid", choices=("paper", "wide"), default="paper", help="the grid's verdicts"),
    arg("--title", default="The paper's claims, side by side"),
)
def _claims_compare(args) -> None:
    from .analysis.claims import CLAIM_COLUMNS, claims_side_by_side
    from .base.io import atomic_output, read_table

    tables = {name: read_table(path, CLAIM_COLUMNS) for name, path in args.claims}
    for (_, path), table in zip(args.claims, tables.values()):
        if args.grid not in set(table["grid"]):
            raise ValueError(f"{path}: no claims on the {args.grid} grid")
    page = claims_side_by_side(tables, args.grid, args.title)
    with atomic_output(args.output) as tmp:
        tmp.write_text(page)
    print(f"{len(tables)} runs' claims side by side in {args.output}")


@command(
    "hands-compare",
    "two hands' labels of the same hypotheses: outcome shares, agreement, kappa, by grasp kind",
    arg("output", type=Path, help="the Markdown page to write"),
    arg(
        "--runs",
        type=_named_path,
        nargs=2,
        required=True,
        help="HAND=RESULTS_DIR for each of two runs on the same hypotheses",
    ),
    arg("--objects", nargs="+", required=True, help="the objects both runs labeled"),
    arg("--table", type=Path, help="the agreement table (CSV) to write beside the page"),
    arg("--figure", type=Path, help="the agreement figure (png, and pdf beside it)"),
    arg("--seed", type=int, default=0, help="the bootstrap's seed"),
    arg("--title", default="Two hands on the same hypotheses"),
)
def _hands_compare(args) -> None:
    import pandas as pd

    from .analysis.engines import engine_confusion
    from .analysis.hands import (
        chord_class,
        hand_agreement,
        hands_markdown,
        outcome_shares,
        paired_hands,
    )
    from .base.grasps import GRASP_COLUMNS
    from .base.io import atomic_output, read_table, write_csv
    from .geometry.approach import approach_class, closing_thickness
    from .geometry.objects import GraspObject

    (first, first_dir), (second, second_dir) = args.runs
    agreements, shares, confusions = [], [], []
    for name in args.objects:
        hypotheses = read_table(first_dir / name / "hypotheses.parquet", ("id", *GRASP_COLUMNS))
        other = read_table(second_dir / name / "hypotheses.parquet", ("id", *GRASP_COLUMNS))
        if not hypotheses[["id", *GRASP_COLUMNS]].equals(other[["id", *GRASP_COLUMNS]]):
            raise ValueError(f"{name}: the two runs' hypotheses differ: not the same grasps")
        mesh = GraspObject.load(first_dir / name / "object.json").mesh
        poses = hypotheses[list(GRASP_COLUMNS)]
        kinds = pd.DataFrame(
            {
                "id": hypotheses["id"],
                "approach": approach_class(mesh, poses),
                "chord": chord_class(closing_thickness(mesh, poses)),
            }
        )
        pairs = paired_hands(
            read_table(first_dir / name / "labels.parquet", ("id", "success", "outcome")),
            read_table(second_dir / name / "labels.parquet", ("id", "success", "outcome")),
            kinds,
        )
        agreements.append(hand_agreement(pairs, name, (first, second), args.seed))
        shares.append(outcome_shares(pairs, name, (first, second)))
        confusions.append(engine_confusion(pairs, name))
    agreement = pd.concat(agreements, ignore_index=True)
    page = hands_markdown(agreement, pd.concat(shares, ignore_index=True), args.title)
    if args.table:
        write_csv(agreement, args.table)
    if args.figure:
        from .plots.engines import plot_engine_agreement

        plot_engine_agreement(
            agreement, pd.concat(confusions, ignore_index=True), args.figure, labelers="hand"
        )
    with atomic_output(args.output) as tmp:
        tmp.write_text(page)
    print(f"{first} and {second} on {len(args.objects)} objects in {args.output}")


@command(
    "spectra",
    "one table of the kernels' bandwidths, ranks and removed negative mass",
    arg("output", type=Path, help="kernels.csv"),
    arg("grams", type=Path, nargs="+", help="results/{object}/gram*.json"),
)
def _spectra(args) -> None:
    from .analysis.summary import kernel_table
    from .base.io import write_csv

    table = kernel_table(args.grams)
    write_csv(table, args.output)
    print(table.to_string(index=False))


def _argument_lists(text: str) -> list:
    try:
        value = json.loads(text)
    except json.JSONDecodeError as error:
        raise argparse.ArgumentTypeError(f"not JSON: {error}") from None
    if not (
        isinstance(value, list)
        and value
        and all(isinstance(a, list) and a and all(isinstance(w, str) for w in a) for a in value)
    ):
        raise argparse.ArgumentTypeError("expected a JSON list of argument lists (strings)")
    return value


@command(
    "batch",
    "run several subcommands in one process (one start and one set of imports for many "
    "small steps: the workflow's families of curves); every one is parsed before the first runs",
    arg(
        "commands",
        type=_argument_lists,
        help='a JSON list of argument lists, e.g. [["curves", ...], ["curves", ...]]',
    ),
)
def _batch(args) -> None:
    parser = build_parser()
    steps = []
    for k, argv in enumerate(args.commands):
        if argv[0] == "batch":
            raise ValueError(f"command {k}: a batch runs no batch")
        try:
            steps.append(parser.parse_args(argv))
        except SystemExit:  # argparse has printed what is wrong with it
            raise ValueError(f"command {k} ({argv[0]}): bad arguments") from None
    for step in steps:
        try:
            step.run(step)
        except (ValueError, FileNotFoundError) as error:
            raise ValueError(f"{step.command}: {error}") from None


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="graspstudy",
        description="Learning grasp affordances under limited supervision: the study's stages.",
    )
    parser.add_argument("--version", action="version", version=f"graspstudy {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, help_text, arguments, exclusive, handler in COMMANDS:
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


if __name__ == "__main__":
    sys.exit(main())


def command_reference() -> str:
    """docs/commands.md: every subcommand's ``--help``, generated (``make docs``)."""
    import os

    os.environ["COLUMNS"] = "100"  # argparse wraps at the terminal's width: fix it
    parser = build_parser()
    parser.prog = "graspstudy"
    action = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    parts = [
        "# Command reference\n",
        "Generated from `graspstudy --help` (`make docs`); each subcommand is one stage of the\n"
        "workflow, run by its rule and runnable by hand.\n",
        "```text\n" + parser.format_help().rstrip() + "\n```\n",
    ]
    for name, sub in action.choices.items():
        parts.append(f"## {name}\n")
        parts.append("```text\n" + sub.format_help().rstrip() + "\n```\n")
    return "\n".join(parts)
