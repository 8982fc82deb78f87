# The figures: the paper's Fig. 3-7, the kernels, readings, objects, soft labels, the
# unlabeled-set sizes, and the learned affordance.


# Merges, tables and figures take a second or two each: on a cluster they run in the
# Snakemake process itself, not as jobs of their own (a SLURM job costs more to start).
localrules:
    unlabeled_size,
    paper_figures,
    kernel_figure,
    readings_figure,
    objects_figure,
    soft_label_figures,


rule paper_figures:
    input:
        rules.aggregate.output.statistics,
    output:
        **paper_figure_files(),
    params:
        figures=lambda w, output: os.path.dirname(output.pdfs[0]),
    log:
        "<results>/logs/paper_figures.log",
    benchmark:
        "<results>/benchmarks/paper_figures.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} {params.figures:q} > {log:q} 2>&1"


rule kernel_figure:
    input:
        rules.aggregate.output.statistics,
    output:
        **figure_files("{object}_kernels", "../report/kernels.rst", report_category("Kernels"), object=OFFLINE),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/kernel_figure.log",
    benchmark:
        "<results>/benchmarks/kernel_figure.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} {params.figures:q} --kernels > {log:q} 2>&1"


rule readings_figure:
    input:
        rules.aggregate.output.statistics,
    output:
        **figure_files("{object}_readings", "../report/readings.rst", report_category("Curves"), object=OFFLINE),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/readings_figure.log",
    benchmark:
        "<results>/benchmarks/readings_figure.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} {params.figures:q} --readings > {log:q} 2>&1"


rule objects_figure:
    input:
        rules.aggregate.output.statistics,
    output:
        **figure_files("objects", "../report/objects.rst", report_category("Objects")),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/objects_figure.log",
    benchmark:
        "<results>/benchmarks/objects_figure.tsv"
    threads: 1
    resources:
        mem_mb=2000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy figures {input:q} {params.figures:q} --objects > {log:q} 2>&1"


rule soft_label_figures:
    input:
        statistics="<results>/curve_statistics.parquet",
        tables=expand("<results>/{object}/soft_labels.parquet", object=OFFLINE),
    output:
        table=report("<results>/soft_labels.csv", caption="../report/soft_labels.rst",
                     category=report_category("Soft labels")),
        **figure_files("{object}_soft_labels", "../report/soft_labels.rst", report_category("Soft labels"), object=OFFLINE),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/soft_label_figures.log",
    benchmark:
        "<results>/benchmarks/soft_label_figures.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy soft-label-figures {output.table:q} {input.statistics:q} {params.figures:q} "
        "{input.tables:q} > {log:q} 2>&1"


rule unlabeled_size:
    input:
        unlabeled_size_curves(),
    output:
        table=report("<results>/unlabeled_size.csv", caption="../report/unlabeled_size.rst",
                     category=report_category("Unlabeled data")),
        paired="<results>/unlabeled_size_paired.csv",
        **figure_files("{object}_unlabeled_size", "../report/unlabeled_size.rst", report_category("Unlabeled data"), object=OFFLINE),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/unlabeled_size.log",
    benchmark:
        "<results>/benchmarks/unlabeled_size.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy unlabeled-size {output.table:q} {params.figures:q} {input:q} > {log:q} 2>&1"


rule affordance:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
        selection="<results>/{object}/selection/ssklr.json",
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
    output:
        figure=report("<results>/{object}/affordance.png", caption="../report/affordance.rst",
                      category=report_category("Affordance"), subcategory="{object}"),
        recording="<results>/{object}/affordance.rrd",
    log:
        "<results>/logs/affordance/{object}.log",
    benchmark:
        "<results>/benchmarks/affordance/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=10,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy affordance {input.gram:q} {input.dataset:q} {input.labels:q} {input.selection:q} "
        "{input.object:q} {input.hypotheses:q} --figure {output.figure:q} "
        "--recording {output.recording:q} > {log:q} 2>&1"
