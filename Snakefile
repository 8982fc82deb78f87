# graspstudy: the study as a Snakemake workflow. Stages live in workflow/rules/*.smk.
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config.yaml"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/objects.smk"


rule all:
    input:
        all_targets(),
