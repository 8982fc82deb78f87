# Beyond the paper: the same grasps labeled in a second physics engine (engines.second), how
# far the two engines agree and why they differ, and a sample of disagreements replayed in
# both.

ENGINES = config["engines"]


rule engine_labels:
    input:
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
        dataset=rules.dataset.output,
        hand=HAND_FILES,
    output:
        "<results>/{object}/engine_labels.parquet",
    params:
        engine=ENGINES["second"],
        test_subset=ENGINES["test_subset"],
        seed=stage_seed("labels"),
        config=sim_params(exclude=("engine",)),
    log:
        "<results>/logs/engine_labels/{object}.log",
    benchmark:
        "<results>/benchmarks/engine_labels/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy engine-labels {input.object:q} {input.hypotheses:q} {input.dataset:q} "
        "{output:q} --engine {params.engine:q} --test-subset {params.test_subset:q} "
        "--seed {params.seed:q} --params {params.config:q} --progress > {log:q} 2>&1"


rule engine_agreement:
    input:
        labels=expand("<results>/{object}/labels.parquet", object=ENGINES["objects"]),
        engine_labels=engine_label_tables(),
        hand=HAND_FILES,
    output:
        table=report("<results>/engine_agreement.csv", caption="../report/engine_agreement.rst",
                     category=report_category("Labels")),
        confusion="<results>/engine_confusion.csv",
        mechanisms=report("<results>/engine_disagreements.csv",
                          caption="../report/engine_disagreements.rst", category=report_category("Labels")),
        figure=report("<results>/figures/engine_agreement.png",
                      caption="../report/engine_agreement.rst", category=report_category("Labels")),
        pdf="<results>/figures/engine_agreement.pdf",
    params:
        seed=lambda w: derive_seed(config["seed"], "engine_agreement"),
        config=sim_params(),
    log:
        "<results>/logs/engine_agreement.log",
    benchmark:
        "<results>/benchmarks/engine_agreement.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=30,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy engine-agreement {output.table:q} --labels {input.labels:q} "
        "--engine-labels {input.engine_labels:q} --confusion {output.confusion:q} "
        "--mechanisms {output.mechanisms:q} --figure {output.figure:q} "
        "--seed {params.seed:q} --params {params.config:q} > {log:q} 2>&1"


rule engine_replays:
    input:
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
        labels="<results>/{object}/labels.parquet",
        engine_labels="<results>/{object}/engine_labels.parquet",
        hand=HAND_FILES,
    output:
        directory("<results>/{object}/engine_replays"),
    params:
        per_kind=ENGINES["replays"],
        seed=stage_seed("labels"),
        config=sim_params(),
    log:
        "<results>/logs/engine_replays/{object}.log",
    benchmark:
        "<results>/benchmarks/engine_replays/{object}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=30,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy engine-replays {input.object:q} {input.hypotheses:q} {output:q} "
        "--labels {input.labels:q} --engine-labels {input.engine_labels:q} "
        "--per-kind {params.per_kind:q} --seed {params.seed:q} --params {params.config:q} "
        "> {log:q} 2>&1"
