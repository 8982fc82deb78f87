"""How much of the labeling the Ferrari-Canny epsilon costs, per object, on one core.

    taskset -c 0 python benchmarks/ferrari_canny_share.py [--grasps 60] [--objects ...]

For each library object: every 100th of its 6000 ECV hypotheses (seed 0, the study's
defaults) up to ``--grasps``, executed once as the label stage does, with the time spent in
``ferrari_canny`` (the contacts' 6-D hull) measured inside the same trials: the labeling
time, the epsilon time and its share. ``simulation: {ferrari_canny: false}`` saves that
share (docs/robot.md, "The analytic cross-check").
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402

from graspstudy import make_object  # noqa: E402
from graspstudy.base.grasps import GRASP_COLUMNS  # noqa: E402
from graspstudy.geometry.descriptors import extract_descriptors  # noqa: E402
from graspstudy.geometry.hypotheses import generate_hypotheses  # noqa: E402
from graspstudy.sim import trial as trial_module  # noqa: E402

LIBRARY = (
    "table_tennis_paddle",
    "watering_can",
    "hammer",
    "pot",
    "cylinder",
    "mug",
    "cup",
    "bowl",
    "bottle",
)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grasps", type=int, default=60)
    parser.add_argument("--objects", nargs="+", default=list(LIBRARY))
    args = parser.parse_args()
    measured = trial_module.ferrari_canny
    spent = [0.0]

    def timed(*a, **k):
        start = time.perf_counter()
        value = measured(*a, **k)
        spent[0] += time.perf_counter() - start
        return value

    trial_module.ferrari_canny = timed
    print(f"{'object':20s} {'grasps':>6s} {'labeling s':>10s} {'epsilon s':>9s} {'share':>6s}")
    for name in args.objects:
        obj = make_object(name)
        hypotheses = generate_hypotheses(obj, extract_descriptors(obj, seed=0), n=6000, seed=0)
        rows = hypotheses[list(GRASP_COLUMNS)].to_numpy()[::100][: args.grasps]
        trial_module.simulate_grasps(obj, rows[:2])  # the hand's builder, once per process
        spent[0] = 0.0
        start = time.perf_counter()
        trial_module.simulate_grasps(obj, rows)
        whole = time.perf_counter() - start
        print(f"{name:20s} {len(rows):6d} {whole:10.2f} {spent[0]:9.2f} {spent[0] / whole:6.0%}")


if __name__ == "__main__":
    main()
