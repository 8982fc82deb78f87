"""The paper's claims, each a function of the result tables that returns its verdict.

Each claim is measured on the main kernel's curves of one object (``results/{object}/
curves``) or on its on-policy test (``onpolicy.json``) and judged by a stated rule:

- a difference (this minus that, per realization, averaged within each unit) is
  ``confirmed`` when the 95 % t interval over the unit means excludes 0 on the side the
  paper claims, ``refuted`` when it excludes 0 on the other side, else ``inconclusive``.
  Within one dataset the unit is the fold (its realizations share its validation set);
  over independent replicates (``workflow/configs/replicated.yaml``), the replicate;
- a claim whose premise does not hold here (the gap that should shrink does not exist; a
  confidence to compare, where both models predict p = 1/2 nearly everywhere) is
  ``not reproduced``, as is a threshold the curves never reach.

Each claim is judged with the hyperparameters chosen on the paper's grid and again on the
wider grid (the ``grid`` column); the on-policy test has fixed ones. Measures: the paper's
validation error, and the balanced error and ROC AUC on the natural test set (where a
constant predictor cannot win).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..base.names import MAIN_KERNEL
from .summary import fold_mean_test

CLAIM_COLUMNS = (
    "object",
    "grid",
    "claim",
    "paper",
    "measure",
    "setting",
    "estimate",
    "ci_low",
    "ci_high",
    "unit",
    "rule",
    "verdict",
    "evidence",
)
# measure -> (its label, +1 if higher is better)
MEASURES = {
    "error": ("validation error", -1),
    "test_balanced_error": ("balanced test error", -1),
    "test_auc": ("test ROC AUC", +1),
}
SMALL_L = (0, 10)  # added labels the paper's "small l" is judged at
LARGE_L = 50
FOLDS = "fold means (t interval, 95 %)"
REPLICATES = "replicate means (t interval, 95 %)"
SEEDS = "seeds (percentile bootstrap, 95 %)"  # the on-policy test's interval over its seeds
INTERVAL_RULE = "the interval excludes 0 on the claimed side (else the other side: refuted)"


def interval_verdict(low, high, claimed_sign) -> str:
    """``confirmed`` / ``refuted`` / ``inconclusive`` of an interval of a difference whose
    claimed sign is ``claimed_sign`` (+1 or -1)."""
    if np.isnan(low) or np.isnan(high):
        return "inconclusive"
    if claimed_sign * low > 0 and claimed_sign * high > 0:
        return "confirmed"
    if claimed_sign * low < 0 and claimed_sign * high < 0:
        return "refuted"
    return "inconclusive"


def _measures(curves):
    """The measures of ``MEASURES`` the curves hold (older runs have no AUC)."""
    return {m: v for m, v in MEASURES.items() if m in curves.columns}


def _at(curves, model, strategy, step, measure) -> pd.Series:
    rows = curves[
        (curves["model"] == model) & (curves["strategy"] == strategy) & (curves["step"] == step)
    ]
    return rows.set_index("realization")[measure]


def _difference(curves, a, b, step, measure):
    """(per-realization a - b, their folds) of two (model, strategy) curves at ``step``."""
    x, y = _at(curves, *a, step, measure), _at(curves, *b, step, measure)
    common = x.index.intersection(y.index)
    folds = curves.drop_duplicates("realization").set_index("realization")["fold"]
    return (x[common] - y[common]).to_numpy(dtype=float), folds[common].to_numpy()


def _row(obj, claim, paper, measure, setting, estimate, low, high, rule, verdict, evidence):
    return dict(
        zip(
            CLAIM_COLUMNS,
            (obj, "", claim, paper, MEASURES.get(measure, (measure,))[0], setting, estimate,
             low, high, FOLDS if not np.isnan(low) else "", rule, verdict, evidence),
        )
    )  # fmt: skip


def ssklr_below_klr(obj, curves) -> list[dict]:
    """ "SSKLR outperforms KLR at small l" (random sampling, each measure, 0 and 10 added)."""
    rows = []
    for measure, (_, better) in _measures(curves).items():
        for step in SMALL_L:
            d, folds = _difference(curves, ("ssklr", "random"), ("klr", "random"), step, measure)
            if not len(d):
                continue
            _, low, high = fold_mean_test(d, folds)
            rows.append(
                _row(obj, "ssklr_better_at_small_l", "SSKLR outperforms KLR at small l",
                     measure, f"random sampling, {step} added", float(d.mean()), low, high,
                     INTERVAL_RULE, interval_verdict(low, high, better),
                     f"SSKLR - KLR over {len(d)} realizations in {len(set(folds))} units")
            )  # fmt: skip
    return rows


def gap_shrinks(obj, curves) -> list[dict]:
    """ "The difference shrinks as l grows": SSKLR's lead at 0 added (the premise) and the
    change of SSKLR - KLR from 0 to 50 added towards 0."""
    rows = []
    for measure, (_, better) in _measures(curves).items():
        start, folds = _difference(curves, ("ssklr", "random"), ("klr", "random"), 0, measure)
        end, _ = _difference(curves, ("ssklr", "random"), ("klr", "random"), LARGE_L, measure)
        if not len(start) or len(end) != len(start):
            continue
        _, low0, high0 = fold_mean_test(start, folds)
        change = end - start  # towards 0 from a lead (better * start > 0) is -better
        _, low, high = fold_mean_test(change, folds)
        if interval_verdict(low0, high0, better) == "confirmed":
            verdict = interval_verdict(low, high, -better)
            premise = "SSKLR leads at 0 added"
        else:
            verdict = "not reproduced"
            premise = (
                f"no SSKLR lead at 0 added to shrink (SSKLR - KLR {start.mean():+.3f} "
                f"[{low0:+.3f}, {high0:+.3f}]); the gap "
                # behind at the start, a change against SSKLR widens the gap
                f"{'grows' if interval_verdict(low, high, -better) == 'confirmed' else 'changes'}"
            )
        rows.append(
            _row(obj, "gap_shrinks_with_l", "the difference shrinks as l grows", measure,
                 f"random sampling, 0 to {LARGE_L} added", float(change.mean()), low, high,
                 "given SSKLR's lead at 0 added, its change excludes 0 towards no difference",
                 verdict, premise)
        )  # fmt: skip
    return rows


# a mean perplexity within this of 2 bits: the model predicts p = 1/2 nearly everywhere (a
# large epsilon shrinks the decision function towards 0 and keeps its signs), and there is
# no confidence to compare
COIN_FLIP = 0.01


def ssklr_more_confident(obj, curves) -> list[dict]:
    """ "SSKLR is more confident at small l": lower perplexity on the validation sets, and
    less variance of it across them (the per-fold standard deviations' log ratio). Where
    both models predict p = 1/2 nearly everywhere (mean perplexity within ``COIN_FLIP`` of
    2 bits), the premise of a confidence to compare fails: ``not reproduced``."""
    rows = []
    for step in SMALL_L:
        a, b = ("ssklr", "random"), ("klr", "random")
        d, folds = _difference(curves, a, b, step, "perplexity")
        if not len(d):
            continue
        means = [float(_at(curves, *m, step, "perplexity").mean()) for m in (a, b)]
        flat = all(abs(m - 2) < COIN_FLIP for m in means)
        premise = (
            f"; both predict p = 1/2 nearly everywhere (perplexity {means[0]:.3f} and "
            f"{means[1]:.3f} bits of 2): no confidence to compare"
            if flat
            else ""
        )
        _, low, high = fold_mean_test(d, folds)
        rows.append(
            _row(obj, "ssklr_lower_perplexity", "SSKLR has the lower perplexity at small l",
                 "perplexity", f"random sampling, {step} added", float(d.mean()), low, high,
                 INTERVAL_RULE, "not reproduced" if flat else interval_verdict(low, high, -1),
                 "SSKLR - KLR, bits" + premise)
        )  # fmt: skip
        spread = {}
        fold = curves.drop_duplicates("realization").set_index("realization")["fold"]
        for model in (a, b):
            values = _at(curves, *model, step, "perplexity")
            spread[model[0]] = values.groupby(fold[values.index].to_numpy()).std()
        with np.errstate(divide="ignore"):  # a fold without spread has no ratio
            ratio = np.log(spread["ssklr"] / spread["klr"])
        ratio = ratio[np.isfinite(ratio)]
        _, low, high = fold_mean_test(ratio.to_numpy(), ratio.index.to_numpy())
        rows.append(
            _row(obj, "ssklr_less_perplexity_variance",
                 "SSKLR's perplexity varies less across validation sets at small l",
                 "perplexity", f"random sampling, {step} added", float(ratio.mean()), low, high,
                 INTERVAL_RULE, "not reproduced" if flat else interval_verdict(low, high, -1),
                 "log of SSKLR's over KLR's standard deviation across the realizations of a "
                 "unit" + premise)
        )  # fmt: skip
    return rows


def active_like_random(obj, curves) -> list[dict]:
    """ "The active setting compares KLR and SSKLR as the random one does": the sign of
    SSKLR - KLR after 50 added under uncertainty sampling against random sampling's."""
    rows = []
    for measure, (_, better) in _measures(curves).items():
        verdicts, texts = [], []
        for strategy in ("random", "uncertainty"):
            d, folds = _difference(curves, ("ssklr", strategy), ("klr", strategy), LARGE_L, measure)
            if not len(d):
                break
            _, low, high = fold_mean_test(d, folds)
            verdicts.append(interval_verdict(low, high, better))
            texts.append(f"{strategy}: {d.mean():+.3f} [{low:+.3f}, {high:+.3f}]")
        if len(verdicts) < 2:
            continue
        decided = [v for v in verdicts if v != "inconclusive"]
        if len(decided) < 2:
            verdict = "inconclusive"
        else:
            verdict = "confirmed" if decided[0] == decided[1] else "refuted"
        rows.append(
            _row(obj, "active_compares_as_random",
                 "the active setting compares KLR and SSKLR as the random one does", measure,
                 f"{LARGE_L} added", np.nan, np.nan, np.nan,
                 "both intervals of SSKLR - KLR exclude 0, on the same side (opposite: refuted)",
                 verdict, "SSKLR - KLR, " + "; ".join(texts))
        )  # fmt: skip
    return rows


def active_reaches_sooner(obj, curves, threshold=0.10) -> list[dict]:
    """ "Active learning reaches 10 % error with 17 instead of 40 labels" (KLR, the mean
    validation error over realizations)."""
    reached = {}
    for strategy in ("uncertainty", "random"):
        rows = curves[(curves["model"] == "klr") & (curves["strategy"] == strategy)]
        mean = rows.groupby("step")["error"].mean()
        hit = mean.index[mean <= threshold]
        reached[strategy] = (int(hit[0]) if len(hit) else None, float(mean.min()))
    (active, active_best), (random, random_best) = reached["uncertainty"], reached["random"]
    if active is None:
        verdict = "not reproduced"
    elif random is None or active < random:
        verdict = "confirmed"
    else:
        verdict = "refuted"

    def when(step):
        return "never" if step is None else f"after {step} added"

    evidence = (
        f"KLR's mean validation error reaches {threshold:.0%} {when(active)} with uncertainty "
        f"sampling (lowest {active_best:.3f}), {when(random)} with random sampling (lowest "
        f"{random_best:.3f})"
    )
    return [
        _row(obj, "active_reaches_10_percent_sooner",
             "active learning reaches 10 % error with 17 instead of 40 labels", "error",
             "KLR, mean over realizations", np.nan if active is None else float(active),
             np.nan, np.nan,
             "uncertainty sampling's mean curve reaches it, and before random sampling's",
             verdict, evidence)
    ]  # fmt: skip


def active_right_on_disagreements(obj, onpolicy: dict) -> list[dict]:
    """ "AS is right on the grasps where the final models disagree most (10 of 10)": the
    share of those tests uncertainty sampling wins, with its interval over seeds."""
    if not onpolicy.get("tests"):
        return []
    low, high = onpolicy["active_share_ci95_over_seeds"]
    verdict = "confirmed" if low > 0.5 else "refuted" if high < 0.5 else "inconclusive"
    row = _row(obj, "active_right_on_disagreements",
               "uncertainty sampling is right where the final models disagree (10 of 10)",
               "share of the tests AS wins", f"on-policy, {onpolicy['seeds']} seeds",
               float(onpolicy["active_share"]), float(low), float(high),
               "the interval over seeds lies above 1/2 (below: refuted)", verdict,
               f"right on {onpolicy['active_right']} of {onpolicy['tests']} tests")  # fmt: skip
    # onpolicy.json's interval is a percentile bootstrap over the seeds, not a t interval
    return [{**row, "unit": SEEDS}]


def by_replicate(curves: pd.DataFrame) -> pd.DataFrame:
    """Curves of several replicates (a ``replicate`` column) with the replicate as the unit:
    each realization keyed by its replicate and number, its ``fold`` the replicate, so
    that the claims' intervals are over replicate means (the independent unit: each
    replicate draws its own data sets)."""
    realization = curves["replicate"].astype(int) * 10_000 + curves["realization"].astype(int)
    return curves.assign(realization=realization, fold=curves["replicate"].astype(int))


def claims_table(
    curves: pd.DataFrame, onpolicy: dict | None = None, grid: str = "paper"
) -> pd.DataFrame:
    """Every claim's rows for each object of ``curves`` (the main kernel's, selected on
    ``grid``: the paper's or the wider one) and of ``onpolicy`` (object -> its
    ``onpolicy.json``; its hyperparameters are fixed, so no grid); ``unit`` names the
    interval's unit: the fold within one dataset, the replicate where ``curves`` holds
    several (a ``replicate`` column, :func:`by_replicate`)."""
    rows = []
    main = curves[curves["kernel"] == MAIN_KERNEL]
    if "unlabeled" in main.columns:  # the study's unlabeled set, not its nested subsets
        largest = main.groupby(["object", "model"])["unlabeled"].transform("max")
        main = main[main["unlabeled"] == largest]
    replicated = "replicate" in main.columns and main["replicate"].nunique() > 1
    if replicated:
        main = by_replicate(main)
    for obj, table in main.groupby("object", sort=True):
        for claim in (ssklr_below_klr, gap_shrinks, ssklr_more_confident, active_like_random):
            rows += claim(obj, table)
        rows += active_reaches_sooner(obj, table)
    for row in rows:
        row["grid"] = grid
        if replicated and row["unit"] == FOLDS:
            row["unit"] = REPLICATES
    for obj, result in sorted((onpolicy or {}).items()):
        for row in active_right_on_disagreements(obj, result):
            row["grid"] = "fixed"
            rows.append(row)
    return pd.DataFrame(rows, columns=list(CLAIM_COLUMNS))


def estimate_text(row, unit=False) -> str:
    """A claim row's estimate and its interval (with its unit), as the pages write them."""
    text = "" if pd.isna(row["estimate"]) else f"{row['estimate']:+.3f}"
    if not pd.isna(row["ci_low"]):
        text += f" [{row['ci_low']:+.3f}, {row['ci_high']:+.3f}]"
        text += f" over {row['unit']}" if unit else ""
    return text.strip()


def _both_grids(rows: pd.DataFrame) -> list[str]:
    """Markdown lines of one object's verdicts side by side under the paper's grid and the
    wider one (none when the table has one grid only)."""
    grids = [g for g in ("paper", "wide") if g in set(rows["grid"])]
    if len(grids) < 2:
        return []
    keys = ["paper", "measure", "setting"]
    both = rows[rows["grid"].isin(grids)].pivot_table(
        index=keys, columns="grid", values="verdict", aggfunc="first", sort=False
    )
    lines = ["| claim | measure | setting | paper's grid | wider grid |", "|---|---|---|---|---|"]
    for (claim, measure, setting), verdicts in both.iterrows():
        changed = " (changes)" if verdicts["paper"] != verdicts["wide"] else ""
        lines.append(
            f"| {claim} | {measure} | {setting} | {verdicts['paper']} | "
            f"{verdicts['wide']}{changed} |"
        )
    return lines + ["", "Each verdict with its evidence:", ""]


def claims_markdown(table: pd.DataFrame, title="The paper's claims, judged") -> str:
    """The claims table as a Markdown page (rounded numbers, one table per object)."""
    lines = [f"# {title}", "", __doc__.split("\n\n", 1)[1].strip(), ""]
    for obj, rows in table.groupby("object", sort=True):
        lines += [f"## {obj}", ""] + _both_grids(rows)
        lines += ["| claim | grid | measure | setting | estimate [95 % "
                  "interval] | unit | verdict | evidence |",
                  "|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for _, row in rows.iterrows():
            lines.append(
                f"| {row['paper']} | {row['grid']} | {row['measure']} | {row['setting']} | "
                f"{estimate_text(row)} | {row['unit']} | **{row['verdict']}** | "
                f"{row['evidence']} |"
            )
        lines.append("")
    return "\n".join(lines)


def claims_side_by_side(
    tables: dict, grid="paper", title="The paper's claims, side by side"
) -> str:
    """The verdicts of several runs' claims tables (``tables``: run name -> claims table)
    on ``grid``: one row per claim, measure and setting of the first run, each run's verdict
    and estimate beside the others'; a row whose verdicts differ is marked."""
    names = list(tables)
    keys = ["object", "paper", "measure", "setting"]
    merged = None
    for name, table in tables.items():
        rows = table[table["grid"] == grid].copy()
        rows[name] = [
            f"{row['verdict']} {estimate_text(row)}".strip() for _, row in rows.iterrows()
        ]
        rows[f"{name} verdict"] = rows["verdict"]
        rows = rows[keys + [name, f"{name} verdict"]]
        merged = rows if merged is None else merged.merge(rows, on=keys, how="left")
    lines = [f"# {title}", ""]
    for obj, rows in merged.groupby("object", sort=True):
        lines += [f"## {obj}", "", "| claim | measure | setting | " + " | ".join(names) + " |"]
        lines.append("|---|---|---|" + "---|" * len(names))
        for _, row in rows.iterrows():
            verdicts = {row[f"{n} verdict"] for n in names}
            mark = " (differs)" if len(verdicts) > 1 else ""
            cells = " | ".join("" if pd.isna(row[n]) else row[n] for n in names)
            lines.append(
                f"| {row['paper']}{mark} | {row['measure']} | {row['setting']} | {cells} |"
            )
        lines.append("")
    return "\n".join(lines)
