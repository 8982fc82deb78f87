# Helpers shared by the rules: wildcard constraints, stage seeds and parameters, targets.
# (The config is checked and completed in the Snakefile, by graspstudy.study.config.)
import json
import os
import shlex
from types import SimpleNamespace

from graspstudy.base.names import PAPER_FIGURES
from graspstudy.learn.models import MODELS
from graspstudy.learn.query import strategy_pattern
from graspstudy.base.seeds import derive_seed
from graspstudy.sim.hand import hand_of
from graspstudy.study.config import grasp_file_of, job_memory_mb
from graspstudy.study.dataset import realization_jobs
from graspstudy.study.plan import StudyPlan, report_category

OBJECTS = list(config["objects"])

wildcard_constraints:
    object="|".join(OBJECTS),
    replicate=r"[1-9]\d*",
    model="|".join(sorted(MODELS, key=len, reverse=True)),
    strategy=strategy_pattern(),
    chunk=r"\d+",
    part=r"\d+",
    size=r"\d+",
    noise=r"\d+",
    variant="success_flips|failure_flips|class_flips|prior_corrected",
    scale=r"\d+(\.\d+)?",


def object_spec(wildcards):
    """The object's config entry as JSON for `graspstudy object --spec`."""
    return json.dumps(config["objects"][wildcards.object] or {}, sort_keys=True)


def stage_seed(stage):
    return lambda wildcards: derive_seed(config["seed"], wildcards.object, stage)


def stage_params(section, exclude=()):
    """A config section as JSON for a stage's --params, without the keys given elsewhere;
    keys sorted, so that the order a config file lists them in does not rerun the stage."""
    return json.dumps({k: v for k, v in config.get(section, {}).items() if k not in exclude},
                      sort_keys=True)


def sim_params(exclude=()):
    """The simulation section and the hand block (graspstudy.sim.hand) as a simulating
    stage's --params JSON, without the keys given elsewhere; keys sorted."""
    section = {k: v for k, v in config.get("simulation", {}).items() if k not in exclude}
    if config.get("hand"):
        section["hand"] = config["hand"]
    return json.dumps(section, sort_keys=True)


# every file the hand is read from (its description, URDF and meshes): an input of every
# simulating rule, so that an edited hand relabels
HAND_FILES = [str(path) for path in hand_of(config.get("hand")).files]


def grasp_file(name):
    """Object ``name``'s file of hypotheses (hypotheses.file, {object} its name), or None."""
    return grasp_file_of(config, name)


def label_chunks(wildcards):
    return expand("<results>/{object}/labels/chunk_{chunk}.parquet", object=wildcards.object,
                  chunk=range(config["labels"]["chunks"]))


def gram_memory(copies):
    """mem_mb of a job holding ``copies`` of an object's Gram (graspstudy.study.config)."""
    return job_memory_mb(config, copies)


def figure_folder(wildcards, output):
    """Where a figure rule writes (its PNGs' folder)."""
    return os.path.dirname(output.figures[0])


def figure_files(name, caption, category, **wildcards):
    """A rule's figures ``<results>/figures/{name}`` (expanded over ``wildcards``): the PNGs
    in the report, the PDFs beside them."""
    pattern = f"<results>/figures/{name}"
    return {
        "figures": report(expand(f"{pattern}.png", **wildcards), caption=caption,
                          category=category),
        "pdfs": expand(f"{pattern}.pdf", **wildcards),
    }


STUDY = config["study"]
ONPOLICY = config["onpolicy"]
COLD_START = config["cold_start"]
OFFLINE = STUDY["offline"]

# which model runs which strategy, the curve files, the family jobs: graspstudy.study.plan
PLAN = StudyPlan(config)
model_strategies = PLAN.model_strategies
family_strategies = PLAN.family_strategies
study_curves = PLAN.study_curves
curve_families = PLAN.curve_families
# the path lists the rules read
stopping_curves = PLAN.stopping_curves
robust_tables = PLAN.robust_tables
wide_selections = PLAN.wide_selections
wide_curves = PLAN.wide_curves
unlabeled_size_curves = PLAN.unlabeled_size_curves
gram_summaries = PLAN.gram_summaries
replicate_curves = PLAN.replicate_curves
engine_label_tables = PLAN.engine_label_tables
PAPER_FIGURE_NAMES = list(PAPER_FIGURES)


def paper_figure_files():
    """The paper's Fig. 3-7 of every offline object: each figure in the report under its own
    caption (``workflow/report/fig3_error_random.rst``, ...) and label, the PDFs beside."""
    pattern = "<results>/figures/{object}_%s"
    files = {
        name: report(expand(f"{pattern % name}.png", object=OFFLINE),
                     caption=f"../report/{name}.rst", category=report_category("Curves"),
                     labels={"figure": PAPER_FIGURES[name][2]})
        for name in PAPER_FIGURE_NAMES
    }
    files["pdfs"] = expand("<results>/figures/{object}_{figure}.pdf", object=OFFLINE,
                           figure=PAPER_FIGURE_NAMES)
    return files


def protocol_args():
    """The protocol's options, one list element per word (quoted one by one in shell)."""
    return ["--folds", STUDY["folds"], "--train-sets", STUDY["train_sets"], "--initial",
            STUDY["initial"]]


def n_realizations():
    return STUDY["folds"] * STUDY["train_sets"]


# How many jobs a curve's realizations are cut into. With one (study.realizations_per_job at
# least the realizations, the default), the job writes the curve itself: no merge job.
CURVE_JOBS = realization_jobs(n_realizations(), STUDY["realizations_per_job"])


def curve_job(part, whole=False):
    """A curve job's file from its ``part`` pattern (with ``{part}``): that pattern where a
    curve's realizations are cut into several jobs; else part 0's name, or with ``whole``
    the curve itself (``parts/`` and ``_{part}`` dropped: the merged curve's path)."""
    if CURVE_JOBS > 1:
        return part
    if not whole:
        return part.replace("{part}", "0")
    folder, _, name = part.rpartition("parts/")
    return folder + name.replace("_{part}", "")


def curve_parts(suffix="", infix=False):
    """The realization chunks of one curve (``suffix``: "_chordal" for the kernel comparison;
    ``infix``: it goes between model and strategy, as "_noise10" of the ablation)."""
    pattern = ("<results>/{object}/curves/parts/{model}{suffix}_{strategy}_{part}.parquet"
               if infix else
               "<results>/{object}/curves/parts/{model}_{strategy}{suffix}_{part}.parquet")
    def parts(wildcards):
        return expand(pattern, object=wildcards.object, model=wildcards.model,
                      strategy=wildcards.strategy, suffix=suffix,
                      part=range(CURVE_JOBS))
    return parts


def checkpoints_only(wildcards):
    """--checkpoints-only for random sampling: its queries do not need the model between
    the checkpoints (0, 10, 25, 50 added), so the secondary curves evaluate only those."""
    return ["--checkpoints-only"] if wildcards.strategy == "random" else []


def main_curve_options(wildcards):
    """The main curves' options: study.random_at_checkpoints evaluates those models'
    random-sampling curves at the checkpoints only; the density strategy's beta."""
    if wildcards.strategy == "density":
        return ["--beta", STUDY["density_beta"]]
    if wildcards.model in STUDY["random_at_checkpoints"]:
        return checkpoints_only(wildcards)
    return []


def main_curve_options_and_predictions(wildcards, output):
    """The main curves' options, and where their test predictions go (the calibration's)."""
    return main_curve_options(wildcards) + ["--predictions", output.predictions]


def curve_params(extra=main_curve_options, seed=None):
    """The params of a curve job: the protocol, the samples added, the seed (default the
    protocol stage's), the realizations per job and this job's part, the solver and
    ``extra`` options."""
    return {
        "protocol": protocol_args(),
        "added": STUDY["added"],
        "seed": seed or stage_seed("protocol"),
        "per_job": STUDY["realizations_per_job"],
        "part": lambda w: w.part if CURVE_JOBS > 1 else 0,
        "extra": extra,
        "solver": STUDY["solver"],
    }


# models whose curves are also run with the chordal kernel (the kernel comparison), with
# random sampling: its queries do not depend on the kernel, so the kernel is the only
# difference (uncertainty sampling would query other grasps with the other kernel)
KERNEL_MODELS = PLAN.kernel_models
# the soft-label ablation's noise rates (percent) and variants (one anchored class flipped,
# or the class prior corrected); their curves use random sampling
SOFT_LABEL_NOISE = PLAN.soft_label_noise
SOFT_LABEL_VARIANTS = PLAN.soft_label_variants


def family_commands(strategies, model=None, seed=None, predictions=True):
    """`graspstudy batch`'s argument lists for one family of curves: ``model``'s (default the
    rule's ``{model}``) with these ``strategies``, one curve job's command each, as
    `curves_part` runs it (its `curve_params`, ``seed`` the protocol stage's by default), with
    the test predictions of the main curves: one process, one start, for the family."""
    p = curve_params(seed=seed)

    def commands(wildcards, input, output):
        argv = []
        for k, strategy in enumerate(strategies):
            w = SimpleNamespace(**{**dict(wildcards.items()), "model": model or wildcards.model,
                                   "strategy": strategy})
            written = ["--predictions", output.predictions[k]] if predictions else []
            argv.append(["curves", input.gram, input.dataset, input.labels, input.selection,
                         output.curves[k], "--model", w.model, "--strategy", strategy,
                         "--part", 0, "--per-job", p["per_job"], "--added", p["added"],
                         "--seed", p["seed"](w), *p["protocol"], *main_curve_options(w),
                         *written, "--solver", p["solver"], "--progress"])
        return json.dumps([[str(word) for word in words] for words in argv])
    return commands


# robust labels (labels.robust): the offline objects' labeled and test grasps at the noise
# of simulation.noise, and their labeled grasps at each scale of the sweep
ROBUST = PLAN.robust


def curve_predictions(wildcards):
    """The test predictions of an object's main curves (every model and strategy)."""
    return [f"<results>/{wildcards.object}/curves/parts/{m}_{s}_{part}_test.parquet"
            for m, s in model_strategies()
            for part in range(CURVE_JOBS)]


# models with the honest nested selection beside the paper's
NESTED_MODELS = PLAN.nested_models


# the wider grid (workflow/rules/wide_grid.smk): its models, its bandwidth multipliers (as
# the Gram files name them: 0.5, 1, 2) and each model's axes
WIDE = STUDY["wide_grid"]
WIDE_MODELS = PLAN.wide_models
WIDE_SCALES = PLAN.wide_scales


def scaled_gram(obj, scale):
    """The Gram at a bandwidth multiplier: the study's own at 1."""
    return (f"<results>/{obj}/gram.npz" if float(scale) == 1
            else f"<results>/{obj}/gram_x{float(scale):g}.npz")


def wide_axes(model):
    """A model's wider-grid axes as JSON for `graspstudy select --wide`."""
    return json.dumps(WIDE[model], sort_keys=True)


def wide_choice_gram(wildcards):
    """The Gram of the bandwidth multiplier the wider grid chose for the model (known once
    its select_wide checkpoint has run)."""
    path = checkpoints.select_wide.get(object=wildcards.object, model=wildcards.model).output[0]
    with open(path) as handle:
        scale = json.load(handle)["wide"]["bandwidth_scale"]
    return scaled_gram(wildcards.object, scale)


# the wider grid taken apart over replicates (workflow/rules/wide_replicated.smk): each arm's
# model, kernel, bandwidth multipliers and axes
ARMS = PLAN.wide_arms
ARM_AXES = ("epsilon", "n_neighbors", "unlabeled_weight")


def arm_gram(wildcards):
    """The Gram of an arm at a bandwidth multiplier: the joint kernel's, or its two-hop."""
    if ARMS[wildcards.arm].get("kernel", "joint") == "two_hop":
        return f"<results>/{wildcards.object}/gram_twohop_x{float(wildcards.scale):g}.npz"
    return scaled_gram(wildcards.object, wildcards.scale)


def arm_dataset(wildcards):
    """Replicate 0 is the main study's dataset; replicate k its own draw."""
    if int(wildcards.rep) == 0:
        return f"<results>/{wildcards.object}/dataset.json"
    return f"<results>/{wildcards.object}/replicates/{wildcards.rep}/dataset.json"


def arm_seed(wildcards):
    """The protocol seed of the replicate: the main study's in replicate 0."""
    if int(wildcards.rep) == 0:
        return derive_seed(config["seed"], wildcards.object, "protocol")
    return derive_seed(config["seed"], wildcards.object, "protocol", "replicate",
                       int(wildcards.rep))


def arm_axes(wildcards):
    """The arm's grid axes as JSON for `graspstudy select --wide`."""
    return json.dumps({k: v for k, v in ARMS[wildcards.arm].items() if k in ARM_AXES},
                      sort_keys=True)


# smaller unlabeled sets for SSKLR (the study's full set is the main curves)
UNLABELED_SIZES = PLAN.unlabeled_sizes


def all_targets():
    """Every output of the study (graspstudy.study.plan's targets), ``rule:NAME`` expanded
    to the outputs of the rule NAME."""
    return [path for target in PLAN.targets()
            for path in (getattr(rules, target[5:]).output if target.startswith("rule:")
                         else [target])]


# Beyond the paper: independent replicates of the offline study (workflow/rules/replicates.smk)
REPLICATES = PLAN.replicates
REPLICATE_MODELS = PLAN.replicate_models


def replicate_seed(stage):
    """The stage's seed in replicate k (replicate 0, the main study, uses stage_seed)."""
    return lambda w: derive_seed(config["seed"], w.object, stage, "replicate", int(w.replicate))


def replicate_curve_parts(wildcards):
    return expand(
        "<results>/{object}/replicates/{replicate}/curves/parts/{model}_{strategy}_{part}.parquet",
        object=wildcards.object, replicate=wildcards.replicate, model=wildcards.model,
        strategy=wildcards.strategy,
        part=range(CURVE_JOBS))


# the comparison across objects (workflow/rules/replicates.smk): its objects and their groups
ACROSS = STUDY["across_objects"]


# the objects with a dataset (and its recordings and closure table): every object, but in a
# survey (learnability.survey) only those something learns on
LEARNED = PLAN.learned
ACROSS_SUMMARY = PLAN.across_summary


def object_group(spec):
    """An object's group: its source (pybullet_random), a user mesh, or the library."""
    spec = spec or {}
    return spec.get("source") or ("user mesh" if "mesh" in spec else "library")


def object_groups(objects=None):
    """Each compared object's group (of ``objects``, study.across_objects by default) as
    JSON."""
    objects = ACROSS if objects is None else objects
    return json.dumps({o: object_group(config["objects"][o]) for o in objects}, sort_keys=True)
