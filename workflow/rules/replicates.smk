# Beyond the paper: independent replicates of the offline study. Replicate 0 is the main
# study; replicate k >= 1 draws its own labeled, unlabeled and test sets (the dataset rule
# with its own seed), folds and initial sets (the protocol seed), selects its own
# hyperparameters and runs the curves of study.replicate_models. The headline comparisons
# are then paired over replicates, the independent unit.

localrules:
    replicates,
    claims_replicates,
    objects_summary,

use rule dataset as dataset_replicate with:
    output:
        "<results>/{object}/replicates/{replicate}/dataset.json",
    params:
        per_class=config["dataset"]["per_class"],
        unlabeled=config["dataset"]["unlabeled"],
        record="none",  # the main study's labeled grasps are the recorded ones
        seed=replicate_seed("dataset"),
    log:
        "<results>/logs/dataset/{object}_replicate{replicate}.log",
    benchmark:
        "<results>/benchmarks/dataset/{object}_replicate{replicate}.tsv"


use rule select as select_replicate with:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset_replicate.output,
        labels=rules.labels.output,
    output:
        "<results>/{object}/replicates/{replicate}/selection/{model}.json",
    params:
        protocol=protocol_args(),
        seed=replicate_seed("protocol"),
    log:
        "<results>/logs/select/{object}_{model}_replicate{replicate}.log",
    benchmark:
        "<results>/benchmarks/select/{object}_{model}_replicate{replicate}.tsv"


use rule curves_part as curves_part_replicate with:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset_replicate.output,
        labels=rules.labels.output,
        selection=rules.select_replicate.output,
    output:
        curves=curve_job(
            "<results>/{object}/replicates/{replicate}/curves/parts/{model}_{strategy}_{part}.parquet",
            whole=True),
    params:
        **curve_params(seed=replicate_seed("protocol")),
    log:
        curve_job("<results>/logs/curves/{object}_{model}_{strategy}_replicate{replicate}_{part}.log"),
    benchmark:
        curve_job("<results>/benchmarks/curves/{object}_{model}_{strategy}_replicate{replicate}_{part}.tsv")


# Where a curve is one job: one job per replicate and model for its curves (`graspstudy
# batch`, as the main curves' families).
rule curves_replicate_family:
    input:
        gram=rules.gram.output.gram,
        dataset=rules.dataset_replicate.output,
        labels=rules.labels.output,
        selection=rules.select_replicate.output,
    output:
        curves=[f"<results>/{{object}}/replicates/{{replicate}}/curves/{{model}}_{s}.parquet"
                for s in STUDY["strategies"]],
    wildcard_constraints:
        replicate=r"[1-9]\d*" if CURVE_JOBS == 1 else "(?!)",
    params:
        commands=family_commands(STUDY["strategies"], seed=replicate_seed("protocol"),
                                 predictions=False),
    log:
        "<results>/logs/curves/{object}_{model}_replicate{replicate}_family.log",
    benchmark:
        "<results>/benchmarks/curves/{object}_{model}_replicate{replicate}_family.tsv"
    threads: 1
    resources:
        mem_mb=gram_memory(2),
        runtime=60 * len(STUDY["strategies"]),
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy batch {params.commands:q} > {log:q} 2>&1"


ruleorder: curves_replicate_family > curves_part_replicate


if CURVE_JOBS > 1:

    localrules:
        curves_replicate,

    use rule curves as curves_replicate with:
        input:
            replicate_curve_parts,
        output:
            "<results>/{object}/replicates/{replicate}/curves/{model}_{strategy}.parquet",
        log:
            "<results>/logs/curves/{object}_{model}_{strategy}_replicate{replicate}.log",
        benchmark:
            "<results>/benchmarks/curves/{object}_{model}_{strategy}_replicate{replicate}.tsv"


rule replicates:
    input:
        replicate_curves(),
    output:
        table=report("<results>/replicates.csv", caption="../report/replicates.rst",
                     category=report_category("Replicates")),
        **figure_files("{object}_replicates", "../report/replicates.rst", report_category("Replicates"), object=OFFLINE),
    params:
        figures=figure_folder,
    log:
        "<results>/logs/replicates.log",
    benchmark:
        "<results>/benchmarks/replicates.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy replicates {output.table:q} {params.figures:q} {input:q} > {log:q} 2>&1"


# The paper's claims judged over the replicates, the independent unit (each replicate's
# realizations averaged into one value per replicate; graspstudy.analysis.claims).
use rule claims as claims_replicates with:
    input:
        curves=replicate_curves(),
        onpolicy=[],
        wide=[],
    output:
        table=report("<results>/claims_replicates.csv", caption="../report/claims.rst",
                     category=report_category("Replicates")),
        page="<results>/claims_replicates.md",
    params:
        extra=["--replicates"],
    log:
        "<results>/logs/claims_replicates.log",
    benchmark:
        "<results>/benchmarks/claims_replicates.tsv"


# Across objects: the headline comparisons per object over its replicates and pooled over the
# objects of study.across_objects by random effects (graspstudy.analysis.across_objects).
rule objects_summary:
    input:
        replicate_curves(ACROSS),
    output:
        table=report("<results>/objects.csv", caption="../report/objects_forest.rst",
                     category=report_category("Across objects")),
        replicates="<results>/objects_replicates.csv",
        **figure_files("objects_forest", "../report/objects_forest.rst", report_category("Across objects")),
    params:
        groups=object_groups(),
    log:
        "<results>/logs/objects_summary.log",
    benchmark:
        "<results>/benchmarks/objects_summary.tsv"
    threads: 1
    resources:
        mem_mb=1000,
        runtime=5,
    conda:
        "../envs/graspstudy.yaml"
    shell:
        "graspstudy objects-summary {output.table:q} {output.figures[0]:q} {input:q} "
        "--groups {params.groups:q} > {log:q} 2>&1"
