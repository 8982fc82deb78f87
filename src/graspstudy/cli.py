"""The ``graspstudy`` command line: one subcommand per workflow stage.

Every stage validates its inputs first and writes its outputs atomically; a bad input ends
with one line ``graspstudy STAGE: error: ...`` and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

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


def _label(args) -> None:
    from .grasps import GRASP_COLUMNS
    from .io import write_parquet
    from .objects import GraspObject
    from .simulation import check_params, simulate_grasps

    check_params(args.params)
    obj = GraspObject.load(args.object)
    hypotheses = _read_table(args.hypotheses, GRASP_COLUMNS)
    if not 0 <= args.chunk < args.chunks:
        raise ValueError(f"--chunk {args.chunk} is outside 0..{args.chunks - 1}")
    rows = np.array_split(np.arange(len(hypotheses)), args.chunks)[args.chunk]
    part = hypotheses.iloc[rows]
    labels = simulate_grasps(obj, part[list(GRASP_COLUMNS)].to_numpy(), seed=args.seed,
                             ids=part["id"].to_numpy(), progress=args.progress, **args.params)
    labels.insert(0, "id", part["id"].to_numpy())
    write_parquet(labels, args.output)
    counts = labels["outcome"].value_counts()
    print(f"{obj.name}: {len(labels)} grasps, " + ", ".join(f"{k} {v}" for k, v in
                                                            counts.items()))


def _merge(args) -> None:
    import pandas as pd

    from .io import write_parquet

    keys = args.by.split(",")
    table = pd.concat([pd.read_parquet(p) for p in args.chunks], ignore_index=True)
    table = table.sort_values(keys, kind="stable").reset_index(drop=True)
    if table.duplicated(keys).any():
        raise ValueError(f"chunks overlap: a row's {', '.join(keys)} appears twice")
    write_parquet(table, args.output)
    print(f"{len(table)} rows from {len(args.chunks)} chunks")


def _record(args) -> None:
    from .grasps import GRASP_COLUMNS
    from .objects import GraspObject
    from .simulation import check_params, simulate_grasps

    check_params(args.params)
    obj = GraspObject.load(args.object)
    hypotheses = _read_table(args.hypotheses, GRASP_COLUMNS).set_index("id", drop=False)
    ids = _read_ids(args.ids) if args.ids else hypotheses["id"].to_numpy()
    missing = sorted(set(ids) - set(hypotheses.index))
    if missing:
        raise ValueError(f"{args.ids}: id {missing[0]} is not a hypothesis of {obj.name}")
    chosen = hypotheses.loc[ids]
    args.output.mkdir(parents=True, exist_ok=True)
    simulate_grasps(obj, chosen[list(GRASP_COLUMNS)].to_numpy(), seed=args.seed, ids=ids,
                    record_dir=args.output, progress=args.progress, **args.params)
    print(f"{obj.name}: {len(ids)} recordings in {args.output}")


def _read_ids(path):
    data = json.loads(Path(path).read_text())
    ids = data["recorded"] if isinstance(data, dict) else data
    return np.asarray(ids, dtype=int)


def _outcomes(args) -> None:
    from .descriptors import DESCRIPTOR_COLUMNS
    from .figures import plot_outcomes
    from .grasps import GRASP_COLUMNS
    from .objects import GraspObject
    from .recording import write_hypotheses_recording

    obj = GraspObject.load(args.object)
    descriptors = _read_table(args.descriptors, DESCRIPTOR_COLUMNS)
    hypotheses = _read_table(args.hypotheses, GRASP_COLUMNS)
    labels = _read_table(args.labels, ("id", "success", "outcome"))
    if not np.array_equal(labels["id"].to_numpy(), hypotheses["id"].to_numpy()):
        raise ValueError(f"{args.labels}: ids do not match {args.hypotheses}")
    plot_outcomes(obj, hypotheses, labels, args.figure)
    write_hypotheses_recording(obj, descriptors, hypotheses, args.recording,
                               outcomes=labels["success"].to_numpy())


def _dataset(args) -> None:
    from .io import write_json
    from .protocol import choose_dataset

    labels = _read_table(args.labels, ("id", "success"))
    data = choose_dataset(labels["id"].to_numpy(), labels["success"].to_numpy(),
                          args.per_class, args.unlabeled, args.seed)
    data["recorded"] = {"all": labels["id"].tolist(), "labeled": data["labeled"],
                        "none": []}[args.record]
    write_json(data, args.output)
    print(f"{len(data['labeled'])} labeled, {len(data['unlabeled'])} unlabeled, "
          f"{len(data['test'])} test, {len(data['recorded'])} to record")


def _protocol(args) -> dict:
    return {"folds": args.folds, "train_sets": args.train_sets, "initial": args.initial,
            "added": getattr(args, "added", 50)}


def _select(args) -> None:
    from .io import write_json
    from .study import StudyData, run_selection

    data = StudyData.load(args.gram, args.dataset, args.labels)
    result = run_selection(data, args.model, _protocol(args), args.seed, args.nested)
    write_json(result, args.output)
    print(f"{args.model}: {result.get('paper') or result.get('nested')}")


def _curves(args) -> None:
    from .io import write_parquet
    from .study import StudyData, run_curves

    data = StudyData.load(args.gram, args.dataset, args.labels)
    if args.unlabeled_size is not None:
        data = data.with_unlabeled(args.unlabeled_size, args.seed)
    selection = json.loads(args.selection.read_text())
    numbers = list(range(args.first, args.last + 1))
    if args.solver == "clarabel":
        from .study import clarabel_estimate

        n = args.initial + args.added + (len(data.unlabeled) if args.model != "klr" else 0)
        fits = len(numbers) * (args.added + 1)
        seconds = clarabel_estimate(n, fits)
        estimate = (f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.0f} min"
                    if seconds < 7200 else f"{seconds / 3600:.1f} h")
        print(f"graspstudy curves: solving every step with cvxpy/Clarabel: {fits} fits of up "
              f"to {n} points, about {estimate} on one core "
              "(the default solver, newton, gives the same certified answers in seconds)",
              file=sys.stderr, flush=True)
    bar = None
    if args.progress:
        from tqdm import tqdm

        bar = tqdm(total=len(numbers), desc=f"{args.model} {args.strategy}", unit="curve")
    table = run_curves(data, args.model, args.strategy, selection["paper"], _protocol(args),
                       args.seed, numbers, progress=(lambda _: bar.update()) if bar else None,
                       solver=args.solver)
    write_parquet(table, args.output)
    last = table[table["step"] == table["step"].max()]
    print(f"{args.model} {args.strategy}: {len(numbers)} curves, final validation error "
          f"{last['error'].mean():.3f}")


def _read_curves(paths):
    """Curve tables of results/{object}/curves/*.parquet, with their object's name."""
    import pandas as pd

    return pd.concat([pd.read_parquet(path).assign(object=Path(path).parent.parent.name)
                      for path in paths], ignore_index=True)


def _aggregate(args) -> None:
    from .io import write_csv, write_parquet
    from .summary import curve_statistics, summary_table

    curves = _read_curves(args.curves)
    stats = curve_statistics(curves)
    write_parquet(stats, args.statistics)
    summary = summary_table(stats, curves)
    selection = {}
    for path in args.selections or []:
        data = json.loads(Path(path).read_text())
        key = (Path(path).parent.parent.name, data["model"])
        entry = selection.setdefault(key, {})
        if "paper" in data:
            entry["selected"] = json.dumps(data["paper"], sort_keys=True)
            entry["selection_error"] = min(row["mean_error"] for row in data["grid"])
        else:
            entry["nested_selected"] = json.dumps(data["nested"], sort_keys=True)
            entry["nested_selection_error"] = data["mean_error"]
    for column in ("selected", "selection_error", "nested_selected",
                   "nested_selection_error"):
        summary[column] = [selection.get((o, m), {}).get(column) for o, m in
                           zip(summary["object"], summary["model"])]
    # every kernel's curves use the hyperparameters selected with the main kernel
    write_csv(summary, args.summary)
    print(f"{len(curves)} curve rows from {len(args.curves)} files")


def _paper_figures(args) -> None:
    import pandas as pd

    from .figures import PAPER_FIGURES, plot_curves, plot_kernel_comparison, plot_objects

    stats = pd.read_parquet(args.statistics)
    if args.objects:
        plot_objects(stats, args.output / "objects.png")
        print(f"figures in {args.output}")
        return
    for obj in sorted(stats["object"].unique()):
        if args.kernels:
            plot_kernel_comparison(stats, obj, args.output / f"{obj}_kernels.png")
            continue
        for name, (metric, strategies, title) in PAPER_FIGURES.items():
            plot_curves(stats, obj, metric, strategies, title,
                        args.output / f"{obj}_{name}.png")
    print(f"figures in {args.output}")


def _unlabeled_size(args) -> None:
    from .figures import plot_unlabeled_size
    from .io import write_csv
    from .summary import unlabeled_size_table

    table = unlabeled_size_table(_read_curves(args.curves))
    write_csv(table, args.output)
    for obj in sorted(table["object"].unique()):
        plot_unlabeled_size(table, obj, args.figures / f"{obj}_unlabeled_size.png")
    print(table.to_string(index=False))


def _spectra(args) -> None:
    import pandas as pd

    from .io import write_csv

    rows = []
    for path in args.grams:
        summary = json.loads(Path(path).read_text())
        rows.append({"object": Path(path).parent.name, "kernel": summary["rotation"],
                     **{k: v for k, v in summary.items() if k != "rotation"}})
    table = pd.DataFrame(rows).sort_values(["object", "kernel"])
    write_csv(table, args.output)
    print(table.to_string(index=False))


def _affordance(args) -> None:
    from .figures import plot_affordance
    from .grasps import GRASP_COLUMNS
    from .objects import GraspObject
    from .recording import write_affordance_recording
    from .study import StudyData, model_factory

    data = StudyData.load(args.gram, args.dataset, args.labels)
    params = json.loads(args.selection.read_text())["paper"]
    make, _, semi = model_factory("ssklr", data.gram)
    model = make(**params).fit_indices(data.gram, data.labeled, data.labels, data.unlabeled)
    probability = model.predict_proba(np.arange(len(data.gram.points)))[:, 1]
    obj = GraspObject.load(args.object)
    hypotheses = _read_table(args.hypotheses, GRASP_COLUMNS)
    plot_affordance(obj, hypotheses, probability, args.figure)
    write_affordance_recording(obj, hypotheses, probability, args.recording)


def _onpolicy(args) -> None:
    import pandas as pd

    from .figures import plot_initial_set
    from .io import atomic_output, write_json
    from .kernels import ProjectedGram
    from .objects import GraspObject
    from .onpolicy import DEFAULTS, run_seed, summarize
    from .params import with_defaults
    from .seeds import derive_seed
    from .simulation import check_params

    params = with_defaults(args.params, DEFAULTS, "on-policy")
    check_params(args.sim_params)
    obj = GraspObject.load(args.object)
    hypotheses = _read_table(args.hypotheses, ("id", "x", "y", "z", "qw", "qx", "qy", "qz"))
    labels = _read_table(args.labels, ("id", "success"))
    gram = ProjectedGram.load(args.gram)
    unlabeled = np.asarray(json.loads(args.dataset.read_text())["unlabeled"], dtype=int)
    queries, tests = [], []
    for k in range(params["seeds"]):
        seed = derive_seed(args.seed, "onpolicy", k)
        folder = args.recordings / f"repetition_{k}" if args.recordings else None
        q, t, initial, initial_y = run_seed(obj, hypotheses, labels, gram, unlabeled, seed,
                                            params, args.sim_params, folder)
        queries.append(q.assign(repetition=k))
        tests.append(t.assign(repetition=k))
        if k == 0:
            plot_initial_set(obj, hypotheses, initial, initial_y, args.figure)
    tests = pd.concat(tests, ignore_index=True)
    with atomic_output(args.output) as tmp:
        pd.concat([pd.concat(queries, ignore_index=True).assign(kind="query"),
                   tests.assign(kind="disagreement")], ignore_index=True).to_csv(
            tmp, index=False, float_format="%.6g")
    summary = summarize(tests)
    write_json({**summary, "params": params}, args.summary)
    print(json.dumps(summary))


def _solver_check(args) -> None:
    from .io import atomic_output
    from .study import StudyData, solver_check

    data = StudyData.load(args.gram, args.dataset, args.labels)
    selections = {json.loads(p.read_text())["model"]: json.loads(p.read_text())["paper"]
                  for p in args.selections}
    numbers = None if args.realizations < 0 else range(args.realizations)
    table = solver_check(data, selections, _protocol(args), args.seed, args.unlabeled,
                         numbers)
    with atomic_output(args.output) as tmp:
        table.to_csv(tmp, index=False, float_format="%.3e")
    worst = table.loc[~table["agree"]]
    print(table.to_string(index=False))
    if len(worst):
        first = worst.iloc[0]
        raise ValueError(f"newton and clarabel disagree on realization {first.realization} "
                         f"({first.model}): |dR| = {first.objective_difference:.2e}, "
                         f"max |dp| = {first.max_probability_difference:.2e}")


def _add_study_inputs(sub):
    sub.add_argument("gram", type=Path, help="the object's gram.npz")
    sub.add_argument("dataset", type=Path, help="its dataset.json")
    sub.add_argument("labels", type=Path, help="its labels.parquet")


def _add_protocol(sub):
    sub.add_argument("--folds", type=int, default=4)
    sub.add_argument("--train-sets", type=int, default=5)
    sub.add_argument("--initial", type=int, default=10)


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

    sub = command("label", _label, "execute grasp hypotheses in SAPIEN and label them")
    sub.add_argument("object", type=Path, help="the object's folder")
    sub.add_argument("hypotheses", type=Path, help="hypotheses.parquet")
    sub.add_argument("output", type=Path, help="labels (parquet) for this chunk")
    sub.add_argument("--chunk", type=int, default=0, help="which chunk (0-based)")
    sub.add_argument("--chunks", type=int, default=1, help="how many chunks in all")
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument("--params", type=_json, default={}, help="simulation parameters as JSON")
    sub.add_argument("--progress", action="store_true", help="show a progress bar")

    sub = command("merge", _merge, "merge chunk tables into one, ordered by id")
    sub.add_argument("output", type=Path)
    sub.add_argument("chunks", type=Path, nargs="+")
    sub.add_argument("--by", default="id", help="comma-separated columns to order by")

    sub = command("record", _record, "re-run grasps with a rerun recording of each")
    sub.add_argument("object", type=Path, help="the object's folder")
    sub.add_argument("hypotheses", type=Path, help="hypotheses.parquet")
    sub.add_argument("output", type=Path, help="folder for {id}.rrd")
    sub.add_argument("--ids", type=Path, help="JSON list of ids, or {'recorded': [...]}; "
                                              "default: every hypothesis")
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument("--params", type=_json, default={}, help="simulation parameters as JSON")
    sub.add_argument("--progress", action="store_true", help="show a progress bar")

    sub = command("outcomes", _outcomes,
                  "figure and rerun overview of every hypothesis coloured by its outcome")
    sub.add_argument("object", type=Path)
    sub.add_argument("descriptors", type=Path)
    sub.add_argument("hypotheses", type=Path)
    sub.add_argument("labels", type=Path)
    sub.add_argument("--figure", type=Path, required=True, help="PNG to write")
    sub.add_argument("--recording", type=Path, required=True, help=".rrd to write")

    sub = command("dataset", _dataset,
                  "choose the balanced labeled set, the unlabeled set and the test set")
    sub.add_argument("labels", type=Path, help="labels.parquet")
    sub.add_argument("output", type=Path, help="dataset.json")
    sub.add_argument("--per-class", type=int, default=100)
    sub.add_argument("--unlabeled", type=int, default=4000)
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument("--record", choices=("all", "labeled", "none"), default="labeled",
                     help="which grasps get a rerun recording")

    sub = command("select", _select,
                  "model selection on the paper's grid at the initial step (and nested)")
    _add_study_inputs(sub)
    sub.add_argument("output", type=Path, help="selection JSON")
    sub.add_argument("--model", choices=("klr", "ssklr", "selftraining"), required=True)
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument("--nested", action="store_true",
                     help="the honest nested selection (one choice per fold) instead")
    _add_protocol(sub)

    sub = command("curves", _curves, "learning curves for a range of realizations")
    _add_study_inputs(sub)
    sub.add_argument("selection", type=Path)
    sub.add_argument("output", type=Path, help="curves (parquet)")
    sub.add_argument("--model", choices=("klr", "ssklr", "selftraining"), required=True)
    sub.add_argument("--strategy", choices=("random", "uncertainty"), required=True)
    sub.add_argument("--first", type=int, default=0, help="first realization")
    sub.add_argument("--last", type=int, default=19, help="last realization (inclusive)")
    sub.add_argument("--added", type=int, default=50, help="samples added per curve")
    sub.add_argument("--solver", choices=("newton", "clarabel"), default="newton",
                     help="the solver of every step (clarabel: slow at paper scale)")
    sub.add_argument("--unlabeled-size", type=int,
                     help="use this many of the unlabeled grasps (a nested fixed-seed subset)")
    sub.add_argument("--seed", type=int, default=0)
    sub.add_argument("--progress", action="store_true")
    _add_protocol(sub)

    sub = command("aggregate", _aggregate,
                  "statistics over realizations and the summary table")
    sub.add_argument("statistics", type=Path, help="curve statistics (parquet)")
    sub.add_argument("summary", type=Path, help="summary.csv")
    sub.add_argument("curves", type=Path, nargs="+", help="results/{object}/curves/*.parquet")
    sub.add_argument("--selections", type=Path, nargs="*",
                     help="selection JSON files (paper and nested) for the summary")

    sub = command("figures", _paper_figures, "the paper's Fig. 3-7 from the curve statistics")
    sub.add_argument("statistics", type=Path)
    sub.add_argument("output", type=Path, help="folder for the PNG and PDF files")
    sub.add_argument("--kernels", action="store_true",
                     help="the kernel comparison ({object}_kernels) instead of Fig. 3-7")
    sub.add_argument("--objects", action="store_true",
                     help="the objects side by side (objects.png) instead of Fig. 3-7")

    sub = command("unlabeled-size", _unlabeled_size,
                  "SSKLR's error against the unlabeled-set size: table and figure")
    sub.add_argument("output", type=Path, help="unlabeled_size.csv")
    sub.add_argument("figures", type=Path, help="folder for {object}_unlabeled_size.png/pdf")
    sub.add_argument("curves", type=Path, nargs="+", help="SSKLR curves at several sizes")

    sub = command("spectra", _spectra,
                  "one table of the kernels' bandwidths, ranks and removed negative mass")
    sub.add_argument("output", type=Path, help="kernels.csv")
    sub.add_argument("grams", type=Path, nargs="+", help="results/{object}/gram*.json")

    sub = command("affordance", _affordance,
                  "figure and rerun recording of the learned affordance of every hypothesis")
    _add_study_inputs(sub)
    sub.add_argument("selection", type=Path, help="the SSKLR selection JSON")
    sub.add_argument("object", type=Path)
    sub.add_argument("hypotheses", type=Path)
    sub.add_argument("--figure", type=Path, required=True)
    sub.add_argument("--recording", type=Path, required=True)

    sub = command("onpolicy", _onpolicy,
                  "the on-policy evaluation (Sec. V-C) with SAPIEN executing each query")
    sub.add_argument("object", type=Path)
    sub.add_argument("hypotheses", type=Path)
    sub.add_argument("labels", type=Path, help="labels.parquet (for the initial set only)")
    sub.add_argument("gram", type=Path)
    sub.add_argument("dataset", type=Path, help="dataset.json (its unlabeled set)")
    sub.add_argument("output", type=Path, help="onpolicy.csv: every query and test")
    sub.add_argument("summary", type=Path, help="onpolicy.json")
    sub.add_argument("--figure", type=Path, required=True, help="Fig. 8(b): the initial set")
    sub.add_argument("--recordings", type=Path, help="folder for the executed grasps' .rrd")
    sub.add_argument("--params", type=_json, default={}, help="on-policy parameters as JSON")
    sub.add_argument("--sim-params", type=_json, default={}, help="simulation parameters")
    sub.add_argument("--seed", type=int, default=0)

    sub = command("solver-check", _solver_check,
                  "certify the fast solver against cvxpy/Clarabel on each realization")
    _add_study_inputs(sub)
    sub.add_argument("output", type=Path, help="solver_check.csv")
    sub.add_argument("selections", type=Path, nargs="+", help="selection JSON files")
    sub.add_argument("--unlabeled", type=int, default=500,
                     help="unlabeled points in the SSKLR check")
    sub.add_argument("--realizations", type=int, default=-1,
                     help="how many realizations to check (-1: all)")
    sub.add_argument("--seed", type=int, default=0)
    _add_protocol(sub)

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
