"""Checks of the study's configuration that stop a run before any job, in one line."""

from __future__ import annotations

from pathlib import Path

import jsonschema
import yaml

from .objects import check_spec
from .simulation import check_params


def _where(path) -> str:
    return ".".join(str(p) for p in path) or "(top level)"


def schema_errors(config: dict, schema_path) -> list[str]:
    """One line per problem, naming the key: unknown keys, wrong types, bad values."""
    schema = yaml.safe_load(Path(schema_path).read_text())
    validator = jsonschema.Draft202012Validator(schema)
    lines = []
    for error in sorted(validator.iter_errors(config), key=lambda e: list(map(str, e.path))):
        where = _where(error.absolute_path)
        if error.validator == "additionalProperties":
            known = sorted(error.schema.get("properties", {}))
            extra = sorted(set(error.instance) - set(known))
            lines.append(f"{_where([*error.absolute_path, extra[0]])}: unknown key; known: "
                         f"{', '.join(known)}")
        elif error.validator == "type":
            lines.append(f"{where}: expected {error.validator_value}, got {error.instance!r}")
        else:
            lines.append(f"{where}: {error.message}")
    return lines


def check_config(config: dict, schema_path) -> None:
    """Raise ``ValueError`` with the first problem of ``config`` against the schema."""
    errors = schema_errors(config, schema_path)
    if errors:
        raise ValueError(errors[0])
    for name, spec in config["objects"].items():
        check_spec(name, spec or {})
    try:
        check_params(config.get("simulation") or {})
    except ValueError as error:
        raise ValueError(f"simulation: {error}") from None
    _check_study(config)


def _check_study(config: dict) -> None:
    """The protocol must fit the data: folds divide each class, the pool is big enough."""
    study = config.get("study") or {}
    for key, names in (("study.offline", study.get("offline", [])),
                       ("onpolicy.objects", (config.get("onpolicy") or {}).get("objects", []))):
        for name in names:
            if name not in config["objects"]:
                raise ValueError(f"{key}: {name!r} is not one of the objects "
                                 f"({', '.join(config['objects'])})")
    models = study.get("models", ["klr", "ssklr", "selftraining"])
    for model in study.get("kernel_comparison", ["klr", "ssklr"]):
        if model not in models:
            raise ValueError(f"study.kernel_comparison: {model!r} is not one of study.models "
                             f"({', '.join(models)})")
    sizes = study.get("unlabeled_sizes", [])
    unlabeled = (config.get("dataset") or {}).get("unlabeled", 4000)
    if sizes and "ssklr" not in models:
        raise ValueError("study.unlabeled_sizes: needs ssklr under study.models")
    for size in sizes:
        if size >= unlabeled:
            raise ValueError(f"study.unlabeled_sizes: {size} is not below dataset.unlabeled "
                             f"({unlabeled}), the size of the main curves")
    if not study.get("offline", ["table_tennis_paddle"]):
        return  # no offline study: its protocol does not constrain the data
    per_class = (config.get("dataset") or {}).get("per_class", 100)
    folds = study.get("folds", 4)
    if per_class % folds:
        raise ValueError(f"study.folds: {folds} folds do not divide the {per_class} grasps "
                         "per class of dataset.per_class")
    initial, added = study.get("initial", 10), study.get("added", 50)
    pool = 2 * (per_class - per_class // folds) - initial
    if initial % 2 or pool < added:
        raise ValueError(f"study.added: {added} samples to add, but each realization's pool "
                         f"holds {pool} (study.initial {initial} must be even and leave room)")


def check_config_or_stop(config: dict, schema_path) -> None:
    """For the Snakefile: a bad config ends the run before any job, with one line."""
    from snakemake.exceptions import WorkflowError

    try:
        check_config(config, schema_path)
    except ValueError as error:
        raise WorkflowError(f"config: {error}") from None
