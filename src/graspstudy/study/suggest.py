"""The next grasps to try, with a person or a real robot as the oracle: the on-policy loop
of Sec. V-C one round at a time.

Given an object's hypotheses and the labels executed so far, a model is fit on them (the
pool's grasps as its unlabeled set), a strategy picks the next round's grasps from the pool
(the hypotheses not yet labeled), and the stopping rule's state is updated. A state file
carries what a round needs from the last one (the initial set, each round's labels, the
random draws, the previous predictions of the stopping rule), so that run again with the
new labels the loop continues where it was: with the study's Gram, pool and seed it
queries exactly what the study's on-policy loop queries.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..base.grasps import GRASP_COLUMNS, as_grasp_rows, check_ids, check_positions
from ..base.params import shown
from ..learn.models import MODELS, model_spec
from ..learn.query import QueryPool, batch_strategy, representativeness
from ..learn.stopping import agreement, stop_round
from .cold_start import EXPLOIT, EXPLORATIONS, LATENT, explorations, picks

POSITION_TOLERANCE = 1e-3  # m: a pose matches a hypothesis within 1 mm ...
ROTATION_TOLERANCE = 0.01  # rad: ... and 0.01 rad (0.57 deg)
SUCCESS_WORDS = {"success", "succeeded", "1", "true", "yes", "held"}
FAILURE_WORDS = {"failure", "failed", "fail", "0", "false", "no"}
FAILURE_WORDS |= {"slipped", "dropped", "no_contact", "collision_at_pregrasp", "sim_unstable"}
# what a state file holds (written by suggest, read back the next round)
STATE_KEYS = ("model", "strategy", "seed", "model_params", "initial", "pool", "rounds", "rng")
STATE_KEYS += ("predictions", "kappas", "pending", "proba", "stop_round")


@dataclass
class Suggestion:
    """One round's suggestion: ``table`` (rank, id, the pose, p(success)), the ``state``
    to carry to the next round, and the stopping rule's reading (``kappa`` of this
    round's predictions of the pool against the last round's, NaN on the first round;
    ``stop_round``, the round the rule says stop at, or None; ``reason``: why these grasps,
    in one line)."""

    table: pd.DataFrame
    state: dict
    kappa: float
    stop_round: int | None
    reason: str = ""  # why these grasps, in one line


def read_outcomes(labels: pd.DataFrame, source="labels") -> np.ndarray:
    """Each row's outcome as a bool, from a ``success`` or ``outcome`` column as a person
    writes it (success/failure, 1/0, true/false, yes/no, or an outcome class: held is
    the success); anything else raises ``ValueError`` naming the row, as does a row whose
    ``success`` and ``outcome`` (both given) disagree."""
    columns = [c for c in ("success", "outcome") if c in labels.columns]
    if not columns:
        raise ValueError(f"{source}: no column success or outcome")
    readings = [_outcomes(labels, column, source) for column in columns]
    if len(readings) == 2 and (readings[0] != readings[1]).any():
        row = int(np.flatnonzero(readings[0] != readings[1])[0])
        raise ValueError(
            f"{source}: row {row} has success {shown(labels['success'].tolist()[row])} but "
            f"outcome {shown(labels['outcome'].tolist()[row])}: they disagree"
        )
    return readings[0]


def _outcomes(labels, column, source) -> np.ndarray:
    words = labels[column].astype(str).str.strip().str.lower()
    words = words.replace({"1.0": "1", "0.0": "0"})
    success, failure = words.isin(SUCCESS_WORDS), words.isin(FAILURE_WORDS)
    unknown = ~(success | failure)
    if unknown.any():
        row = int(np.flatnonzero(unknown)[0])
        raise ValueError(
            f"{source}: row {row} has {column} {shown(str(labels[column].iloc[row]))}; write "
            "success/failure, 1/0, true/false or an outcome class"
        )
    return success.to_numpy()


def match_ids(labels: pd.DataFrame, hypotheses: pd.DataFrame, source="labels", **tolerances):
    """The hypothesis id of each label row: its ``id`` column (each one a hypothesis), or
    its pose (the grasp columns) matched to the nearest hypothesis within the tolerances."""
    known = hypotheses["id"].to_numpy()
    has_pose = all(column in labels.columns for column in GRASP_COLUMNS)
    if "id" not in labels.columns and not has_pose:
        raise ValueError(
            f"{source}: no column id and no pose columns ({', '.join(GRASP_COLUMNS)}): each "
            "row names its grasp by one of them"
        )
    if len(labels) == 0:  # a robot's first round: nothing executed yet
        return np.array([], dtype=int)
    if "id" in labels.columns:
        ids = labels["id"]
        if not pd.api.types.is_integer_dtype(ids):  # whole numbers read as floats are ids
            whole = pd.to_numeric(ids, errors="coerce")
            bad = np.flatnonzero((whole.isna() | (whole % 1 != 0)).to_numpy())
            if len(bad):
                raise ValueError(
                    f"{source}: row {bad[0]} has id {shown(ids.tolist()[bad[0]])}, not an integer"
                )
            ids = whole.astype(np.int64)
        ids = ids.to_numpy()
        unknown = ~np.isin(ids, known)
        if unknown.any():
            row = int(np.flatnonzero(unknown)[0])
            raise ValueError(f"{source}: row {row} has id {ids[row].item()!r}, not a hypothesis id")
        if has_pose:  # both name the grasp: they must name the same one
            _same_poses(labels, hypotheses.set_index("id").loc[ids], source, **tolerances)
        return ids.astype(int)
    from scipy.spatial import cKDTree

    position_tolerance = tolerances.get("position_tolerance", POSITION_TOLERANCE)
    rotation_tolerance = tolerances.get("rotation_tolerance", ROTATION_TOLERANCE)
    poses = as_grasp_rows(labels[list(GRASP_COLUMNS)], source)
    rows = hypotheses[list(GRASP_COLUMNS)].to_numpy()
    tree = cKDTree(rows[:, :3])
    ids = np.empty(len(poses), dtype=int)
    for row, pose in enumerate(poses):
        near = tree.query_ball_point(pose[:3], position_tolerance)
        if near:
            angles = 2 * np.arccos(np.clip(np.abs(rows[near, 3:] @ pose[3:]), 0, 1))
            best = int(np.argmin(angles))
            if angles[best] <= rotation_tolerance:
                ids[row] = known[near[best]]
                continue
        raise ValueError(
            f"{source}: row {row}'s pose matches no hypothesis within {position_tolerance} m "
            f"and {rotation_tolerance} rad"
        )
    return ids


def _same_poses(
    labels,
    named,
    source,
    position_tolerance=POSITION_TOLERANCE,
    rotation_tolerance=ROTATION_TOLERANCE,
) -> None:
    """Refuse a labels row whose pose is not the pose of the hypothesis its id names."""
    poses = as_grasp_rows(labels[list(GRASP_COLUMNS)], source)
    rows = named[list(GRASP_COLUMNS)].to_numpy()
    apart = np.linalg.norm(poses[:, :3] - rows[:, :3], axis=1)
    angles = 2 * np.arccos(np.clip(np.abs(np.sum(poses[:, 3:] * rows[:, 3:], axis=1)), 0, 1))
    off = (apart > position_tolerance) | (angles > rotation_tolerance)
    if off.any():
        row = int(np.flatnonzero(off)[0])
        raise ValueError(
            f"{source}: row {row}'s id {int(named.index[row])} and its pose disagree "
            f"({apart[row]:.4g} m and {angles[row]:.4g} rad apart)"
        )


def check_hypotheses(hypotheses: pd.DataFrame, source="hypotheses") -> None:
    """Refuse a hypotheses table the Gram and the labels cannot rest on: ids that are not
    distinct 64-bit integers, a pose that is not a grasp row or lies far off the object."""
    check_ids(hypotheses["id"], source)
    check_positions(as_grasp_rows(hypotheses[list(GRASP_COLUMNS)], source), source)


def check_model_params(model: str, params: dict) -> None:
    """Refuse a model name or a parameter its estimator does not take, before any work."""
    import inspect

    if model not in MODELS:
        raise ValueError(f"model must be one of {', '.join(MODELS)}, got {shown(model)}")
    if not isinstance(params, dict):
        raise ValueError(f"--params: a JSON object of the model's parameters, got {shown(params)}")
    estimator = MODELS[model].estimator_class
    known = sorted(set(inspect.signature(estimator).parameters) - {"rotation"})
    unknown = sorted(set(params) - set(known))
    if unknown:
        raise ValueError(
            f"--params: {shown(unknown[0])} is no parameter of {model}; known: {', '.join(known)}"
        )


def check_state(state, source="state") -> None:
    """Refuse a state file that is not the one :func:`suggest` writes."""
    if not isinstance(state, dict):
        raise ValueError(f"{source}: not a suggest state (a JSON object), got {shown(state)}")
    missing = [key for key in STATE_KEYS if key not in state]
    if missing:
        raise ValueError(f"{source}: not a suggest state, no key {missing[0]!r}")


def labeled_so_far(labels: pd.DataFrame, hypotheses: pd.DataFrame, source="labels", **tolerances):
    """(hypothesis ids in the order first executed, their outcomes as -1/+1) of a labels
    table; the same id twice with one outcome counts once, with two is refused."""
    ids = match_ids(labels, hypotheses, source, **tolerances)
    success = read_outcomes(labels, source)
    first = {}
    for row, (grasp, outcome) in enumerate(zip(ids.tolist(), success.tolist())):
        if grasp in first and first[grasp][1] != outcome:
            raise ValueError(
                f"{source}: hypothesis {grasp} is labeled twice with different outcomes "
                f"(rows {first[grasp][0]} and {row})"
            )
        first.setdefault(grasp, (row, outcome))
    y = np.array([1 if outcome else -1 for _, outcome in first.values()], dtype=int)
    return np.array(list(first), dtype=int), y


def suggest(
    hypotheses,
    labels,
    gram,
    model="klr",
    strategy="uncertainty",
    seed=0,
    pool=None,
    state=None,
    model_params=None,
    beta=0.25,
    stop_threshold=0.99,
    stop_window=3,
    source="labels",
    exploration="random",
    ucb_beta=4.0,
    **tolerances,
) -> Suggestion:
    """The next round's grasps to try (see the module's docstring).

    ``hypotheses``: the object's table (``id`` and the grasp columns, ``id`` the Gram's
    row order); ``labels``: the labels executed so far; ``gram``: the hypotheses'
    ``ProjectedGram``; ``pool``: the ids the strategy may pick from (default every
    hypothesis; read on the first round, the state's from then on); ``state``: the last
    round's (None on the first). A state from another model, strategy or seed is refused.
    Until the labels hold a success and a failure (none at all, on the first round) the
    ``exploration`` rule picks (:func:`graspstudy.study.cold_start.explore`), as the cold
    start's loop does.
    """
    name, size = suggest_strategy(strategy, model)
    check_model_params(model, model_params or {})
    if exploration not in EXPLORATIONS:
        raise ValueError(
            f"exploration must be one of {', '.join(EXPLORATIONS)}, got {exploration!r}"
        )
    if state is not None:
        check_state(state)
    ids, y = labeled_so_far(labels, hypotheses, source, **tolerances)
    position = pd.Series(np.arange(len(hypotheses)), index=hypotheses["id"].to_numpy())
    pool = hypotheses["id"].to_numpy() if pool is None else np.asarray(pool, dtype=int)
    unknown = ~np.isin(pool, hypotheses["id"].to_numpy())
    if unknown.any():
        raise ValueError(f"pool: id {int(pool[np.flatnonzero(unknown)[0]])} is not a hypothesis id")
    settings = {
        "model": model,
        "strategy": strategy,
        "seed": int(seed),
        "model_params": model_params or {},
    }
    state = _continued(state, settings, ids, source)
    if state["initial"] is None:
        state["initial"] = ids.tolist()
        labeled = set(ids.tolist())
        state["pool"] = [int(i) for i in pool if i not in labeled]
    elif state["pending"] is not None and not _new(ids, state):
        return _repeated(hypotheses, state)  # nothing executed since: the same suggestion
    else:
        state["rounds"].append([int(i) for i in ids if i not in _seen(state)])
    original = position.loc[state["pool"]].to_numpy()
    labeled = set(ids.tolist())
    left = np.array([i not in labeled for i in state["pool"]], dtype=bool)
    rng = np.random.default_rng([int(seed), 1])  # the on-policy and cold-start loops' draws
    if state["rng"] is not None:
        rng.bit_generator.state = state["rng"]
    if not ((y == 1).any() and (y == -1).any()):  # no model yet: explore
        executed = position.loc[ids].to_numpy()
        at = explorations(exploration, size, original[left], executed, gram, rng)
        picked = original[left][at]
        state["rng"] = copy.deepcopy(rng.bit_generator.state)
        chosen = hypotheses["id"].to_numpy()[picked]
        state["pending"], state["proba"] = chosen.tolist(), [np.nan] * len(chosen)
        kappa = state["kappas"][-1] if state["kappas"] else np.nan
        return Suggestion(_table(hypotheses, state), state, kappa, state["stop_round"],
                          _exploring(y, exploration))  # fmt: skip
    # the model of the labels so far, the pool left as its unlabeled set
    fitted = model_spec(model).make(**(model_params or {}), rotation=gram.rotation)
    fitted.fit_indices(gram, position.loc[ids].to_numpy(), y, original[left])
    density = None
    if name == "density":
        density = representativeness(gram.matrix[np.ix_(original, original)])[left]
    if name in EXPLOIT:
        picked = original[left][picks(name, size, fitted, original[left], rng, ucb_beta=ucb_beta)]
    else:
        candidates = QueryPool(original[left], name, size, rng, gram.matrix, density, beta)
        picked = candidates.take(candidates.pick(fitted.predict_proba))
    state["rng"] = copy.deepcopy(rng.bit_generator.state)
    # the stopping rule: this round's predictions of the whole pool against the last's
    p_pool = fitted.predict_proba(original)[:, 1]
    calls = np.where(p_pool > 0.5, 1, -1)
    kappa = np.nan
    if state["predictions"] is not None:
        kappa = agreement(np.array([1 if c == "+" else -1 for c in state["predictions"]]), calls)
        state["kappas"].append(float(kappa))
    state["predictions"] = "".join("+" if c == 1 else "-" for c in calls)
    stopped = stop_round(state["kappas"], stop_threshold, stop_window)
    if stopped is not None:  # the rule counts kappas; a round of this loop is what it says
        stopped = len(state["rounds"]) + 1 - (len(state["kappas"]) - stopped)
    chosen = np.array([int(hypotheses["id"].iloc[g]) for g in picked])
    state["pending"] = chosen.tolist()
    at = pd.Series(np.arange(len(original)), index=original)
    state["proba"] = p_pool[at.loc[list(picked)].to_numpy()].tolist()  # the picks are in the pool
    state["stop_round"] = stopped
    reason = f"{model} fit on {len(y)} labels ({int((y == 1).sum())} successes): {strategy}"
    return Suggestion(_table(hypotheses, state), state, kappa, stopped, reason)


def suggest_strategy(strategy: str, model: str) -> tuple[str, int]:
    """(strategy, batch size) of a suggest strategy: the study's (:func:`batch_strategy`) or
    an exploiting one (greedy, ucb, thompson; the last two the GP's), optionally a batch
    ``_b<size>`` of its highest scores."""
    name, _, size = strategy.rpartition("_b")
    name, size = (name, int(size)) if name in EXPLOIT and size.isdigit() else (strategy, 1)
    if name in EXPLOIT:
        if name in LATENT and model != "gaussian_process":
            raise ValueError(
                f"strategy {name}: needs the GP's posterior (--model gaussian_process)"
            )
        if size < 1:
            raise ValueError(f"strategy {strategy}: a batch of at least 1")
        return name, size
    return batch_strategy(strategy)


def _exploring(y, rule) -> str:
    """Why an exploration pick, in one line."""
    seen = ("no labels yet" if len(y) == 0
            else f"only {'successes' if y[0] == 1 else 'failures'} so far ({len(y)})")  # fmt: skip
    what = "a random pick" if rule == "random" else "the grasp farthest from those executed"
    return f"{seen}: no model can be fit until both classes are seen; {what} (--exploration {rule})"


def _continued(state, settings, ids, source) -> dict:
    if state is None:
        return {
            **settings,
            "initial": None,
            "pool": None,
            "rounds": [],
            "rng": None,
            "predictions": None,
            "kappas": [],
            "pending": None,
            "proba": None,
            "stop_round": None,
        }
    for key, value in settings.items():
        if state.get(key) != value:
            raise ValueError(
                f"the state is of {key} {state.get(key)!r}, not {value!r}: continue with the "
                "same settings, or start over without the state file"
            )
    missing = sorted(set(_seen(state)) - set(ids.tolist()))
    if missing:
        raise ValueError(
            f"{source}: hypothesis {missing[0]} was labeled before and is missing now: "
            "keep every label executed so far"
        )
    return copy.deepcopy(state)


def _seen(state) -> list:
    return state["initial"] + [i for batch in state["rounds"] for i in batch]


def _new(ids, state) -> bool:
    return bool(set(ids.tolist()) - set(_seen(state)))


def _repeated(hypotheses, state) -> Suggestion:
    kappa = state["kappas"][-1] if state["kappas"] else np.nan
    return Suggestion(_table(hypotheses, state), state, kappa, state["stop_round"])


def _table(hypotheses, state) -> pd.DataFrame:
    rows = hypotheses.set_index("id").loc[state["pending"], list(GRASP_COLUMNS)]
    table = rows.reset_index()
    table.insert(0, "rank", np.arange(1, len(table) + 1))
    table["p_success"] = state["proba"]
    table["round"] = len(state["rounds"]) + 1
    return table


def suggest_round(
    hypotheses_path: Path,
    labels_path: Path,
    output: Path,
    model: str,
    strategy: str,
    seed: int,
    state_path: Path | None = None,
    pool=None,
    pool_source=None,
    gram_path: Path | None = None,
    params: dict | None = None,
    beta: float = 0.25,
    position_tolerance: float = POSITION_TOLERANCE,
    rotation_tolerance: float = ROTATION_TOLERANCE,
    exploration: str = "random",
    ucb_beta: float = 4.0,
) -> tuple[Suggestion, Path]:
    """One round of the loop from files: every input checked before any work (the
    hypotheses, the labels executed so far, the state, the ``pool`` ids read from
    ``pool_source``, the Gram, which must be of these hypotheses), the suggestions written
    to ``output`` and the state beside it (``state_path``, default OUTPUT with
    ``.state.json``), atomically, neither ever over an input. Without ``gram_path`` the
    Gram is computed once and kept beside the hypotheses (:func:`cached_gram`). Returns (the
    suggestion, the state's path)."""
    from ..base.io import outputs_apart, read_json, read_table, write_csv, write_json
    from ..learn.kernels import ProjectedGram

    params = params or {}
    tolerances = {
        "position_tolerance": position_tolerance,
        "rotation_tolerance": rotation_tolerance,
    }
    suggest_strategy(strategy, model)  # everything checked before any work
    stop_round([])
    check_model_params(model, params)
    state_path = Path(state_path) if state_path else Path(output).with_suffix(".state.json")
    outputs_apart(
        {"OUTPUT": output, "--state": state_path},
        {"HYPOTHESES": hypotheses_path, "LABELS": labels_path, "--pool": pool_source,
         "--gram": gram_path or gram_cache_path(hypotheses_path)},
    )  # fmt: skip
    hypotheses = read_table(hypotheses_path, GRASP_COLUMNS)
    if "id" not in hypotheses.columns:
        hypotheses.insert(0, "id", np.arange(len(hypotheses)))
    check_hypotheses(hypotheses, str(hypotheses_path))
    labels = read_table(labels_path)
    labeled_so_far(labels, hypotheses, str(labels_path), **tolerances)
    state = read_json(state_path) if state_path.exists() else None
    if state is not None:
        check_state(state, str(state_path))
    if pool is not None and not np.isin(pool, hypotheses["id"]).all():
        unknown = pool[~np.isin(pool, hypotheses["id"])][0]
        raise ValueError(f"--pool: {pool_source}: id {unknown} is not a hypothesis id")
    if gram_path is not None:
        gram = ProjectedGram.load(gram_path)
        if not gram.is_of(hypotheses[list(GRASP_COLUMNS)]):
            raise ValueError(
                f"--gram: {gram_path} is the Gram of other grasps than {hypotheses_path}'s "
                f"({len(gram.points)} grasps, {len(hypotheses)} hypotheses)"
            )
    else:
        gram = cached_gram(hypotheses_path, hypotheses)
    result = suggest(
        hypotheses, labels, gram, model, strategy, seed, pool, state, params, beta,
        source=str(labels_path), exploration=exploration, ucb_beta=ucb_beta, **tolerances,
    )  # fmt: skip
    write_csv(result.table, output, float_format="%.9g")
    write_json(result.state, state_path)
    return result, state_path


def gram_cache_path(hypotheses_path) -> Path:
    """Where :func:`cached_gram` keeps the Gram of a hypotheses file: beside it, its name
    with ``.gram.npz`` (``hypotheses.parquet`` -> ``hypotheses.gram.npz``)."""
    return Path(hypotheses_path).with_suffix(".gram.npz")


def cached_gram(hypotheses_path, hypotheses: pd.DataFrame):
    """The study's Gram of ``hypotheses`` (positions standardized, the paper's bandwidths):
    read from beside the file where it is these grasps', else computed (minutes at 6000
    hypotheses) and written there atomically for the next round."""
    from ..learn.kernels import ProjectedGram

    rows = hypotheses[list(GRASP_COLUMNS)]
    path = gram_cache_path(hypotheses_path)
    if path.is_file():
        gram = ProjectedGram.load(path)
        if gram.is_of(rows):
            print(f"the Gram of {len(hypotheses)} hypotheses: {path}")
            return gram
    print(f"computing the Gram of {len(hypotheses)} hypotheses once, kept as {path}")
    gram = ProjectedGram.of_hypotheses(rows, name=str(hypotheses_path))
    gram.save(path)
    return gram


def selection_params(path) -> tuple[str, dict]:
    """(model, hyperparameters) of a study's selection file (``selection/MODEL.json``: the
    choice of the paper's protocol on the object's labeled set, under ``paper``)."""
    from ..base.io import read_json

    document = read_json(path, ("model", "paper"))
    if not isinstance(document["paper"], dict):
        raise ValueError(f"{path}: paper is not the chosen hyperparameters")
    return document["model"], dict(document["paper"])


def stopping_text(result: Suggestion) -> str:
    """The stopping rule's reading after a round, in one line."""
    if np.isnan(result.kappa):
        reading = "no kappa yet (the first round)"
    else:
        reading = f"kappa with the last round {result.kappa:.3f}"
    verdict = "continue" if result.stop_round is None else f"stop (since round {result.stop_round})"
    return (
        "stopping rule (stabilizing predictions, mean kappa >= 0.99 over 3 rounds): "
        f"{reading}; {verdict}"
    )
