# graspstudy: the study as a Snakemake workflow. Stages live in workflow/rules/*.smk.
from snakemake.utils import min_version

from graspstudy.study.config import checked_config_or_stop

min_version("9.0")


# `--configfile FILE` replaces config.yaml rather than extending it.
if not config:

    configfile: f"{workflow.basedir}/config.yaml"


SCHEMA = f"{workflow.basedir}/workflow/schemas/config.schema.yaml"
# one line naming the first problem, before any job; then every default filled in
config.update(checked_config_or_stop(config, SCHEMA))


include: "workflow/rules/common.smk"
include: "workflow/rules/objects.smk"
include: "workflow/rules/labels.smk"
include: "workflow/rules/study.smk"
include: "workflow/rules/replicates.smk"


rule all:
    input:
        all_targets(),
