# Beyond the paper: robots from their first grasp (cold_start). On each object's pool (every
# hypothesis but the test set, at its natural success rate) each arm's robots start from zero
# labels and execute one grasp at a time; each arm's model on the study's selection of it
# (the paper's protocol on the balanced labeled set: a cold-started robot has no folds).

localrules:
    cold_start_report,


rule cold_start:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selections=lambda w: sorted({f"<results>/{w.object}/selection/{arm['model']}.json"
                                     for arm in COLD_START["arms"].values()}),
    output:
        "<results>/{object}/cold_start.parquet",
    params:
        arms=json.dumps(COLD_START["arms"], sort_keys=True),
        seeds=COLD_START["seeds"],
        executions=COLD_START["executions"],
        top=COLD_START["top"],
        seed=stage_seed("cold_start"),
    log:
        "<results>/logs/cold_start/{object}.log",
    benchmark:
        "<results>/benchmarks/cold_start/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=120,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy cold-start {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} "
        "--arms {params.arms:q} --selections {input.selections:q} --seeds {params.seeds} "
        "--executions {params.executions} --top {params.top} --seed {params.seed} "
        "> {log:q} 2>&1"


rule cold_start_report:
    input:
        expand("<results>/{object}/cold_start.parquet", object=COLD_START["objects"]),
    output:
        table="<results>/cold_start.csv",
        summary=report("<results>/cold_start_summary.csv", caption="../report/cold_start.rst",
                       category=report_category("A robot from its first grasp")),
        tests="<results>/cold_start_tests.csv",
        objects="<results>/cold_start_objects.csv",
        markdown="<results>/cold_start.md",
        **figure_files("cold_start_{measure}", "../report/cold_start.rst",
                       report_category("A robot from its first grasp"),
                       measure=["top1_held", "top_held", "successes", "test_balanced_error",
                                "test_auc", "objects_top1_held", "objects_successes",
                                "objects_test_auc"]),
    params:
        figures=figure_folder,
        baseline=COLD_START["baseline"] or next(iter(COLD_START["arms"]), ""),
        at=COLD_START["at"],
        groups=object_groups(COLD_START["objects"]),
    log:
        "<results>/logs/cold_start_report.log",
    benchmark:
        "<results>/benchmarks/cold_start_report.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy cold-start-report {output.table:q} {output.summary:q} {output.tests:q} "
        "{output.markdown:q} {params.figures:q} {input:q} --baseline {params.baseline:q} "
        "--at {params.at} --objects {output.objects:q} --groups {params.groups:q} "
        "> {log:q} 2>&1"
