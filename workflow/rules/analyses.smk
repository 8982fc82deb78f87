# The analyses of the curves and labels: the summary, the soft labels' quality, the solver
# check, calibration, query strategies and the stopping rule.


# Merges, tables and figures take a second or two each: on a cluster they run in the
# Snakemake process itself, not as jobs of their own (a SLURM job costs more to start).
localrules:
    findings,
    claims,
    calibration,
    aggregate,


rule aggregate:
    input:
        curves=study_curves(),
        selections=expand("<results>/{object}/selection/{model}.json", object=OFFLINE,
                          model=STUDY["models"]) +
                   expand("<results>/{object}/selection/{model}_nested.json", object=OFFLINE,
                          model=NESTED_MODELS) + wide_selections(),
        datasets=expand("<results>/{object}/dataset.json", object=OFFLINE),
        labels=expand("<results>/{object}/labels.parquet", object=OFFLINE),
    output:
        statistics="<results>/curve_statistics.parquet",
        summary=report("<results>/summary.csv", caption="../report/summary.rst",
                       category=report_category("Summary")),
        long="<results>/summary_long.csv",
    log:
        "<results>/logs/aggregate.log",
    benchmark:
        "<results>/benchmarks/aggregate.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy aggregate {output.statistics:q} {output.summary:q} {input.curves:q} "
        "--selections {input.selections:q} --datasets {input.datasets:q} "
        "--labels {input.labels:q} --long {output.long:q} > {log:q} 2>&1"


rule soft_label_quality:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        curves=expand("<results>/{{object}}/curves/ssklr_{strategy}.parquet",
                      strategy=STUDY["strategies"]),
    output:
        "<results>/{object}/soft_labels.parquet",
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
        sizes=UNLABELED_SIZES,
    log:
        "<results>/logs/soft_labels/{object}.log",
    benchmark:
        "<results>/benchmarks/soft_labels/{object}.tsv"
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


rule solver_check:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selections=expand("<results>/{{object}}/selection/{model}.json",
                          model=config["solver_check"]["models"]),
    output:
        report("<results>/{object}/solver_check.csv", caption="../report/solver_check.rst",
               category=report_category("Solver check")),
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
        unlabeled=config["solver_check"]["unlabeled"],
        realizations=config["solver_check"]["realizations"],
    log:
        "<results>/logs/solver_check/{object}.log",
    benchmark:
        "<results>/benchmarks/solver_check/{object}.tsv"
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
        robust="<results>/{object}/robust_labels.parquet",
        predictions=curve_predictions,
    output:
        table="<results>/{object}/calibration.csv",
        reliability="<results>/{object}/reliability.csv",
        figure=report("<results>/figures/{object}_calibration.png",
                      caption="../report/calibration.rst", category=report_category("Calibration"),
                      subcategory="{object}"),
    log:
        "<results>/logs/calibration/{object}.log",
    benchmark:
        "<results>/benchmarks/calibration/{object}.tsv"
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
        [f"<results>/{o}/curves/{m}_{s}.parquet" for o in OFFLINE for m, s in model_strategies()],
    output:
        table=report("<results>/strategies.csv", caption="../report/strategies.rst",
                     category=report_category("Query strategies")),
        **figure_files("{object}_strategies", "../report/strategies.rst", report_category("Query strategies"), object=OFFLINE),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/query_strategies.log",
    benchmark:
        "<results>/benchmarks/query_strategies.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy query-strategies {output.table:q} {input:q} --figures {params.figures:q} "
        "> {log:q} 2>&1"


# Beyond the paper: the stabilizing-predictions stopping rule on every curve evaluated at
# every round (study.stopping)
rule stopping:
    input:
        stopping_curves(),
    output:
        table=report("<results>/stopping.csv", caption="../report/stopping.rst",
                     category=report_category("Query strategies")),
        realizations="<results>/stopping_realizations.csv",
        **figure_files("{object}_stopping", "../report/stopping.rst", report_category("Query strategies"), object=OFFLINE),
    params:
        figures=figure_folder,
        thresholds=STUDY["stopping"]["thresholds"],
        window=STUDY["stopping"]["window"],
        form=STUDY["stopping"]["form"],
    log:
        "<results>/logs/stopping.log",
    benchmark:
        "<results>/benchmarks/stopping.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy stopping {output.table:q} {output.realizations:q} {input:q} "
        "--thresholds {params.thresholds:q} --window {params.window:q} --form {params.form:q} "
        "--figures {params.figures:q} "
        "> {log:q} 2>&1"


# The paper's claims, each judged by its stated rule from the main curves and the on-policy
# tests (graspstudy.analysis.claims): the table and its Markdown rendering.
rule claims:
    input:
        curves=lambda w: [f"<results>/{o}/curves/{m}_{s}.parquet" for o in OFFLINE
                          for m in ("klr", "ssklr") for s in ("random", "uncertainty")
                          if m in STUDY["models"] and s in STUDY["strategies"]],
        onpolicy=expand("<results>/{object}/onpolicy.json", object=ONPOLICY["objects"]),
        wide=wide_curves(),
    output:
        table=report("<results>/claims.csv", caption="../report/claims.rst", category=report_category("Summary")),
        page="<results>/claims.md",
    params:
        extra=[],
    log:
        "<results>/logs/claims.log",
    benchmark:
        "<results>/benchmarks/claims.tsv"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy claims {output.table:q} {input.curves:q} --onpolicy {input.onpolicy:q} "
        "--wide-curves {input.wide:q} --markdown {output.page:q} {params.extra:q} > {log:q} 2>&1"


# The report's landing page: the headline written from the summary and the on-policy tests.
rule findings:
    input:
        summary=rules.aggregate.output.summary,
        onpolicy=expand("<results>/{object}/onpolicy.json", object=ONPOLICY["objects"]),
        claims=rules.claims.output.table,
        objects=["<results>/objects.csv"] if ACROSS_SUMMARY else [],
        figure=expand("<results>/figures/{object}_fig7_error_all.png", object=OFFLINE[:1]),
    output:
        "<results>/findings.rst",
    params:
        engine=(config.get("simulation") or {}).get("engine", "sapien"),
        objects=lambda w, input: ["--objects", *input.objects] if input.objects else [],
        figure=lambda w, input: ["--figure", *input.figure] if input.figure else [],
    log:
        "<results>/logs/findings.log",
    benchmark:
        "<results>/benchmarks/findings.tsv"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy findings {output:q} {input.summary:q} --onpolicy {input.onpolicy:q} "
        "--claims {input.claims:q} --engine {params.engine:q} {params.objects:q} "
        "{params.figure:q} > {log:q} 2>&1"
