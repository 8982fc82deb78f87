"""The study's headline, written from its result files: the report's landing page."""

from __future__ import annotations

import base64
import math
import textwrap
from pathlib import Path

import pandas as pd

from ..base.names import MAIN_KERNEL
from ..learn.models import model_label
from .claims import estimate_text, holm_text
from .summary import TESTED_METRICS

# what the headline compares: the paper's validation error first (its figures' measure),
# then the measures a constant predictor cannot win on the natural test set
HEADLINE_METRICS = {
    "error": "validation error",
    "test_balanced_error": "balanced test error",
    "test_auc": "test ROC AUC",
}

INTRO = """This report is the **graspstudy** study of its configuration: a reproduction and
extension of Erkan, Kroemer, Detry, Altun, Piater and Peters, *Learning Probabilistic
Discriminative Models of Grasp Affordances under Limited Supervision* (IROS 2010), with a
simulated Barrett hand in {engine} as the robot. Everything below is written from this run's
result files. The categories on the left follow in reading order; each table and figure
there says what it measures.
"""

HEADLINE_NOTE = """Written from ``summary.csv`` (the paper's validation error, then the
balanced error and the ROC AUC on the natural test set, where a constant predictor cannot
win; each a mean over the realizations, the difference with its 95 % bootstrap interval over
realizations and its Wilcoxon p-value after Holm's correction, then, with the fold as the
unit (the realizations of one fold share its validation set), the t interval over the fold
means and its Holm p) and ``onpolicy.json`` (the seed is the unit)."""


def _number(value, digits=3) -> str:
    return (
        "n/a"
        if value is None or (isinstance(value, float) and math.isnan(value))
        else (f"{value:.{digits}f}")
    )


def _p(value) -> str:
    """A p-value: two decimals, or two significant digits below 0.01 (never "0.00")."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "n/a"
    return f"{value:.2f}" if value >= 0.01 else f"{value:.1e}"


def _row(summary, obj, model, strategy):
    rows = summary[
        (summary["object"] == obj)
        & (summary["kernel"] == MAIN_KERNEL)
        & (summary["model"] == model)
        & (summary["strategy"] == strategy)
    ]
    return rows.iloc[0] if len(rows) else None


def _comparison(row, other, versus, added, metric="error") -> str | None:
    """'a vs b, +d [low, high], Holm p' of a summary row against the row it was tested with
    (on ``metric``, a key of ``TESTED_METRICS``), and the interval and Holm p with the fold
    as the unit where the summary has them."""
    infix = TESTED_METRICS[metric]
    suffix = f"{infix}vs_{versus}@{added}"
    if row is None or other is None or f"diff_{suffix}" not in row.index:
        return None
    diff = row[f"diff_{suffix}"]
    if isinstance(diff, float) and math.isnan(diff):
        return None
    low, high = row[f"ci_low_{suffix}"], row[f"ci_high_{suffix}"]
    holm = row.get(f"p_holm_{suffix}", float("nan"))
    text = (
        f"{_number(row[f'{metric}_mean@{added}'])} vs {_number(other[f'{metric}_mean@{added}'])}, "
        f"{diff:+.3f} [{low:+.3f}, {high:+.3f}], Holm p = {_p(holm)}"
    )
    if f"ci_low_folds_{suffix}" in row.index and not math.isnan(row[f"ci_low_folds_{suffix}"]):
        text += (
            f" (over the fold means [{row[f'ci_low_folds_{suffix}']:+.3f}, "
            f"{row[f'ci_high_folds_{suffix}']:+.3f}], Holm p = "
            f"{_p(row.get(f'p_holm_folds_{suffix}', float('nan')))})"
        )
    return text


def _comparisons(row, other, versus, added) -> str | None:
    """The paper's validation error, then the headline's test-set measures, where given."""
    parts = []
    for metric, name in HEADLINE_METRICS.items():
        text = _comparison(row, other, versus, added, metric)
        if text:
            parts.append(f"{name}: {text}" if parts or metric != "error" else text)
    return "; ".join(parts) or None


def _selections(summary, obj, prefix="") -> str:
    """Each model's selected hyperparameters (``prefix`` "wide_": on the wider grid), with
    the grid edges they sit at and by how many standard errors the edge leads."""
    if f"{prefix}selected" not in summary.columns:
        return ""
    rows = summary[(summary["object"] == obj) & summary[f"{prefix}selected"].notna()]
    parts = []
    for model, row in rows.drop_duplicates("model").set_index("model").iterrows():
        edge, gap = row.get(f"{prefix}selected_at_edge"), row.get(f"{prefix}edge_gap_se")
        at_edge = ""
        if isinstance(edge, str) and edge:
            lead = (
                f", ahead of the best inner point by {gap:.1f} standard errors"
                if pd.notna(gap)
                else ""
            )
            at_edge = f" (at the grid's edge: {edge}{lead})"
        parts.append(f"{model_label(model)} {row[f'{prefix}selected']}{at_edge}")
    return "; ".join(parts)


def headline_lines(summary: pd.DataFrame, onpolicy: dict | None = None) -> list[str]:
    """The headline's bullet points: per offline object, SSKLR against KLR with random
    sampling at the first and last checkpoint reached, uncertainty against random sampling
    for KLR and SSKLR at the last, and the perplexities there; per on-policy object, the
    paper's disagreement test and the balanced accuracy over every unseen hypothesis."""
    lines = []
    checkpoints = sorted(
        int(c.split("@")[1]) for c in summary.columns if c.startswith("error_mean@")
    )
    last = checkpoints[-1] if checkpoints else 0
    for obj in sorted(summary["object"].unique()):
        klr, ssklr = _row(summary, obj, "klr", "random"), _row(summary, obj, "ssklr", "random")
        for added in dict.fromkeys([checkpoints[0], last]) if checkpoints else []:
            text = _comparisons(ssklr, klr, "klr", added)
            if text:
                lines.append(
                    f"**{obj}**, SSKLR against KLR with random sampling after {added} added "
                    f"labels (validation error): {text}."
                )
        for model in ("klr", "ssklr"):
            active, random = (
                _row(summary, obj, model, "uncertainty"),
                _row(summary, obj, model, "random"),
            )
            text = _comparisons(active, random, "random", last)
            if text and last:
                lines.append(
                    f"**{obj}**, uncertainty against random sampling for "
                    f"{model_label(model)} after {last} added labels: {text}."
                )
        chosen = _selections(summary, obj)
        if chosen:
            lines.append(
                f"**{obj}**, the hyperparameters selected (the paper's selection on the "
                f"validation folds at the initial step): {chosen}."
            )
        chosen = _selections(summary, obj, "wide_")
        if chosen:
            lines.append(
                f"**{obj}**, the same selection on the wider grid (``summary_wide.csv``; "
                f"bandwidth_scale multiplies both bandwidths): {chosen}."
            )
        if klr is not None and ssklr is not None and f"perplexity_mean@{last}" in summary:
            lines.append(
                f"**{obj}**, perplexity after {last} random labels (lower: more confident): "
                f"SSKLR {_number(ssklr[f'perplexity_mean@{last}'], 2)}, KLR "
                f"{_number(klr[f'perplexity_mean@{last}'], 2)}."
            )
    for obj, result in sorted((onpolicy or {}).items()):
        if not result.get("tests"):
            continue
        line = (
            f"**{obj}**, on-policy: uncertainty sampling is right on {result['active_right']} "
            f"of the {result['tests']} hypotheses where the final models disagree most "
            f"({result['seeds']} seeds; the paper: 10 of 10)"
        )
        unseen = result.get("scores", {}).get("active_minus_random_balanced_accuracy_unseen")
        if unseen and unseen.get("ci95"):
            low, high = unseen["ci95"]
            line += (
                f"; over every unseen hypothesis its balanced accuracy is "
                f"{unseen['mean_over_seeds']:+.3f} [{low:+.3f}, {high:+.3f}] against random "
                "sampling's"
            )
        lines.append(line + ".")
    return lines


def _list_table(header, rows, widths=None) -> list[str]:
    """An RST list-table (cells as given: plain text or inline markup)."""
    lines = [".. list-table::", "   :header-rows: 1", ""]
    if widths:
        lines.insert(2, f"   :widths: {' '.join(map(str, widths))}")
    for row in [header, *rows]:
        cells = [str(cell) if str(cell) else "-" for cell in row]
        lines += [f"   * - {cells[0]}", *(f"     - {cell}" for cell in cells[1:])]
    return lines


def _verdict(text) -> str:
    return f"**{text}**" if isinstance(text, str) and text else "-"


def verdict_table(claims: pd.DataFrame) -> list[str]:
    """The report's opening table: each claim of the paper with its verdict and effect
    under the paper's grid (or the on-policy test's fixed hyperparameters), and its verdict
    under the wider grid where the run has one (``claims.csv``)."""
    keys = ["object", "paper", "measure", "setting"]
    wide = claims[claims["grid"] == "wide"].set_index(keys)["verdict"]
    rows = []
    for _, row in claims[claims["grid"] != "wide"].iterrows():
        key = tuple(row[k] for k in keys)
        wider = _verdict(wide.get(key)) if len(wide) else None
        cells = [row["paper"], row["object"], row["measure"], row["setting"]]
        cells += [_verdict(row["verdict"]), estimate_text(row), row["unit"], holm_text(row)]
        rows.append(cells + ([wider] if wider is not None else []))
    header = ["claim", "object", "measure", "setting", "verdict", "effect [95 % interval]"]
    header += ["unit", "Holm p (claims)"] + (["wider grid"] if len(wide) else [])
    return _list_table(header, rows)


def claims_table(claims: pd.DataFrame) -> list[str]:
    """Every judged claim of ``claims.csv`` with its rule's evidence: the claims page."""
    rows = [
        [row["object"], row["paper"], row["grid"], row["measure"], row["setting"]]
        + [_verdict(row["verdict"]), estimate_text(row), row["unit"], row["evidence"]]
        for _, row in claims.iterrows()
    ]
    header = ["object", "claim", "grid", "measure", "setting", "verdict"]
    return _list_table(header + ["effect [95 % interval]", "unit", "evidence"], rows)


def _section(title: str) -> list[str]:
    return ["", title, "-" * len(title), ""]


def _embedded_figure(path: Path, alt: str) -> list[str]:
    """A PNG inside the page itself (a data URI: the report is one self-contained file),
    its base64 cut into lines: docutils, which renders the page, refuses a line over 10,000
    characters and joins the URI's lines again."""
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    lines = textwrap.wrap(f"data:image/png;base64,{data}", 76, break_on_hyphens=False)
    return [".. image::", *(f"   {line}" for line in lines), f"   :alt: {alt}", "   :width: 720px"]


ENGINE_NAMES = {"sapien": "SAPIEN", "mujoco": "MuJoCo"}


def headline_rst(
    summary: pd.DataFrame,
    onpolicy: dict | None = None,
    claims: pd.DataFrame | None = None,
    engine: str = "sapien",
    objects: pd.DataFrame | None = None,
    figure: Path | None = None,
) -> str:
    """The report's landing page: what the study is (its labels from ``engine``); given
    ``claims.csv`` the verdict on each of the paper's claims; the headline ``figure`` (a
    PNG); the headline from the summary and the on-policy tests; every claim with its
    evidence; given ``objects.csv`` the comparisons pooled across objects."""
    lines = [INTRO.format(engine=ENGINE_NAMES[engine])]
    has_claims = claims is not None and len(claims)
    if has_claims:
        lines += _section("Verdicts")
        lines += [
            "The paper's claims, each judged by the rule stated in ``claims.csv`` "
            "(``graspstudy.analysis.claims``): the effect is this minus that, with its 95 % "
            "t interval over the unit named.",
            "",
            *verdict_table(claims),
        ]
    if figure is not None:
        lines += _section("Headline figure")
        lines += [*_embedded_figure(figure, Path(figure).stem), ""]
        lines += [f"``{Path(figure).name}``, with the paper's other figures under *Curves*."]
    lines += _section("Headline")
    lines += [HEADLINE_NOTE, "", *(f"- {line}" for line in headline_lines(summary, onpolicy))]
    if has_claims:
        lines += _section("Each claim with its evidence")
        lines += claims_table(claims)
    if objects is not None and len(objects):
        from .across_objects import pooled_sentences

        lines += _section("Across objects")
        lines += [
            "``objects.csv``: each object's mean over its replicates, pooled by a random-"
            "effects model on the replicates (beside it the unweighted mean over objects); "
            "below 0 the first is lower; the permutation p of whether the objects differ is "
            "not corrected for the many rows.",
            "",
            *(f"- {line}." for line in pooled_sentences(objects, steps=(0, 10, 50))),
        ]
    return "\n".join(lines) + "\n"
