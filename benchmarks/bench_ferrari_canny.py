"""The Ferrari-Canny epsilon's friction-cone linearisation on simulated contact sets.

    python benchmarks/bench_ferrari_canny.py RESULTS [--grasps 150] [--rotations 10]

For each object of a finished run (RESULTS/<object>/labels.parquet), the first ``--grasps``
hypotheses whose hand closed on the object are simulated again and their contact sets at
the end of closing kept. Per number of cone edges (4 to 32): the time per set, the share
in force closure, how often the closure decision agrees with 32 edges (the nearest to the
true cone), the median epsilon relative to 32 edges; and, at the study's edges, the largest
relative change of epsilon and the closure flips under ``--rotations`` rigid random motions
of each set (the frame invariance).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

from graspstudy.base.grasps import GRASP_COLUMNS  # noqa: E402
from graspstudy.base.names import CONTACT_OUTCOMES  # noqa: E402
from graspstudy.geometry.objects import GraspObject  # noqa: E402
from graspstudy.sim import trial as trial_module  # noqa: E402
from graspstudy.sim.quality import CONE_EDGES, ferrari_canny  # noqa: E402

EDGES = (4, 6, 8, 16, 32)


def contact_sets(results: Path, name: str, grasps: int) -> list:
    """(points, normals, mu, centre, scale) of the first ``grasps`` contact grasps."""
    sets = []

    def capture(points, normals, mu, centre, scale):
        sets.append((np.array(points), np.array(normals), mu, np.array(centre), scale))
        return 0.0

    folder = results / name
    labels = pd.read_parquet(folder / "labels.parquet")
    hypotheses = pd.read_parquet(folder / "hypotheses.parquet").set_index("id")
    ids = labels.loc[labels["outcome"].isin(CONTACT_OUTCOMES), "id"].to_numpy()[:grasps]
    trial_module.ferrari_canny, original = capture, trial_module.ferrari_canny
    try:
        trial_module.simulate_grasps(
            GraspObject.load(folder / "object.json"),
            hypotheses.loc[ids, list(GRASP_COLUMNS)].to_numpy(),
            ids=ids,
        )
    finally:
        trial_module.ferrari_canny = original
    return sets


def edges_table(sets: list) -> pd.DataFrame:
    values, rows = {}, []
    for edges in sorted(EDGES, reverse=True):
        start = time.perf_counter()
        values[edges] = np.array([ferrari_canny(*s, edges=edges) for s in sets])
        seconds = (time.perf_counter() - start) / len(sets)
        ref, closed = values[max(EDGES)], values[max(EDGES)] > 0
        rows.append(
            {
                "edges": edges,
                "ms_per_set": 1000 * seconds,
                "closure": float((values[edges] > 0).mean()),
                "closure_agrees_with_32": float(((values[edges] > 0) == closed).mean()),
                "median_quality_over_32": float(np.median(values[edges][closed] / ref[closed])),
            }
        )
    return pd.DataFrame(rows).sort_values("edges")


def invariance(sets: list, rotations: int, seed=0) -> tuple[float, int, int]:
    """(largest relative change of epsilon, closure flips, motions) at the study's edges."""
    rng, worst, flips, count = np.random.default_rng(seed), 0.0, 0, 0
    for points, normals, mu, centre, scale in sets:
        epsilon = ferrari_canny(points, normals, mu, centre, scale)
        for rotation in Rotation.random(rotations, random_state=rng):
            R, shift = rotation.as_matrix(), rng.normal(size=3)
            moved = ferrari_canny(
                points @ R.T + shift, normals @ R.T, mu, R @ centre + shift, scale
            )
            flips += (moved > 0) != (epsilon > 0)
            worst = max(worst, abs(moved - epsilon) / epsilon) if epsilon > 0 else worst
            count += 1
    return worst, flips, count


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", type=Path)
    parser.add_argument("--objects", nargs="+", default=["table_tennis_paddle", "watering_can"])
    parser.add_argument("--grasps", type=int, default=150)
    parser.add_argument("--rotations", type=int, default=10)
    args = parser.parse_args()
    sets = [s for name in args.objects for s in contact_sets(args.results, name, args.grasps)]
    print(f"{len(sets)} contact sets ({', '.join(args.objects)})")
    print(edges_table(sets).to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    worst, flips, count = invariance(sets, args.rotations)
    print(
        f"{CONE_EDGES} edges under {count} rigid motions: epsilon moved at most "
        f"{worst:.1e} (relative), closure flipped {flips} times"
    )


if __name__ == "__main__":
    main()
