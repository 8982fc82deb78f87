# Helpers shared by the rules: config checks beyond the schema, seeds and the targets.
import json

from graspstudy.seeds import derive_seed

OBJECTS = list(config["objects"])

wildcard_constraints:
    object="|".join(OBJECTS),


def object_spec(wildcards):
    """The object's config entry as JSON for `graspstudy object --spec`."""
    return json.dumps(config["objects"][wildcards.object] or {})


def stage_seed(stage):
    return lambda wildcards: derive_seed(config["seed"], wildcards.object, stage)


def stage_params(section, exclude=()):
    """A config section as JSON for a stage's --params, without the keys given elsewhere."""
    return json.dumps({k: v for k, v in config.get(section, {}).items() if k not in exclude})


def label_chunks(wildcards):
    return expand("results/{object}/labels/chunk_{chunk}.parquet", object=wildcards.object,
                  chunk=range(config["labels"]["chunks"]))


def all_targets():
    """Every final output of the study for the configured objects."""
    return expand(["results/{object}/hypotheses.png", "results/{object}/outcomes.png",
                   "results/{object}/recordings"], object=OBJECTS)
