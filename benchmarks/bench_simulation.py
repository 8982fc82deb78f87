"""Grasp trials per second on one core, per engine, against the bare stepping of the same
trials.

    taskset -c 0 python benchmarks/bench_simulation.py [--grasps 200] [--rounds 3]
        [--engines sapien mujoco]

For the paddle and the watering can, in each engine: trials/s without and with a rerun
recording, and of noisy executions (``execution=1`` under NOISE, no recording), the time
spent inside the engine's step (PhysX's or ``mj_step``: the bare stepping time of the same
trials), the time building the trials' scenes (object and hand), and the ratio of the whole
trial to the bare stepping (our overhead, scene building included); the last column of the
plain runs is MuJoCo's time over SAPIEN's. Targets: SAPIEN >= 25 trials/s, within 1.3x of
bare stepping; recording at most 25% more; noise on as fast as off; MuJoCo at most twice
SAPIEN's time.
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from graspstudy import make_object  # noqa: E402
from graspstudy.base.grasps import GRASP_COLUMNS  # noqa: E402
from graspstudy.geometry.descriptors import extract_descriptors  # noqa: E402
from graspstudy.geometry.hypotheses import generate_hypotheses  # noqa: E402
from graspstudy.sim.mujoco_scene import MujocoScene  # noqa: E402
from graspstudy.sim.sapien_scene import SapienScene  # noqa: E402
from graspstudy.sim.trial import simulate_grasps  # noqa: E402

SCENES = {"sapien": SapienScene, "mujoco": MujocoScene}


class StepTimer:
    """Adds up the time spent inside the engine's step, by wrapping each trial scene's bare
    step, and the time spent building the trials' scenes."""

    def __init__(self, engine):
        self.seconds, self.steps, self.build_seconds = 0.0, 0, 0.0
        self.scene = SCENES[engine]
        self.original = self.scene.__init__

    def __enter__(self):
        timer, original = self, self.original

        def init(scene, *args, **kwargs):
            start = time.perf_counter()
            original(scene, *args, **kwargs)
            timer.build_seconds += time.perf_counter() - start
            bare = scene.step_physics

            def step():
                start = time.perf_counter()
                bare()
                timer.seconds += time.perf_counter() - start
                timer.steps += 1

            scene.step_physics = step

        self.scene.__init__ = init
        return self

    def __exit__(self, *exc):
        self.scene.__init__ = self.original


NOISE = {"position_sigma": 0.005, "rotation_sigma": 0.05, "friction_sigma": 0.1}


def timed_run(obj, poses, record, noisy=False, engine="sapien"):
    """(seconds, stepping seconds, steps, scene build seconds, KB per recording)."""
    folder = Path(tempfile.mkdtemp()) if record else None
    noise = {"execution": 1, "noise": NOISE} if noisy else {}
    with StepTimer(engine) as timer:
        start = time.perf_counter()
        simulate_grasps(obj, poses, record_dir=folder, engine=engine, **noise)
        total = time.perf_counter() - start
    size = sum(p.stat().st_size for p in folder.iterdir()) / len(poses) / 1024 if record else 0.0
    return total, timer.seconds, timer.steps, timer.build_seconds, size


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grasps", type=int, default=200)
    parser.add_argument(
        "--rounds",
        type=int,
        default=3,
        help="runs of each configuration, interleaved; medians are shown",
    )
    parser.add_argument("--engines", nargs="+", default=["sapien", "mujoco"], choices=SCENES)
    args = parser.parse_args()
    for engine in args.engines:
        simulate_grasps(
            make_object("box"),
            [[0, 0, 0, 1, 0, 0, 0]],  # warm the hand builder
            record_dir=tempfile.mkdtemp(),
            engine=engine,
        )  # and the recorder's one-off set-up
    print(
        f"{'object':>20} {'engine':>7} {'run':>9} {'trials/s':>9} {'steps':>7} {'step s':>8} "
        f"{'build s':>8} {'total s':>8} {'ratio':>6} {'KB/grasp':>9} {'vs plain':>10} "
        f"{'vs sapien':>10}"
    )
    for name in ("table_tennis_paddle", "watering_can"):
        obj = make_object(name)
        hypotheses = generate_hypotheses(
            obj, extract_descriptors(obj, seed=0), n=args.grasps, seed=0
        )
        poses = hypotheses[list(GRASP_COLUMNS)].to_numpy()
        # every engine and kind in turn, so that drifts of the machine hit them alike
        kinds = {"plain": (False, False), "recorded": (True, False), "noisy": (False, True)}
        runs = {(engine, kind): [] for engine in args.engines for kind in kinds}
        for _ in range(args.rounds):
            for engine in args.engines:
                for kind, (record, noisy) in kinds.items():
                    runs[engine, kind].append(timed_run(obj, poses, record, noisy, engine))
        medians = {key: np.median(np.array(rows), axis=0) for key, rows in runs.items()}
        for (engine, kind), (total, stepping, steps, build, size) in medians.items():
            plain = medians[engine, "plain"][0]
            extra = f"{total / plain - 1:+.0%}" if kind != "plain" else ""
            versus = ""
            if engine != "sapien" and ("sapien", kind) in medians:
                versus = f"{total / medians['sapien', kind][0]:.2f}x"
            print(
                f"{name:>20} {engine:>7} {kind:>9} {len(poses) / total:>9.1f} {steps:>7.0f} "
                f"{stepping:>8.2f} {build:>8.2f} {total:>8.2f} {total / stepping:>6.2f} "
                f"{size:>9.0f} {extra:>10} {versus:>10}"
            )


if __name__ == "__main__":
    main()
