"""The density strategy's beta: a sweep over the learning curves of one offline object.

    python benchmarks/density_beta.py results/table_tennis_paddle --folds 3 --train-sets 2 \\
        --initial 4 --added 4                       # the smoke config's protocol
    python benchmarks/density_beta.py results/table_tennis_paddle   # the default's

Runs KLR's and SSKLR's density curves (their selected hyperparameters, the study's
realizations and seed) for each beta and prints, per model and beta, the mean validation
error over the added steps (the area under the curve the protocol selects by: no test
label), at the end, and the test error at the end, with the labels needed to reach random
sampling's final test error (graspstudy.analysis.strategies). beta 0 is uncertainty sampling.
"""

import argparse
import json
from pathlib import Path

import pandas as pd

from graspstudy.analysis.strategies import labels_needed
from graspstudy.base.io import write_csv
from graspstudy.base.seeds import derive_seed
from graspstudy.study.object_data import StudyData
from graspstudy.study.offline import run_curves


def sweep(folder: Path, betas, protocol, seed, models=("klr", "ssklr")) -> pd.DataFrame:
    data = StudyData.load(folder / "gram.npz", folder / "dataset.json", folder / "labels.parquet")
    numbers = range(protocol["folds"] * protocol["train_sets"])
    rows = []
    for model in models:
        params = json.loads((folder / "selection" / f"{model}.json").read_text())["paper"]
        random = run_curves(data, model, "random", params, protocol, seed, numbers)
        for beta in betas:
            curves = run_curves(data, model, "density", params, protocol, seed, numbers, beta=beta)
            both = pd.concat([random, curves]).assign(object=folder.name)
            needed = labels_needed(both)
            needed = needed[needed["strategy"] == "density"]
            added = curves[curves["step"] > 0]
            last = curves[curves["step"] == curves["step"].max()]
            rows.append(
                {
                    "model": model,
                    "beta": beta,
                    "validation_error_mean_over_steps": added["error"].mean(),
                    "validation_error_final": last["error"].mean(),
                    "test_error_final": last["test_error"].mean(),
                    "labels_to_random_final_test_error": needed["labels"].mean(),
                    "random_test_error_final": random.loc[
                        random["step"] == random["step"].max(), "test_error"
                    ].mean(),
                }
            )
    return pd.DataFrame(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="results/{object} of a finished study")
    parser.add_argument("--betas", type=float, nargs="+", default=[0, 0.25, 0.5, 1, 2, 4])
    parser.add_argument("--folds", type=int, default=4)
    parser.add_argument("--train-sets", type=int, default=5)
    parser.add_argument("--initial", type=int, default=10)
    parser.add_argument("--added", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0, help="the study's seed")
    parser.add_argument("--output", type=Path, help="also write the table here (CSV)")
    args = parser.parse_args()
    protocol = {
        "folds": args.folds,
        "train_sets": args.train_sets,
        "initial": args.initial,
        "added": args.added,
    }
    seed = derive_seed(args.seed, args.folder.name, "protocol")
    table = sweep(args.folder, args.betas, protocol, seed)
    if args.output:
        write_csv(table, args.output)
    print(table.round(4).to_markdown(index=False))


if __name__ == "__main__":
    main()
