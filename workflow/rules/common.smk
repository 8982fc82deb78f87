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


def engine_label_tables():
    return expand("<results>/{object}/engine_labels.parquet", object=config["engines"]["objects"])


def engine_targets():
    objects = config["engines"]["objects"]
    if not objects:
        return []
    return [*rules.engine_agreement.output, *engine_label_tables(),
            *expand("<results>/{object}/engine_replays", object=objects)]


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
OFFLINE = STUDY["offline"]

# which model runs which strategy, the curve files, the family jobs: graspstudy.study.plan
PLAN = StudyPlan(config)
model_strategies = PLAN.model_strategies
family_strategies = PLAN.family_strategies
study_curves = PLAN.study_curves
curve_families = PLAN.curve_families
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
# models beyond KLR and SSKLR whose readings of eq. (1) and (3) get their own figure
READING_MODELS = [m for m in STUDY["models"] if m in ("ssklr_consistent", "klr_sum", "ssklr_sum")]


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


def stopping_curves():
    """The main curves evaluated at every round (the stopping rule's)."""
    return [f"<results>/{o}/curves/{m}_{s}.parquet" for o in OFFLINE
            for m, s in model_strategies()
            if not (s == "random" and (MODELS[m].checkpoints_only
                                       or m in STUDY["random_at_checkpoints"]))]


# robust labels (labels.robust): the offline objects' labeled and test grasps at the noise
# of simulation.noise, and their labeled grasps at each scale of the sweep
ROBUST = config["labels"]["robust"]


NOISE_SCALES = (0, 0.5, 1, 2)  # the label-stability sweep's default


def robust_tables():
    scales = [s for s in ROBUST.get("noise_scales", NOISE_SCALES) if s != 1]
    return expand("<results>/{object}/robust_labels.parquet", object=OFFLINE) + \
        expand("<results>/{object}/robust_labels_x{scale}.parquet", object=OFFLINE, scale=scales)


def curve_predictions(wildcards):
    """The test predictions of an object's main curves (every model and strategy)."""
    return [f"<results>/{wildcards.object}/curves/parts/{m}_{s}_{part}_test.parquet"
            for m, s in model_strategies()
            for part in range(CURVE_JOBS)]


# models with the honest nested selection beside the paper's
NESTED_MODELS = [m for m in STUDY["models"] if m in STUDY["nested_selection"]]


# the wider grid (workflow/rules/wide_grid.smk): its models, its bandwidth multipliers (as
# the Gram files name them: 0.5, 1, 2) and each model's axes
WIDE = STUDY["wide_grid"]
WIDE_MODELS = [m for m in WIDE["models"] if m in STUDY["models"]] if OFFLINE else []
WIDE_SCALES = [f"{float(s):g}" for s in WIDE["bandwidth_scale"]]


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


def wide_selections():
    return expand("<results>/{object}/selection/{model}_wide.json", object=OFFLINE,
                  model=WIDE_MODELS)


def wide_curves():
    """The wider grid's curves: its models with the paper's strategies."""
    return expand("<results>/{object}/curves/{model}_wide_{strategy}.parquet", object=OFFLINE,
                  model=WIDE_MODELS, strategy=STUDY["strategies"])


# smaller unlabeled sets for SSKLR (the study's full set is the main curves)
UNLABELED_SIZES = STUDY.get("unlabeled_sizes", [])


def unlabeled_size_curves():
    """SSKLR's curves at each unlabeled-set size, the full size (the main curves) included."""
    return expand("<results>/{object}/curves/ssklr_{strategy}_u{size}.parquet", object=OFFLINE,
                  strategy=STUDY["strategies"], size=UNLABELED_SIZES) + \
        expand("<results>/{object}/curves/ssklr_{strategy}.parquet", object=OFFLINE,
               strategy=STUDY["strategies"])


def gram_summaries():
    """The Gram summaries the study computes: every offline and on-policy object's, and the
    chordal kernel's where it is compared."""
    grams = expand("<results>/{object}/gram.json", object=sorted(set(OFFLINE)
                                                                | set(ONPOLICY["objects"])))
    scaled = [s for s in WIDE_SCALES if float(s) != 1] if WIDE_MODELS else []
    return grams + (expand("<results>/{object}/gram_chordal.json", object=OFFLINE)
                    if KERNEL_MODELS else []) + \
        expand("<results>/{object}/gram_x{scale}.json", object=OFFLINE, scale=scaled)


def all_targets():
    """Every output of the study, intermediates included: deleting any of them reruns it
    and, through its newer timestamp, only what depends on it."""
    # the datasets (labeled, unlabeled and test sets), their recordings and closure of every
    # object something learns on; a survey labels only
    per_object = expand(["<results>/{object}/hypotheses.png", "<results>/{object}/outcomes.png",
                         "<results>/{object}/labels.parquet"], object=OBJECTS) + \
        expand(["<results>/{object}/dataset.json", "<results>/{object}/recordings"],
               object=LEARNED) + \
        (["<results>/grasp_quality.csv", "<results>/figures/grasp_quality.png"]
         if LEARNED and config.get("simulation", {}).get("ferrari_canny", True) else []) + \
        [*rules.learnability.output]
    affordance = expand(["<results>/{object}/affordance.png"], object=OFFLINE) \
        if "ssklr" in STUDY["models"] else []
    offline = affordance + expand(["<results>/{object}/gram.npz",
                                   "<results>/{object}/selection/{model}.json"],
                                  object=OFFLINE, model=STUDY["models"]) + \
        expand("<results>/{object}/selection/{model}_nested.json", object=OFFLINE,
               model=NESTED_MODELS)
    if ROBUST is not None and OFFLINE:
        offline += ["<results>/label_stability.csv"] + expand(
            ["<results>/{object}/calibration.csv", "<results>/figures/{object}_calibration.png"],
            object=OFFLINE)
    onpolicy = expand("<results>/{object}/onpolicy.json", object=ONPOLICY["objects"])
    if config["solver_check"]["models"]:
        onpolicy += expand("<results>/{object}/solver_check.csv", object=OFFLINE)
    summary = ["<results>/summary.csv", "<results>/findings.rst", "<results>/claims.csv",
               *rules.paper_figures.output] if OFFLINE else []
    if OFFLINE:
        summary += [*rules.query_strategies.output, *rules.stopping.output]
    if OFFLINE and KERNEL_MODELS:
        summary += rules.kernel_figure.output
    if len(OFFLINE) > 1:
        summary += rules.objects_figure.output
    if OFFLINE and UNLABELED_SIZES:
        summary += rules.unlabeled_size.output
    if OFFLINE and "ssklr" in STUDY["models"]:
        summary += rules.soft_label_figures.output
    if OFFLINE and READING_MODELS:
        summary += rules.readings_figure.output
    if OFFLINE and STUDY["replicates"] > 1:
        summary += [*rules.replicates.output, *rules.claims_replicates.output]
    if ACROSS_SUMMARY:
        summary += rules.objects_summary.output
    if WIDE_MODELS:
        summary += ["<results>/summary_wide.csv", *wide_selections(),
                    *rules.wide_grid_figure.output]
    spectra = ["<results>/kernels.csv"] if gram_summaries() else []
    return per_object + offline + onpolicy + study_curves() + summary + spectra + engine_targets()


# Beyond the paper: independent replicates of the offline study (workflow/rules/replicates.smk)
REPLICATES = STUDY["replicates"]
REPLICATE_MODELS = STUDY["replicate_models"]


def replicate_seed(stage):
    """The stage's seed in replicate k (replicate 0, the main study, uses stage_seed)."""
    return lambda w: derive_seed(config["seed"], w.object, stage, "replicate", int(w.replicate))


def replicate_curve_parts(wildcards):
    return expand(
        "<results>/{object}/replicates/{replicate}/curves/parts/{model}_{strategy}_{part}.parquet",
        object=wildcards.object, replicate=wildcards.replicate, model=wildcards.model,
        strategy=wildcards.strategy,
        part=range(CURVE_JOBS))


def replicate_curves(objects=OFFLINE):
    """Every replicate's curves of the replicate models on ``objects`` (default the offline
    ones), replicate 0 being the main ones."""
    main = expand("<results>/{object}/curves/{model}_{strategy}.parquet", object=objects,
                  model=REPLICATE_MODELS, strategy=STUDY["strategies"])
    return main + expand(
        "<results>/{object}/replicates/{replicate}/curves/{model}_{strategy}.parquet",
        object=objects, replicate=range(1, REPLICATES), model=REPLICATE_MODELS,
        strategy=STUDY["strategies"])


# the comparison across objects (workflow/rules/replicates.smk): its objects and their groups
ACROSS = STUDY["across_objects"]


# the objects with a dataset (and its recordings and closure table): every object, but in a
# survey (learnability.survey) only those something learns on
LEARNED = [o for o in OBJECTS if not config["learnability"]["survey"]
           or o in set(OFFLINE) | set(ONPOLICY["objects"]) | set(ACROSS)]
ACROSS_SUMMARY = len(ACROSS) > 1 and REPLICATES > 1 and bool(REPLICATE_MODELS)


def object_group(spec):
    """An object's group: its source (pybullet_random), a user mesh, or the library."""
    spec = spec or {}
    return spec.get("source") or ("user mesh" if "mesh" in spec else "library")


def object_groups():
    """Each compared object's group as JSON."""
    return json.dumps({o: object_group(config["objects"][o]) for o in ACROSS}, sort_keys=True)
