"""Checks of the study's configuration that stop a run before any job, in one line.

The schema (``workflow/schemas/config.schema.yaml``) is the one place defaults live: a
config is checked against it as given, then completed from it (Snakemake's ``validate``
on a copy), and the checks that relate sections to each other read the completed copy.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path

import jsonschema
import yaml

from ..base.params import SHOWN, shown
from ..geometry.objects import check_spec
from ..geometry.random_objects import check_survey_fits, expand_samples
from ..learn.models import models_where
from ..learn.query import onpolicy_strategies
from ..sim.hand import hand_of
from ..sim.trial import check_sim_params

# keys that were renamed: the old name stops the run with the new one
RENAMED = {
    ("study", "chunk"): "study.realizations_per_job (realizations per curve job; "
    "labels.chunks stays the number of labeling jobs)"
}
# the offline study's preferred object, and the on-policy evaluation's (Sec. V-B, V-C)
PAPER_OBJECTS = ("table_tennis_paddle", "watering_can")


def _where(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


# A config holds some hundred values; far more under one key is a mistake (or a YAML alias
# bomb, a few hundred bytes that expand to billions of values), stopped before validation.
MAX_VALUES = 100_000


def oversized_key(config: dict, limit=MAX_VALUES) -> str | None:
    """The first top-level key under which ``config`` holds more than ``limit`` values
    (counting every value reached, so that shared YAML aliases count each time), if any."""
    for key, value in config.items():
        budget, stack = limit, [value]
        while stack:
            item = stack.pop()
            budget -= 1
            if budget < 0:
                return str(key)
            if isinstance(item, dict):
                stack.extend(item.values())
            elif isinstance(item, list):
                stack.extend(item)
    return None


def schema_errors(config: dict, schema_path) -> list[str]:
    """One line per problem, naming the key: unknown keys, wrong types, bad values (each
    shown cut short)."""
    big = oversized_key(config) if isinstance(config, dict) else None
    if big is not None:
        return [f"{big}: holds more than {MAX_VALUES:,} values (a YAML alias expanded?)"]
    schema = yaml.safe_load(Path(schema_path).read_text())
    validator = jsonschema.Draft202012Validator(schema)
    lines = [
        f"{section}.{key}: renamed to {new}"
        for (section, key), new in RENAMED.items()
        if isinstance(config.get(section), dict) and key in config[section]
    ]
    for error in sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.path))):
        where = _where(error.absolute_path)
        if error.validator == "additionalProperties":
            known = sorted(error.schema.get("properties", {}))
            extra = sorted(set(error.instance) - set(known))
            lines.append(
                f"{_where([*error.absolute_path, extra[0]])}: unknown key; known: "
                f"{', '.join(known)}"
            )
        elif error.validator == "type":
            lines.append(f"{where}: expected {error.validator_value}, got {shown(error.instance)}")
        else:
            message = error.message
            if len(message) > 3 * SHOWN:  # jsonschema's messages repeat the whole value
                rule = f"{error.validator} {shown(error.validator_value)}"
                message = f"{shown(error.instance)} fails {rule}"
            lines.append(f"{where}: {message}")
    return lines


NESTED_BY_DEFAULT = ("klr", "ssklr", "selftraining")
DEFAULT_TEST_SUBSET = 1000  # test grasps the second engine labels without robust labels


def default_objects(objects) -> tuple[list[str], list[str]]:
    """The defaults of ``study.offline`` and ``onpolicy.objects`` for these objects: the
    paper's objects where they are configured (the paddle offline, the watering can
    on-policy); otherwise the first configured object offline and none on-policy."""
    names = list(objects)
    offline = [PAPER_OBJECTS[0]] if PAPER_OBJECTS[0] in names else names[:1]
    onpolicy = [PAPER_OBJECTS[1]] if PAPER_OBJECTS[1] in names else []
    return offline, onpolicy


def completed(config: dict, schema_path) -> dict:
    """A copy of ``config`` with every default filled in: the schema's, and the study's
    objects from the configured ones (``default_objects``)."""
    from snakemake.utils import validate

    config = copy.deepcopy(config)
    offline, onpolicy = default_objects(config["objects"])
    config.setdefault("study", {}).setdefault("offline", offline)
    config.setdefault("onpolicy", {}).setdefault("objects", onpolicy)
    validate(config, str(schema_path), set_default=True)
    study = config["study"]
    if study["nested_selection"] is None:  # the paper's models (and self-training)
        study["nested_selection"] = [m for m in study["models"] if m in NESTED_BY_DEFAULT]
    check = config.setdefault("solver_check", {})
    if check.get("models") is None:  # every model of eq. (3) in the study
        checked = models_where(solver_checked=True)
        check["models"] = [m for m in study["models"] if m in checked]
    if study["replicate_models"] is None:  # the paper's two models
        study["replicate_models"] = [m for m in study["models"] if m in ("klr", "ssklr")]
    if study["across_objects"] is None:
        study["across_objects"] = list(study["offline"])
    engines = config["engines"]
    if engines["second"] is None:  # the engine the labels do not come from
        first = (config.get("simulation") or {}).get("engine", "sapien")
        engines["second"] = "mujoco" if first == "sapien" else "sapien"
    if engines.get("objects") is None:
        engines["objects"] = list(dict.fromkeys(study["offline"] + config["onpolicy"]["objects"]))
    if engines.get("test_subset") is None:
        robust = config["labels"]["robust"]
        dataset = config["dataset"]
        test = config["hypotheses"]["count"] - 2 * dataset["per_class"] - dataset["unlabeled"]
        default = min(DEFAULT_TEST_SUBSET, max(test, 0))
        engines["test_subset"] = robust["test_subset"] if robust else default
    return config


def checked_config(config: dict, schema_path) -> dict:
    """``config`` completed with its defaults, or ``ValueError`` with its first problem."""
    errors = schema_errors(config, schema_path)
    if errors:
        raise ValueError(errors[0])
    original = config["objects"]
    config = with_samples_expanded(config)
    for name, spec in config["objects"].items():
        check_spec(name, spec or {})
    hand = hand_of(config.get("hand"))  # its messages name the key or the description's file
    try:  # with the hand: a trial's steps depend on its pre-grasp distance
        check_sim_params({**(config.get("simulation") or {}), "hand": hand})
    except ValueError as error:
        raise ValueError(f"simulation: {error}") from None
    samples = {n: e for n, e in original.items() if (e or {}).get("learnable_in")}
    config = completed(config, schema_path)
    for name, entry in samples.items():
        check_survey_fits(
            name, entry, config["hypotheses"]["count"], config["dataset"]["per_class"]
        )
    _check_grasp_files(config)
    _check_study(config)
    check_results_folder(config, Path(schema_path).resolve().parents[2], Path.cwd())
    return config


# the project's own top-level files and folders (what git tracks, tests/test_structure.py
# holds it so): a results folder is never one of them, nor inside one
PROJECT_PATHS = (
    ".ci", ".gitignore", "CITATION.cff", "LICENSE", "Makefile", "README.md", "Snakefile",
    "benchmarks", "config.yaml", "docs", "pyproject.toml", "requirements.lock", "src",
    "tests", "workflow", ".git",
)  # fmt: skip
# a results folder's own subfolders, which no object may be named
RESULTS_SUBFOLDERS = ("logs", "benchmarks", "figures")


def check_results_folder(config: dict, project: Path, workdir: Path) -> None:
    """``results`` is a folder of outputs only: no option-like string, never the working
    directory, the project or a folder above them, never a tracked path of the project (or
    inside one), not outside the working directory unless given as an absolute path; no
    object is named like one of its own subfolders or another configuration's folder in it."""
    given = str(config["results"])
    if given.startswith("-"):
        raise ValueError(f"results: {given!r} reads as an option, not a folder")
    if not os.path.isabs(given) and os.path.normpath(given).split(os.sep)[0] == "..":
        raise ValueError(f"results: {given!r} leaves the working directory (give an absolute path)")
    folder = (workdir / given).resolve()
    project, workdir = project.resolve(), workdir.resolve()
    for place, what in ((workdir, "the working directory"), (project, "the project")):
        if folder == place or place.is_relative_to(folder):
            raise ValueError(f"results: {given!r} is {what} or holds it: give a folder of its own")
    if folder.is_relative_to(project):
        top = folder.relative_to(project).parts[0]
        if top in PROJECT_PATHS:
            raise ValueError(
                f"results: {given!r} is inside the project's {top}: its files are tracked"
            )
    others = {Path(p).name for p in _other_results(project, given)}
    for name in config["objects"]:
        if name in RESULTS_SUBFOLDERS or name in others:
            raise ValueError(
                f"objects: {name!r} is also a folder of results {given!r} (its "
                f"{'own' if name in RESULTS_SUBFOLDERS else 'other configuration'}'s): rename it"
            )


def _other_results(project: Path, results: str) -> list[str]:
    """The results folders of the configurations in workflow/configs that lie in ``results``."""
    found = []
    for path in sorted((project / "workflow" / "configs").glob("*.yaml")):
        other = str((yaml.safe_load(path.read_text()) or {}).get("results", ""))
        if os.path.dirname(os.path.normpath(other)) == os.path.normpath(results):
            found.append(other)
    return found


def grasp_file_of(config: dict, name: str) -> str | None:
    """Object ``name``'s file of hypotheses (``hypotheses.file`` with ``{object}`` its
    name), or None for the paper's ECV pairs."""
    pattern = config["hypotheses"].get("file")
    return pattern.replace("{object}", name) if pattern else None


def _check_grasp_files(config: dict) -> None:
    """Each object's grasp file is read and checked now, before any job."""
    from ..geometry.grasp_files import hypotheses_from_file

    if not config["hypotheses"].get("file"):
        return
    for name in config["objects"]:
        path = grasp_file_of(config, name)
        try:
            hypotheses_from_file(path, config["hypotheses"]["count"])
        except ValueError as error:
            raise ValueError(f"hypotheses.file: {error}") from None


def with_samples_expanded(config: dict) -> dict:
    """A copy of ``config`` whose object samples (``source: pybullet_random, count``) are one
    object per member, and whose object lists name the members where they named the sample."""
    objects, members = expand_samples(config["objects"])
    if not members and objects == config["objects"]:
        return config
    config = copy.deepcopy(config)
    config["objects"] = objects
    for section, key in (
        ("study", "offline"),
        ("study", "across_objects"),
        ("onpolicy", "objects"),
        ("engines", "objects"),
    ):
        names = (config.get(section) or {}).get(key)
        if names:
            config[section][key] = [m for n in names for m in members.get(n, [n])]
    return config


def _check_study(config: dict) -> None:
    """The protocol must fit the data: folds divide each class, the pool is big enough."""
    study, dataset = config["study"], config["dataset"]
    for key, names in (
        ("study.offline", study["offline"]),
        ("study.across_objects", study["across_objects"]),
        ("onpolicy.objects", config["onpolicy"]["objects"]),
        ("engines.objects", config["engines"]["objects"]),
    ):
        for name in names:
            if name not in config["objects"]:
                raise ValueError(
                    f"{key}: {name!r} is not one of the objects ({', '.join(config['objects'])})"
                )
    models = study["models"]
    # replicate 0 of the replicates is the main study: its curves are the main curves
    for key, names in (
        ("study.kernel_comparison", study["kernel_comparison"]),
        ("study.nested_selection", study["nested_selection"]),
        ("study.replicate_models", study["replicate_models"]),
        ("study.random_at_checkpoints", study["random_at_checkpoints"]),
    ):
        for model in names:
            if model not in models:
                raise ValueError(
                    f"{key}: {model!r} is not one of study.models ({', '.join(models)})"
                )
    sizes = study["unlabeled_sizes"]
    if sizes and "ssklr" not in models:
        raise ValueError("study.unlabeled_sizes: needs ssklr under study.models")
    replicate_models = study["replicate_models"]
    if (
        study["replicates"] > 1
        and replicate_models
        and "klr" not in replicate_models
        and (len(study["strategies"]) < 2 or not replicate_models)
    ):
        raise ValueError(
            "study.replicates: the replicates compare models against klr or strategies "
            "against random; study.replicate_models and study.strategies give neither"
        )
    if study["batch_size"] > 1 and study["added"] % study["batch_size"]:
        raise ValueError(
            f"study.batch_size: {study['added']} added (study.added) is not a whole number of "
            f"batches of {study['batch_size']}"
        )
    onpolicy = config["onpolicy"]["params"]
    try:
        onpolicy_strategies(onpolicy["challenger"], onpolicy["queries"])
    except ValueError as error:
        raise ValueError(f"onpolicy.params.{error}") from None
    for key in ("soft_label_noise", "soft_label_variants"):
        if study.get(key) and "ssklr" not in models:
            raise ValueError(f"study.{key}: needs ssklr under study.models")
    for size in sizes:
        if size >= dataset["unlabeled"]:
            raise ValueError(
                f"study.unlabeled_sizes: {size} is not below dataset.unlabeled "
                f"({dataset['unlabeled']}), the size of the main curves"
            )
    first = (config.get("simulation") or {}).get("engine", "sapien")
    if config["engines"]["second"] == first and config["engines"]["objects"]:
        raise ValueError(
            f"engines.second: {first} is simulation.engine already; compare with the other one"
        )
    if config["engines"]["objects"] and not (config.get("simulation") or {}).get(
        "ferrari_canny", True
    ):
        raise ValueError(
            "engines.objects: the engine comparison splits by force closure, which needs "
            "simulation.ferrari_canny"
        )
    robust = config["labels"]["robust"]
    test = config["hypotheses"]["count"] - 2 * dataset["per_class"] - dataset["unlabeled"]
    if robust is not None:
        if robust["test_subset"] > test:
            raise ValueError(
                f"labels.robust.test_subset: {robust['test_subset']} test hypotheses asked for, "
                f"the test set holds {test} (hypotheses.count - 2 dataset.per_class - "
                "dataset.unlabeled)"
            )
    if config["engines"]["objects"] and config["engines"]["test_subset"] > test:
        raise ValueError(
            f"engines.test_subset: {config['engines']['test_subset']} test hypotheses asked "
            f"for, the test set holds {test} (hypotheses.count - 2 dataset.per_class - "
            "dataset.unlabeled)"
        )
    _check_wide_replicated(study)
    _check_cold_start(config)
    if not study["offline"] and not study["across_objects"]:
        return  # no offline study: its protocol does not constrain the data
    per_class, folds = dataset["per_class"], study["folds"]
    if per_class % folds:
        raise ValueError(
            f"study.folds: {folds} folds do not divide the {per_class} grasps "
            "per class of dataset.per_class"
        )
    initial, added = study["initial"], study["added"]
    pool = 2 * (per_class - per_class // folds) - initial
    if initial % 2 or pool < added:
        raise ValueError(
            f"study.added: {added} samples to add, but each realization's pool "
            f"holds {pool} (study.initial {initial} must be even and leave room)"
        )
    for model in config["solver_check"]["models"]:
        if model not in models:
            raise ValueError(
                f"solver_check.models: {model!r} is not one of study.models ({', '.join(models)})"
            )


def _check_wide_replicated(study: dict) -> None:
    """The arms of study.wide_replicated: the SSKLR models with K and lambda axes, KLR with
    epsilon only, the two-hop kernel for KLR only; comparisons of arms it has, over at least
    two replicates."""
    section = study["wide_replicated"]
    arms = section["arms"]
    for name, arm in arms.items():
        where = f"study.wide_replicated.arms.{name}"
        soft = arm["model"] != "klr"
        for axis in ("n_neighbors", "unlabeled_weight"):
            if soft != (axis in arm):
                need = "needs" if soft else "is for the SSKLR models, not"
                raise ValueError(f"{where}: {axis} {need} {arm['model']}")
        if arm.get("kernel") == "two_hop" and soft:
            raise ValueError(f"{where}: the two-hop kernel is KLR's control, not {arm['model']}'s")
    for k, pair in enumerate(section["comparisons"]):
        for name in pair:
            if name not in arms:
                raise ValueError(f"study.wide_replicated.comparisons[{k}]: no arm {name!r}")
    if arms and study["replicates"] < 2:
        raise ValueError("study.wide_replicated: needs study.replicates of at least 2")


def _check_cold_start(config: dict) -> None:
    """cold_start: objects the config has, arms on models the registry has (each chosen by
    the study's selection on the object's labeled set), the GP's strategies on the GP, a
    baseline among the arms, the executions within the pool."""
    from ..learn.models import MODELS

    section = config["cold_start"]
    if not section["objects"]:
        return
    for obj in section["objects"]:
        if obj not in config["objects"]:
            raise ValueError(f"cold_start.objects: {obj} is not among the config's objects")
    if not section["arms"]:
        raise ValueError("cold_start.arms: none given for cold_start.objects")
    for name, arm in section["arms"].items():
        where = f"cold_start.arms.{name}"
        if arm["model"] not in MODELS:
            raise ValueError(
                f"{where}: model must be one of {', '.join(MODELS)}, got {arm['model']!r}"
            )
        if arm["strategy"] in ("ucb", "thompson") and arm["model"] != "gaussian_process":
            raise ValueError(
                f"{where}: {arm['strategy']} needs the GP's posterior (gaussian_process)"
            )
    if section["baseline"] is not None and section["baseline"] not in section["arms"]:
        raise ValueError(f"cold_start.baseline: no arm {section['baseline']!r}")
    dataset = config["dataset"]
    pool = 2 * dataset["per_class"] + dataset["unlabeled"]  # every hypothesis but the test set
    if section["executions"] > pool:
        raise ValueError(
            f"cold_start.executions: {section['executions']} exceed the pool of {pool}"
        )


def job_memory_mb(config: dict, copies: int) -> int:
    """mem_mb of a job holding ``copies`` of an object's H x H Gram (8 H^2 bytes each, H the
    hypotheses' count) and, for the learning jobs, the block shared by the fits in lockstep
    (about 12 (U + 200)^2 bytes, a few times that with their solvers' state): at least the
    4 GB that the default sizes need (docs/speed.md gives the measured peaks)."""
    H = config["hypotheses"]["count"]
    U = config["dataset"]["unlabeled"] + 2 * config["dataset"]["per_class"]
    return max(4000, int(1000 + copies * 8 * H**2 / 1e6 + 60 * U**2 / 1e6))


GRAM_COPIES = 4  # the most copies of the Gram a job holds (the gram job's eigendecomposition)


def machine_memory_mb() -> int:
    """This machine's physical memory in MB."""
    import os

    return int(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 1e6)


def check_sizes(config: dict, memory_mb: int) -> None:
    """The largest job must fit in ``memory_mb`` (the declared ``--resources mem_mb`` or the
    machine's): a ``hypotheses.count`` or ``dataset.unlabeled`` too large stops the run
    here, naming the key, before any job asks for the memory."""
    needed = job_memory_mb(config, GRAM_COPIES)
    if needed <= memory_mb:
        return
    count, unlabeled = config["hypotheses"]["count"], config["dataset"]["unlabeled"]
    gram = 8 * count**2 / 1e9
    key = "hypotheses.count" if gram * GRAM_COPIES * 1e3 >= needed / 2 else "dataset.unlabeled"
    value = count if key == "hypotheses.count" else unlabeled
    raise ValueError(
        f"{key}: {value} needs jobs of {needed / 1e3:,.0f} GB (a Gram of {gram:,.1f} GB, "
        f"{GRAM_COPIES} copies at most, and the lockstep block), more than the "
        f"{memory_mb / 1e3:,.0f} GB here (declare more with --resources mem_mb=...)"
    )


def checked_config_or_stop(config: dict, schema_path, memory_mb: int | None = None) -> dict:
    """For the Snakefile: the completed config, or the run ends before any job with one
    line naming the problem. ``memory_mb``: what jobs may use (default this machine's)."""
    from snakemake.exceptions import WorkflowError

    try:
        config = checked_config(config, schema_path)
        check_sizes(config, memory_mb or machine_memory_mb())
        return config
    except ValueError as error:
        raise WorkflowError(f"config: {error}") from None


def analyses_on(config: dict) -> str:
    """Which of the study's analyses a completed ``config`` runs, in one line: what a run
    says as it starts (a config of one's own runs the schema's defaults for every key it
    does not set, a smaller study than config.yaml's)."""
    study, labels, engines = config["study"], config["labels"], config["engines"]
    robust = labels.get("robust")
    parts = [
        f"offline {', '.join(study['offline']) or 'none'}",
        f"models {', '.join(study['models'])}",
        f"strategies {', '.join(study['strategies'] + study['query_strategies'])}"
        + (f", batches of {study['batch_size']}" if study["batch_size"] > 1 else ""),
        f"robust labels {'x' + str(robust['trials']) if robust else 'off'}",
        f"second engine {', '.join(engines['objects']) or 'off'}",
        f"on-policy {', '.join(config['onpolicy']['objects']) or 'off'}",
        f"replicates {study['replicates']}",
        f"wider grid {', '.join(study['wide_grid']['models']) or 'off'}",
        f"unlabeled sizes {', '.join(map(str, study['unlabeled_sizes'])) or 'off'}",
        f"soft-label noise {', '.join(map(str, study['soft_label_noise'])) or 'off'}",
    ]
    n = len(config["objects"])
    return f"graspstudy: {n} object{'s' * (n != 1)}; " + "; ".join(parts)
