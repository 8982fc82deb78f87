"""MuJoCo's settings against the labels: has the timestep converged, and does any contact
setting decide where the engines disagree?

    python benchmarks/engine_settings.py [results] [--config config.yaml] [--grasps 120] \
        [--output DIR]      # also DIR/engine_steps.csv and DIR/engine_variants.csv

Reads a default study's results (SAPIEN's ``{object}/labels.parquet``, MuJoCo's
``engine_labels.parquet``) for the paddle and the watering can.

1. Convergence: the first ``--grasps`` labeled grasps in MuJoCo at steps of 2, 1, 0.5 and
   0.25 ms (contacts always two steps stiff): the share held, the agreement with SAPIEN's
   labels and with the finest step's, and the seconds each took.
2. Disagreements: the grasps SAPIEN holds and MuJoCo does not (at most ``--grasps``),
   labeled again in MuJoCo under variants of ``simulation.mujoco``: the share it now holds
   and its outcomes. A setting that turns most of them into holds is where the disagreement
   comes from; none doing so points at the engines' contact models themselves.
"""

import argparse
import json
import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from graspstudy.base.grasps import GRASP_COLUMNS
from graspstudy.base.io import write_csv
from graspstudy.base.seeds import derive_seed
from graspstudy.geometry.objects import GraspObject
from graspstudy.sim.trial import simulate_grasps

STEPS = (0.002, 0.001, 0.0005, 0.00025)  # s
VARIANTS = {
    "study settings": {},
    "softer contacts (solref 0.02 s)": {"solref": [0.02, 1.0]},
    "noslip post-pass (10 iterations)": {"noslip_iterations": 10},
    "impratio 100": {"impratio": 100.0},
    "point contacts (condim 3)": {"condim": 3},
    "rolling friction (condim 6)": {"condim": 6},
    "torsional friction 2 cm": {"torsional_friction": 0.02},
}


def label(obj, poses, ids, seed, simulation, settings):
    params = {**simulation, "engine": "mujoco", "mujoco": settings}
    start = time.perf_counter()
    table = simulate_grasps(obj, poses, seed=seed, ids=ids, **params)
    return table, time.perf_counter() - start


def convergence(name, obj, folder, hypotheses, first, seed, simulation, n):
    ids = np.array(json.loads((folder / "dataset.json").read_text())["labeled"][:n])
    poses = hypotheses.loc[ids, list(GRASP_COLUMNS)].to_numpy()
    runs = {}
    for step in STEPS:
        settings = {**simulation.get("mujoco", {}), "timestep": step, "solref": [2 * step, 1.0]}
        runs[step] = label(obj, poses, ids, seed, simulation, settings)
    finest = runs[STEPS[-1]][0]["success"].to_numpy()
    sapien = first.loc[ids, "success"].to_numpy()
    rows = []
    for step, (table, seconds) in runs.items():
        held = table["success"].to_numpy()
        print(
            f"{name:>20} {step * 1000:>7.2f} {len(ids):>6} {held.mean():>6.1%} "
            f"{(held == sapien).mean():>12.1%} {(held == finest).mean():>12.1%} {seconds:>8.1f}",
            flush=True,
        )
        rows.append(
            {"object": name, "engine": "mujoco", "timestep": step, "grasps": len(ids),
             "held": held.mean(), "agree_sapien": (held == sapien).mean(),
             "agree_finest": (held == finest).mean(), "seconds": seconds}
        )  # fmt: skip
    print(f"{name:>20} {'sapien':>7} {len(ids):>6} {sapien.mean():>6.1%}")
    rows.append({"object": name, "engine": "sapien", "grasps": len(ids), "held": sapien.mean()})
    return rows


def disagreements(name, obj, hypotheses, first, second, seed, simulation, n):
    both = first.loc[second.index, "success"].to_numpy()
    ids = second.index[both & ~second["success"].to_numpy()][:n].to_numpy()
    poses = hypotheses.loc[ids, list(GRASP_COLUMNS)].to_numpy()
    rows = []
    for variant, settings in VARIANTS.items():
        table, _ = label(
            obj, poses, ids, seed, simulation, {**simulation.get("mujoco", {}), **settings}
        )
        counts = ", ".join(f"{k} {v}" for k, v in table["outcome"].value_counts().items())
        print(
            f"{name:>20} {variant:>34} {len(ids):>6} {table['success'].mean():>6.1%}  {counts}",
            flush=True,
        )
        rows.append(
            {"object": name, "variant": variant, "grasps": len(ids),
             "held": table["success"].mean(), "outcomes": counts}
        )  # fmt: skip
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="?", type=Path, default=Path("results"))
    parser.add_argument("--config", type=Path, default=Path("config.yaml"))
    parser.add_argument("--grasps", type=int, default=120)
    parser.add_argument("--output", type=Path, help="a folder for the two tables (CSV)")
    args = parser.parse_args()
    config = yaml.safe_load(args.config.read_text())
    simulation = dict(config.get("simulation") or {})
    objects = ("table_tennis_paddle", "watering_can")
    data = {}
    for name in objects:
        folder = args.results / name
        seed = derive_seed(config.get("seed", 0), name, "labels")  # the label stage's
        data[name] = (
            GraspObject.load(folder),
            folder,
            pd.read_parquet(folder / "hypotheses.parquet").set_index("id"),
            pd.read_parquet(folder / "labels.parquet").set_index("id"),
            pd.read_parquet(folder / "engine_labels.parquet").set_index("id"),
            seed,
        )
    print(f"{'object':>20} {'step ms':>7} {'grasps':>6} {'held':>6} {'vs sapien':>12} "
          f"{'vs finest':>12} {'seconds':>8}")  # fmt: skip
    steps, variants = [], []
    for name, (obj, folder, hypotheses, first, _, seed) in data.items():
        steps += convergence(name, obj, folder, hypotheses, first, seed, simulation, args.grasps)
    print(
        f"\n{'object':>20} {'variant (held in SAPIEN only)':>34} {'grasps':>6} {'held':>6}"
        "  outcomes"
    )
    for name, (obj, _, hypotheses, first, second, seed) in data.items():
        variants += disagreements(
            name, obj, hypotheses, first, second, seed, simulation, args.grasps
        )
    if args.output:
        write_csv(pd.DataFrame(steps), args.output / "engine_steps.csv")
        write_csv(pd.DataFrame(variants), args.output / "engine_variants.csv")


if __name__ == "__main__":
    main()
