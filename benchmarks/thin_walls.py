"""Thin walls in both engines: can closing fingers pass through one, and why does a pinch
from straight above across a vessel's wall end without contact?

    python benchmarks/thin_walls.py [--output DIR]   # also DIR/tunnelling.csv, DIR/pinches.csv

1. Tunnelling: a slab 0.5-3 mm thick across the closing axis, the hand from above with the
   slab between finger 3 and fingers 1 and 2, closed at the study's speed (3 rad/s) and at
   10 and 20 rad/s (the top of the hand's closing-speed range). A finger that passed through
   the slab ends fully closed (2.44 rad) touching nothing.
2. The pinch across a wall at y = 0 (grasp x along world y, closing along world x, approach
   down), on the -x and the +x wall of the mug, cup, bowl and pot, at depths 0-4 cm below
   the rim: its outcome, how far short of the grasp pose the guarded approach stopped and
   which hand parts touched first.
"""

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.spatial.transform import Rotation

from graspstudy import make_object
from graspstudy.base.io import write_csv
from graspstudy.sim.engines import ENGINES, configure_engine
from graspstudy.sim.hand import hand_of
from graspstudy.sim.trial import GraspTrial, check_sim_params

PROXIMAL_JOINTS = hand_of().closing_joints  # the Barrett's flexion joints

DOWN = Rotation.from_matrix(np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1]], float))
QUATERNION = DOWN.as_quat(scalar_first=True)  # columns: grasp x, y (closing), z (approach)


def trial(obj, position, engine, **params):
    p = check_sim_params({"engine": engine, **params})
    configure_engine(p)
    return GraspTrial(obj, np.array([*position, *QUATERNION]), p, np.random.default_rng(0))


def tunnelling() -> list[dict]:
    print("wall mm  engine  close rad/s  proximal (f1 f2 f3)  touching")
    rows = []
    for thickness in (0.0005, 0.001, 0.002, 0.003):
        slab = make_object("box", extents=(thickness, 0.2, 0.1))
        for engine in ENGINES:
            for speed in (3.0, 10.0, 20.0):  # rad/s: the study's, and up to the range's top
                t = trial(slab, (0, 0, 0.04), engine, hand={"close_speed": speed})
                t._step()
                t._approach()
                t._close()
                scene = t.scene
                proximal = [float(scene.qpos()[scene.index[n]]) for n in PROXIMAL_JOINTS]
                angles = " ".join(f"{a:.2f}" for a in proximal)
                touching = ",".join(sorted(scene.contacts()[0])) or "nothing"
                print(
                    f"{thickness * 1000:7.1f}  {engine:6s}  {speed:11.0f}  {angles:>19s}  "
                    f"{touching}"
                )
                rows.append(
                    {"wall_mm": thickness * 1000, "engine": engine, "close_speed": speed,
                     **{f"proximal_{k + 1}": a for k, a in enumerate(proximal)},
                     "touching": touching}
                )  # fmt: skip
    return rows


def wall_x(mesh, side, top):
    """The middle of the wall at y = 0 on the ``side`` (+1 or -1) of x, 5 mm below the rim."""
    start = np.array([side * 1.0, 0.0, top - 0.005])
    hits, _, _ = mesh.ray.intersects_location([start], [[-side, 0.0, 0.0]])
    along = np.sort(side * hits[:, 0])[::-1]
    return side * (along[0] + along[1]) / 2, along[0] - along[1]


def pinches() -> list[dict]:
    print("\nobject  wall mm  side  engine  depth cm  outcome  approach short mm  first touch")
    rows = []
    for name in ("mug", "cup", "bowl", "pot"):
        obj = make_object(name)
        top = obj.mesh.bounds[1, 2]
        for side in (-1, 1):
            x, thickness = wall_x(obj.mesh, side, top)
            for engine in ENGINES:
                for depth in (0.0, 0.02, 0.04):
                    t = trial(obj, (x, 0, top - depth), engine)
                    first = []
                    approach = t._approach

                    def watched(approach=approach, first=first, t=t):
                        approach()
                        first.append(sorted(t.scene.contacts()[0]))
                        z = t.scene.qpos()[t.scene.index["wrist_z"]]
                        first.append(-1000 * float(z))

                    t._approach = watched
                    outcome = t.run()["outcome"]
                    touch, short = (",".join(first[0]) or "nothing", first[1]) if first else ("", 0)
                    print(
                        f"{name:6s}  {thickness * 1000:7.1f}  {side:+4d}  {engine:6s}  "
                        f"{depth * 100:8.0f}  {outcome:12s}  {short:8.1f}  {touch}"
                    )
                    rows.append(
                        {"object": name, "wall_mm": thickness * 1000, "side": side,
                         "engine": engine, "depth_cm": depth * 100, "outcome": outcome,
                         "approach_short_mm": short, "first_touch": touch}
                    )  # fmt: skip
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, help="a folder for the two tables (CSV)")
    args = parser.parse_args()
    slabs, walls = tunnelling(), pinches()
    if args.output:
        write_csv(pd.DataFrame(slabs), args.output / "tunnelling.csv")
        write_csv(pd.DataFrame(walls), args.output / "pinches.csv")


if __name__ == "__main__":
    main()
