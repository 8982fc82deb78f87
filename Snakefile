# graspstudy: the study as a Snakemake workflow. Stages live in workflow/rules/*.smk.
import os
import sys

from snakemake.utils import min_version

from graspstudy.base.io import lock_folder
from graspstudy.study.config import analyses_on, checked_config_or_stop
from snakemake.exceptions import WorkflowError

min_version("9.0")


# `--configfile FILE` replaces config.yaml rather than extending it.
if not config:

    configfile: f"{workflow.basedir}/config.yaml"


SCHEMA = f"{workflow.basedir}/workflow/schemas/config.schema.yaml"
# --resources mem_mb=N bounds what a job may ask for (else this machine's memory)
DECLARED = workflow.resource_settings.resources.get("mem_mb")
# one line naming the first problem, before any job; then every default filled in
config.update(
    checked_config_or_stop(config, SCHEMA, DECLARED.value if DECLARED is not None else None)
)


# one run at a time writes a results folder, whatever its working directory (Snakemake locks
# only that): the lock is held until this process ends; --nolock takes neither
onstart:
    print(analyses_on(config), file=sys.stderr)  # a config of one's own: what it turned on
    if workflow.execution_settings.lock:
        try:
            lock_folder(config["results"])
        except ValueError as error:
            raise WorkflowError(str(error)) from None


# the report opens on the headline written from the results (the findings rule), or on the
# study's questions where the run has none yet
FINDINGS = os.path.abspath(f"{config['results']}/findings.rst")


report: FINDINGS if os.path.exists(FINDINGS) else "workflow/report/workflow.rst"


# every output under the config's folder (`results`): the rules' paths start with <results>
pathvars:
    results=config["results"],


include: "workflow/rules/common.smk"
include: "workflow/rules/objects.smk"
include: "workflow/rules/labels.smk"
include: "workflow/rules/engines.smk"
include: "workflow/rules/kernels.smk"
include: "workflow/rules/selection.smk"
include: "workflow/rules/curves.smk"
include: "workflow/rules/analyses.smk"
include: "workflow/rules/wide_grid.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/onpolicy.smk"
include: "workflow/rules/replicates.smk"
include: "workflow/rules/wide_replicated.smk"
include: "workflow/rules/cold_start.smk"


rule all:
    input:
        all_targets(),
