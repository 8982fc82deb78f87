"""Hypotheses from a file of another sampler's grasps: read by column name, checked row by
row, sampled with a seed."""

import numpy as np
import pandas as pd
import pytest
from helpers import random_grasps

from graspstudy import GRASP_COLUMNS
from graspstudy.geometry.grasp_files import hypotheses_from_file, read_grasp_file

SCALAR_LAST = ["x", "y", "z", "qx", "qy", "qz", "qw"]


def _grasps(n=20, seed=0):
    return pd.DataFrame(random_grasps(n, seed), columns=GRASP_COLUMNS)


def test_a_parquet_file_of_poses_becomes_hypotheses_with_row_ids(tmp_path):
    grasps = _grasps()
    grasps.to_parquet(tmp_path / "grasps.parquet")
    table = hypotheses_from_file(tmp_path / "grasps.parquet", 20)
    assert list(table.columns) == ["id", "source_id", *GRASP_COLUMNS]
    np.testing.assert_array_equal(table["id"], np.arange(20))
    np.testing.assert_array_equal(table["source_id"], np.arange(20))
    np.testing.assert_array_equal(table[list(GRASP_COLUMNS)], grasps)


def test_a_scalar_last_csv_with_its_own_ids_is_reordered_by_name(tmp_path):
    grasps = _grasps()
    grasps[SCALAR_LAST].assign(id=np.arange(100, 120)).to_csv(tmp_path / "g.csv", index=False)
    table = read_grasp_file(tmp_path / "g.csv")
    np.testing.assert_array_equal(table["source_id"], np.arange(100, 120))
    np.testing.assert_allclose(table[list(GRASP_COLUMNS)], grasps, rtol=1e-15)


def test_quaternions_take_the_canonical_sign(tmp_path):
    grasps = _grasps()
    flipped = grasps.copy()
    flipped.loc[::2, ["qw", "qx", "qy", "qz"]] *= -1
    flipped.to_parquet(tmp_path / "g.parquet")
    table = read_grasp_file(tmp_path / "g.parquet")
    assert (table["qw"] >= 0).all()
    np.testing.assert_array_equal(table[list(GRASP_COLUMNS)], grasps)


def test_a_larger_file_gives_a_seeded_sample_in_file_order(tmp_path):
    _grasps(50).to_parquet(tmp_path / "g.parquet")
    first = hypotheses_from_file(tmp_path / "g.parquet", 10, seed=3)
    again = hypotheses_from_file(tmp_path / "g.parquet", 10, seed=3)
    other = hypotheses_from_file(tmp_path / "g.parquet", 10, seed=4)
    assert first.equals(again) and not first.equals(other)
    assert first["source_id"].is_monotonic_increasing and first["source_id"].is_unique


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda g: g.assign(score=1.0), r"g.parquet: unknown column 'score'; expected columns"),
        (lambda g: g.drop(columns="qz"), r"g.parquet: no column qz"),
        (lambda g: g.assign(id=[0, 1] * 10), r"g.parquet: id 0 appears more than once"),
        (lambda g: g.assign(id=0.5), r"g.parquet: column id holds float64 values"),
        (
            lambda g: g.assign(qw=g["qw"].where(g.index != 4, 2.0)),
            r"g.parquet: row 4 has a quaternion of norm",
        ),
        (
            lambda g: g.assign(x=g["x"].where(g.index != 2, np.nan)),
            r"g.parquet: row 2 has a non-finite value",
        ),
        # silent wrong answers once: a far position standardized to 0, an id that wraps
        (
            lambda g: g.assign(x=g["x"].where(g.index != 3, 1e300)),
            r"g.parquet: row 3's position .* lies over 10 m from the object's origin",
        ),
        (
            lambda g: g.assign(id=np.arange(20, dtype=np.uint64) + np.uint64(2**63 - 10)),
            r"g.parquet: row 10 has id 9223372036854775808, above 2\^63 - 1",
        ),
        (lambda g: g.assign(y=["0.0"] * 5 + ["abc"] * 15), r"g.parquet: row 5 has y 'abc', not a"),
        (lambda g: g.assign(**{"c" * 100_000: 1.0}), r"g.parquet: unknown column '[c.]{78}'; "),
    ],
)
def test_a_bad_file_is_named_with_its_column_or_row(tmp_path, change, message):
    change(_grasps()).to_parquet(tmp_path / "g.parquet")
    with pytest.raises(ValueError, match=message):
        read_grasp_file(tmp_path / "g.parquet")


def test_too_few_grasps_a_missing_file_or_another_format_are_named(tmp_path):
    _grasps(20).to_parquet(tmp_path / "g.parquet")
    with pytest.raises(ValueError, match=r"g.parquet: 20 grasps, hypotheses.count asks for 30"):
        hypotheses_from_file(tmp_path / "g.parquet", 30)
    with pytest.raises(ValueError, match=r"none.parquet: no such file"):
        read_grasp_file(tmp_path / "none.parquet")
    with pytest.raises(ValueError, match=r"g.json: a grasp file is .parquet or .csv"):
        read_grasp_file(tmp_path / "g.json")


def test_a_file_of_more_grasps_than_a_run_can_check_is_refused_unread(tmp_path, monkeypatch):
    from graspstudy.geometry import grasp_files

    monkeypatch.setattr(grasp_files, "MAX_GRASPS", 15)
    monkeypatch.setattr(grasp_files, "read_table", None)  # never read
    for suffix in (".parquet", ".csv"):
        path = tmp_path / f"g{suffix}"
        grasps = _grasps(20)
        grasps.to_parquet(path) if suffix == ".parquet" else grasps.to_csv(path, index=False)
        with pytest.raises(ValueError, match=f"g{suffix}: 20 grasps, more than 15: give a sample"):
            read_grasp_file(path)
