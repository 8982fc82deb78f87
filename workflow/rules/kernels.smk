# The projected joint-kernel Gram of each offline object, the chordal kernel of the
# comparison, and one table of their spectra.


# Merges, tables and figures take a second or two each: on a cluster they run in the
# Snakemake process itself, not as jobs of their own (a SLURM job costs more to start).
localrules:
    spectra,


rule gram:
    input:
        rules.hypotheses.output,
    output:
        gram="<results>/{object}/gram.npz",
        summary="<results>/{object}/gram.json",
    params:
        rotation="geodesic",
        extra=[],
    log:
        "<results>/logs/gram/{object}.log",
    benchmark:
        "<results>/benchmarks/gram/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(4),
        runtime=30,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy gram {input:q} {output.gram:q} --summary {output.summary:q} "
        "--rotation {params.rotation:q} {params.extra:q} > {log:q} 2>&1"


# The kernel comparison: the positive semidefinite chordal kernel in place of the paper's
# geodesic one, with the hyperparameters selected for the geodesic kernel (only the kernel
# differs between the two sets of curves).
use rule gram as gram_chordal with:
    output:
        gram="<results>/{object}/gram_chordal.npz",
        summary="<results>/{object}/gram_chordal.json",
    params:
        rotation="chordal",
        extra=[],
    log:
        "<results>/logs/gram/{object}_chordal.log",
    benchmark:
        "<results>/benchmarks/gram/{object}_chordal.tsv"


rule spectra:
    input:
        gram_summaries(),
    output:
        report("<results>/kernels.csv", caption="../report/spectra.rst", category=report_category("Kernels")),
    log:
        "<results>/logs/spectra.log",
    benchmark:
        "<results>/benchmarks/spectra.tsv"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy spectra {output:q} {input:q} > {log:q} 2>&1"
