# Beyond the paper: the headline models (study.wide_grid.models) chosen again on a grid past
# both of the paper's edges (graspstudy.study.selection.WIDE_GRID): a Gram per bandwidth
# multiplier, the protocol's selection at each, the best over them (a checkpoint: the
# curves then run on the chosen multiplier's Gram), the curves with that choice, their
# summary, and every claim judged under both grids (the claims rule).

localrules:
    select_wide,
    aggregate_wide,
    wide_grid_figure,


use rule gram as gram_scaled with:
    output:
        gram="<results>/{object}/gram_x{scale}.npz",
        summary="<results>/{object}/gram_x{scale}.json",
    params:
        rotation="geodesic",
        extra=lambda w: ["--bandwidth-scale", w.scale],
    log:
        "<results>/logs/gram/{object}_x{scale}.log",
    benchmark:
        "<results>/benchmarks/gram/{object}_x{scale}.tsv"


use rule select as select_wide_part with:
    input:
        gram=lambda w: scaled_gram(w.object, w.scale),
        dataset=rules.dataset.output,
        labels=rules.labels.output,
    output:
        "<results>/{object}/selection/wide/{model}_x{scale}.json",
    params:
        protocol=lambda w: protocol_args() + ["--wide", wide_axes(w.model),
                                              "--bandwidth-scale", w.scale],
        seed=stage_seed("protocol"),
        score="error",  # the wider grid is chosen by the paper's error
    log:
        "<results>/logs/select_wide/{object}_{model}_x{scale}.log",
    benchmark:
        "<results>/benchmarks/select_wide/{object}_{model}_x{scale}.tsv"


checkpoint select_wide:
    input:
        lambda w: expand("<results>/{object}/selection/wide/{model}_x{scale}.json",
                         object=w.object, model=w.model, scale=WIDE_SCALES),
    output:
        "<results>/{object}/selection/{model}_wide.json",
    log:
        "<results>/logs/select_wide/{object}_{model}.log",
    benchmark:
        "<results>/benchmarks/select_wide/{object}_{model}.tsv"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy select-wide {output:q} {input:q} > {log:q} 2>&1"


use rule curves_part as curves_part_wide with:
    input:
        gram=wide_choice_gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection="<results>/{object}/selection/{model}_wide.json",
    output:
        curves=curve_job(
            "<results>/{object}/curves/parts/{model}_wide_{strategy}_{part}.parquet",
            whole=True),
    params:
        # every step: the claims read KLR's curves where they reach 10 % error
        **curve_params(extra=lambda w: []),
    log:
        curve_job("<results>/logs/curves/{object}_{model}_wide_{strategy}_{part}.log"),
    benchmark:
        curve_job("<results>/benchmarks/curves/{object}_{model}_wide_{strategy}_{part}.tsv")


if CURVE_JOBS > 1:

    localrules:
        curves_wide,

    use rule curves as curves_wide with:
        input:
            lambda w: curve_parts("_wide", infix=True)(w),
        output:
            "<results>/{object}/curves/{model}_wide_{strategy}.parquet",
        log:
            "<results>/logs/curves/{object}_{model}_wide_{strategy}.log",
        benchmark:
            "<results>/benchmarks/curves/{object}_{model}_wide_{strategy}.tsv"


use rule aggregate as aggregate_wide with:
    input:
        curves=wide_curves(),
        selections=wide_selections(),
        datasets=expand("<results>/{object}/dataset.json", object=OFFLINE),
        labels=expand("<results>/{object}/labels.parquet", object=OFFLINE),
    output:
        statistics="<results>/curve_statistics_wide.parquet",
        summary=report("<results>/summary_wide.csv", caption="../report/summary_wide.rst",
                       category=report_category("Summary")),
        long="<results>/summary_wide_long.csv",
    log:
        "<results>/logs/aggregate_wide.log",
    benchmark:
        "<results>/benchmarks/aggregate_wide.tsv"


rule wide_grid_figure:
    input:
        wide_selections(),
        expand("<results>/{object}/selection/{model}.json", object=OFFLINE, model=WIDE_MODELS),
    output:
        **figure_files("{object}_wide_grid", "../report/wide_grid.rst", report_category("Selection"),
                       object=OFFLINE),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/wide_grid_figure.log",
    benchmark:
        "<results>/benchmarks/wide_grid_figure.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy wide-grid-figure {params.figures:q} {input:q} > {log:q} 2>&1"
