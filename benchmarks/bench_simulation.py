"""Grasp trials per second on one core, against the bare PhysX stepping of the same trials.

    python benchmarks/bench_simulation.py [--grasps 200]

For the paddle and the watering can: trials/s without and with a rerun recording, the time
spent inside PhysX's step (the bare stepping time of the same trials) and the ratio of the
whole trial to it (our overhead). Targets: >= 25 trials/s, within 1.3x of bare stepping;
recording at most 25% more.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import sapien  # noqa: E402

from graspstudy import make_object  # noqa: E402
from graspstudy.descriptors import extract_descriptors  # noqa: E402
from graspstudy.grasps import GRASP_COLUMNS  # noqa: E402
from graspstudy.hypotheses import generate_hypotheses  # noqa: E402
from graspstudy.simulation import simulate_grasps  # noqa: E402


class StepTimer:
    """Wraps sapien.Scene.step to add up the time spent in PhysX."""

    def __init__(self):
        self.seconds, self.steps = 0.0, 0
        self.original = sapien.Scene.step

    def __enter__(self):
        timer = self

        def step(scene):
            start = time.perf_counter()
            timer.original(scene)
            timer.seconds += time.perf_counter() - start
            timer.steps += 1

        sapien.Scene.step = step
        return self

    def __exit__(self, *exc):
        sapien.Scene.step = self.original


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grasps", type=int, default=200)
    args = parser.parse_args()
    simulate_grasps(make_object("box"), [[0, 0, 0, 1, 0, 0, 0]])  # warm the hand builder
    print(f"{'object':>20} {'record':>6} {'trials/s':>9} {'steps':>7} {'physx s':>8} "
          f"{'total s':>8} {'ratio':>6} {'KB/grasp':>9}")
    for name in ("table_tennis_paddle", "watering_can"):
        obj = make_object(name)
        hypotheses = generate_hypotheses(obj, extract_descriptors(obj, seed=0), n=args.grasps,
                                         seed=0)
        poses = hypotheses[list(GRASP_COLUMNS)].to_numpy()
        for record in (False, True):
            folder = Path(tempfile.mkdtemp()) if record else None
            with StepTimer() as timer:
                start = time.perf_counter()
                simulate_grasps(obj, poses, record_dir=folder)
                total = time.perf_counter() - start
            size = (sum(p.stat().st_size for p in folder.iterdir()) / len(poses) / 1024
                    if record else 0.0)
            print(f"{name:>20} {str(record):>6} {len(poses) / total:>9.1f} {timer.steps:>7} "
                  f"{timer.seconds:>8.2f} {total:>8.2f} {total / timer.seconds:>6.2f} "
                  f"{size:>9.0f}")


if __name__ == "__main__":
    main()
