"""The paper's claims, each a function of the result tables that returns its verdict.

Each claim is measured on the main kernel's curves of one object (``results/{object}/
curves``) or on its on-policy test (``onpolicy.json``) and judged by a stated rule:

- a difference (this minus that, per realization, averaged within each unit) is tested
  with a one-sample t-test over the unit means (``p``, two-sided; the 95 % t interval
  beside it). Within one dataset the unit is the fold (its realizations share its
  validation set); over independent replicates (``workflow/configs/replicated.yaml``),
  the replicate. The verdicts are controlled for their number: Holm's step-down over
  every tested row of one table (one run, one grid: ``p_holm``); a row is ``confirmed``
  where ``p_holm`` < 0.05 and the difference lies on the side the paper claims,
  ``refuted`` where it lies on the other side, else ``inconclusive``;
- ``not reproduced``: what the claim rests on does not happen here (the lead that should
  shrink does not exist; a threshold the curves never reach);
- ``not testable``: the data cannot test it (both models predict p = 1/2 nearly
  everywhere, so there is no confidence to compare; one dataset's validation sets give
  one spread per model, no interval) -- counted apart from the failures.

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
    "p",
    "p_holm",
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
INTERVAL_RULE = (
    "Holm p < 0.05 over the table's tested rows, on the claimed side (the other side: refuted)"
)
ALPHA = 0.05  # the family-wise error rate of the table's verdicts
VERDICTS = ("confirmed", "refuted", "inconclusive", "not reproduced", "not testable")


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


def _row(obj, claim, paper, measure, setting, estimate, low, high, rule, verdict, evidence,
         p=np.nan, side=0, centre=None):  # fmt: skip
    """A claim row; ``p`` and ``side`` (the claimed sign of the difference, 0: the row is not
    in the table's tested family) let :func:`controlled` decide its verdict over the family;
    ``verdict`` is the row's own (the uncorrected interval's) until then."""
    row = dict(
        zip(
            CLAIM_COLUMNS,
            (obj, "", claim, paper, MEASURES.get(measure, (measure,))[0], setting, estimate,
             low, high, p, np.nan, FOLDS if not np.isnan(low) else "", rule, verdict, evidence),
        )
    )  # fmt: skip
    return {**row, "_side": side, "_centre": (low + high) / 2 if centre is None else centre}


def controlled(rows: list[dict], alpha: float = ALPHA) -> list[dict]:
    """The verdicts of the tested rows (a claimed side and a p-value) decided together:
    Holm's step-down over them (statsmodels' ``multipletests``), ``confirmed`` where the
    corrected p is below ``alpha`` and the unit means' centre is on the claimed side,
    ``refuted`` on the other, else ``inconclusive``; a row whose premise failed keeps its
    verdict."""
    from statsmodels.stats.multitest import multipletests

    tested = [r for r in rows if r["_side"] and np.isfinite(r["p"]) and r["verdict"] in
              ("confirmed", "refuted", "inconclusive")]  # fmt: skip
    if tested:
        corrected = multipletests([r["p"] for r in tested], alpha=alpha, method="holm")[1]
        for row, p in zip(tested, corrected):
            row["p_holm"] = float(p)
            side = np.sign(row["_centre"]) * row["_side"]
            verdict = "confirmed" if side > 0 else "refuted"
            row["verdict"] = verdict if p < alpha and side != 0 else "inconclusive"
    return [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]


def ssklr_below_klr(obj, curves) -> list[dict]:
    """ "SSKLR outperforms KLR at small l" (random sampling, each measure, 0 and 10 added)."""
    rows = []
    for measure, (_, better) in _measures(curves).items():
        for step in SMALL_L:
            d, folds = _difference(curves, ("ssklr", "random"), ("klr", "random"), step, measure)
            if not len(d):
                continue
            p, low, high = fold_mean_test(d, folds)
            rows.append(
                _row(obj, "ssklr_better_at_small_l", "SSKLR outperforms KLR at small l",
                     measure, f"random sampling, {step} added", float(d.mean()), low, high,
                     INTERVAL_RULE, interval_verdict(low, high, better),
                     f"SSKLR - KLR over {len(d)} realizations in {len(set(folds))} units",
                     p=p, side=better)
            )  # fmt: skip
    return rows


def gap_shrinks(obj, curves) -> list[dict]:
    """ "The difference shrinks as l grows", on independent halves of the units: SSKLR's
    lead at 0 added (the premise) on every other unit (the first, third, ...), the change
    of SSKLR - KLR from 0 to 50 added towards 0 on the others. A lead found on the same
    units would be its own evidence: selected where the start's noise favours SSKLR, the
    gap shrinks back by regression to the mean alone. Fewer than two units in a half:
    ``not testable``."""
    rows = []
    for measure, (_, better) in _measures(curves).items():
        start, folds = _difference(curves, ("ssklr", "random"), ("klr", "random"), 0, measure)
        end, _ = _difference(curves, ("ssklr", "random"), ("klr", "random"), LARGE_L, measure)
        if not len(start) or len(end) != len(start):
            continue
        units = sorted(set(folds))
        first = np.isin(folds, units[0::2])  # the premise's half; the rest test the change
        change = end - start  # towards 0 from a lead (better * start > 0) is -better
        p, low, high = fold_mean_test(change[~first], folds[~first])
        _, low0, high0 = fold_mean_test(start[first], folds[first])
        premise_units = ", ".join(str(int(u)) for u in units[0::2])
        lead = (f"SSKLR - KLR at 0 added {start[first].mean():+.3f} [{low0:+.3f}, "
                f"{high0:+.3f}] on units {premise_units}, the change on the others")  # fmt: skip
        if len(units) < 4:
            verdict, evidence = "not testable", f"{len(units)} units: too few for two halves"
        elif interval_verdict(low0, high0, better) == "confirmed":
            verdict, evidence = interval_verdict(low, high, -better), f"{lead}: SSKLR leads"
        else:
            verdict = "not reproduced"
            evidence = (
                f"{lead}: no SSKLR lead to shrink; on the other half the gap "
                # behind at the start, a change against SSKLR widens the gap
                f"{'grows' if interval_verdict(low, high, -better) == 'confirmed' else 'changes'}"
            )
        rows.append(
            _row(obj, "gap_shrinks_with_l", "the difference shrinks as l grows", measure,
                 f"random sampling, 0 to {LARGE_L} added", float(change[~first].mean()), low,
                 high, "given SSKLR's lead at 0 added on half the units, its change on the "
                 "other half towards no difference: Holm p < 0.05", verdict, evidence,
                 p=p, side=-better)
        )  # fmt: skip
    return rows


# a mean perplexity within this of 2 bits: the model predicts p = 1/2 nearly everywhere (a
# large epsilon shrinks the decision function towards 0 and keeps its signs), and there is
# no confidence to compare
COIN_FLIP = 0.01


def ssklr_more_confident(obj, curves) -> list[dict]:
    """ "SSKLR is more confident at small l": lower perplexity on the validation sets, and
    less variance of it across them (:func:`_spread_across_validation_sets`). Where both
    models predict p = 1/2 nearly everywhere (mean perplexity within ``COIN_FLIP`` of 2
    bits), there is no confidence to compare: ``not testable``."""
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
        p, low, high = fold_mean_test(d, folds)
        rows.append(
            _row(obj, "ssklr_lower_perplexity", "SSKLR has the lower perplexity at small l",
                 "perplexity", f"random sampling, {step} added", float(d.mean()), low, high,
                 INTERVAL_RULE, "not testable" if flat else interval_verdict(low, high, -1),
                 "SSKLR - KLR, bits" + premise, p=p, side=-1)
        )  # fmt: skip
        rows.append(_spread_across_validation_sets(obj, curves, step, flat, premise))
    return rows


def _spread_across_validation_sets(obj, curves, step, flat, premise) -> dict:
    """ "SSKLR's perplexity varies less across validation sets": per model, the standard
    deviation across the validation sets (the folds) of their mean perplexity, as the
    log of SSKLR's over KLR's. One dataset gives one such ratio, no interval: ``not
    testable``; over replicates (each its own folds), one ratio per replicate, t-tested."""
    claim = "SSKLR's perplexity varies less across validation sets at small l"
    setting = f"random sampling, {step} added"
    index = ["fold", "validation_set"] if "validation_set" in curves.columns else ["fold"]
    spread = {}
    for model in ("ssklr", "klr"):
        rows = curves[(curves["model"] == model) & (curves["strategy"] == "random")
                      & (curves["step"] == step)]  # fmt: skip
        per_set = rows.groupby(index)["perplexity"].mean()
        spread[model] = per_set.groupby(level=0).std() if len(index) == 2 else per_set.std()
    with np.errstate(divide="ignore", invalid="ignore"):  # no spread: no ratio
        ratio = np.log(spread["ssklr"] / spread["klr"])
    evidence = "log of SSKLR's over KLR's standard deviation across the validation sets"
    if len(index) == 1:
        evidence += " (one dataset: one ratio, no unit to test it over)"
        return _row(obj, "ssklr_less_perplexity_variance", claim, "perplexity", setting,
                    float(ratio), np.nan, np.nan, INTERVAL_RULE, "not testable",
                    evidence + premise)  # fmt: skip
    ratio = ratio[np.isfinite(ratio)]
    p, low, high = fold_mean_test(ratio.to_numpy(), ratio.index.to_numpy())
    verdict = "not testable" if flat else interval_verdict(low, high, -1)
    return _row(obj, "ssklr_less_perplexity_variance", claim, "perplexity", setting,
                float(ratio.mean()), low, high, INTERVAL_RULE, verdict,
                f"{evidence}, one per replicate" + premise, p=p, side=-1)  # fmt: skip


def active_like_random(obj, curves) -> list[dict]:
    """ "The active setting compares KLR and SSKLR as the random one does": SSKLR - KLR
    under uncertainty sampling against random sampling's, at 10 added (small l, where the
    paper has SSKLR ahead) and at 50. The row's test is both differences' (an
    intersection-union test: its p the larger of the two); ``confirmed`` where both lie on
    one side, ``refuted`` where they lie on opposite sides."""
    rows = []
    for measure, (_, better) in _measures(curves).items():
        for step in (SMALL_L[-1], LARGE_L):
            tests, texts = [], []
            for strategy in ("random", "uncertainty"):
                pair = (("ssklr", strategy), ("klr", strategy))
                d, folds = _difference(curves, *pair, step, measure)
                if not len(d):
                    break
                p, low, high = fold_mean_test(d, folds)
                tests.append((p, interval_verdict(low, high, better), (low + high) / 2))
                texts.append(f"{strategy}: {d.mean():+.3f} [{low:+.3f}, {high:+.3f}]")
            if len(tests) < 2:
                continue
            decided = [v for _, v, _ in tests if v != "inconclusive"]
            if len(decided) < 2:
                verdict = "inconclusive"
            else:
                verdict = "confirmed" if decided[0] == decided[1] else "refuted"
            same = np.sign(tests[0][2]) * np.sign(tests[1][2])
            rows.append(
                _row(obj, "active_compares_as_random",
                     "the active setting compares KLR and SSKLR as the random one does", measure,
                     f"{step} added", np.nan, np.nan, np.nan,
                     "both differences SSKLR - KLR Holm p < 0.05 (the larger p of the two), on "
                     "one side (opposite sides: refuted)", verdict,
                     "SSKLR - KLR, " + "; ".join(texts), p=max(t[0] for t in tests), side=1,
                     centre=same)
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
    share of those tests uncertainty sampling wins, with its percentile-bootstrap interval
    over seeds, judged against a coin (above 1/2) and as the paper states it (all of them:
    ``confirmed`` where it wins every test, ``refuted`` where the interval lies below 1).
    Neither has a p-value: they are outside the table's Holm family."""
    if not onpolicy.get("tests"):
        return []
    low, high = (float(v) for v in onpolicy["active_share_ci95_over_seeds"])
    share = float(onpolicy["active_share"])
    right, tests = onpolicy["active_right"], onpolicy["tests"]
    setting = f"on-policy, {onpolicy['seeds']} seeds"
    evidence = f"right on {right} of {tests} tests"
    coin = "confirmed" if low > 0.5 else "refuted" if high < 0.5 else "inconclusive"
    every = "confirmed" if right == tests else "refuted" if high < 1 else "inconclusive"
    rows = [
        _row(obj, "active_right_on_disagreements",
             "uncertainty sampling is right where the final models disagree (better than a coin)",
             "share of the tests AS wins", setting, share, low, high,
             "the interval over seeds lies above 1/2 (below: refuted)", coin, evidence),
        _row(obj, "active_right_on_every_disagreement",
             "uncertainty sampling is right where the final models disagree (10 of 10)",
             "share of the tests AS wins", setting, share, low, high,
             "right on every test (the interval over seeds below 1: refuted)", every, evidence),
    ]  # fmt: skip
    # onpolicy.json's interval is a percentile bootstrap over the seeds, not a t interval
    return [{**row, "unit": SEEDS} for row in rows]


def by_replicate(curves: pd.DataFrame) -> pd.DataFrame:
    """Curves of several replicates (a ``replicate`` column) with the replicate as the unit:
    each realization keyed by its replicate and number, its ``fold`` the replicate, so
    that the claims' intervals are over replicate means (the independent unit: each
    replicate draws its own data sets)."""
    realization = curves["replicate"].astype(int) * 10_000 + curves["realization"].astype(int)
    return curves.assign(
        realization=realization,
        fold=curves["replicate"].astype(int),
        validation_set=curves["fold"],  # each replicate's own folds
    )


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
    return pd.DataFrame(controlled(rows), columns=list(CLAIM_COLUMNS))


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


def holm_text(row) -> str:
    """A row's Holm p as the pages write it (``-`` outside the family)."""
    p = row.get("p_holm", np.nan)
    if pd.isna(p):
        return "-"
    return f"{p:.2f}" if p >= 0.01 else f"{p:.1e}"


def verdict_tally(table: pd.DataFrame) -> str:
    """``12 confirmed, 3 refuted, ...``: the verdicts of ``table`` counted, each kind apart
    (``not testable`` is not a failure to reproduce)."""
    counts = table["verdict"].value_counts()
    return ", ".join(f"{int(counts.get(v, 0))} {v}" for v in VERDICTS)


def claims_markdown(table: pd.DataFrame, title="The paper's claims, judged") -> str:
    """The claims table as a Markdown page (rounded numbers, one table per object), each
    grid's verdicts counted first."""
    lines = [f"# {title}", "", __doc__.split("\n\n", 1)[1].strip(), ""]
    for grid, rows in table.groupby("grid", sort=False):
        tested = int(rows["p_holm"].notna().sum()) if "p_holm" in rows.columns else 0
        family = f"Holm over {tested} tested rows" if tested else "no p-value: outside Holm"
        lines.append(f"- {grid}: {verdict_tally(rows)} ({family})")
    lines.append("")
    for obj, rows in table.groupby("object", sort=True):
        lines += [f"## {obj}", ""] + _both_grids(rows)
        lines += ["| claim | grid | measure | setting | estimate [95 % "
                  "interval] | unit | Holm p | verdict | evidence |",
                  "|---|---|---|---|---|---|---|---|---|"]  # fmt: skip
        for _, row in rows.iterrows():
            lines.append(
                f"| {row['paper']} | {row['grid']} | {row['measure']} | {row['setting']} | "
                f"{estimate_text(row)} | {row['unit']} | {holm_text(row)} | "
                f"**{row['verdict']}** | {row['evidence']} |"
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
