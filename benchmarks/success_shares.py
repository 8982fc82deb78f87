"""The Barrett hand's success share per object: which library objects the balanced
protocol (100 held grasps among 6000 hypotheses) can run on.

    python benchmarks/success_shares.py results [results ...]

Reads every ``{object}/labels.parquet`` (and ``object.json``) under the given result
folders and prints a Markdown table: mass, hypotheses, the share and number held, and the
outcome mix.
"""

import json
import sys
from pathlib import Path

import pandas as pd

from graspstudy.base.names import OUTCOMES

NEEDED = 100  # held grasps the default balanced labeled set needs


def shares(folders) -> pd.DataFrame:
    rows = {}
    for folder in folders:
        for labels in sorted(Path(folder).glob("*/labels.parquet")):
            name = labels.parent.name
            table = pd.read_parquet(labels, columns=["outcome"])
            mass = json.loads((labels.parent / "object.json").read_text())["mass"]
            counts = table["outcome"].value_counts()
            rows[name] = {
                "object": name,
                "mass kg": round(mass, 2),
                "hypotheses": len(table),
                "held": int(counts.get("held", 0)),
                "held %": round(100 * counts.get("held", 0) / len(table), 1),
                **{o: round(100 * counts.get(o, 0) / len(table), 1) for o in OUTCOMES[1:]},
                "protocol runs": "yes" if counts.get("held", 0) >= NEEDED else "no",
            }
    return pd.DataFrame(list(rows.values())).sort_values("held %", ascending=False)


if __name__ == "__main__":
    print(shares(sys.argv[1:] or ["results"]).to_markdown(index=False))
