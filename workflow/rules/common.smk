# Helpers shared by the rules: config checks beyond the schema, seeds and the targets.
import json

from graspstudy.figures import PAPER_FIGURES
from graspstudy.seeds import derive_seed

OBJECTS = list(config["objects"])

wildcard_constraints:
    object="|".join(OBJECTS),
    model="klr|ssklr|selftraining",
    strategy="random|uncertainty",
    chunk=r"\d+",
    part=r"\d+",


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


STUDY = config["study"]
ONPOLICY = config["onpolicy"]
OFFLINE = STUDY["offline"]
PAPER_FIGURE_NAMES = list(PAPER_FIGURES)


def protocol_args():
    return (f"--folds {STUDY['folds']} --train-sets {STUDY['train_sets']} "
            f"--initial {STUDY['initial']}")


def n_realizations():
    return STUDY["folds"] * STUDY["train_sets"]


def curve_parts(wildcards):
    parts = range(-(-n_realizations() // STUDY["chunk"]))
    return expand("results/{object}/curves/parts/{model}_{strategy}_{part}.parquet",
                  object=wildcards.object, model=wildcards.model,
                  strategy=wildcards.strategy, part=parts)


def study_curves():
    return expand("results/{object}/curves/{model}_{strategy}.parquet", object=OFFLINE,
                  model=STUDY["models"], strategy=STUDY["strategies"])


def all_targets():
    """Every output of the study, intermediates included: deleting any of them reruns it
    and, through its newer timestamp, only what depends on it."""
    per_object = expand(["results/{object}/hypotheses.png", "results/{object}/outcomes.png",
                         "results/{object}/recordings", "results/{object}/labels.parquet",
                         "results/{object}/dataset.json"], object=OBJECTS)
    affordance = expand(["results/{object}/affordance.png"], object=OFFLINE) \
        if "ssklr" in STUDY["models"] else []
    offline = affordance + expand(["results/{object}/gram.npz",
                                   "results/{object}/selection/{model}.json",
                                   "results/{object}/selection/{model}_nested.json"],
                                  object=OFFLINE, model=STUDY["models"])
    onpolicy = expand("results/{object}/onpolicy.json", object=ONPOLICY["objects"])
    onpolicy += expand("results/{object}/solver_check.csv", object=OFFLINE)
    summary = ["results/summary.csv", *rules.paper_figures.output] if OFFLINE else []
    return per_object + offline + onpolicy + study_curves() + summary
