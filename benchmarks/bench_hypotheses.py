"""Descriptor and hypothesis generation speed on one core, per library object.

    python benchmarks/bench_hypotheses.py [--count 6000]

Target: 6000 hypotheses for the watering can within 20 s (descriptors included).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import time  # noqa: E402

from graspstudy import make_object, object_names  # noqa: E402
from graspstudy.geometry.descriptors import extract_descriptors  # noqa: E402
from graspstudy.geometry.hypotheses import generate_hypotheses  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=6000)
    args = parser.parse_args()
    print(f"{'object':>20} {'descriptors':>11} {'desc s':>7} {'hyp s':>7} {'hyp/s':>9}")
    for name in object_names():
        if name == "sphere":
            continue  # too few co-planar pairs for 6000 on a 6 cm sphere
        obj = make_object(name)
        t0 = time.perf_counter()
        descriptors = extract_descriptors(obj, seed=0)
        t1 = time.perf_counter()
        generate_hypotheses(obj, descriptors, n=args.count, seed=0)
        t2 = time.perf_counter()
        print(
            f"{name:>20} {len(descriptors):>11} {t1 - t0:>7.3f} {t2 - t1:>7.3f} "
            f"{args.count / (t2 - t0):>9.0f}"
        )


if __name__ == "__main__":
    main()
