"""What each phase of the grasp trial costs and which labels its length decides.

    taskset -c 0 python benchmarks/trial_phases.py RESULTS [--every 20] [--objects ...]
        [--variant NAME KEY=VALUE ...]

For each object of a finished run (``RESULTS/{object}/`` with object.json, hypotheses.parquet
and labels.parquet), every ``--every``-th hypothesis is executed again as the label stage
does (the study's seed and simulation settings, ``simulation:`` of ``--config``), first as
it is, then with each variant of the trial's parameters. Per object and variant: the steps
and seconds the trials took, the share of grasps whose success and outcome are the run's
labels, and how each changed label moved (outcome before -> after). The plain row must
agree with the run on every grasp: it is the check that the benchmark executes what the
label stage did.

The default variants move the start by 0.1 micrometre (the simulation's own sensitivity: a
trial is a chaotic system, and every change of its path moves labels at least that much),
shorten one phase each (the approach, the shake to one cycle, the hold test to 0.1 s an
axis, the lift, the drop watch) and stop a trial once it cannot succeed (``success_only``,
what the robust labels' noisy executions do: its path is the same up to there).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import pandas as pd  # noqa: E402
import yaml  # noqa: E402

from graspstudy.base.grasps import GRASP_COLUMNS  # noqa: E402
from graspstudy.base.io import read_table  # noqa: E402
from graspstudy.base.seeds import derive_seed  # noqa: E402
from graspstudy.geometry.objects import GraspObject  # noqa: E402
from graspstudy.sim.sapien_scene import SapienScene  # noqa: E402
from graspstudy.sim.trial import simulate_grasps  # noqa: E402

VARIANTS = {
    # the same trial with its start moved by 0.1 micrometre (the hand starts that much
    # farther back): how far the labels move when nothing but rounding changes
    "start 0.1 um back": {"hand": {"pregrasp_distance": 0.1000001}},
    "approach 0.45 m/s": {"approach_speed": 0.45},
    "shake one cycle": {"shake_time": 0.5},
    "hold 0.1 s an axis": {"hold_time": 0.1},
    "lift 0.25 s": {"lift_time": 0.25},
    "lost after 0.05 s": {"lost_time": 0.05},
    "stop once failed": {"success_only": True},
}


class Steps:
    """Counts the physics steps of every trial scene built while it is active."""

    def __init__(self):
        self.count, self.original = 0, SapienScene.step

    def __enter__(self):
        counter, original = self, self.original

        def step(scene, gravity=None):
            counter.count += 1
            original(scene, gravity)

        SapienScene.step = step
        return self

    def __exit__(self, *exc):
        SapienScene.step = self.original


def parse_variant(words):
    name, settings = words[0], {}
    for word in words[1:]:
        key, value = word.split("=", 1)
        settings[key] = yaml.safe_load(value)
    return name, settings


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    parser.add_argument("--config", type=Path, default=Path("config.yaml"))
    parser.add_argument("--every", type=int, default=20)
    parser.add_argument("--objects", nargs="+")
    parser.add_argument("--variant", nargs="+", action="append", metavar="NAME KEY=VALUE")
    parser.add_argument("--output", type=Path, help="write the table (CSV) here too")
    args = parser.parse_args()
    config = yaml.safe_load(args.config.read_text())
    params = dict(config.get("simulation", {}))
    params.pop("noise", None)
    variants = {"as the run": {}}
    variants.update(dict(map(parse_variant, args.variant)) if args.variant else VARIANTS)
    objects = args.objects or sorted(p.parent.name for p in args.results.glob("*/labels.parquet"))
    rows, moves = [], []
    for name in objects:
        folder = args.results / name
        obj = GraspObject.load(folder / "object.json")
        hypotheses = read_table(folder / "hypotheses.parquet", ("id", *GRASP_COLUMNS))
        labels = pd.read_parquet(folder / "labels.parquet").set_index("id")
        sample = hypotheses.iloc[:: args.every]
        poses, ids = sample[list(GRASP_COLUMNS)].to_numpy(), sample["id"].to_numpy()
        seed = derive_seed(config.get("seed", 0), name, "labels")
        simulate_grasps(obj, poses[:1], seed=seed, ids=ids[:1], **params)  # the hand, once
        truth = labels.loc[ids]
        for variant, settings in variants.items():
            with Steps() as steps:
                start = time.perf_counter()
                table = simulate_grasps(obj, poses, seed=seed, ids=ids, **params, **settings)
                seconds = time.perf_counter() - start
            same_success = table["success"].to_numpy() == truth["success"].to_numpy()
            same = same_success & (table["outcome"].to_numpy() == truth["outcome"].to_numpy())
            rows.append(
                {
                    "object": name,
                    "variant": variant,
                    "grasps": len(ids),
                    "steps": steps.count,
                    "seconds": round(seconds, 2),
                    "success_identical": same_success.mean(),
                    "label_identical": same.mean(),
                    "held": int(table["success"].sum()),
                    "held_before": int(truth["success"].sum()),
                }
            )
            for before, after in zip(truth["outcome"][~same], table["outcome"][~same]):
                moves.append({"object": name, "variant": variant, "move": f"{before} -> {after}"})
    table = pd.DataFrame(rows)
    plain = table[table["variant"] == "as the run"].set_index("object")
    table["steps_share"] = (table["steps"] / table["object"].map(plain["steps"])).round(3)
    print(table.to_string(index=False))
    if moves:
        counts = pd.DataFrame(moves).value_counts().rename("grasps").reset_index()
        print()
        print(counts.to_string(index=False))
    if args.output is not None:
        table.to_csv(args.output, index=False)


if __name__ == "__main__":
    main()
