"""Do MuJoCo's contact settings decide where the engines disagree? The grasps SAPIEN holds
and MuJoCo does not, labeled again in MuJoCo under variants of ``simulation.mujoco``.

    python benchmarks/engine_settings.py [results] [--grasps 150]

Reads a default study's ``{object}/labels.parquet`` (SAPIEN) and ``engine_labels.parquet``
(MuJoCo) for the paddle and the watering can, takes the first ``--grasps`` grasps held in
SAPIEN only, and prints per variant the share MuJoCo now holds and its outcomes. A setting
that turns most of them into holds is where the disagreement comes from; none doing so
points at the engines' contact models themselves.
"""

import argparse
from pathlib import Path

import pandas as pd
import yaml

from graspstudy.base.grasps import GRASP_COLUMNS
from graspstudy.base.seeds import derive_seed
from graspstudy.geometry.objects import GraspObject
from graspstudy.sim.trial import simulate_grasps

VARIANTS = {
    "study settings": {},
    "impratio 100": {"impratio": 100.0},
    "softer contacts (solref 0.02 s)": {"solref": [0.02, 1.0]},
    "rolling friction (condim 6)": {"condim": 6},
    "point contacts (condim 3)": {"condim": 3},
    "torsional friction 2 cm": {"torsional_friction": 0.02},
    "timestep 1 ms": {"timestep": 0.001, "solref": [0.002, 1.0]},
}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="?", type=Path, default=Path("results"))
    parser.add_argument("--config", type=Path, default=Path("config.yaml"))
    parser.add_argument("--grasps", type=int, default=150)
    args = parser.parse_args()
    config = yaml.safe_load(args.config.read_text())
    simulation = dict(config.get("simulation") or {})
    print(f"{'object':>20} {'variant':>32} {'grasps':>6} {'held':>6}  outcomes")
    for name in ("table_tennis_paddle", "watering_can"):
        folder = args.results / name
        first = pd.read_parquet(folder / "labels.parquet").set_index("id")
        second = pd.read_parquet(folder / "engine_labels.parquet").set_index("id")
        ids = second.index[first.loc[second.index, "success"].to_numpy() & ~second["success"]]
        ids = ids[: args.grasps]
        poses = pd.read_parquet(folder / "hypotheses.parquet").set_index("id")
        poses = poses.loc[ids, list(GRASP_COLUMNS)].to_numpy()
        obj = GraspObject.load(folder)
        seed = derive_seed(config.get("seed", 0), name, "labels")  # the label stage's
        for variant, settings in VARIANTS.items():
            params = {**simulation, "engine": "mujoco", "mujoco": settings}
            table = simulate_grasps(obj, poses, seed=seed, ids=ids.to_numpy(), **params)
            counts = ", ".join(f"{k} {v}" for k, v in table["outcome"].value_counts().items())
            print(
                f"{name:>20} {variant:>32} {len(ids):>6} {table['success'].mean():>6.1%}  {counts}",
                flush=True,
            )


if __name__ == "__main__":
    main()
