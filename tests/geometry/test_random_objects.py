"""pybullet's random objects as a source: read as pybullet ships them (a stand-in package
with the same layout here; the real set where pybullet is installed), sampled by seed, and
bad entries named before any work."""

import importlib.util
import sys
import types

import numpy as np
import pandas as pd
import pytest
import trimesh
import yaml
from runner import ROOT

from graspstudy.geometry import random_objects
from graspstudy.geometry.objects import object_from_spec
from graspstudy.geometry.random_objects import expand_samples, random_object, sample
from graspstudy.study.config import checked_config

SCHEMA = ROOT / "workflow" / "schemas" / "config.schema.yaml"

URDF = """<robot name="blob{i:03d}">
  <link name="random_obj_{i:03d}">
    <contact><lateral_friction value="0.8"/></contact>
    <inertial><mass value="0.1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <collision><geometry><mesh filename="{i:03d}.obj" scale="0.01 0.01 0.01"/></geometry>
    </collision>
  </link>
</robot>
"""


@pytest.fixture
def fake_pybullet_data(tmp_path, monkeypatch):
    """A pybullet_data package of 12 random objects, two overlapping boxes each (units of
    1 cm after the URDF's 0.01 scale)."""
    root = tmp_path / "pybullet_data"
    for i in range(12):
        folder = root / "random_urdfs" / f"{i:03d}"
        folder.mkdir(parents=True)
        a = trimesh.creation.box(extents=[4 + i % 3, 3, 2])
        b = trimesh.creation.box(extents=[2, 6, 2])
        b.apply_translation([1, 1, 0])
        trimesh.util.concatenate([a, b]).export(folder / f"{i:03d}.obj")
        (folder / f"{i:03d}.urdf").write_text(URDF.format(i=i))
    module = types.ModuleType("pybullet_data")
    module.getDataPath = lambda: str(root)
    monkeypatch.setitem(sys.modules, "pybullet_data", module)
    return root


def test_an_object_is_its_convex_pieces_with_the_urdfs_mass_and_friction(fake_pybullet_data):
    obj = random_object("pybullet_random_004", 4)
    assert len(obj.parts) == 2 and all(p.is_convex for p in obj.parts)
    assert obj.friction == 0.8
    # the pieces overlap: the mass counts the overlap once and is the URDF's
    assert obj.mass == pytest.approx(0.1, rel=1e-6)
    assert obj.extents == pytest.approx([0.05, 0.06, 0.02], abs=1e-6)
    assert object_from_spec("x", {"source": "pybullet_random", "index": 4}).mass == pytest.approx(
        0.1, rel=1e-6
    )


def test_a_sample_is_seeded_and_expands_into_named_members(fake_pybullet_data):
    entry = {"source": "pybullet_random", "count": 5, "seed": 3}
    objects, members = expand_samples({"random": entry, "mug": {}})
    assert objects == expand_samples({"random": entry, "mug": {}})[0]
    assert len(members["random"]) == 5 and "mug" in objects and "random" not in objects
    assert all(
        objects[m] == {"source": "pybullet_random", "index": int(m[-3:])} for m in members["random"]
    )
    assert sample({**entry, "seed": 4}, "objects.random") != sample(entry, "objects.random")


def test_the_config_names_the_members_where_it_named_the_sample(fake_pybullet_data):
    config = {
        "objects": {"random": {"source": "pybullet_random", "count": 3, "seed": 0}},
        "study": {
            "offline": ["random"],
            "models": ["klr"],
            "kernel_comparison": [],
            "folds": 3,
            "train_sets": 2,
            "initial": 4,
            "added": 4,
        },
        "hypotheses": {"count": 600},
        "dataset": {"per_class": 12, "unlabeled": 300},
        "onpolicy": {"objects": []},
    }
    checked = checked_config(config, SCHEMA)
    names = list(checked["objects"])
    assert len(names) == 3 and all(n.startswith("pybullet_random_") for n in names)
    assert checked["study"]["offline"] == names == checked["study"]["across_objects"]


def _learnability(path, learnable):
    pd.DataFrame(
        {
            "object": [f"pybullet_random_{i:03d}" for i in range(len(learnable))],
            "learnable": learnable,
        }
    ).to_csv(path, index=False)
    return str(path)


def test_a_sample_from_a_survey_draws_only_its_learnable_objects(fake_pybullet_data, tmp_path):
    table = _learnability(tmp_path / "learnability.csv", [True, False, True, True, False])
    drawn = sample({"count": 3, "seed": 0, "learnable_in": table}, "objects.random")
    assert drawn == [0, 2, 3]


@pytest.mark.parametrize(
    "entry, message",
    [
        ({"source": "shapenet", "count": 2}, "objects.random.source: unknown source 'shapenet'"),
        (
            {"source": "pybullet_random", "count": 13},
            "objects.random.count: 13 objects asked for, pybullet's random set holds 12",
        ),
        ({"source": "pybullet_random", "index": 12}, "objects.random.index: 12 is not an object"),
        (
            {"source": "pybullet_random", "count": 2, "scale": 2},
            "objects.random.scale: not a key of a pybullet_random entry",
        ),
        (
            {"source": "pybullet_random", "count": 2, "learnable_in": "nowhere.csv"},
            "objects.random.learnable_in: no such file: nowhere.csv",
        ),
    ],
)
def test_a_bad_sample_is_named(fake_pybullet_data, entry, message):
    with pytest.raises(ValueError, match=message):
        expand_samples({"random": entry})


def test_too_few_learnable_objects_for_the_sample_are_named(fake_pybullet_data, tmp_path):
    table = _learnability(tmp_path / "learnability.csv", [True, False, True])
    with pytest.raises(
        ValueError,
        match=r"objects.random.count: 5 objects asked for, .*"
        r"learnability.csv marks 2 of its objects learnable",
    ):
        expand_samples({"random": {"source": "pybullet_random", "count": 5, "learnable_in": table}})


def test_without_pybullet_the_error_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "pybullet_data", None)  # import fails
    config = yaml.safe_load((ROOT / "config.yaml").read_text())
    config["objects"]["random"] = {"source": "pybullet_random", "count": 2}
    with pytest.raises(ValueError, match=r"needs pybullet: pip install '\.\[objects\]'"):
        checked_config(config, SCHEMA)


@pytest.mark.skipif(
    importlib.util.find_spec("pybullet_data") is None,
    reason="pybullet (the extra '.[objects]') is not installed",
)
def test_the_real_set_reads_as_the_docs_state():
    assert random_objects.set_size() == 1000
    info = random_objects.urdf_properties(17)
    assert (info["mass"], info["friction"], info["scale"]) == (0.1, 1.0, 0.015)
    obj = random_object("pybullet_random_017", 17)
    assert obj.mass == pytest.approx(0.1, rel=1e-6)
    assert 0.05 < float(np.max(obj.extents)) < 0.15


def test_a_survey_judged_for_a_larger_protocol_is_refused(fake_pybullet_data, tmp_path):
    path = tmp_path / "learnability.csv"
    pd.DataFrame(
        {
            "object": ["pybullet_random_000", "pybullet_random_001"],
            "learnable": [True, True],
            "study_hypotheses": [2000, 2000],
            "per_class": [100, 100],
        }
    ).to_csv(path, index=False)
    config = {
        "objects": {"random": {"source": "pybullet_random", "count": 2, "learnable_in": str(path)}},
        "hypotheses": {"count": 1000},
        "dataset": {"per_class": 100, "unlabeled": 500},
        "study": {"offline": ["random"]},
        "onpolicy": {"objects": []},
    }
    with pytest.raises(
        ValueError,
        match=r"objects.random.learnable_in: .* judged its objects "
        r"learnable for 2000 hypotheses and 100 labeled per "
        r"class; this study has 1000",
    ):
        checked_config(config, SCHEMA)


def test_a_member_shipped_broken_is_replaced_and_named(fake_pybullet_data):
    obj = fake_pybullet_data / "random_urdfs" / "003" / "003.obj"
    obj.write_text(
        "\n".join(
            "v nan nan nan" if line.startswith("v ") else line
            for line in obj.read_text().splitlines()
        )
    )
    drawn = [sample({"count": 11, "seed": s}, "objects.random") for s in range(5)]
    assert all(len(d) == 11 and 3 not in d for d in drawn)
    with pytest.raises(
        ValueError, match="objects.random.count: 12 objects asked for, .*1 of them are broken"
    ):
        sample({"count": 12, "seed": 0}, "objects.random")
    with pytest.raises(ValueError, match="objects.one.index: 3: its OBJ's vertices are not"):
        expand_samples({"one": {"source": "pybullet_random", "index": 3}})
