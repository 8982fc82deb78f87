# The offline study (Sec. V-B): the Gram, model selection, learning curves, figures, summary.


# Merges, the summary and its figures take a second or two each: on a cluster they run in
# the Snakemake process itself, not as jobs of their own (a SLURM job costs more to start).
localrules:
    calibration,
    curves,
    curves_unlabeled,
    curves_chordal,
    curves_ablation,
    unlabeled_size,
    aggregate,
    paper_figures,
    kernel_figure,
    readings_figure,
    objects_figure,
    soft_label_figures,
    spectra,


rule gram:
    input:
        rules.hypotheses.output,
    output:
        gram="results/{object}/gram.npz",
        summary="results/{object}/gram.json",
    params:
        rotation="geodesic",
    log:
        "results/logs/gram/{object}.log",
    benchmark:
        "results/benchmarks/gram/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(4),
        runtime=30,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy gram {input:q} {output.gram:q} --summary {output.summary:q} "
        "--rotation {params.rotation:q} > {log:q} 2>&1"


# The kernel comparison: the positive semidefinite chordal kernel in place of the paper's
# geodesic one, with the hyperparameters selected for the geodesic kernel (only the kernel
# differs between the two sets of curves).
use rule gram as gram_chordal with:
    output:
        gram="results/{object}/gram_chordal.npz",
        summary="results/{object}/gram_chordal.json",
    params:
        rotation="chordal",
    log:
        "results/logs/gram/{object}_chordal.log",
    benchmark:
        "results/benchmarks/gram/{object}_chordal.tsv"


rule select:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
    output:
        "results/{object}/selection/{model}.json",
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
    log:
        "results/logs/select/{object}_{model}.log",
    benchmark:
        "results/benchmarks/select/{object}_{model}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy select {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} "
        "--model {wildcards.model:q} --seed {params.seed:q} {params.protocol:q} > {log:q} 2>&1"


rule select_nested:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
    output:
        "results/{object}/selection/{model}_nested.json",
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
    log:
        "results/logs/select_nested/{object}_{model}.log",
    benchmark:
        "results/benchmarks/select_nested/{object}_{model}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=120,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy select {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} --nested "
        "--model {wildcards.model:q} --seed {params.seed:q} {params.protocol:q} > {log:q} 2>&1"


rule curves_part:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection=rules.select.output,
    output:
        curves="results/{object}/curves/parts/{model}_{strategy}_{part}.parquet",
        # the test grasps' success probabilities at the checkpoints, for the calibration
        predictions="results/{object}/curves/parts/{model}_{strategy}_{part}_test.parquet",
    params:
        protocol=protocol_args(),
        added=config["study"]["added"],
        seed=stage_seed("protocol"),
        per_job=STUDY["realizations_per_job"],
        extra=lambda w, output: main_curve_options(w) + ["--predictions", output.predictions],
        solver=STUDY["solver"],
    log:
        "results/logs/curves/{object}_{model}_{strategy}_{part}.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_{strategy}_{part}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy curves {input.gram:q} {input.dataset:q} {input.labels:q} {input.selection:q} "
        "{output.curves:q} --model {wildcards.model:q} --strategy {wildcards.strategy:q} "
        "--part {wildcards.part:q} --per-job {params.per_job:q} --added {params.added:q} "
        "--seed {params.seed:q} {params.protocol:q} {params.extra:q} --solver {params.solver:q} "
        "> {log:q} 2>&1"


# Beyond the paper: SSKLR with smaller unlabeled sets (nested subsets of the study's), the
# labeled sets, realizations and test set unchanged.
use rule curves_part as curves_part_unlabeled with:
    output:
        curves="results/{object}/curves/parts/{model}_{strategy}_u{size}_{part}.parquet",
    params:
        protocol=protocol_args(),
        added=config["study"]["added"],
        seed=stage_seed("protocol"),
        per_job=STUDY["realizations_per_job"],
        # random queries do not need the model between checkpoints, and the figure of
        # error against u reads the checkpoints only
        extra=lambda w: ["--unlabeled-size", w.size] + checkpoints_only(w),
        solver=STUDY["solver"],
    log:
        "results/logs/curves/{object}_{model}_{strategy}_u{size}_{part}.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_{strategy}_u{size}_{part}.tsv"


use rule curves_part as curves_part_chordal with:
    input:
        gram=rules.gram_chordal.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection=rules.select.output,
    output:
        curves="results/{object}/curves/parts/{model}_{strategy}_chordal_{part}.parquet",
    params:
        protocol=protocol_args(),
        added=config["study"]["added"],
        seed=stage_seed("protocol"),
        per_job=STUDY["realizations_per_job"],
        extra=lambda w: checkpoints_only(w),  # random sampling: compared at the checkpoints
        solver=STUDY["solver"],
    log:
        "results/logs/curves/{object}_{model}_{strategy}_chordal_{part}.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_{strategy}_chordal_{part}.tsv"


# Beyond the paper: the soft-label ablation, SSKLR (with its selected hyperparameters) whose
# soft labels are the simulated labels, a share of them flipped; random sampling.
use rule curves_part as curves_part_ablation with:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection="results/{object}/selection/ssklr.json",
    output:
        curves="results/{object}/curves/parts/{model}_noise{noise}_{strategy}_{part}.parquet",
    params:
        protocol=protocol_args(),
        added=config["study"]["added"],
        seed=stage_seed("protocol"),
        per_job=STUDY["realizations_per_job"],
        extra=lambda w: ["--soft-label-noise", w.noise],
        solver=STUDY["solver"],
    log:
        "results/logs/curves/{object}_{model}_noise{noise}_{strategy}_{part}.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_noise{noise}_{strategy}_{part}.tsv"


rule curves:
    input:
        curve_parts(),
    output:
        "results/{object}/curves/{model}_{strategy}.parquet",
    log:
        "results/logs/curves/{object}_{model}_{strategy}.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_{strategy}.tsv"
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
        "results/{object}/curves/{model}_{strategy}_u{size}.parquet",
    log:
        "results/logs/curves/{object}_{model}_{strategy}_u{size}.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_{strategy}_u{size}.tsv"


use rule curves as curves_ablation with:
    input:
        lambda w: curve_parts(f"_noise{w.noise}", infix=True)(w),
    output:
        "results/{object}/curves/{model}_noise{noise}_{strategy}.parquet",
    log:
        "results/logs/curves/{object}_{model}_noise{noise}_{strategy}.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_noise{noise}_{strategy}.tsv"


rule soft_label_quality:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        curves=expand("results/{{object}}/curves/ssklr_{strategy}.parquet",
                      strategy=STUDY["strategies"]),
    output:
        "results/{object}/soft_labels.parquet",
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
        sizes=UNLABELED_SIZES,
    log:
        "results/logs/soft_labels/{object}.log",
    benchmark:
        "results/benchmarks/soft_labels/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(1),
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy soft-labels {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} "
        "{input.curves:q} --sizes {params.sizes:q} --seed {params.seed:q} {params.protocol:q} "
        "> {log:q} 2>&1"


rule soft_label_figures:
    input:
        statistics="results/curve_statistics.parquet",
        tables=expand("results/{object}/soft_labels.parquet", object=OFFLINE),
    output:
        table=report("results/soft_labels.csv", caption="../report/soft_labels.rst",
                     category="Soft labels"),
        figures=report(expand("results/figures/{object}_soft_labels.{ext}", object=OFFLINE,
                              ext=("png", "pdf")),
                       caption="../report/soft_labels.rst", category="Soft labels"),
    log:
        "results/logs/soft_label_figures.log",
    benchmark:
        "results/benchmarks/soft_label_figures.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy soft-label-figures {output.table:q} {input.statistics:q} results/figures "
        "{input.tables:q} > {log:q} 2>&1"


rule unlabeled_size:
    input:
        unlabeled_size_curves(),
    output:
        table=report("results/unlabeled_size.csv", caption="../report/unlabeled_size.rst",
                     category="Unlabeled data"),
        figures=report(expand("results/figures/{object}_unlabeled_size.{ext}",
                              object=OFFLINE, ext=("png", "pdf")),
                       caption="../report/unlabeled_size.rst", category="Unlabeled data"),
    log:
        "results/logs/unlabeled_size.log",
    benchmark:
        "results/benchmarks/unlabeled_size.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy unlabeled-size {output.table:q} results/figures {input:q} > {log:q} 2>&1"


use rule curves as curves_chordal with:
    input:
        curve_parts("_chordal"),
    output:
        "results/{object}/curves/{model}_{strategy}_chordal.parquet",
    log:
        "results/logs/curves/{object}_{model}_{strategy}_chordal.log",
    benchmark:
        "results/benchmarks/curves/{object}_{model}_{strategy}_chordal.tsv"


rule aggregate:
    input:
        curves=study_curves(),
        selections=expand("results/{object}/selection/{model}.json", object=OFFLINE,
                          model=STUDY["models"]) +
                   expand("results/{object}/selection/{model}_nested.json", object=OFFLINE,
                          model=NESTED_MODELS),
    output:
        statistics="results/curve_statistics.parquet",
        summary=report("results/summary.csv", caption="../report/summary.rst",
                       category="Summary"),
    log:
        "results/logs/aggregate.log",
    benchmark:
        "results/benchmarks/aggregate.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy aggregate {output.statistics:q} {output.summary:q} {input.curves:q} "
        "--selections {input.selections:q} > {log:q} 2>&1"


rule paper_figures:
    input:
        rules.aggregate.output.statistics,
    output:
        report(expand("results/figures/{object}_{figure}.{ext}", object=OFFLINE,
                      figure=PAPER_FIGURE_NAMES, ext=("png", "pdf")),
               caption="../report/curves.rst", category="Curves"),
    log:
        "results/logs/paper_figures.log",
    benchmark:
        "results/benchmarks/paper_figures.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} results/figures > {log:q} 2>&1"


rule kernel_figure:
    input:
        rules.aggregate.output.statistics,
    output:
        report(expand("results/figures/{object}_kernels.{ext}", object=OFFLINE,
                      ext=("png", "pdf")),
               caption="../report/kernels.rst", category="Kernels"),
    log:
        "results/logs/kernel_figure.log",
    benchmark:
        "results/benchmarks/kernel_figure.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} results/figures --kernels > {log:q} 2>&1"


rule readings_figure:
    input:
        rules.aggregate.output.statistics,
    output:
        report(expand("results/figures/{object}_readings.{ext}", object=OFFLINE,
                      ext=("png", "pdf")),
               caption="../report/readings.rst", category="Curves"),
    log:
        "results/logs/readings_figure.log",
    benchmark:
        "results/benchmarks/readings_figure.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} results/figures --readings > {log:q} 2>&1"


rule objects_figure:
    input:
        rules.aggregate.output.statistics,
    output:
        report(expand("results/figures/objects.{ext}", ext=("png", "pdf")),
               caption="../report/objects.rst", category="Objects"),
    log:
        "results/logs/objects_figure.log",
    benchmark:
        "results/benchmarks/objects_figure.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} results/figures --objects > {log:q} 2>&1"


rule spectra:
    input:
        gram_summaries(),
    output:
        report("results/kernels.csv", caption="../report/spectra.rst", category="Kernels"),
    log:
        "results/logs/spectra.log",
    benchmark:
        "results/benchmarks/spectra.tsv"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy spectra {output:q} {input:q} > {log:q} 2>&1"


rule affordance:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection="results/{object}/selection/ssklr.json",
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
    output:
        figure=report("results/{object}/affordance.png", caption="../report/affordance.rst",
                      category="Affordance", subcategory="{object}"),
        recording="results/{object}/affordance.rrd",
    log:
        "results/logs/affordance/{object}.log",
    benchmark:
        "results/benchmarks/affordance/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy affordance {input.gram:q} {input.dataset:q} {input.labels:q} {input.selection:q} "
        "results/{wildcards.object:q} {input.hypotheses:q} --figure {output.figure:q} "
        "--recording {output.recording:q} > {log:q} 2>&1"


rule onpolicy:
    input:
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
        labels=rules.labels.output,
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
    output:
        table="results/{object}/onpolicy.csv",
        summary="results/{object}/onpolicy.json",
        figure=report("results/{object}/onpolicy_initial.png",
                      caption="../report/onpolicy.rst", category="On-policy",
                      subcategory="{object}"),
        recordings=directory("results/{object}/onpolicy_recordings"),
    params:
        config=lambda w: json.dumps(ONPOLICY["params"], sort_keys=True),
        sim=stage_params("simulation"),
        seed=stage_seed("onpolicy"),
    log:
        "results/logs/onpolicy/{object}.log",
    benchmark:
        "results/benchmarks/onpolicy/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy onpolicy results/{wildcards.object:q} {input.hypotheses:q} {input.labels:q} "
        "{input.gram:q} {input.dataset:q} {output.table:q} {output.summary:q} "
        "--figure {output.figure:q} --recordings {output.recordings:q} --params {params.config:q} "
        "--sim-params {params.sim:q} --seed {params.seed:q} > {log:q} 2>&1"


rule solver_check:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selections=expand("results/{{object}}/selection/{model}.json",
                          model=config["solver_check"]["models"]),
    output:
        report("results/{object}/solver_check.csv", caption="../report/solver_check.rst",
               category="Solver check"),
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
        unlabeled=config["solver_check"]["unlabeled"],
        realizations=config["solver_check"]["realizations"],
    log:
        "results/logs/solver_check/{object}.log",
    benchmark:
        "results/benchmarks/solver_check/{object}.tsv"
    threads: 2
    resources:
        mem_mb=8000,
        runtime=120,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy solver-check {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} "
        "{input.selections:q} --unlabeled {params.unlabeled:q} "
        "--realizations {params.realizations:q} --seed {params.seed:q} {params.protocol:q} "
        "> {log:q} 2>&1"


# Beyond the paper: are the models' probabilities right? Their test predictions at the
# checkpoints against the robust success probabilities (labels.robust).
rule calibration:
    input:
        robust="results/{object}/robust_labels.parquet",
        predictions=curve_predictions,
    output:
        table="results/{object}/calibration.csv",
        reliability="results/{object}/reliability.csv",
        figure=report("results/figures/{object}_calibration.png",
                      caption="../report/calibration.rst", category="Calibration",
                      subcategory="{object}"),
    log:
        "results/logs/calibration/{object}.log",
    benchmark:
        "results/benchmarks/calibration/{object}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy calibration {input.robust:q} {output.table:q} {output.reliability:q} "
        "{input.predictions:q} --figure {output.figure:q} > {log:q} 2>&1"


# Beyond the paper: which query strategy reaches random sampling's final error with the
# fewest labels and rounds, and where its queries land (study.query_strategies,
# study.batch_size)
rule query_strategies:
    input:
        [f"results/{o}/curves/{m}_{s}.parquet" for o in OFFLINE for m, s in model_strategies()],
    output:
        table=report("results/strategies.csv", caption="../report/strategies.rst",
                     category="Query strategies"),
        figures=report(expand("results/figures/{object}_strategies.{ext}", object=OFFLINE,
                              ext=("png", "pdf")),
                       caption="../report/strategies.rst", category="Query strategies"),
    log:
        "results/logs/query_strategies.log",
    benchmark:
        "results/benchmarks/query_strategies.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy query-strategies {output.table:q} {input:q} --figures results/figures "
        "> {log:q} 2>&1"


# Beyond the paper: the stabilizing-predictions stopping rule on every curve evaluated at
# every round (study.stopping)
rule stopping:
    input:
        stopping_curves(),
    output:
        table=report("results/stopping.csv", caption="../report/stopping.rst",
                     category="Query strategies"),
        realizations="results/stopping_realizations.csv",
        figures=report(expand("results/figures/{object}_stopping.{ext}", object=OFFLINE,
                              ext=("png", "pdf")),
                       caption="../report/stopping.rst", category="Query strategies"),
    params:
        thresholds=STUDY["stopping"]["thresholds"],
        window=STUDY["stopping"]["window"],
    log:
        "results/logs/stopping.log",
    benchmark:
        "results/benchmarks/stopping.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy stopping {output.table:q} {output.realizations:q} {input:q} "
        "--thresholds {params.thresholds:q} --window {params.window:q} --figures results/figures "
        "> {log:q} 2>&1"
