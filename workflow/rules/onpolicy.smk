# The on-policy evaluation (Sec. V-C) with the simulator in the loop.


rule onpolicy:
    input:
        object=rules.object.output.json,
        hypotheses=rules.hypotheses.output,
        labels=rules.labels.output,
        gram=rules.gram.output.gram,
        dataset=rules.dataset.output,
        hand=HAND_FILES,
    output:
        table="<results>/{object}/onpolicy.csv",
        summary="<results>/{object}/onpolicy.json",
        figure=report("<results>/{object}/onpolicy_initial.png",
                      caption="../report/onpolicy.rst", category=report_category("On-policy"),
                      subcategory="{object}"),
        recordings=directory("<results>/{object}/onpolicy_recordings"),
    params:
        config=lambda w: json.dumps(ONPOLICY["params"], sort_keys=True),
        sim=sim_params(),
        seed=stage_seed("onpolicy"),
    log:
        "<results>/logs/onpolicy/{object}.log",
    benchmark:
        "<results>/benchmarks/onpolicy/{object}.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy onpolicy {input.object:q} {input.hypotheses:q} {input.labels:q} "
        "{input.gram:q} {input.dataset:q} {output.table:q} {output.summary:q} "
        "--figure {output.figure:q} --recordings {output.recordings:q} --params {params.config:q} "
        "--sim-params {params.sim:q} --seed {params.seed:q} > {log:q} 2>&1"
