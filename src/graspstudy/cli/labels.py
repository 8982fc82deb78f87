"""Subcommands: labels by simulated execution (nominal and robust), their stability, the
recordings, the outcome overview, the dataset and the grasp quality."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..base.names import RECORDINGS
from .registry import (
    DESCRIPTORS,
    FIGURE,
    HYPOTHESES,
    OBJECT,
    PROGRESS,
    RECORDING,
    SEED,
    SIM_PARAMS,
    _fixed_grasp_inputs,
    _read_ids,
    arg,
    command,
)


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
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_table, write_parquet
    from ..geometry.objects import GraspObject
    from ..sim.labeling import chunk_rows, label_chunk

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
    from ..base.io import write_parquet
    from ..sim.labeling import robust_labels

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
    "label-stability",
    "how often nominal labels disagree with the majority of noisy executions, per noise level",
    arg("output", type=Path, help="label_stability.csv"),
    arg("labels", type=Path, nargs="+", help="each object's labels.parquet"),
    arg("--robust", type=Path, nargs="+", required=True, help="robust label tables"),
)
def _label_stability(args) -> None:
    from ..analysis.calibration import label_stability_table
    from ..base.io import read_table, write_csv

    nominal = {p.parent.name: read_table(p, ("id", "success", "outcome")) for p in args.labels}
    columns = ("id", "role", "trials", "p_success", "noise_scale")
    robust = [(p.parent.name, read_table(p, columns)) for p in args.robust]
    result = label_stability_table(nominal, robust)
    write_csv(result, args.output)
    overall = result[result["outcome"] == "all"]
    for row in overall.itertuples():
        print(f"{row.object} x{row.noise_scale}: {row.disagreement:.1%} of {row.grasps} disagree")


@command(
    "grasp-quality",
    "how well the Ferrari-Canny quality predicts the simulated outcomes, per object",
    arg("output", type=Path, help="grasp_quality.csv (one row per object)"),
    arg("disagreements", type=Path, help="grasp_quality_disagreements.csv (recorded grasps)"),
    arg("labels", type=Path, nargs="+", help="each object's labels.parquet"),
    arg(
        "--datasets",
        type=Path,
        nargs="+",
        help="each object's dataset.json: its recorded grasps come first among the disagreements",
    ),
    arg("--figure", type=Path, help="ROC curves and the quality by outcome (png)"),
)
def _grasp_quality(args) -> None:
    from ..analysis.grasp_quality import quality_tables
    from ..base.io import read_json, read_table, write_csv

    if args.datasets and len(args.datasets) != len(args.labels):
        raise ValueError(f"{len(args.labels)} labels but {len(args.datasets)} datasets given")
    columns = ("id", "success", "outcome", "ferrari_canny", "contact_links")
    labels = {p.parent.name: read_table(p, columns) for p in args.labels}
    recorded = {p.parent.name: read_json(p, ("recorded",))["recorded"] for p in args.datasets or []}
    table, picks = quality_tables(labels, recorded)
    write_csv(table, args.output)
    write_csv(picks, args.disagreements)
    if args.figure:
        from ..plots.grasp_quality import plot_grasp_quality

        plot_grasp_quality(labels, table, args.figure)
    shown = ["object", "auc", "auc_touched", "held_without_closure", "dropped_with_large_quality"]
    print(table[shown].round(3).to_string(index=False))


@command(
    "merge",
    "merge chunk tables into one, ordered by id",
    arg("output", type=Path),
    arg("chunks", type=Path, nargs="+"),
    arg("--by", default="id", help="comma-separated columns to order by"),
)
def _merge(args) -> None:
    from ..base.io import merge_tables, read_table, write_parquet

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
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_table, write_csv
    from ..geometry.objects import GraspObject
    from ..sim.recording import recordings_index
    from ..sim.trial import check_sim_params, simulate_grasps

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
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_table
    from ..geometry.descriptors import DESCRIPTOR_COLUMNS
    from ..geometry.objects import GraspObject
    from ..plots.grasps import plot_outcomes
    from ..sim.recording import write_hypotheses_recording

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
    from ..base.io import read_table, write_json
    from ..study.dataset import choose_dataset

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
