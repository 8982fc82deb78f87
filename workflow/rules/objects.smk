# Objects, ECV-like descriptors and grasp hypotheses (Sec. II).


rule object:
    output:
        json="<results>/{object}/object.json",
        mesh="<results>/{object}/object.glb",
        parts=directory("<results>/{object}/parts"),
    params:
        folder=lambda w, output: os.path.dirname(output.json),
        spec=object_spec,
    log:
        "<results>/logs/object/{object}.log",
    benchmark:
        "<results>/benchmarks/object/{object}.tsv"
    threads: 1
    resources:
        # a user mesh may need a convex decomposition (CoACD, at most MAX_FACES faces)
        mem_mb=lambda w: 4000 if "mesh" in (config["objects"][w.object] or {}) else 1000,
        runtime=lambda w: 30 if "mesh" in (config["objects"][w.object] or {}) else 10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy object {wildcards.object:q} {params.folder:q} "
        "--spec {params.spec:q} > {log:q} 2>&1"


rule descriptors:
    input:
        rules.object.output.json,
    output:
        "<results>/{object}/descriptors.parquet",
    params:
        seed=stage_seed("descriptors"),
        config=stage_params("descriptors"),
    log:
        "<results>/logs/descriptors/{object}.log",
    benchmark:
        "<results>/benchmarks/descriptors/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy descriptors {input:q} {output:q} --seed {params.seed:q} "
        "--params {params.config:q} > {log:q} 2>&1"


rule hypotheses:
    input:
        object=rules.object.output.json,
        descriptors=rules.descriptors.output,
        file=lambda w: grasp_file(w.object) or [],
    output:
        "<results>/{object}/hypotheses.parquet",
    params:
        seed=stage_seed("hypotheses"),
        n=config["hypotheses"]["count"],
        config=stage_params("hypotheses", exclude=("count", "file")),
        file=lambda w, input: f"--file {shlex.quote(str(input.file))}" if input.file else "",
    log:
        "<results>/logs/hypotheses/{object}.log",
    benchmark:
        "<results>/benchmarks/hypotheses/{object}.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy hypotheses {input.object:q} {input.descriptors:q} {output:q} "
        "--count {params.n:q} --seed {params.seed:q} --params {params.config:q} {params.file} "
        "> {log:q} 2>&1"


rule hypotheses_overview:
    input:
        object=rules.object.output.json,
        descriptors=rules.descriptors.output,
        hypotheses=rules.hypotheses.output,
    output:
        figure=report("<results>/{object}/hypotheses.png", caption="../report/hypotheses.rst",
                      category=report_category("Hypotheses"), subcategory="{object}"),
        recording="<results>/{object}/hypotheses.rrd",
    log:
        "<results>/logs/hypotheses_overview/{object}.log",
    benchmark:
        "<results>/benchmarks/hypotheses_overview/{object}.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy overview {input.object:q} {input.descriptors:q} {input.hypotheses:q} "
        "--figure {output.figure:q} --recording {output.recording:q} > {log:q} 2>&1"


# Which objects the hypotheses and the hand can learn on (graspstudy.analysis.learnability).
rule learnability:
    input:
        objects=expand("<results>/{object}/object.json", object=OBJECTS),
        descriptors=expand("<results>/{object}/descriptors.parquet", object=OBJECTS),
        hypotheses=expand("<results>/{object}/hypotheses.parquet", object=OBJECTS),
        labels=expand("<results>/{object}/labels.parquet", object=OBJECTS),
    output:
        table=report("<results>/learnability.csv", caption="../report/learnability.rst",
                     category=report_category("Labels")),
        **figure_files("learnability", "../report/learnability.rst", report_category("Labels")),
    params:
        folders=lambda w, input: [os.path.dirname(p) for p in input.objects],
        per_class=config["dataset"]["per_class"],
        study=config["learnability"]["hypotheses"] or config["hypotheses"]["count"],
        groups=json.dumps({o: object_group(config["objects"][o]) for o in OBJECTS},
                          sort_keys=True),
    log:
        "<results>/logs/learnability.log",
    benchmark:
        "<results>/benchmarks/learnability.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy learnability {output.table:q} {output.figures[0]:q} {params.folders:q} "
        "--per-class {params.per_class:q} --study-hypotheses {params.study:q} "
        "--groups {params.groups:q} > {log:q} 2>&1"
