# Learning curves (Sec. V-B): one job per model, strategy and realization chunk; the chunks
# merged per model and strategy where there are several (CURVE_JOBS > 1; by default one job
# holds every realization and writes the curve itself); beyond the paper, the same curves
# with smaller unlabeled sets, the chordal kernel and the soft-label ablation.


rule curves_part:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection=rules.select.output,
    output:
        curves="<results>/{object}/curves/parts/{model}_{strategy}_{part}.parquet",
        # the test grasps' success probabilities at the checkpoints, for the calibration
        predictions="<results>/{object}/curves/parts/{model}_{strategy}_{part}_test.parquet",
    # where a curve is one job (CURVE_JOBS 1), the main curves come from their model's family
    # job (below): this rule's own files are never asked for, its variants name their own
    wildcard_constraints:
        part=r"\d+" if CURVE_JOBS > 1 else "(?!)",
    params:
        **curve_params(extra=main_curve_options_and_predictions),
    log:
        "<results>/logs/curves/{object}_{model}_{strategy}_{part}.log",
    benchmark:
        "<results>/benchmarks/curves/{object}_{model}_{strategy}_{part}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy curves {input.gram:q} {input.dataset:q} {input.labels:q} {input.selection:q} "
        "{output.curves:q} --model {wildcards.model:q} --strategy {wildcards.strategy:q} "
        "--part {params.part:q} --per-job {params.per_job:q} --added {params.added:q} "
        "--seed {params.seed:q} {params.protocol:q} {params.extra:q} --solver {params.solver:q} "
        "--progress > {log:q} 2>&1"


# Where a curve is one job: one job per model and object for all of the model's main curves
# (`graspstudy batch`: one process start for the family, each curve computed as its own job
# would, byte for byte).
if CURVE_JOBS == 1:
    for name, objects, model, strategies in curve_families():

        rule:
            name:
                f"curves_{name}"
            input:
                gram=rules.gram.output.gram,
                dataset=rules.dataset.output,
                labels=rules.labels.output,
                selection=f"<results>/{{object}}/selection/{model}.json",
            output:
                curves=[f"<results>/{{object}}/curves/{model}_{s}.parquet" for s in strategies],
                predictions=[f"<results>/{{object}}/curves/parts/{model}_{s}_0_test.parquet"
                             for s in strategies],
            wildcard_constraints:
                object="|".join(objects),
            params:
                commands=family_commands(strategies, model),
            log:
                f"<results>/logs/curves/{{object}}_{name}_family.log",
            benchmark:
                f"<results>/benchmarks/curves/{{object}}_{name}_family.tsv"
            threads: 1
            resources:
                mem_mb=gram_memory(2),
                runtime=60 * len(strategies),
            conda:
                "../envs/graspstudy.yaml"
            shell:
                "graspstudy batch {params.commands:q} > {log:q} 2>&1"


# Beyond the paper: SSKLR with smaller unlabeled sets (nested subsets of the study's), the
# labeled sets, realizations and test set unchanged.
use rule curves_part as curves_part_unlabeled with:
    output:
        curves=curve_job(
            "<results>/{object}/curves/parts/{model}_{strategy}_u{size}_{part}.parquet",
            whole=True),
    params:
        # random queries do not need the model between checkpoints, and the figure of
        # error against u reads the checkpoints only
        **curve_params(extra=lambda w: ["--unlabeled-size", w.size] + checkpoints_only(w)),
    log:
        curve_job("<results>/logs/curves/{object}_{model}_{strategy}_u{size}_{part}.log"),
    benchmark:
        curve_job("<results>/benchmarks/curves/{object}_{model}_{strategy}_u{size}_{part}.tsv")


use rule curves_part as curves_part_chordal with:
    input:
        gram=rules.gram_chordal.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection=rules.select.output,
    output:
        curves=curve_job(
            "<results>/{object}/curves/parts/{model}_{strategy}_chordal_{part}.parquet",
            whole=True),
    params:
        # random sampling: compared at the checkpoints
        **curve_params(extra=checkpoints_only),
    log:
        curve_job("<results>/logs/curves/{object}_{model}_{strategy}_chordal_{part}.log"),
    benchmark:
        curve_job("<results>/benchmarks/curves/{object}_{model}_{strategy}_chordal_{part}.tsv")


# Beyond the paper: the soft-label ablation, SSKLR (with its selected hyperparameters) whose
# soft labels are the simulated labels, a share of them flipped; random sampling.
use rule curves_part as curves_part_ablation with:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection="<results>/{object}/selection/ssklr.json",
    output:
        curves=curve_job(
            "<results>/{object}/curves/parts/{model}_noise{noise}_{strategy}_{part}.parquet",
            whole=True),
    params:
        **curve_params(extra=lambda w: ["--soft-label-noise", w.noise]),
    log:
        curve_job("<results>/logs/curves/{object}_{model}_noise{noise}_{strategy}_{part}.log"),
    benchmark:
        curve_job("<results>/benchmarks/curves/{object}_{model}_noise{noise}_{strategy}_{part}.tsv")


# The ablation's variants (study.soft_label_variants): flips in one anchored class at the
# real soft labels' error rate there, or the real soft labels corrected for the class prior.
use rule curves_part_ablation as curves_part_variant with:
    output:
        curves=curve_job(
            "<results>/{object}/curves/parts/{model}_{variant}_{strategy}_{part}.parquet",
            whole=True),
    params:
        **curve_params(extra=lambda w: ["--soft-label-variant", w.variant]),
    log:
        curve_job("<results>/logs/curves/{object}_{model}_{variant}_{strategy}_{part}.log"),
    benchmark:
        curve_job("<results>/benchmarks/curves/{object}_{model}_{variant}_{strategy}_{part}.tsv")


if CURVE_JOBS > 1:

    # Merges take a second or two each: on a cluster they run in the Snakemake process itself,
    # not as jobs of their own (a SLURM job costs more to start).
    localrules:
        curves,
        curves_unlabeled,
        curves_chordal,
        curves_ablation,
        curves_variant,


    rule curves:
        input:
            curve_parts(),
        output:
            "<results>/{object}/curves/{model}_{strategy}.parquet",
        log:
            "<results>/logs/curves/{object}_{model}_{strategy}.log",
        benchmark:
            "<results>/benchmarks/curves/{object}_{model}_{strategy}.tsv"
        threads: 1
        resources:
            mem_mb=1000,
            runtime=5,
        conda:
            "../envs/graspstudy.yaml"
        shell:
            "graspstudy merge {output:q} {input:q} --by realization,step > {log:q} 2>&1"


    use rule curves as curves_unlabeled with:
        input:
            lambda w: curve_parts(f"_u{w.size}")(w),
        output:
            "<results>/{object}/curves/{model}_{strategy}_u{size}.parquet",
        log:
            "<results>/logs/curves/{object}_{model}_{strategy}_u{size}.log",
        benchmark:
            "<results>/benchmarks/curves/{object}_{model}_{strategy}_u{size}.tsv"


    use rule curves as curves_ablation with:
        input:
            lambda w: curve_parts(f"_noise{w.noise}", infix=True)(w),
        output:
            "<results>/{object}/curves/{model}_noise{noise}_{strategy}.parquet",
        log:
            "<results>/logs/curves/{object}_{model}_noise{noise}_{strategy}.log",
        benchmark:
            "<results>/benchmarks/curves/{object}_{model}_noise{noise}_{strategy}.tsv"


    use rule curves as curves_variant with:
        input:
            lambda w: curve_parts(f"_{w.variant}", infix=True)(w),
        output:
            "<results>/{object}/curves/{model}_{variant}_{strategy}.parquet",
        log:
            "<results>/logs/curves/{object}_{model}_{variant}_{strategy}.log",
        benchmark:
            "<results>/benchmarks/curves/{object}_{model}_{variant}_{strategy}.tsv"


    use rule curves as curves_chordal with:
        input:
            curve_parts("_chordal"),
        output:
            "<results>/{object}/curves/{model}_{strategy}_chordal.parquet",
        log:
            "<results>/logs/curves/{object}_{model}_{strategy}_chordal.log",
        benchmark:
            "<results>/benchmarks/curves/{object}_{model}_{strategy}_chordal.tsv"
