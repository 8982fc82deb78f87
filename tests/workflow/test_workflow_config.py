"""A bad config stops the workflow before any job, with one line naming the key."""

import re
import sys

import pytest
import yaml
from runner import ROOT, snakemake

from graspstudy.study.config import checked_config, schema_errors

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"


def _default():
    return yaml.safe_load((ROOT / "config.yaml").read_text())


def test_default_and_smoke_configs_are_valid():
    assert schema_errors(_default(), SCHEMA) == []
    checked_config(yaml.safe_load((ROOT / "tests" / "smoke.yaml").read_text()), SCHEMA)


@pytest.mark.parametrize(
    "change, message",
    [
        ({"hypotheses": {"cuont": 5}}, "hypotheses.cuont: unknown key"),
        ({"hypotheses": {"count": "many"}}, "hypotheses.count: expected integer"),
        ({"descriptors": {"position_noise": -0.1}}, "descriptors.position_noise"),
        ({"objects": {"paddle": {"type": "table_tennis_padle"}}}, "unknown object type"),
        ({"objects": {"box": {"extent": [1, 1, 1]}}}, "objects.box.extent: not a parameter"),
        ({"objects": {"mug": {"density": "heavy"}}}, "objects.mug.density: expected number"),
        ({"colour": "red"}, "colour: unknown key"),
    ],
)
def test_bad_config_is_named(change, message):
    config = {**_default(), **change}
    with pytest.raises(ValueError, match=message):
        checked_config(config, SCHEMA)


@pytest.mark.workflow
def test_workflow_stops_before_any_job(tmp_path):
    config = tmp_path / "bad.yaml"
    config.write_text("objects:\n  table_tennis_paddle: {}\nhypotheses:\n  cuont: 5\n")
    run = snakemake(tmp_path, "--configfile", str(config))
    assert run.returncode != 0
    assert "config: hypotheses.cuont: unknown key" in run.stderr + run.stdout
    assert not (tmp_path / "results").exists()


@pytest.mark.parametrize(
    "change, message",
    [
        ({"study": {"folds": 3}}, "study.folds: 3 folds do not divide the 100"),
        ({"study": {"offline": ["teapot"]}}, "study.offline: 'teapot' is not one of the objects"),
        ({"study": {"added": 200}}, "study.added: 200 samples to add"),
        ({"hypotheses": {"count": -5}}, "hypotheses.count"),
        ({"dataset": {"per_class": 0}}, "dataset.per_class"),
        ({"study": {"unlabeled_sizes": [4000]}}, "study.unlabeled_sizes: 4000 is not below"),
        (
            {"study": {"models": ["klr"], "kernel_comparison": ["ssklr"]}},
            "study.kernel_comparison: 'ssklr' is not one of study.models",
        ),
        (
            {"study": {"models": ["klr"], "kernel_comparison": [], "unlabeled_sizes": [100]}},
            "study.unlabeled_sizes: needs ssklr",
        ),
        (
            {"study": {"models": ["klr"], "kernel_comparison": [], "replicate_models": ["ssklr"]}},
            "study.replicate_models: 'ssklr' is not one of study.models",
        ),
        ({"study": {"replicates": 0}}, "study.replicates"),
        ({"labels": {"robust": {"trials": 0, "test_subset": 5}}}, "labels.robust.trials"),
        (
            {"labels": {"robust": {"trials": 3, "test_subset": 5, "noise_scales": [-0.5]}}},
            "labels.robust.noise_scales",
        ),
        (
            {"labels": {"robust": {"trials": 2, "test_subset": 5000}}},
            "labels.robust.test_subset: 5000 test hypotheses asked for, the test set holds 1800",
        ),
        (
            {"simulation": {"noise": {"position_sigma": -0.001}}},
            "simulation.noise.position_sigma: -0.001 is less than the minimum of 0",
        ),
        (
            {
                "study": {"models": ["klr"], "kernel_comparison": []},
                "solver_check": {"models": ["ssklr"]},
            },
            "solver_check.models: 'ssklr' is not one of study.models",
        ),
        (
            {"study": {"replicates": 3, "replicate_models": ["ssklr"], "strategies": ["random"]}},
            "study.replicates: the replicates compare",
        ),
        (
            {"study": {"batch_size": 3}},
            "study.batch_size: 50 added .* not a whole number of batches of 3",
        ),
        ({"study": {"batch_strategies": ["farthest"]}}, "study.batch_strategies"),
        ({"onpolicy": {"params": {"challenger": "farthest"}}}, "onpolicy.params.challenger"),
        (
            {"onpolicy": {"params": {"challenger": "diverse_b4"}}},
            "onpolicy.params.challenger: 15 queries .* not whole rounds of 4",
        ),
        ({"engines": {"objects": ["mug"]}}, "engines.objects: 'mug' is not one of the objects"),
        ({"engines": {"second": "sapien"}}, "engines.second: sapien is simulation.engine"),
        ({"engines": {"second": "bullet"}}, "engines.second"),
        ({"engines": {"test_subset": 5000}}, "engines.test_subset: 5000 test hypotheses"),
        ({"simulation": {"engine": "physx"}}, "simulation: simulation.engine must be one of"),
        ({"simulation": {"spread": 1.0}}, "simulation parameter spread is the hand's"),
        ({"simulation": {"ferrari_canny": "no"}}, "ferrari_canny must be true or false"),
        (
            {"simulation": {"ferrari_canny": False}},
            "engines.objects: the engine comparison splits by force closure",
        ),
        (
            {"hand": {"name": "robotiq"}},
            "hand.name must be one of .*'franka_hand'.*, got 'robotiq'",
        ),
        ({"hand": {"file": "no_hand.yaml"}}, "^hand.file: no_hand.yaml: no such file"),
        ({"hand": {"preshape": 3.5}}, "preshape.value must be in"),
        # runaway values: each would hang the label jobs or crash them
        ({"hand": {"pregrasp_distance": 1e6}}, "hand.pregrasp_distance: .* maximum of 0.5"),
        ({"simulation": {"timestep": 1e-9}}, "simulation.timestep: .* minimum of 0.0001"),
        ({"simulation": {"approach_speed": 1e-9}}, "simulation.approach_speed: .* minimum"),
        ({"simulation": {"timestep": True}}, "simulation.timestep: expected number, got True"),
        ({"simulation": {"timestep": float("inf")}}, "simulation.timestep: inf is greater"),
        ({"simulation": {"timestep": float("nan")}}, r"simulation.timestep must be a number in"),
        ({"simulation": {"mujoco": {"timestep": 1e-9}}}, "simulation.mujoco.timestep: .* minimum"),
        ({"simulation": {"mujoco": {"iterations": 1e12}}}, "mujoco.iterations: .* the maximum"),
        ({"simulation": {"mujoco": {"iterations": 2.5}}}, "mujoco.iterations: expected integer"),
        ({"simulation": {"mujoco": {"impratio": float("inf")}}}, "mujoco.impratio: inf is greater"),
        (
            {"simulation": {"mujoco": {"solref": [0.002, -1.0]}}},
            r"simulation.mujoco.solref\[1\] \(damping ratio\) must be a number in \[0.1, 10\]",
        ),
        (
            {"simulation": {"mujoco": {"solimp": [0.95, 0.99, -0.001]}}},
            r"simulation.mujoco.solimp\[2\] \(width\) must be a number in .* m, got -0.001",
        ),
        (
            {"simulation": {"engine": "mujoco", "mujoco": {"timestep": 0.0001}}},
            "max_steps: a trial would take 338[0-9]{2} steps, above the budget of 20000",
        ),
        ({"simulation": {"shake_time": 10, "max_steps": 100}}, "above the budget of 100"),
    ],
)
def test_bad_protocol_in_config_is_named(change, message):
    config = {**_default(), **change}
    with pytest.raises(ValueError, match=message):
        checked_config(config, SCHEMA)


def test_a_renamed_key_names_its_new_name():
    config = {**_default(), "study": {**_default()["study"], "chunk": 5}}
    del config["study"]["realizations_per_job"]
    with pytest.raises(ValueError, match="study.chunk: renamed to study.realizations_per_job"):
        checked_config(config, SCHEMA)


def test_the_study_objects_follow_the_configured_ones():
    from graspstudy.study.config import checked_config

    mesh_only = checked_config({"objects": {"hammer": {}}}, SCHEMA)
    assert mesh_only["study"]["offline"] == ["hammer"]
    assert mesh_only["onpolicy"]["objects"] == []
    both = checked_config({"objects": {"watering_can": {}, "table_tennis_paddle": {}}}, SCHEMA)
    assert both["study"]["offline"] == ["table_tennis_paddle"]
    assert both["onpolicy"]["objects"] == ["watering_can"]
    assert both["study"]["realizations_per_job"] == 20  # the schema's defaults, filled in
    assert both["onpolicy"]["params"]["seeds"] == 10
    # the second engine labels the study's objects, in the engine the labels do not use
    assert both["engines"]["objects"] == ["table_tennis_paddle", "watering_can"]
    assert both["engines"]["second"] == "mujoco" and both["engines"]["test_subset"] == 1000
    on_mujoco = checked_config(
        {"objects": {"hammer": {}}, "simulation": {"engine": "mujoco"}}, SCHEMA
    )
    assert on_mujoco["engines"]["second"] == "sapien"


def _mesh(path):
    import trimesh

    trimesh.creation.annulus(r_min=0.03, r_max=0.04, height=0.09).export(path)  # a cup wall


def test_a_config_of_one_user_mesh_plans_the_whole_study(tmp_path, monkeypatch):
    from graspstudy.study.plan import StudyPlan

    _mesh(tmp_path / "mug.stl")
    monkeypatch.chdir(tmp_path)
    config = checked_config({"objects": {"mine": {"mesh": "mug.stl"}}}, SCHEMA)
    assert "<results>/mine/curves/ssklr_uncertainty.parquet" in StudyPlan(config).study_curves()
    assert config["onpolicy"]["objects"] == []  # one object: it is the offline one


def _mesh_with_grasp_file(tmp_path, n):
    """A config of one user mesh whose hypotheses are a CSV of ``n`` grasps."""
    import pandas as pd
    from helpers import random_grasps

    _mesh(tmp_path / "mug.stl")
    grasps = pd.DataFrame(random_grasps(n), columns=["x", "y", "z", "qw", "qx", "qy", "qz"])
    grasps.to_csv(tmp_path / "mine_grasps.csv", index=False)
    config = tmp_path / "mine.yaml"
    config.write_text(
        "objects:\n  mine: {mesh: mug.stl}\nhypotheses: {file: '{object}_grasps.csv'}\n"
    )
    return config


@pytest.mark.workflow
def test_hypotheses_from_a_file_go_through_labeling_and_learning(tmp_path):
    config = _mesh_with_grasp_file(tmp_path, 6000)
    dry = snakemake(tmp_path, "--configfile", str(config), "-n", "-p")
    assert dry.returncode == 0, (dry.stdout + dry.stderr)[-3000:]
    assert "--file mine_grasps.csv" in dry.stdout
    assert "results/mine/curves/ssklr_uncertainty.parquet" in dry.stdout
    assert "MissingInputException" not in dry.stdout + dry.stderr
    stats = dry.stdout.split("Job stats:")[1].split("\n\n")[0]  # the table of jobs only
    assert "total" in stats and not re.search(r"^onpolicy", stats, re.MULTILINE)


def test_a_short_grasp_file_is_named_by_the_config_check(tmp_path, monkeypatch):
    config = yaml.safe_load(_mesh_with_grasp_file(tmp_path, 100).read_text())
    monkeypatch.chdir(tmp_path)  # a config's paths resolve against the working directory
    message = "hypotheses.file: mine_grasps.csv: 100 grasps, hypotheses.count asks for 6000"
    with pytest.raises(ValueError, match=re.escape(message)):
        checked_config(config, SCHEMA)


def test_a_missing_mesh_is_named_by_the_config_check(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ValueError, match="objects.mine.mesh: no such mesh file: data/mug.stl"):
        checked_config({"objects": {"mine": {"mesh": "data/mug.stl"}}}, SCHEMA)


@pytest.mark.parametrize(
    "entry, message",
    [
        ({"source": "thingiverse", "count": 3}, "objects.random.source: unknown source"),
        (
            {"source": "pybullet_random", "count": 3, "learnable_in": "survey.csv"},
            "objects.random.learnable_in: no such file: survey.csv",
        ),
    ],
)
def test_a_bad_object_sample_is_named_by_the_config_check(tmp_path, monkeypatch, entry, message):
    # a stand-in pybullet_data (the extra is not installed here): 12 random objects' folders
    package = tmp_path / "standin" / "pybullet_data"
    package.mkdir(parents=True)
    data = tmp_path / "data"
    for i in range(12):
        (data / "random_urdfs" / f"{i:03d}").mkdir(parents=True)
    (package / "__init__.py").write_text(f"def getDataPath():\n    return {str(data)!r}\n")
    monkeypatch.syspath_prepend(str(package.parent))
    monkeypatch.delitem(sys.modules, "pybullet_data", raising=False)
    monkeypatch.chdir(tmp_path)
    config = {"objects": {"random": entry}, "study": {"offline": ["random"]}}
    with pytest.raises(ValueError, match=message):
        checked_config(config, SCHEMA)


@pytest.mark.workflow
def test_a_mesh_path_with_a_space_and_an_apostrophe_works(tmp_path):
    folder = tmp_path / "Bob's meshes"
    folder.mkdir()
    _mesh(folder / "my mug.stl")
    config = tmp_path / "mine.yaml"
    config.write_text('objects:\n  mine: {mesh: "Bob\'s meshes/my mug.stl", density: 800}\n')
    run = snakemake(tmp_path, "results/mine/object.json", "--configfile", str(config))
    assert run.returncode == 0, (run.stdout + run.stderr)[-3000:]
    from graspstudy.geometry.objects import GraspObject

    obj = GraspObject.load(tmp_path / "results" / "mine")
    assert obj.name == "mine" and obj.mesh.is_watertight


def test_sizes_beyond_the_memory_stop_the_run_naming_the_key():
    from graspstudy.study.config import check_sizes, checked_config

    config = checked_config({**_default(), "hypotheses": {"count": 100_000_000}}, SCHEMA)
    with pytest.raises(ValueError, match=r"hypotheses.count: 100000000 needs jobs of .* GB"):
        check_sizes(config, 24_000)
    check_sizes(checked_config(_default(), SCHEMA), 24_000)  # the default study fits here


def test_an_onpolicy_challenger_that_is_no_strategy_names_its_key():
    config = {**_default(), "onpolicy": {"params": {"challenger": "diverse_b0"}}}
    with pytest.raises(ValueError, match="onpolicy.params.challenger: strategy must be"):
        checked_config(config, SCHEMA)


def test_a_yaml_alias_bomb_is_named_in_one_short_line():
    levels = ['a0: &a0 ["x","x","x","x","x","x","x","x","x"]'] + [
        f"a{k}: &a{k} [" + ",".join([f"*a{k - 1}"] * 9) + "]" for k in range(1, 9)
    ]
    text = "objects:\n  table_tennis_paddle: {}\nseed: &s\n  " + "\n  ".join(levels) + "\n"
    with pytest.raises(ValueError) as error:  # YAML keeps an alias a reference: loading is cheap
        checked_config(yaml.safe_load(text), SCHEMA)
    assert len(str(error.value)) < 200 and "holds more than 100,000 values" in str(error.value)
    assert str(error.value).startswith("seed")


@pytest.mark.workflow
def test_a_config_names_its_own_results_folder(tmp_path):
    config = tmp_path / "cup.yaml"
    config.write_text("results: results/cup\nobjects:\n  cup: {}\n")
    dry = snakemake(tmp_path, "--configfile", str(config), "-n")
    assert dry.returncode == 0, (dry.stdout + dry.stderr)[-3000:]
    planned = dry.stdout
    assert "results/cup/cup/labels.parquet" in planned
    assert "results/cup/summary.csv" in planned
    assert "results/cup/figures/cup_fig7_error_all.png" in planned
    assert " results/cup/" in planned and " results/summary.csv" not in planned


def _job_counts(dry) -> dict:
    table = (dry.stdout + dry.stderr).split("Job stats:")[1].split("total")[0]
    rows = [line.split() for line in table.splitlines()[3:] if line.strip()]
    return {row[0]: int(row[1]) for row in rows}


def _outputs(dry_run: str, rules) -> set:
    """The curve tables (not their parts) that the dry run's jobs of ``rules`` write."""
    files, rule = set(), None
    for line in dry_run.splitlines():
        head = re.match(r"^(?:local)?(?:rule|checkpoint) (\w+):$", line)
        if head:
            rule = head.group(1)
        elif rule in rules and line.strip().startswith("output:"):
            outputs = line.split(":", 1)[1].split(", ")
            files |= {f.strip() for f in outputs if "/parts/" not in f}
    return files


@pytest.mark.workflow
def test_a_curve_is_one_job_or_its_parts_and_their_merge(tmp_path):
    smoke = yaml.safe_load((ROOT / "tests" / "smoke.yaml").read_text())
    one = snakemake(tmp_path, "--configfile", str(ROOT / "tests" / "smoke.yaml"), "-n")
    assert one.returncode == 0, (one.stdout + one.stderr)[-3000:]
    whole = _job_counts(one)
    # one job per model (its family of main curves) writes the curves themselves: no merge,
    # no job per main curve
    assert "curves" not in whole and "curves_part" not in whole
    families = {
        rule: n for rule, n in whole.items() if re.fullmatch(r"curves_(?!part|replicate)\w+", rule)
    }
    # the paddle's models, and the can's replicate models (compared across objects)
    paper = {f"curves_{m}_paper" for m in smoke["study"].get("replicate_models", ["klr", "ssklr"])}
    assert set(families) == {f"curves_{m}" for m in smoke["study"]["models"]} | paper
    main = _outputs(one.stdout, families)
    assert "results/table_tennis_paddle/curves/ssklr_uncertainty.parquet" in main
    smoke["study"]["realizations_per_job"] = 3  # 6 realizations: two parts a curve
    config = tmp_path / "parts.yaml"
    config.write_text(yaml.safe_dump(smoke))
    two = snakemake(tmp_path, "--configfile", str(config), "-n")
    assert two.returncode == 0, (two.stdout + two.stderr)[-3000:]
    parts = _job_counts(two)
    assert not set(parts) & set(families)  # parts and their merges instead of families
    assert parts["curves"] == len(main)
    assert parts["curves_part"] == 2 * parts["curves"]
    # a replicate's family holds one curve per strategy
    strategies = len(smoke["study"].get("strategies", ["random", "uncertainty"]))
    assert "curves_part_replicate" not in whole
    assert parts["curves_replicate"] == strategies * whole["curves_replicate_family"]
    assert "results/table_tennis_paddle/curves/parts/ssklr_uncertainty_1.parquet" in two.stdout


@pytest.mark.workflow
def test_the_hand_block_reaches_every_simulating_job(tmp_path):
    dry = snakemake(
        tmp_path,
        "--configfile",
        str(ROOT / "config.yaml"),
        str(ROOT / "workflow" / "configs" / "parallel_jaw.yaml"),
        "-n",
        "-p",
    )
    assert dry.returncode == 0, (dry.stdout + dry.stderr)[-3000:]
    labels = [line for line in dry.stdout.splitlines() if "graspstudy label " in line]
    assert labels and all('"hand": {"name": "franka_hand"}' in line for line in labels)
    assert "results/parallel_jaw/table_tennis_paddle/curves" in dry.stdout


@pytest.mark.parametrize(
    "results, message",
    [
        ("/", "is the working directory or holds it"),
        (".", "is the working directory or holds it"),
        ("..", "leaves the working directory"),
        ("../../tmp/x", "leaves the working directory"),
        ("results/../..", "leaves the working directory"),
        ("docs", "inside the project's docs: its files are tracked"),
        ("src/graspstudy", "inside the project's src"),
        ("workflow", "inside the project's workflow"),
        ("--help", "reads as an option"),
    ],
)
def test_a_results_folder_is_a_folder_of_outputs_only(results, message):
    with pytest.raises(ValueError, match=f"results: .*{re.escape(message)}"):
        checked_config({**_default(), "results": results}, SCHEMA)


def test_a_results_folder_elsewhere_or_of_its_own_is_taken(tmp_path):
    for results in ("results", "results/mug", str(tmp_path / "out")):
        assert checked_config({**_default(), "results": results}, SCHEMA)["results"] == results


def test_no_object_is_named_like_a_folder_of_its_results():
    from graspstudy.study.config import check_results_folder

    for name, whose in (("logs", "own"), ("figures", "own"), ("wide_grid", "other configuration")):
        config = {"results": "results", "objects": {name: {}}}
        with pytest.raises(
            ValueError, match=f"objects: '{name}' is also a folder of results .*{whose}"
        ):
            check_results_folder(config, ROOT, ROOT)
    check_results_folder({"results": "results", "objects": {"mug": {}}}, ROOT, ROOT)


def test_a_bad_hand_stops_the_run_with_one_config_prefix():
    from snakemake.exceptions import WorkflowError

    from graspstudy.study.config import checked_config_or_stop

    with pytest.raises(WorkflowError) as stop:
        checked_config_or_stop({**_default(), "hand": {"file": "no_hand.yaml"}}, SCHEMA)
    assert str(stop.value).startswith("config: hand.file: no_hand.yaml: no such file")


def test_a_run_says_which_analyses_its_config_turns_on():
    from graspstudy.study.config import analyses_on

    default = analyses_on(
        checked_config(yaml.safe_load((ROOT / "config.yaml").read_text()), SCHEMA)
    )
    assert "robust labels x5" in default and "on-policy watering_can" in default
    own = analyses_on(checked_config({"objects": {"mug": {}}}, SCHEMA))
    assert own.startswith("graspstudy: 1 object;") and "robust labels off" in own
    assert "models klr, ssklr, selftraining;" in own and "on-policy off" in own


def _wide_replicated():
    config = _default()
    for name in ("replicated", "wide_replicated"):
        extra = yaml.safe_load((ROOT / "workflow" / "configs" / f"{name}.yaml").read_text())
        for key, value in extra.items():
            config[key] = {**config.get(key, {}), **value} if isinstance(value, dict) else value
    return config


@pytest.mark.parametrize(
    "arm, comparison, message",
    [
        ({"model": "klr", "bandwidth_scale": [1], "epsilon": [1], "n_neighbors": [10]},
         None, "arms.bad: n_neighbors is for the SSKLR models, not klr"),
        ({"model": "ssklr", "bandwidth_scale": [1], "epsilon": [1], "n_neighbors": [10]},
         None, "arms.bad: unlabeled_weight needs ssklr"),
        ({"model": "ssklr", "kernel": "two_hop", "bandwidth_scale": [1], "epsilon": [1],
          "n_neighbors": [10], "unlabeled_weight": [1]}, None, "two-hop kernel is KLR's"),
        (None, ["ssklr", "klr_coarse"], r"comparisons\[7\]: no arm 'klr_coarse'"),
    ],
)  # fmt: skip
def test_a_bad_arm_of_the_wider_grid_taken_apart_is_named(arm, comparison, message):
    config = _wide_replicated()
    checked_config(config, SCHEMA)  # the config as it ships is valid
    section = config["study"]["wide_replicated"]
    if arm:
        section["arms"]["bad"] = arm
    if comparison:
        section["comparisons"].append(comparison)
    with pytest.raises(ValueError, match=message):
        checked_config(config, SCHEMA)
