# Beyond the paper: the wider grid taken apart over replicates (study.wide_replicated). Each
# arm is a model on a kernel (the joint one, or its two-hop K K / n) with its own grid and
# bandwidth multipliers; in every replicate (0, the main dataset, to study.replicates - 1)
# each arm is chosen by nested selection at each multiplier, the multipliers merged fold by
# fold, and its honest scores at the initial labels compared with its baseline arms'.

localrules:
    select_arm,
    wide_replicated,


use rule gram as gram_two_hop with:
    output:
        gram="<results>/{object}/gram_twohop_x{scale}.npz",
        summary="<results>/{object}/gram_twohop_x{scale}.json",
    params:
        rotation="geodesic",
        extra=lambda w: ["--bandwidth-scale", w.scale, "--two-hop"],
    log:
        "<results>/logs/gram/{object}_twohop_x{scale}.log",
    benchmark:
        "<results>/benchmarks/gram/{object}_twohop_x{scale}.tsv"


rule select_arm_part:
    input:
        gram=arm_gram,
        dataset=arm_dataset,
        labels=rules.labels.output,
    output:
        "<results>/{object}/wide_replicated/{rep}/parts/{arm}_x{scale}.json",
    wildcard_constraints:
        rep=r"\d+",
        arm="|".join(ARMS) or "(?!)",
    params:
        protocol=lambda w: protocol_args() + ["--nested", "--wide", arm_axes(w),
                                              "--bandwidth-scale", w.scale],
        seed=arm_seed,
        model=lambda w: ARMS[w.arm]["model"],
    log:
        "<results>/logs/select_arm/{object}_{rep}_{arm}_x{scale}.log",
    benchmark:
        "<results>/benchmarks/select_arm/{object}_{rep}_{arm}_x{scale}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        # the paper's error, as the wider grid is chosen
        "graspstudy select {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} "
        "--model {params.model:q} --seed {params.seed:q} --score error "
        "{params.protocol:q} > {log:q} 2>&1"


rule select_arm:
    input:
        lambda w: expand("<results>/{object}/wide_replicated/{rep}/parts/{arm}_x{scale}.json",
                         object=w.object, rep=w.rep, arm=w.arm,
                         scale=[f"{float(s):g}" for s in ARMS[w.arm]["bandwidth_scale"]]),
    output:
        "<results>/{object}/wide_replicated/{rep}/{arm}.json",
    wildcard_constraints:
        rep=r"\d+",
        arm="|".join(ARMS) or "(?!)",
    log:
        "<results>/logs/select_arm/{object}_{rep}_{arm}.log",
    benchmark:
        "<results>/benchmarks/select_arm/{object}_{rep}_{arm}.tsv"
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy select-wide {output:q} {input:q} > {log:q} 2>&1"


rule wide_replicated:
    input:
        expand("<results>/{object}/wide_replicated/{rep}/{arm}.json", object=OFFLINE,
               rep=range(REPLICATES), arm=list(ARMS)),
    output:
        table="<results>/wide_replicated.csv",
        claims=report("<results>/claims_wide_replicated.csv",
                      caption="../report/wide_replicated.rst",
                      category=report_category("Selection")),
        markdown="<results>/claims_wide_replicated.md",
        **figure_files("{object}_wide_replicated", "../report/wide_replicated.rst",
                       report_category("Selection"), object=OFFLINE),
    params:
        figures=figure_folder,
        arms=json.dumps(ARMS, sort_keys=True),
        comparisons=json.dumps(STUDY["wide_replicated"]["comparisons"]),
    log:
        "<results>/logs/wide_replicated.log",
    benchmark:
        "<results>/benchmarks/wide_replicated.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy wide-replicated {output.table:q} {output.claims:q} {output.markdown:q} "
        "{params.figures:q} --arms {params.arms:q} --comparisons {params.comparisons:q} "
        "{input:q} > {log:q} 2>&1"
