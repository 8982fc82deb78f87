# Objects, ECV-like descriptors and grasp hypotheses (Sec. II).


rule object:
    output:
        json="results/{object}/object.json",
        mesh="results/{object}/object.glb",
        parts=directory("results/{object}/parts"),
    params:
        spec=object_spec,
    log:
        "results/logs/object/{object}.log",
    benchmark:
        "results/benchmarks/object/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy object {wildcards.object} results/{wildcards.object} "
        "--spec '{params.spec}' > {log} 2>&1"


rule descriptors:
    input:
        rules.object.output.json,
    output:
        "results/{object}/descriptors.parquet",
    params:
        seed=stage_seed("descriptors"),
        config=stage_params("descriptors"),
    log:
        "results/logs/descriptors/{object}.log",
    benchmark:
        "results/benchmarks/descriptors/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy descriptors results/{wildcards.object} {output} --seed {params.seed} "
        "--params '{params.config}' > {log} 2>&1"


rule hypotheses:
    input:
        object=rules.object.output.json,
        descriptors=rules.descriptors.output,
    output:
        "results/{object}/hypotheses.parquet",
    params:
        seed=stage_seed("hypotheses"),
        n=config["hypotheses"]["count"],
        config=stage_params("hypotheses", exclude=("count",)),
    log:
        "results/logs/hypotheses/{object}.log",
    benchmark:
        "results/benchmarks/hypotheses/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy hypotheses results/{wildcards.object} {input.descriptors} {output} "
        "--count {params.n} --seed {params.seed} --params '{params.config}' > {log} 2>&1"


rule hypotheses_overview:
    input:
        object=rules.object.output.json,
        descriptors=rules.descriptors.output,
        hypotheses=rules.hypotheses.output,
    output:
        figure=report("results/{object}/hypotheses.png", caption="../report/hypotheses.rst",
                      category="Hypotheses", subcategory="{object}"),
        recording="results/{object}/hypotheses.rrd",
    log:
        "results/logs/hypotheses_overview/{object}.log",
    benchmark:
        "results/benchmarks/hypotheses_overview/{object}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy overview results/{wildcards.object} {input.descriptors} {input.hypotheses} "
        "--figure {output.figure} --recording {output.recording} > {log} 2>&1"
