"""Subcommands: the Gram, model selection, learning curves, soft labels, the solver check,
the affordance map, the on-policy loop, suggestions for a robot, spectra and batches."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..base.names import ROTATIONS, SELECTION_SCORES, SOFT_LABEL_VARIANTS, SOLVERS
from ..learn.models import MODELS
from .registry import (
    FIGURE,
    HYPOTHESES,
    MODEL,
    OBJECT,
    PROGRESS,
    PROTOCOL,
    RECORDING,
    SEED,
    STUDY_INPUTS,
    _json,
    _protocol,
    _read_ids,
    _study_data,
    arg,
    build_parser,
    command,
)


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
    arg(
        "--two-hop",
        action="store_true",
        help="write the two-hop Gram K K / n instead (the matched-capacity control's kernel)",
    ),
    arg("--summary", type=Path, help="also write the summary JSON here"),
)
def _gram(args) -> None:
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_table, write_json
    from ..learn.kernels import ProjectedGram

    table = read_table(args.hypotheses, GRASP_COLUMNS)
    if len(table) < 3:
        raise ValueError(f"{args.hypotheses}: {len(table)} hypotheses; a Gram needs at least 3")
    gram = ProjectedGram.of_hypotheses(
        table[list(GRASP_COLUMNS)].to_numpy(),
        args.rotation,
        str(args.hypotheses),
        args.bandwidth_scale,
    )
    if args.two_hop:
        gram = gram.two_hop()
    gram.save(args.output)
    summary = {**gram.summary(), **({"kernel": "two_hop"} if args.two_hop else {})}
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
    arg(
        "--score",
        choices=SELECTION_SCORES,
        default="error",
        help="the mean validation score the choice minimises: the paper's 0-1 error, or a "
        "proper scoring rule, log loss or Brier (the wider grid: error only)",
    ),
    *PROTOCOL,
)
def _select(args) -> None:
    from ..base.io import write_json
    from ..study.offline import run_selection

    if args.wide is not None and args.score != "error":
        raise ValueError("--score: the wider grid is chosen by the paper's error only")
    result = run_selection(
        _study_data(args), args.model, _protocol(args), args.seed, args.nested, args.wide,
        args.bandwidth_scale, args.score,
    )  # fmt: skip
    write_json(result, args.output)
    print(f"{args.model}: {result.get('paper') or result.get('wide') or result.get('nested')}")


@command(
    "select-wide",
    "one model's wider-grid choice over its selections at each bandwidth multiplier",
    arg("output", type=Path, help="selection JSON ({model}_wide.json)"),
    arg(
        "parts",
        type=Path,
        nargs="+",
        help="the model's `select --wide` JSON, one per multiplier (all `--nested`, or none)",
    ),
)
def _select_wide(args) -> None:
    from ..base.io import read_json, write_json
    from ..study.selection import best_over_bandwidths, nested_over_bandwidths

    parts = [read_json(p, ("model", "bandwidth_scale")) for p in args.parts]
    models = sorted({part["model"] for part in parts})
    if len(models) != 1:
        raise ValueError(f"{args.parts[0]}: the parts are of several models: {', '.join(models)}")
    scales = [part["bandwidth_scale"] for part in parts]
    if len(set(scales)) != len(scales):
        raise ValueError(f"{args.parts[0]}: a bandwidth multiplier repeats among the parts")
    kinds = {"nested" if "inner" in part else "paper" for part in parts}
    if len(kinds) != 1:
        raise ValueError(f"{args.parts[0]}: the parts mix nested and paper selections")
    if kinds == {"nested"}:
        document = nested_over_bandwidths(parts)
        write_json(document, args.output)
        print(f"{models[0]}: honest error {document['mean_error']:.4f}")
        return
    for path, part in zip(args.parts, parts):
        if "grid" not in part:
            raise ValueError(f"{path}: no 'grid' in it")
    best, rows = best_over_bandwidths({part["bandwidth_scale"]: part["grid"] for part in parts})
    document = {"model": models[0], "wide": best, "grid": rows}
    if "realizations" in parts[0]:
        document["realizations"] = parts[0]["realizations"]
    write_json(document, args.output)
    print(f"{models[0]}: {best}")


def _strategy(name: str) -> str:
    """A curve's strategy name, checked (argparse shows the message)."""
    from ..learn.query import batch_strategy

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
    from ..base.io import read_json, write_parquet
    from ..study.dataset import realization_numbers
    from ..study.offline import prediction_table, run_curves
    from ..study.selection import chosen_params
    from ..study.solver_check import clarabel_notice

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

    from ..base.io import read_table, write_parquet
    from ..study.offline import soft_label_rows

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
    from ..base.io import read_json, write_csv
    from ..study.solver_check import require_agreement, solver_check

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
    from ..base.grasps import GRASP_COLUMNS
    from ..base.io import read_json, read_table
    from ..geometry.objects import GraspObject
    from ..plots.grasps import plot_affordance
    from ..sim.recording import write_affordance_recording
    from ..study.offline import affordance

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
    from ..analysis.onpolicy import summarize_run
    from ..base.io import write_csv, write_json
    from ..plots.grasps import plot_initial_set
    from ..sim.trial import check_sim_params
    from ..study.onpolicy import check_onpolicy_params, load_inputs, run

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
    arg(
        "--model",
        choices=MODELS,
        default=None,
        help="the model (default: the --selection's, else klr, the study's better one)",
    ),
    arg(
        "--selection",
        type=Path,
        help="a study's selection/MODEL.json: its model and the hyperparameters the study "
        "chose for it (default: none; --params, else the estimator's defaults)",
    ),
    arg(
        "--strategy",
        default="uncertainty",
        help="uncertainty (default), random, density, greedy (the highest p(success)), ucb "
        "and thompson (GP-UCB and Thompson sampling: --model gaussian_process), or a batch: "
        "(random|uncertainty|diverse|greedy|ucb|thompson)_b<size>",
    ),
    arg(
        "--exploration",
        choices=("random", "k_center"),
        default="random",
        help="until the labels hold a success and a failure (none, on the first round): a "
        "random pick, or the grasp farthest (kernel distance) from those executed "
        "(default: random)",
    ),
    arg(
        "--gram",
        type=Path,
        help="the hypotheses' gram.npz (default: computed once and kept beside the "
        "hypotheses as HYPOTHESES.gram.npz)",
    ),
    arg(
        "--pool",
        type=Path,
        help="dataset.json (its unlabeled set: the study's on-policy pool) or a JSON list of "
        "ids (default: every hypothesis)",
    ),
    arg("--params", type=_json, default={}, help="the model's parameters as JSON (default: {})"),
    arg("--beta", type=float, default=0.25, help="the density strategy's power (default: 0.25)"),
    arg("--ucb-beta", type=float, default=4.0, help="GP-UCB's width beta (default: 4)"),
    arg("--state", type=Path, help="the loop's state (default: OUTPUT with .state.json)"),
    arg(
        "--position-tolerance",
        type=float,
        default=1e-3,
        help="m, to match label poses (default: 0.001)",
    ),
    arg(
        "--rotation-tolerance",
        type=float,
        default=0.01,
        help="rad, to match label poses (default: 0.01)",
    ),
    arg("--seed", type=int, default=0, help="the draws' seed (default: 0)"),
)
def _suggest(args) -> None:
    from ..study.suggest import selection_params, stopping_text, suggest_round

    model, params = args.model or "klr", args.params
    if args.selection is not None:
        model, chosen = selection_params(args.selection)
        if args.model is not None and args.model != model:
            raise ValueError(f"--selection: {args.selection} is {model}'s, not {args.model}'s")
        params = {**chosen, **args.params}
    pool = None if args.pool is None else _read_ids(args.pool, "unlabeled")
    result, state_path = suggest_round(
        args.hypotheses, args.labels, args.output, model, args.strategy, args.seed,
        state_path=args.state, pool=pool, pool_source=args.pool, gram_path=args.gram,
        params=params, beta=args.beta, position_tolerance=args.position_tolerance,
        rotation_tolerance=args.rotation_tolerance, exploration=args.exploration,
        ucb_beta=args.ucb_beta,
    )  # fmt: skip
    round_ = int(result.table["round"].iloc[0])
    print(f"round {round_}: try {len(result.table)} grasp(s) ({model}, {args.strategy})")
    print(result.reason)
    print(result.table.to_string(index=False, float_format=lambda v: f"{v:.4f}"))
    print(stopping_text(result))
    print(f"wrote {args.output} and {state_path}; add the outcomes to {args.labels} and rerun")


@command(
    "spectra",
    "one table of the kernels' bandwidths, ranks and removed negative mass",
    arg("output", type=Path, help="kernels.csv"),
    arg("grams", type=Path, nargs="+", help="results/{object}/gram*.json"),
)
def _spectra(args) -> None:
    from ..analysis.summary import kernel_table
    from ..base.io import write_csv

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


@command(
    "cold-start",
    "robots from their first grasp on an object's pool at its natural success rate: each arm "
    "(model, strategy, start) over seeds, every execution counted",
    *STUDY_INPUTS,
    arg("output", type=Path, help="the runs (parquet): a row per arm, seed and execution"),
    arg(
        "--arms",
        type=_json,
        required=True,
        help='JSON: arm name -> {"model", "strategy"[, "start": cold|balanced, '
        '"exploration": random|k_center, "beta", "ucb_beta"]}',
    ),
    arg(
        "--selections",
        type=Path,
        nargs="+",
        required=True,
        help="each model's selection JSON (its hyperparameters: the `paper` choice)",
    ),
    arg("--seeds", type=int, default=10, help="robots per arm (default 10)"),
    arg("--executions", type=int, default=80, help="executions per robot (default 80)"),
    arg("--top", type=int, default=10, help="the top-k whose held share is read (default 10)"),
    SEED,
)
def _cold_start(args) -> None:
    from ..base.io import read_json, write_parquet
    from ..study.cold_start import run_arms

    params = {}
    for path in args.selections:
        document = read_json(path, ("model", "paper"))
        params[document["model"]] = document["paper"]
    runs = run_arms(_study_data(args), args.arms, params, args.seeds, args.executions,
                    args.seed, top=args.top)  # fmt: skip
    runs.insert(0, "object", args.dataset.parent.name)
    write_parquet(runs, args.output)
    last = runs[runs["execution"] == args.executions]
    print(last.groupby("arm")[["successes", "top1_held", "test_auc"]].mean().to_string())
