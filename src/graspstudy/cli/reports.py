"""Subcommands: the analyses and figures read from the results: calibration, strategies,
stopping, the wider grid, soft labels, the summary, replicates, objects, learnability, the
findings and the claims."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..sim.engines import ENGINES
from .registry import _json, arg, command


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

    from ..analysis.calibration import calibration_rows, reliability_rows, scored_predictions
    from ..base.io import read_table, write_csv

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
        from ..plots.calibration import plot_calibration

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
    from ..analysis.strategies import strategy_table
    from ..analysis.summary import read_curves
    from ..base.io import write_csv

    curves = read_curves(args.curves)
    table = strategy_table(curves)
    if table.empty:
        raise ValueError("no model has a random-sampling curve to set the target error")
    write_csv(table, args.output)
    if args.figures:
        from ..plots.strategies import plot_strategies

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

    from ..analysis.strategies import stopping_rows, stopping_summary
    from ..analysis.summary import read_curves
    from ..base.io import write_csv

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
        from ..plots.strategies import plot_stopping

        first = summary[summary["threshold"] == args.thresholds[0]]
        for obj in sorted(curves["object"].unique()):
            plot_stopping(curves, first, obj, args.figures / f"{obj}_stopping.png")
    columns = ["model", "strategy", "threshold", "stop_added_mean", "excess_over_best_mean"]
    print(summary[columns].to_string())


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
    from ..base.io import read_json
    from ..plots.grid_profile import plot_wide_grid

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


@command(
    "soft-label-figures",
    "one soft-label table of every object, and its figure with the ablation curves",
    arg("output", type=Path, help="soft_labels.csv"),
    arg("statistics", type=Path, help="curve_statistics.parquet (the ablation curves)"),
    arg("figures", type=Path, help="folder for {object}_soft_labels.png/pdf"),
    arg("tables", type=Path, nargs="+", help="results/{object}/soft_labels.parquet"),
)
def _soft_label_figures(args) -> None:
    from ..analysis.summary import stack_objects
    from ..base.io import read_table, write_csv
    from ..plots.soft_labels import plot_soft_labels

    table = stack_objects({p.parent.name: read_table(p, ("accuracy",)) for p in args.tables})
    write_csv(table, args.output)
    stats = read_table(args.statistics, ("object", "model", "strategy", "step"))
    for obj in sorted(table["object"].unique()):
        plot_soft_labels(table, stats, obj, args.figures / f"{obj}_soft_labels.png")
    print(f"{len(table)} rows; figures in {args.figures}")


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
    arg("--long", type=Path, help="summary_long.csv: the summary as one row a value and step"),
)
def _aggregate(args) -> None:
    import pandas as pd

    from ..analysis.summary import (
        add_selections,
        constant_predictors,
        curve_statistics,
        read_curves,
        summary_long,
        summary_table,
    )
    from ..base.io import write_csv, write_parquet

    curves = read_curves(args.curves)
    stats = curve_statistics(curves)
    if args.datasets:
        steps = sorted(stats["step"].unique())
        constants = constant_predictors(args.datasets, args.labels, steps)
        stats = pd.concat([stats, constants], ignore_index=True)
    write_parquet(stats, args.statistics)
    summary = add_selections(summary_table(stats, curves), args.selections)
    write_csv(summary, args.summary)
    if args.long:
        write_csv(summary_long(summary), args.long)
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
    from ..base.io import read_table
    from ..plots.curves import plot_statistics

    kinds = {"objects": args.objects, "readings": args.readings, "kernels": args.kernels}
    kind = next((name for name, chosen in kinds.items() if chosen), "paper")
    stats = read_table(args.statistics, ("object", "model", "strategy", "step"))
    plot_statistics(stats, args.output, kind)
    print(f"figures in {args.output}")


@command(
    "unlabeled-size",
    "SSKLR's error against the unlabeled-set size: table and figure",
    arg("output", type=Path, help="unlabeled_size.csv (unlabeled_size_paired.csv beside it)"),
    arg("figures", type=Path, help="folder for {object}_unlabeled_size.png/pdf"),
    arg("curves", type=Path, nargs="+", help="SSKLR curves at several sizes"),
)
def _unlabeled_size(args) -> None:
    from ..analysis.summary import read_curves, unlabeled_size_paired, unlabeled_size_table
    from ..base.io import write_csv
    from ..plots.curves import plot_unlabeled_size

    curves = read_curves(args.curves)
    table = unlabeled_size_table(curves)
    write_csv(unlabeled_size_paired(curves), args.output.with_name("unlabeled_size_paired.csv"))
    write_csv(table, args.output)
    for obj in sorted(table["object"].unique()):
        plot_unlabeled_size(table, obj, args.figures / f"{obj}_unlabeled_size.png")
    print(table.to_string(index=False))


# objects-summary's replicate-level differences, beside its objects.csv (objects-forest reads it)
REPLICATES_TABLE = "objects_replicates.csv"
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
    from ..analysis.replicates import (
        read_replicate_curves,
        replicate_bands,
        replicate_means,
        replicate_tests,
    )
    from ..base.io import write_csv
    from ..plots.curves import plot_replicates

    means = replicate_means(read_replicate_curves(args.curves))
    table = replicate_tests(means)
    bands = replicate_bands(means)
    write_csv(table, args.output)
    for obj in sorted(means["object"].unique()):
        plot_replicates(means, bands, obj, args.figures / f"{obj}_replicates.png")
    shown = table[table["metric"] == "test_error"]
    print(shown.drop(columns="method").to_string(index=False))


@command(
    "cold-start-report",
    "robots from their first grasp over seeds: each arm's measures against the executions, "
    "the executions to the target, the stopping rule, each arm against a baseline",
    arg("table", type=Path, help="cold_start.csv: each arm's measures at each execution"),
    arg("summary", type=Path, help="cold_start_summary.csv: one row per object and arm"),
    arg("tests", type=Path, help="cold_start_tests.csv: each arm against the baseline"),
    arg("markdown", type=Path, help="cold_start.md: the arms as a page"),
    arg("figures", type=Path, help="folder for cold_start_{measure}.png/pdf"),
    arg("runs", type=Path, nargs="+", help="each object's runs of `graspstudy cold-start`"),
    arg("--baseline", required=True, help="the arm the others are compared with"),
    arg(
        "--at",
        type=int,
        nargs="+",
        default=[20, 40],
        help="the executions at which the arms are compared (default 20 40; the last one too)",
    ),
    arg(
        "--objects",
        type=Path,
        help="cold_start_objects.csv: the arms against the baseline "
        "per object and pooled across the objects (random effects on the seeds; with "
        "figures/cold_start_objects_*.png)",
    ),
    arg("--groups", type=_json, default={}, help="JSON: each object's group (library by default)"),
)
def _cold_start_report(args) -> None:
    import pandas as pd

    from ..analysis.cold_start import (
        COMPARED,
        MEASURES,
        POOLED_FROM,
        TARGET,
        arm_summary,
        cold_start_markdown,
        curves,
        objects_against,
        paired_against,
        pooled_curves,
        pooled_summary,
    )
    from ..base.io import atomic_output, read_table, write_csv
    from ..plots.cold_start import plot_cold_start, plot_cold_start_objects

    runs = pd.concat([read_table(path) for path in args.runs], ignore_index=True)
    table, summary = curves(runs), arm_summary(runs)
    last = int(runs["execution"].max())
    tests = pd.concat(
        [paired_against(runs, args.baseline, measure, at)
         for at in sorted({*args.at, last}) for measure in COMPARED],
        ignore_index=True,
    )  # fmt: skip
    objects = None
    pooling = runs["object"].nunique() >= POOLED_FROM
    if pooling:  # each measure's mean over the objects
        pooled = pooled_curves(table)
        table = pd.concat([table, pooled], ignore_index=True)
        summary = pd.concat([summary, pooled_summary(summary, pooled)], ignore_index=True)
    if args.objects is not None or pooling:
        # as the cross-object summary pools (one object: nothing pooled)
        objects = objects_against(runs, tests, args.groups)
    write_csv(table, args.table)
    write_csv(summary, args.summary)
    write_csv(tests, args.tests)
    if args.objects is not None:
        write_csv(objects, args.objects)
        for measure in COMPARED:
            path = args.figures / f"cold_start_objects_{measure}.png"
            plot_cold_start_objects(objects, measure, MEASURES[measure], path)
    with atomic_output(args.markdown) as tmp:
        tmp.write_text(cold_start_markdown(summary, tests, "A robot from its first grasp", objects))
    for measure, label in MEASURES.items():
        target = TARGET if measure == "top1_held" else None
        path = args.figures / f"cold_start_{measure}.png"
        plot_cold_start(table, measure, label, path, target)
    print(summary[["object", "arm", "first_fit", "to_target", "successes_end", "top1_held_end"]]
          .to_string(index=False))  # fmt: skip


def _pairs(text: str) -> list:
    """A JSON list of [arm, baseline] pairs of names."""
    try:
        value = json.loads(text)
    except json.JSONDecodeError as error:
        raise argparse.ArgumentTypeError(f"not JSON: {error}") from None
    if not (isinstance(value, list) and all(
        isinstance(p, list) and len(p) == 2 and all(isinstance(n, str) for n in p) for p in value
    )):  # fmt: skip
        raise argparse.ArgumentTypeError("expected a JSON list of [arm, baseline] pairs")
    return value


@command(
    "wide-replicated",
    "the wider grid taken apart over replicates: each arm's honest scores (nested selection "
    "over its grid and bandwidths) and the arms compared paired over replicates",
    arg("table", type=Path, help="wide_replicated.csv: one row per object, replicate and arm"),
    arg("claims", type=Path, help="claims_wide_replicated.csv: the comparisons"),
    arg("markdown", type=Path, help="claims_wide_replicated.md: the comparisons as a page"),
    arg("figures", type=Path, help="folder for {object}_wide_replicated.png/pdf"),
    arg("selections", type=Path, nargs="+", help="OBJECT/wide_replicated/REPLICATE/ARM.json"),
    arg("--arms", type=_json, required=True, help="JSON: study.wide_replicated.arms"),
    arg(
        "--comparisons",
        type=_pairs,
        required=True,
        help='JSON: [[arm, baseline], ...], e.g. [["ssklr", "klr"]]',
    ),
)
def _wide_replicated(args) -> None:
    from ..analysis.wide_replicated import arm_comparisons, arm_table, wide_replicated_markdown
    from ..base.io import atomic_output, write_csv
    from ..plots.wide_replicated import plot_wide_replicated

    table = arm_table(args.selections, args.arms)
    tests = arm_comparisons(table, args.comparisons)
    write_csv(table, args.table)
    write_csv(tests, args.claims)
    title = "The wider grid taken apart, over replicates"
    with atomic_output(args.markdown) as tmp:
        tmp.write_text(wide_replicated_markdown(tests, table, title))
    for obj in sorted(table["object"].unique()):
        plot_wide_replicated(table, tests, obj, args.figures / f"{obj}_wide_replicated.png")
    print(tests[["arm", "baseline", "measure", "diff", "ci_low", "ci_high", "verdict"]]
          .to_string(index=False))  # fmt: skip


@command(
    "objects-summary",
    "the headline comparisons per object over its replicates and pooled over the objects "
    "(random effects on the replicates): objects.csv, objects_replicates.csv beside it and "
    "the forest plot",
    arg("output", type=Path, help="objects.csv (objects_replicates.csv goes beside it)"),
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
    from ..analysis.across_objects import (
        METRICS,
        object_effects,
        objects_table,
        replicate_differences,
    )
    from ..analysis.replicates import read_replicate_curves, replicate_means
    from ..base.io import write_csv
    from ..plots.across_objects import plot_objects_forest

    means = replicate_means(read_replicate_curves(args.curves), METRICS)
    differences = replicate_differences(means, args.groups)
    table = objects_table(object_effects(means, args.groups), differences)
    write_csv(differences, args.output.with_name(REPLICATES_TABLE))
    write_csv(table, args.output)
    plot_objects_forest(table, args.figure)
    print(table.drop(columns="method").to_string(index=False))


@command(
    "objects-forest",
    "one forest plot from the objects.csv of several runs (their objects pooled again, per "
    "group and over all)",
    arg("figure", type=Path, help="the forest plot (.png, and .pdf beside it)"),
    arg(
        "tables",
        type=Path,
        nargs="+",
        help="objects.csv of each run (its objects_replicates.csv beside it)",
    ),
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
    from ..analysis.across_objects import (
        EFFECT_COLUMNS,
        REPLICATE_COLUMNS,
        merged_effects,
        objects_page,
    )
    from ..base.io import atomic_output, read_table, write_csv
    from ..plots.across_objects import plot_objects_forest

    def named(paths, offset=0):
        return [str(args.runs[offset + k]) if offset + k < len(args.runs) else str(p)
                for k, p in enumerate(paths)]  # fmt: skip

    table = merged_effects(
        [read_table(path, EFFECT_COLUMNS) for path in args.tables],
        [read_table(path.with_name(REPLICATES_TABLE), REPLICATE_COLUMNS) for path in args.tables],
    )
    page = objects_page(
        table,
        named(args.tables),
        [read_table(path, ("object", "model")) for path in args.summaries],
        [read_table(path, ("object", "step", "mass_ratio")) for path in args.soft_labels],
        [read_table(path, ("object", "learnable")) for path in args.learnability],
        named(args.learnability, len(args.tables)),
    )
    if args.output:
        write_csv(table, args.output)
    if args.markdown:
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
    from ..analysis.learnability import learnability_row, learnability_table
    from ..base.io import read_table, write_csv
    from ..plots.learnability import plot_learnability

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
    arg("--figure", type=Path, help="the headline figure (PNG), shown inside the page"),
)
def _findings(args) -> None:
    import pandas as pd

    from ..analysis.headline import headline_rst
    from ..base.io import atomic_output, read_json, read_table

    for path in (args.summary, args.figure):
        if path is not None and not path.is_file():
            raise ValueError(f"{path}: no such file")
    summary = pd.read_csv(args.summary)
    onpolicy = {p.parent.name: read_json(p, ("tests",)) for p in args.onpolicy}
    claims = None if args.claims is None else read_table(args.claims, ("claim", "verdict"))
    objects = None if args.objects is None else read_table(args.objects, ("object", "p_het"))
    text = headline_rst(summary, onpolicy, claims, args.engine, objects, args.figure)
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

    from ..analysis.claims import claims_markdown, claims_table
    from ..analysis.replicates import read_replicate_curves
    from ..analysis.summary import read_curves
    from ..base.io import atomic_output, read_json, write_csv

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
    from ..analysis.claims import CLAIM_COLUMNS, claims_side_by_side
    from ..base.io import atomic_output, read_table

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
    arg("--shares", type=Path, help="each hand's outcome shares (CSV) to write beside the page"),
    arg("--figure", type=Path, help="the agreement figure (png, and pdf beside it)"),
    arg("--seed", type=int, default=0, help="the bootstrap's seed"),
    arg("--title", default="Two hands on the same hypotheses"),
)
def _hands_compare(args) -> None:
    from ..analysis.hands import compare_hands
    from ..base.io import atomic_output, write_csv

    (first, first_dir), (second, second_dir) = args.runs
    agreement, shares, confusions, page = compare_hands(
        (first, second), (first_dir, second_dir), args.objects, args.seed, args.title
    )
    if args.table:
        write_csv(agreement, args.table)
    if args.shares:
        write_csv(shares, args.shares)
    if args.figure:
        from ..plots.engines import plot_engine_agreement

        plot_engine_agreement(agreement, confusions, args.figure, labelers="hand")
    with atomic_output(args.output) as tmp:
        tmp.write_text(page)
    print(f"{first} and {second} on {len(args.objects)} objects in {args.output}")


@command(
    "docs",
    "render README.md and docs/ from the named runs under docs/runs (and the command "
    "reference); with --snapshot, first copy a run's tables in as docs/runs/NAME",
    arg("--root", type=Path, default=Path("."), help="the project's folder"),
    arg("--check", action="store_true", help="write nothing; exit 1 if a document is stale"),
    arg("--snapshot", nargs=2, metavar=("NAME", "RESULTS"), help="a run's name, its results"),
    arg(
        "--config",
        type=Path,
        nargs="+",
        help="with --snapshot: the run's config file (or files, in the order it was given them)",
    ),
    arg("--commit", help="with --snapshot: the commit it ran at (default: the root's HEAD)"),
    arg("--wall", type=float, help="with --snapshot: the run's wall time, s"),
    arg("--cpu", type=float, help="with --snapshot: the run's CPU time (user + system), s"),
    arg("--note", help="with --snapshot: how it was timed, if not alone on a fresh clone"),
)
def _docs(args) -> None:
    import subprocess
    import sys

    from ..study.documents import snapshot_run, stale_documents, write_documents
    from .reference import command_reference

    extra = {Path("docs") / "commands.md": command_reference()}
    if args.snapshot:
        if args.config is None:
            raise ValueError("--snapshot needs --config: the run's config file")
        for path in args.config:
            if not path.is_file():
                raise ValueError(f"--config {path}: no such file")
        commit = (
            args.commit
            or subprocess.run(
                ["git", "-C", str(args.root), "rev-parse", "--short", "HEAD"],
                capture_output=True,
                text=True,
                check=True,
            ).stdout.strip()
        )
        cost = {k: round(v) for k, v in (("wall_s", args.wall), ("cpu_s", args.cpu)) if v}
        cost.update({"note": args.note} if args.note else {})
        name, results = args.snapshot
        files = snapshot_run(name, Path(results), args.config, commit, args.root, cost)
        print(f"docs/runs/{name}: {len(files)} files from {results} at {commit}")
    if args.check:
        stale = stale_documents(args.root, extra)
        for path in stale:
            print(f"{path}: differs from its rendering (make docs)")
        sys.exit(1 if stale else 0)
    for path in write_documents(args.root, extra):
        print(f"wrote {path}")
