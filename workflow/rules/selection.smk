# Model selection (Sec. V-A): the paper's grid at the initial step, and the nested one.


rule select:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
    output:
        "<results>/{object}/selection/{model}.json",
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
        score=STUDY["selection_score"],
    log:
        "<results>/logs/select/{object}_{model}.log",
    benchmark:
        "<results>/benchmarks/select/{object}_{model}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy select {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} "
        "--model {wildcards.model:q} --seed {params.seed:q} --score {params.score:q} "
        "{params.protocol:q} > {log:q} 2>&1"


rule select_nested:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        labels=rules.labels.output,
    output:
        "<results>/{object}/selection/{model}_nested.json",
    params:
        protocol=protocol_args(),
        seed=stage_seed("protocol"),
        score=STUDY["selection_score"],
    log:
        "<results>/logs/select_nested/{object}_{model}.log",
    benchmark:
        "<results>/benchmarks/select_nested/{object}_{model}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=120,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy select {input.gram:q} {input.dataset:q} {input.labels:q} {output:q} --nested "
        "--model {wildcards.model:q} --seed {params.seed:q} --score {params.score:q} "
        "{params.protocol:q} > {log:q} 2>&1"
