# Grasp execution in SAPIEN as the labeling oracle, chunked; the dataset; recordings.


rule label_chunk:
    input:
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
        hand=HAND_FILES,
    output:
        "<results>/{object}/labels/chunk_{chunk}.parquet",
    params:
        chunks=config["labels"]["chunks"],
        seed=stage_seed("labels"),
        config=sim_params(),
    log:
        "<results>/logs/label/{object}_{chunk}.log",
    benchmark:
        "<results>/benchmarks/label/{object}_{chunk}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy label {input.object:q} {input.hypotheses:q} {output:q} "
        "--chunk {wildcards.chunk:q} --chunks {params.chunks:q} --seed {params.seed:q} "
        "--params {params.config:q} --progress > {log:q} 2>&1"


rule labels:
    input:
        label_chunks,
    output:
        "<results>/{object}/labels.parquet",
    log:
        "<results>/logs/labels/{object}.log",
    benchmark:
        "<results>/benchmarks/labels/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy merge {output:q} {input:q} > {log:q} 2>&1"


rule outcomes:
    input:
        object=rules.object.output.json,
        descriptors=rules.descriptors.output,
        hypotheses=rules.hypotheses.output,
        labels=rules.labels.output,
    output:
        figure=report("<results>/{object}/outcomes.png", caption="../report/outcomes.rst",
                      category=report_category("Hypotheses"), subcategory="{object}"),
        recording="<results>/{object}/outcomes.rrd",
    log:
        "<results>/logs/outcomes/{object}.log",
    benchmark:
        "<results>/benchmarks/outcomes/{object}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy outcomes {input.object:q} {input.descriptors:q} "
        "{input.hypotheses:q} {input.labels:q} --figure {output.figure:q} "
        "--recording {output.recording:q} > {log:q} 2>&1"


rule dataset:
    input:
        rules.labels.output,
    output:
        "<results>/{object}/dataset.json",
    params:
        per_class=config["dataset"]["per_class"],
        unlabeled=config["dataset"]["unlabeled"],
        record=config["recordings"],
        seed=stage_seed("dataset"),
    log:
        "<results>/logs/dataset/{object}.log",
    benchmark:
        "<results>/benchmarks/dataset/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy dataset {input:q} {output:q} --per-class {params.per_class:q} "
        "--unlabeled {params.unlabeled:q} --seed {params.seed:q} --record {params.record:q} "
        "> {log:q} 2>&1"


rule recordings:
    input:
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
        dataset=rules.dataset.output,
        hand=HAND_FILES,
    output:
        directory("<results>/{object}/recordings"),
    params:
        seed=stage_seed("labels"),
        config=sim_params(),
    log:
        "<results>/logs/recordings/{object}.log",
    benchmark:
        "<results>/benchmarks/recordings/{object}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy record {input.object:q} {input.hypotheses:q} {output:q} "
        "--ids {input.dataset:q} --seed {params.seed:q} --params {params.config:q} --progress "
        "> {log:q} 2>&1"


# Beyond the paper: robust labels (labels.robust), the labeled grasps and a fixed sample of
# the test hypotheses each executed many times under simulation.noise, with the label
# stage's seed (so that zero noise repeats the nominal labels).
rule robust_labels:
    input:
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
        dataset=rules.dataset.output,
        hand=HAND_FILES,
    output:
        "<results>/{object}/robust_labels.parquet",
    params:
        trials=lambda w: config["labels"]["robust"]["trials"],
        test_subset=lambda w: config["labels"]["robust"]["test_subset"],
        seed=stage_seed("labels"),
        config=sim_params(),
        scale=1,
    log:
        "<results>/logs/robust_labels/{object}.log",
    benchmark:
        "<results>/benchmarks/robust_labels/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1500,
        runtime=120,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy robust-labels {input.object:q} {input.hypotheses:q} "
        "{input.dataset:q} {output:q} --trials {params.trials:q} "
        "--test-subset {params.test_subset:q} --noise-scale {params.scale:q} "
        "--seed {params.seed:q} --params {params.config:q} --progress > {log:q} 2>&1"


# The label-stability sweep: the labeled grasps again under simulation.noise scaled by each
# of labels.robust.noise_scales (the main robust labels are scale 1; scale 0 is the check
# that an exact execution repeats the label).
use rule robust_labels as robust_labels_scaled with:
    output:
        "<results>/{object}/robust_labels_x{scale}.parquet",
    params:
        # at zero noise every execution is the nominal one: once shows it repeats the label
        trials=lambda w: 1 if float(w.scale) == 0 else config["labels"]["robust"]["trials"],
        test_subset=0,
        seed=stage_seed("labels"),
        config=sim_params(),
        scale=lambda w: w.scale,
    log:
        "<results>/logs/robust_labels/{object}_x{scale}.log",
    benchmark:
        "<results>/benchmarks/robust_labels/{object}_x{scale}.tsv"


localrules:
    label_stability,
    grasp_quality,


rule label_stability:
    input:
        labels=expand("<results>/{object}/labels.parquet", object=OFFLINE),
        robust=lambda w: robust_tables(),
    output:
        report("<results>/label_stability.csv", caption="../report/label_stability.rst",
               category=report_category("Labels")),
    log:
        "<results>/logs/label_stability.log",
    benchmark:
        "<results>/benchmarks/label_stability.tsv"
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy label-stability {output:q} {input.labels:q} --robust {input.robust:q} "
        "> {log:q} 2>&1"


# Beyond the paper: the analytic cross-check, the Ferrari-Canny quality of every nominal
# grasp (the labels' ferrari_canny column) against its simulated outcome, per object.
rule grasp_quality:
    input:
        labels=expand("<results>/{object}/labels.parquet", object=LEARNED),
        datasets=expand("<results>/{object}/dataset.json", object=LEARNED),
    output:
        table=report("<results>/grasp_quality.csv", caption="../report/grasp_quality.rst",
                     category=report_category("Labels")),
        disagreements="<results>/grasp_quality_disagreements.csv",
        figure=report("<results>/figures/grasp_quality.png", caption="../report/grasp_quality.rst",
                      category=report_category("Labels")),
    log:
        "<results>/logs/grasp_quality.log",
    benchmark:
        "<results>/benchmarks/grasp_quality.tsv"
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy grasp-quality {output.table:q} {output.disagreements:q} {input.labels:q} "
        "--datasets {input.datasets:q} --figure {output.figure:q} > {log:q} 2>&1"
