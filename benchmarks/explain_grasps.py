"""What happens in the grasps where epsilon and the simulation disagree: each grasp of
``results/grasp_quality_disagreements.csv`` replayed (the same trial as its label and its
recording), printing, phase by phase, which hand parts touch the object.

    python benchmarks/explain_grasps.py [results] [config.yaml] [--output CSV]

Per grasp: its outcome and epsilon, the parts touching after closing, how far their contact
points reach off a line, epsilon again from the contacts at the end of the trial (where
the released object settled), the first of those parts to let go and the phase where none
touches (after closing), and per phase the parts touching at its start and end.
"""

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from graspstudy.base.grasps import GRASP_COLUMNS
from graspstudy.base.io import write_csv
from graspstudy.base.seeds import derive_seed
from graspstudy.geometry.objects import GraspObject
from graspstudy.sim.engines import configure_engine
from graspstudy.sim.quality import ferrari_canny
from graspstudy.sim.trial import GraspTrial, check_sim_params


class PartsTrial(GraspTrial):
    """A recorded trial that also keeps the touching hand parts of every frame and the
    contact points epsilon is computed from."""

    def record_frame(self):
        super().record_frame()
        self.trace.parts = getattr(self.trace, "parts", []) + [self.scene.contacts()[0]]

    def _close(self):
        super()._close()
        self.closing_points = self.scene.contact_forces()[0]


def line_spread(points) -> float:
    """How far the contact points reach off their best-fitting line (mm, the second singular
    value's share): near 0, point contacts cannot resist a torque about that line."""
    if len(points) < 2:
        return 0.0
    centred = points - points.mean(axis=0)
    return float(1000 * np.linalg.svd(centred, compute_uv=False)[1] / np.sqrt(len(points)))


def explain(results: Path, config: dict) -> pd.DataFrame:
    picks = pd.read_csv(results / "grasp_quality_disagreements.csv")
    params = check_sim_params(config.get("simulation") or {})
    configure_engine(params)  # as simulate_grasps does: the same trials as the labels
    rows = []
    for obj_name, group in picks.groupby("object", sort=False):
        folder = results / obj_name
        obj = GraspObject.load(folder)
        hypotheses = pd.read_parquet(folder / "hypotheses.parquet").set_index("id")
        seed = derive_seed(config.get("seed", 0), obj_name, "labels")  # the label stage's
        for pick in group.itertuples():
            pose = hypotheses.loc[pick.id, list(GRASP_COLUMNS)].to_numpy(float)
            rng = np.random.default_rng([seed, int(pick.id)])
            trial = PartsTrial(obj, pose, params, rng, record=True)
            result = trial.run()
            # epsilon again at the end, where the object settled (its centre of mass moved)
            body = trial.scene.body
            centre = (body.entity_pose * body.cmass_local_pose).p
            end_quality = ferrari_canny(
                *trial.scene.contact_forces(), centre, obj.size_about_centre()
            )
            trace = trial.trace
            times = np.array(trace.times)
            parts = trace.parts
            phases = trace.phases + [(times[-1] + 1, "end")]
            story = []
            closed = set(trace.after_close)
            first_lost = dropped_in = ""  # after closing: the first part to let go, no contact
            for (start, name), (stop, _) in zip(phases[:-1], phases[1:]):
                inside = [k for k, t in enumerate(times) if start <= t < stop]
                if not inside or name in ("pregrasp", "approach"):
                    continue
                first, last = parts[inside[0]], parts[inside[-1]]
                story.append(
                    f"{name}: {'+'.join(sorted(first)) or '-'} -> {'+'.join(sorted(last)) or '-'}"
                )
                if name == "close":
                    continue
                for k in inside:
                    lost = closed - set(parts[k])
                    if lost and not first_lost:
                        first_lost = f"{name}: {'+'.join(sorted(lost))}"
                    if not parts[k] and not dropped_in:
                        dropped_in = name
            rows.append(
                {
                    "object": obj_name,
                    "kind": pick.kind,
                    "id": pick.id,
                    "outcome": result["outcome"],
                    "ferrari_canny": round(result["ferrari_canny"], 4),
                    "after_close": "+".join(sorted(trace.after_close)),
                    "contacts": len(getattr(trial, "closing_points", [])),
                    "off_line_mm": round(
                        line_spread(getattr(trial, "closing_points", np.empty((0, 3)))), 2
                    ),
                    "end_quality": round(end_quality, 4),
                    "time_held": round(result["time_held"], 2),
                    "first_lost": first_lost,
                    "dropped_in": dropped_in,
                    "phases": "; ".join(story),
                }
            )
    return pd.DataFrame(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="?", type=Path, default=Path("results"))
    parser.add_argument("config", nargs="?", type=Path, default=Path("config.yaml"))
    parser.add_argument("--output", type=Path, help="also write the table here (CSV)")
    args = parser.parse_args()
    table = explain(args.results, yaml.safe_load(args.config.read_text()))
    if args.output:
        write_csv(table, args.output)
    pd.set_option("display.max_colwidth", 200)
    print(table.to_string(index=False))


if __name__ == "__main__":
    main()
