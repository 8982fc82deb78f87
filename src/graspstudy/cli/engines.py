"""Subcommands: the second engine's labels, the engines' agreement and the replays of
their disagreements."""

from __future__ import annotations

from pathlib import Path

from ..sim.engines import ENGINES
from .registry import (
    HYPOTHESES,
    OBJECT,
    PROGRESS,
    SEED,
    SIM_PARAMS,
    _fixed_grasp_inputs,
    arg,
    command,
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
    from ..base.io import write_parquet
    from ..sim.labeling import engine_labels
    from ..sim.trial import check_sim_params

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
    from ..analysis.engines import LABEL_COLUMNS, paired_labels
    from ..base.io import read_table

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

    from ..analysis.engines import disagreement_mechanisms, engine_agreement, engine_confusion
    from ..base.io import write_csv
    from ..sim.trial import check_sim_params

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
        from ..plots.engines import plot_engine_agreement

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
    from ..analysis.engines import mechanism, replay_sample
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_table, write_csv
    from ..geometry.objects import GraspObject
    from ..sim.trial import check_sim_params, simulate_grasps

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
    index = sample[["id", "role", "approach", "outcome_1", "outcome_2", "ferrari_canny_1"]].copy()
    index["mechanism"] = [mechanism(row, engines, params) for _, row in sample.iterrows()]
    for k, engine in enumerate(engines, start=1):
        index[f"recording_{k}"] = [f"{engine}/{i}.rrd" for i in sample["id"]]
    write_csv(index, args.output / "index.csv")
    print(f"{name}: {len(sample)} disagreements recorded in {', '.join(engines)}")
