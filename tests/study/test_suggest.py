"""The next grasps to try with a person or a robot as the oracle: driven with the simulation
standing in for the robot, the loop queries exactly what the study's on-policy loop queries;
labels as people write them; bad input named in one line."""

import json
import re

import numpy as np
import pandas as pd
import pytest

from graspstudy import GRASP_COLUMNS, make_object, simulate_grasps
from graspstudy.base.seeds import derive_seed
from graspstudy.cli import main
from graspstudy.geometry.descriptors import extract_descriptors
from graspstudy.geometry.hypotheses import generate_hypotheses
from graspstudy.learn.kernels import ProjectedGram
from graspstudy.study import onpolicy
from graspstudy.study.cold_start import run_arm
from graspstudy.study.object_data import StudyData
from graspstudy.study.suggest import suggest

SEED = 5


@pytest.fixture(scope="module")
def loop():
    """A box, 150 edge hypotheses, their simulated labels, their Gram and a pool of 100."""
    obj = make_object("box", extents=(0.06, 0.04, 0.1))
    hypotheses = generate_hypotheses(obj, extract_descriptors(obj, seed=0), n=150, seed=0)
    labels = simulate_grasps(obj, hypotheses, seed=0)
    labels.insert(0, "id", hypotheses["id"])
    gram = ProjectedGram.of_hypotheses(hypotheses[list(GRASP_COLUMNS)])
    pool = np.sort(np.random.default_rng(1).choice(150, 100, replace=False))
    return obj, hypotheses, labels, gram, pool


def _robot(obj, hypotheses, ids, seed):
    """The simulation standing in for the robot: the grasps executed, outcomes as words."""
    executed = simulate_grasps(obj, hypotheses.set_index("id").loc[ids].reset_index(), seed=seed)
    return pd.DataFrame({"id": ids, "success": np.where(executed["success"], "success", "failure")})


@pytest.mark.parametrize("strategy", ["uncertainty", "random", "diverse_b2", "density"])
def test_suggest_queries_what_the_on_policy_loop_queries(loop, strategy):
    obj, hypotheses, labels, gram, pool = loop
    challenger = None if strategy in ("random", "uncertainty") else strategy
    params = {"initial_per_class": 3, "queries": 4, "disagreements": 2, "seeds": 1,
              "challenger": challenger}  # fmt: skip
    run = onpolicy.run(obj, hypotheses, labels, gram, pool, SEED, params, {})
    expected = run.queries.loc[run.queries["strategy"] == strategy, "id"].tolist()
    initial, initial_y = run.initial
    seed = derive_seed(SEED, "onpolicy", 0)  # the repetition's seed
    executed = pd.DataFrame({"id": initial, "success": np.where(initial_y == 1, 1, 0)})
    state, suggested = None, []
    while len(suggested) < len(expected):
        step = suggest(hypotheses, executed, gram, "ssklr", strategy, seed, pool, state)
        state = json.loads(json.dumps(step.state))  # as the state file carries it
        ids = step.table["id"].tolist()
        suggested += ids
        executed = pd.concat([executed, _robot(obj, hypotheses, ids, seed)], ignore_index=True)
    assert suggested == expected
    assert len(state["kappas"]) == len(state["rounds"])  # one kappa a round after the first


@pytest.mark.parametrize(
    "exploration, strategy", [("k_center", "greedy"), ("random", "uncertainty")]
)
def test_suggest_from_zero_labels_to_the_stop_queries_what_the_cold_start_loop_queries(
    loop, exploration, strategy
):
    obj, hypotheses, labels, gram, _ = loop
    truth = np.where(labels["success"], 1, -1)
    test = np.arange(100, 150)  # held out: the pool is the rest
    data = StudyData(gram, np.arange(0), truth[:0], np.arange(100), test, truth[test], truth)
    params = {"epsilon": 1e-3}
    arm = run_arm(data, "klr", params, strategy, SEED, 60, exploration=exploration,
                  stop_window=2)  # fmt: skip
    executed = pd.DataFrame({"id": [], "success": []})  # the robot's first round
    state, suggested, reasons = None, [], []
    while state is None or state["stop_round"] is None:
        step = suggest(hypotheses, executed, gram, "klr", strategy, SEED, np.arange(100), state,
                       params, stop_window=2, exploration=exploration)  # fmt: skip
        state = json.loads(json.dumps(step.state))
        suggested += step.table["id"].tolist()
        reasons.append(step.reason)
        executed = pd.concat([executed, _robot(obj, hypotheses, step.table["id"].tolist(), 0)],
                             ignore_index=True)  # fmt: skip
        assert len(suggested) <= 60, "no stopping decision within 60 executions"
    assert suggested == arm["picked"].tolist()[: len(suggested)]
    assert reasons[0].startswith("no labels yet: no model can be fit until both classes")
    assert step.stop_round == step.table["round"].iloc[0]  # the round it first says stop
    # suggest says stop on the round after the execution at which the loop's rule fired
    assert arm.loc[len(suggested) - 2, "stopped"] and not arm.loc[len(suggested) - 3, "stopped"]


def test_a_rerun_without_new_labels_repeats_the_suggestion(loop):
    obj, hypotheses, labels, gram, pool = loop
    executed = pd.concat([labels[labels["success"]].iloc[:6], labels[~labels["success"]].iloc[:6]])
    executed = executed[["id", "success"]]
    first = suggest(hypotheses, executed, gram, "klr", "random_b3", 0, pool, None)
    again = suggest(hypotheses, executed, gram, "klr", "random_b3", 0, pool, first.state)
    assert again.table.equals(first.table) and again.state == first.state
    with pytest.raises(ValueError, match="the state is of strategy 'random_b3', not 'uncertainty'"):
        suggest(hypotheses, executed, gram, "klr", "uncertainty", 0, pool, first.state)
    missing = executed["id"].iloc[0]
    with pytest.raises(ValueError, match=f"hypothesis {missing} was labeled before and is missing"):
        suggest(hypotheses, executed.iloc[1:], gram, "klr", "random_b3", 0, pool, first.state)


@pytest.mark.parametrize(
    "written",
    [("success", "failure"), (1, 0), ("true", "false"), (True, False), ("held", "dropped")],
)
def test_outcomes_as_people_write_them(loop, written):
    _, hypotheses, labels, gram, pool = loop
    ids = labels["id"].iloc[:40].to_numpy()
    success = labels["success"].iloc[:40].to_numpy()
    reference = pd.DataFrame({"id": ids, "success": success})
    mine = pd.DataFrame({"id": ids, "outcome": np.where(success, *written)})
    expected = suggest(hypotheses, reference, gram, "klr", "uncertainty", 0, pool)
    assert suggest(hypotheses, mine, gram, "klr", "uncertainty", 0, pool).table.equals(
        expected.table
    )


def test_poses_are_matched_to_hypotheses_within_the_tolerance(loop):
    _, hypotheses, labels, gram, pool = loop
    chosen = labels.iloc[:40]
    poses = hypotheses.set_index("id").loc[chosen["id"], list(GRASP_COLUMNS)].reset_index(drop=True)
    poses["x"] += 2e-4  # 0.2 mm off: within 1 mm
    scalar_last = poses[["x", "y", "z", "qx", "qy", "qz", "qw"]].assign(
        success=chosen["success"].to_numpy()
    )
    by_id = chosen[["id", "success"]]
    expected = suggest(hypotheses, by_id, gram, "klr", "uncertainty", 0, pool)
    assert suggest(hypotheses, scalar_last, gram, "klr", "uncertainty", 0, pool).table.equals(
        expected.table
    )
    scalar_last.loc[3, "x"] += 0.005
    with pytest.raises(
        ValueError, match="row 3's pose matches no hypothesis within 0.001 m and 0.01 rad"
    ):
        suggest(hypotheses, scalar_last, gram, "klr", "uncertainty", 0, pool)


@pytest.mark.parametrize(
    "rows, message",
    [
        (
            {"id": [0, 1, 999], "success": [1, 0, 1]},
            "labels: row 2 has id 999, not a hypothesis id",
        ),
        (
            {"id": [3, 4, 3], "success": [1, 0, 0]},
            "hypothesis 3 is labeled twice with different outcomes \\(rows 0 and 2\\)",
        ),
        ({"id": [3, 4], "outcome": ["success", "maybe"]}, "row 1 has outcome 'maybe'"),
        ({"id": [3, 4], "result": [1, 0]}, "labels: no column success or outcome"),
        ({"grasp": [3, 4], "success": [1, 0]}, "labels: no column id and no pose columns"),
        ({"id": ["a", "b"], "success": [1, 0]}, "labels: row 0 has id 'a', not an integer"),
        (
            {"id": [3, 4], "success": [1, 0], "outcome": ["held", "held"]},
            "labels: row 1 has success 0 but outcome 'held': they disagree",
        ),
    ],
)
def test_bad_labels_are_named_in_one_line(loop, rows, message):
    _, hypotheses, _, gram, pool = loop
    with pytest.raises(ValueError, match=message):
        suggest(hypotheses, pd.DataFrame(rows), gram, "klr", "uncertainty", 0, pool)


def test_the_command_writes_the_suggestion_and_continues(loop, tmp_path, capsys):
    _, hypotheses, labels, _, _ = loop
    hypotheses.to_parquet(tmp_path / "hypotheses.parquet")
    executed = labels[["id", "success"]].iloc[:30]
    executed.to_csv(tmp_path / "labels.csv", index=False)
    files = [tmp_path / name for name in ("hypotheses.parquet", "labels.csv", "next.csv")]
    command = ["suggest", *map(str, files), "--model", "klr", "--strategy", "uncertainty_b2"]
    main(command)
    first = pd.read_csv(tmp_path / "next.csv")
    assert list(first.columns) == ["rank", "id", *GRASP_COLUMNS, "p_success", "round"]
    assert len(first) == 2 and (first["round"] == 1).all()
    assert "no kappa yet (the first round); continue" in capsys.readouterr().out
    more = labels.set_index("id").loc[first["id"], ["success"]].reset_index()
    pd.concat([executed, more]).to_csv(tmp_path / "labels.csv", index=False)
    main(command)
    second = pd.read_csv(tmp_path / "next.csv")
    assert (second["round"] == 2).all() and not set(second["id"]) & set(first["id"])
    assert "kappa with the last round" in capsys.readouterr().out


def test_the_command_never_writes_over_its_inputs_or_into_a_folder(loop, tmp_path, capsys):
    _, hypotheses, labels, _, _ = loop
    hypotheses.to_parquet(tmp_path / "hypotheses.parquet")
    labels[["id", "success"]].iloc[:30].to_csv(tmp_path / "labels.csv", index=False)
    kept = {p: p.read_bytes() for p in tmp_path.iterdir()}
    inputs = [str(tmp_path / "hypotheses.parquet"), str(tmp_path / "labels.csv")]
    cases = {
        "OUTPUT: .*labels.csv is LABELS too": [*inputs, inputs[1]],
        "OUTPUT: .*hypotheses.parquet is HYPOTHESES too": [*inputs, inputs[0]],
        "--state: .*next.csv is OUTPUT too": [*inputs, str(tmp_path / "next.csv"), "--state",
                                             str(tmp_path / "next.csv")],
        "OUTPUT: .* is a folder": [*inputs, str(tmp_path)],
    }  # fmt: skip
    for message, argv in cases.items():
        capsys.readouterr()
        assert main(["suggest", *argv, "--model", "klr"]) == 2
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and re.search(message, err), err
    assert {p: p.read_bytes() for p in tmp_path.iterdir()} == kept  # nothing written


def test_a_labels_row_whose_id_and_pose_disagree_is_refused(loop):
    _, hypotheses, labels, gram, pool = loop
    rows = labels[["id", "success"]].iloc[:30].reset_index(drop=True)
    poses = hypotheses.set_index("id").loc[rows["id"], list(GRASP_COLUMNS)].reset_index(drop=True)
    both = pd.concat([rows, poses], axis=1)
    agreed = suggest(hypotheses, both, gram, "klr", "uncertainty", 0, pool)
    assert agreed.table.equals(suggest(hypotheses, rows, gram, "klr", "uncertainty", 0, pool).table)
    both.loc[4, list(GRASP_COLUMNS)] = poses.loc[5].to_numpy()  # row 4 names 4, shows 5's pose
    with pytest.raises(ValueError, match=r"labels: row 4's id \d+ and its pose disagree"):
        suggest(hypotheses, both, gram, "klr", "uncertainty", 0, pool)


def test_the_commands_bad_inputs_are_named_in_one_line_before_any_work(
    loop, tmp_path, capsys, monkeypatch
):
    _, hypotheses, labels, gram, _ = loop
    hypotheses.to_parquet(tmp_path / "hypotheses.parquet")
    labels[["id", "success"]].iloc[:30].to_csv(tmp_path / "labels.csv", index=False)
    gram.save(tmp_path / "gram.npz")
    other = hypotheses.assign(x=hypotheses["x"][::-1].to_numpy())  # the same size, other grasps
    ProjectedGram.of_hypotheses(other[list(GRASP_COLUMNS)]).save(tmp_path / "other.npz")
    (tmp_path / "corrupt.npz").write_bytes((tmp_path / "gram.npz").read_bytes()[:5000])
    hypotheses.assign(id=[0, *hypotheses["id"][:-1]]).to_parquet(tmp_path / "twice.parquet")
    (tmp_path / "pool.json").write_text("[1, 2, 9999]")
    (tmp_path / "list.state.json").write_text("[1, 2]")
    (tmp_path / "partial.state.json").write_text('{"model": "klr"}')
    files = [str(tmp_path / n) for n in ("hypotheses.parquet", "labels.csv", "next.csv")]
    gram_args = ["--gram", str(tmp_path / "gram.npz")]
    cases = {
        "--gram: .*other.npz is the Gram of other grasps": ["--gram", str(tmp_path / "other.npz")],
        "corrupt.npz: not a Gram": ["--gram", str(tmp_path / "corrupt.npz")],
        "twice.parquet: id 0 appears more than once": ["HYPOTHESES=twice.parquet", *gram_args],
        "--pool: .*pool.json: id 9999 is not a hypothesis id": [
            "--pool", str(tmp_path / "pool.json"), *gram_args],
        r"list.state.json: not a suggest state \(a JSON object\)": [
            "--state", str(tmp_path / "list.state.json"), *gram_args],
        "partial.state.json: not a suggest state, no key 'strategy'": [
            "--state", str(tmp_path / "partial.state.json"), *gram_args],
        "--params: 'bandwidth' is no parameter of klr; known: ": ["--params", '{"bandwidth": 1}'],
    }  # fmt: skip
    # none of them may compute a Gram first
    monkeypatch.setattr(ProjectedGram, "of_hypotheses", None)
    for message, extra in cases.items():
        argv = list(files)
        if extra[0].startswith("HYPOTHESES="):
            argv[0] = str(tmp_path / extra.pop(0).split("=")[1])
        capsys.readouterr()
        assert main(["suggest", *argv, "--model", "klr", *extra]) == 2, message
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and re.search(message, err), err
    assert not (tmp_path / "next.csv").exists()


def test_the_on_policy_recordings_folder_has_an_index_of_its_files(loop, tmp_path):
    obj, hypotheses, labels, gram, pool = loop
    params = {"initial_per_class": 3, "queries": 2, "disagreements": 2, "seeds": 1}
    run = onpolicy.run(obj, hypotheses, labels, gram, pool, SEED, params, {}, tmp_path)
    index = pd.read_csv(tmp_path / "repetition_0" / "index.csv")
    assert sorted(index["file"]) == sorted(
        p.name for p in (tmp_path / "repetition_0").glob("*.rrd")
    )
    executed = set(run.table["id"])  # every query and test, each recorded once
    assert set(index["id"]) == executed and index["id"].is_unique


def test_labels_of_one_class_get_the_exploration_rules_pick_and_say_why(loop):
    _, hypotheses, _, gram, pool = loop
    only = pd.DataFrame({"id": [int(pool[0]), int(pool[1])], "success": [1, 1]})
    step = suggest(hypotheses, only, gram, "klr", "uncertainty", 0, pool, exploration="k_center")
    assert step.reason.startswith("only successes so far (2): no model can be fit")
    assert "farthest from those executed" in step.reason
    assert step.table["p_success"].isna().all() and step.table["id"].item() in set(pool[2:])


def test_the_command_starts_from_nothing_on_a_selection_and_keeps_its_gram(loop, tmp_path, capsys):
    _, hypotheses, labels, gram, _ = loop
    hypotheses.to_parquet(tmp_path / "hypotheses.parquet")
    (tmp_path / "labels.csv").write_text("id,success\n")  # nothing executed yet
    selection = {"model": "klr", "paper": {"epsilon": 0.01}, "grid": []}
    (tmp_path / "klr.json").write_text(json.dumps(selection))
    files = [tmp_path / name for name in ("hypotheses.parquet", "labels.csv", "next.csv")]
    command = ["suggest", *map(str, files), "--selection", str(tmp_path / "klr.json")]
    main(command)
    out = capsys.readouterr().out
    assert "computing the Gram of 150 hypotheses once" in out and "no labels yet:" in out
    kept = ProjectedGram.load(tmp_path / "hypotheses.gram.npz")
    assert np.allclose(kept.matrix, gram.matrix)
    first = pd.read_csv(tmp_path / "next.csv")
    labels.set_index("id").loc[first["id"], ["success"]].reset_index().to_csv(
        tmp_path / "labels.csv", index=False
    )
    main(command)
    assert (
        f"the Gram of 150 hypotheses: {tmp_path / 'hypotheses.gram.npz'}" in capsys.readouterr().out
    )
    assert main([*command, "--model", "gaussian_process"]) == 2
    assert "klr.json is klr's, not gaussian_process's" in capsys.readouterr().err
