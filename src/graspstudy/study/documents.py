"""The project's documents, rendered from named runs: a number in ``README.md`` or ``docs/``
comes from a run's result tables, never typed.

A named run keeps the tables its documents quote, small, under ``docs/runs/NAME/``, with
``run.yaml``: the config and commit that made them and what the run cost. A template
(``docs/templates/*.j2``, Jinja) quotes them through :class:`Run` and the filters below;
:func:`render_documents` renders every template (``README.md.j2`` into ``README.md``, the
others into ``docs/``) and the command reference, ``make docs`` writes them, and a test holds
the committed documents equal to their rendering. :func:`snapshot_run` copies a run's tables
into its folder; ``graspstudy docs --snapshot NAME RESULTS --config CONFIG`` does that and
rerenders.
"""

from __future__ import annotations

import json
import math
import re
import shutil
import statistics
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import pandas as pd
import yaml

from ..analysis.summary import TESTED_METRICS, mean_difference_interval
from ..base.io import atomic_output
from ..base.names import MAIN_KERNEL

RUNS = Path("docs") / "runs"
TEMPLATES = Path("docs") / "templates"
RUN_FILE = "run.yaml"
RUN_KEYS = ("config", "commit", "command")
# graspstudy hands-compare's tables, written into the second hand's results folder
HANDS_AGREEMENT, HANDS_SHARES = "hands_agreement.csv", "hands_shares.csv"
# the result files a snapshot keeps (those present): the tables the documents quote
SNAPSHOT_FILES = (
    "summary.csv",
    "summary_wide.csv",
    "claims.csv",
    "claims_replicates.csv",
    "soft_labels.csv",
    "stopping.csv",
    "strategies.csv",
    "kernels.csv",
    "calibration.csv",
    "label_stability.csv",
    "grasp_quality.csv",
    "engine_agreement.csv",
    "engine_disagreements.csv",
    "engine_confusion.csv",
    "replicates.csv",
    "objects.csv",
    "objects_replicates.csv",
    HANDS_AGREEMENT,
    HANDS_SHARES,
    "learnability.csv",
    "solver_check.csv",
    "unlabeled_size.csv",
    "unlabeled_size_paired.csv",
    "wide_replicated.csv",
    "claims_wide_replicated.csv",
    "cold_start.csv",
    "cold_start_summary.csv",
    "cold_start_tests.csv",
    "cold_start_objects.csv",
)
SNAPSHOT_PER_OBJECT = (
    "onpolicy.json",
    "calibration.csv",
    "selection/klr.json",
    "selection/ssklr.json",
    "selection/klr_wide.json",
    "selection/ssklr_wide.json",
)
# the figures a snapshot may keep, per object: those present that a template shows
# (``runs/NAME/...png``), so that a page shows its run's own
SNAPSHOT_FIGURES = (
    "figures/{object}_fig7_error_all.png",
    "figures/{object}_kernels.png",
    "figures/{object}_readings.png",
    "figures/{object}_soft_labels.png",
    "figures/{object}_calibration.png",
    "figures/{object}_strategies.png",
    "figures/{object}_stopping.png",
    "figures/{object}_wide_grid.png",
    "figures/{object}_replicates.png",
    "figures/{object}_wide_replicated.png",
    "{object}/outcomes.png",
    "{object}/affordance.png",
    "{object}/onpolicy_initial.png",
)
SNAPSHOT_RUN_FIGURES = (
    "figures/engine_agreement.png",
    "figures/grasp_quality.png",
    "figures/hands.png",
    "figures/learnability.png",
    "figures/objects_forest.png",
    "figures/cold_start_top1_held.png",
    "figures/cold_start_top_held.png",
    "figures/cold_start_successes.png",
    "figures/cold_start_test_balanced_error.png",
    "figures/cold_start_test_auc.png",
    "figures/cold_start_objects_top1_held.png",
    "figures/cold_start_objects_successes.png",
    "figures/cold_start_objects_test_auc.png",
)
FIGURES_LIMIT = 4_000_000  # bytes
STAGES = "stages.csv"  # job-seconds, CPU seconds and peak memory per stage (study.costs)
SNAPSHOT_LIMIT = 2_000_000  # bytes: a snapshot stays small enough to keep in the repository


# -- numbers as the documents write them -------------------------------------------------


def _missing(value) -> bool:
    return value is None or (isinstance(value, float) and math.isnan(value))


def number(value, digits: int = 3) -> str:
    """``0.172``: a fixed number of decimals (n/a for a missing value)."""
    return "n/a" if _missing(value) else f"{float(value):.{digits}f}"


def signed(value, digits: int = 3) -> str:
    """``+0.038``: a difference, with its sign."""
    return "n/a" if _missing(value) else f"{float(value):+.{digits}f}"


def percent(value, digits: int = 0) -> str:
    """``18 %`` of a share in [0, 1]."""
    return "n/a" if _missing(value) else f"{100 * float(value):.{digits}f} %"


def p_value(value) -> str:
    """Two decimals, or two significant digits below 0.01 (never "0.00")."""
    if _missing(value):
        return "n/a"
    return f"{value:.2f}" if value >= 0.01 else f"{value:.1e}"


def interval(low, high, digits: int = 3) -> str:
    """``[+0.019, +0.058]``."""
    return f"[{signed(low, digits)}, {signed(high, digits)}]"


def duration(seconds) -> str:
    """``26 min 19 s`` (or ``52 s``, ``1 h 4 min``) of a time in seconds."""
    seconds = int(round(float(seconds)))
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{seconds // 60} min {seconds % 60} s"
    return f"{seconds // 3600} h {seconds % 3600 // 60} min"


def span(values, digits: int = 2) -> str:
    """``0.29-0.32``: the lowest and the highest of some values (one value if they agree)."""
    values = [float(v) for v in values]
    low, high = number(min(values), digits), number(max(values), digits)
    return low if low == high else f"{low}-{high}"


def pick(mapping: dict, keys) -> list:
    """The values of ``mapping`` under ``keys``, in their order."""
    missing = [k for k in keys if k not in mapping]
    if missing:
        raise ValueError(f"no {', '.join(map(str, missing))} among {sorted(mapping)}")
    return [mapping[k] for k in keys]


def median(values) -> float:
    return statistics.median(float(v) for v in values)


FILTERS = {
    "num": number,
    "span": span,
    "pick": pick,
    "median": median,
    "signed": signed,
    "pct": percent,
    "p": p_value,
    "duration": duration,
    "fromjson": json.loads,
}


# -- named runs --------------------------------------------------------------------------


def _dotted(mapping: dict, key: str):
    """``mapping["study"]["folds"]`` for ``study.folds`` (KeyError where a part is missing)."""
    value = mapping
    for part in key.split("."):
        if not isinstance(value, dict) or part not in value:
            raise KeyError(key)
        value = value[part]
    return value


@dataclass
class Run:
    """A named run's snapshot (``docs/runs/NAME``): its ``run.yaml`` and its tables."""

    name: str
    folder: Path
    _tables: dict = field(default_factory=dict, repr=False)

    @cached_property
    def info(self) -> dict:
        path = self.folder / RUN_FILE
        if not path.is_file():
            raise ValueError(f"{path}: no such file (a named run states its config and commit)")
        info = yaml.safe_load(path.read_text()) or {}
        missing = [k for k in RUN_KEYS if k not in info]
        if missing:
            raise ValueError(f"{path}: missing {', '.join(missing)}")
        return info

    @property
    def commit(self) -> str:
        return str(self.info["commit"])

    @property
    def config(self) -> str:
        return str(self.info["config"])

    @property
    def named(self) -> str:
        """How a document names the run: its folder and its config (none: a benchmark that
        reads no config)."""
        folder = f"`docs/runs/{self.name}`"
        return f"{folder} (`{self.config}`)" if self.config else folder

    @cached_property
    def _config(self) -> dict:
        """The run's config as it was given (its copy, ``config.yaml``, beside its tables)."""
        path = self.folder / "config.yaml"
        if not path.is_file():
            raise ValueError(f"{path}: no such file (the snapshot keeps the run's config)")
        return yaml.safe_load(path.read_text()) or {}

    @cached_property
    def _completed(self) -> dict:
        """The run's config completed as the study completes it, by the project's schema."""
        from .config import completed

        schema = self.folder.parents[2] / "workflow" / "schemas" / "config.schema.yaml"
        return completed(self._config, schema) if schema.is_file() else {}

    def setting(self, key: str):
        """A value of the run's config by its dotted key, e.g. ``study.folds``; a key the
        config leaves out is the schema's default (:attr:`_completed`)."""
        for config in (self._config, self._completed):  # the second only where needed
            try:
                return _dotted(config, key)
            except KeyError:
                continue
        raise ValueError(f"{self.folder / 'config.yaml'}: no key {key!r}")

    def simulation(self, key: str):
        """A simulation setting of the run: its config's ``simulation.KEY``, else the
        simulator's default (``graspstudy.sim.trial.DEFAULTS``)."""
        from ..sim.trial import DEFAULTS

        config = self.setting("simulation") or {}
        if key in config:
            return config[key]
        if key not in DEFAULTS:
            raise ValueError(f"simulation setting {key!r}: no such setting")
        return DEFAULTS[key]

    def table(self, name: str) -> pd.DataFrame:
        if name not in self._tables:
            path = self.folder / name
            if not path.is_file():
                raise ValueError(f"{path}: not in the run's snapshot")
            self._tables[name] = pd.read_csv(path)
        return self._tables[name]

    def json(self, name: str) -> dict:
        path = self.folder / name
        if not path.is_file():
            raise ValueError(f"{path}: not in the run's snapshot")
        return json.loads(path.read_text())

    def _where(self, name: str, **where) -> pd.DataFrame:
        """The rows of table ``name`` where every column equals its value, in file order."""
        table = self.table(name)
        for column, value in where.items():
            if column not in table.columns:
                raise ValueError(f"{self.folder / name}: no column {column!r}")
            table = table[table[column] == value]
        return table

    def row(self, name: str, **where) -> pd.Series:
        """The one row of table ``name`` where every column equals its value."""
        rows = self._where(name, **where)
        if len(rows) != 1:
            raise ValueError(f"{self.folder / name}: {len(rows)} rows where {where}, not one")
        return rows.iloc[0]

    def records(self, name: str, **where) -> list[dict]:
        """The rows of table ``name`` where every column equals its value, in file order."""
        return self._where(name, **where).to_dict("records")

    def by(self, name: str, *keys: str, **where) -> dict:
        """As :meth:`records`, each row under its ``keys`` columns' values joined by "/"
        (``run.by("strategies.csv", "model", "strategy")["klr/random"]``)."""
        return {
            "/".join(str(record[k]) for k in keys): record for record in self.records(name, **where)
        }

    def mean(self, name: str, column: str, **where) -> float:
        """The mean of ``column`` over the rows of table ``name`` where every column equals
        its value (e.g. over a checkpoint's realizations)."""
        return self.means(name, column, None, **where)

    def means(self, name: str, column: str, by: str | None, **where):
        """As :meth:`mean`, per value of column ``by`` (a dict); no rows is an error."""
        rows = self._where(name, **where)
        if rows.empty or column not in rows.columns:
            raise ValueError(f"{self.folder / name}: no {column!r} where {where}")
        if by is None:
            return float(rows[column].mean())
        return {k: float(v) for k, v in rows.groupby(by, sort=True)[column].mean().items()}

    def paired(
        self, name: str, column: str, this: dict, that: dict, on: str = "realization", **where
    ) -> dict:
        """``this`` minus ``that`` in ``column`` of table ``name``, the rows paired on column
        ``on`` (each side's rows selected by its dict and ``where``): ``diff`` (the mean) with
        its 95 % percentile-bootstrap interval over the pairs (``low``, ``high``, as the
        summary's), ``pairs``, ``higher`` (the pairs where this is higher) and ``text``
        (``+0.131 [+0.120, +0.142]``)."""
        sides = []
        for side in (this, that):
            rows = self._where(name, **where, **side)
            if rows.empty or rows[on].duplicated().any():
                raise ValueError(f"{self.folder / name}: no rows, or {on} repeats, where {side}")
            sides.append(rows.set_index(on)[column].sort_index())
        a, b = sides
        if not a.index.equals(b.index):
            raise ValueError(f"{self.folder / name}: {this} and {that} differ in their {on}s")
        diff, low, high = mean_difference_interval(a.to_numpy(), b.to_numpy())
        text = f"{signed(diff)} {interval(low, high)}"
        return {"diff": diff, "low": low, "high": high, "pairs": len(a),
                "higher": int((a > b).sum()), "text": text}  # fmt: skip

    def stage_seconds(self, *names: str) -> float:
        """Job-seconds of the named stages (all of them: none named), from ``stages.csv``."""
        table = self.table(STAGES)
        unknown = sorted(set(names) - set(table["stage"]))
        if unknown:
            raise ValueError(f"{self.folder / STAGES}: no stage {', '.join(unknown)}")
        rows = table[table["stage"].isin(names)] if names else table
        return float(rows["seconds"].sum())

    def stages(self, min_share: float = 0.01) -> str:
        """The run's cost per stage (``stages.csv``) as a Markdown table: the stages of at
        least ``min_share`` of the job-seconds, the others summed, the total last."""
        table = self.table(STAGES).sort_values("seconds", ascending=False, kind="stable")
        big = table["seconds"] >= min_share * table["seconds"].sum()
        lines = ["| stage | jobs | job-seconds | CPU-seconds | peak MB |", "|---|---|---|---|---|"]
        rest = table[~big]
        rows = [(r.stage, r.jobs, r.seconds, r.cpu, r.peak_mb) for r in table[big].itertuples()]
        if len(rest):
            name = f"the other {len(rest)} stages (tables, figures, checks)"
            rows.append((name, rest["jobs"].sum(), *rest[["seconds", "cpu"]].sum(),
                         rest["peak_mb"].max()))  # fmt: skip
        rows.append(("total", table["jobs"].sum(), *table[["seconds", "cpu"]].sum(),
                     table["peak_mb"].max()))  # fmt: skip
        for stage, jobs, seconds, cpu, peak in rows:
            lines.append(f"| {stage} | {jobs} | {seconds:.0f} | {cpu:.0f} | {peak:.0f} |")
        return "\n".join(lines)

    def value(self, name: str, column: str, **where):
        row = self.row(name, **where)
        if column not in row.index:
            raise ValueError(f"{self.folder / name}: no column {column!r}")
        return row[column]

    def summary(self, obj: str, kernel: str = MAIN_KERNEL, table: str = "summary.csv"):
        return SummaryView(self, table, obj, kernel)


@dataclass
class SummaryView:
    """One object's rows of a run's ``summary.csv`` (the main kernel's), as the documents
    quote them: a curve's mean at a checkpoint, a paired difference with its interval and
    its p-value, each p named by its kind."""

    run: Run
    table: str
    obj: str
    kernel: str

    def _row(self, model: str, strategy: str) -> pd.Series:
        return self.run.row(
            self.table, object=self.obj, kernel=self.kernel, model=model, strategy=strategy
        )

    def _get(self, model, strategy, column):
        row = self._row(model, strategy)
        if column not in row.index:
            raise ValueError(f"{self.run.folder / self.table}: no column {column!r}")
        return row[column]

    def mean(self, model: str, strategy: str, added: int, metric: str = "error") -> float:
        return self._get(model, strategy, f"{metric}_mean@{added}")

    def _suffix(self, versus, added, metric, unit) -> str:
        if unit not in ("realizations", "folds"):
            raise ValueError(f"unit {unit!r}: realizations or folds")
        folds = "folds_" if unit == "folds" else ""
        return f"{folds}{TESTED_METRICS[metric]}vs_{versus}@{added}"

    def diff(self, model, strategy, versus, added, metric="error", unit="realizations") -> str:
        """``+0.038 [+0.019, +0.058]``: this minus ``versus`` (the model or the strategy it
        was tested against) with its 95 % interval over ``unit``."""
        plain = self._suffix(versus, added, metric, "realizations")
        estimate = self._get(model, strategy, f"diff_{plain}")
        suffix = self._suffix(versus, added, metric, unit)
        low = self._get(model, strategy, f"ci_low_{suffix}")
        high = self._get(model, strategy, f"ci_high_{suffix}")
        return f"{signed(estimate)} {interval(low, high)}"

    def p(
        self, model, strategy, versus, added, metric="error", unit="realizations", kind="holm"
    ) -> str:
        """``Holm p = 0.20`` (``kind`` "holm": after Holm's correction over the summary's
        tests of its kind) or ``raw p = 0.002`` (``kind`` "raw": before it): Wilcoxon over
        realizations, t over fold means; every p says which it is."""
        suffix = self._suffix(versus, added, metric, unit)
        if kind not in ("holm", "raw"):
            raise ValueError(f"p-value kind {kind!r}: holm or raw")
        column = f"p_holm_{suffix}" if kind == "holm" else f"p_{suffix}"
        label = "Holm p" if kind == "holm" else "raw p"
        return f"{label} = {p_value(self._get(model, strategy, column))}"

    def value(self, model: str, strategy: str, column: str):
        return self._get(model, strategy, column)


class Runs(dict):
    """The named runs under ``docs/runs``, each read at its first use."""

    def __init__(self, root: Path):
        super().__init__()
        self.root = Path(root)

    def __missing__(self, name: str) -> Run:
        folder = self.root / RUNS / name
        if not folder.is_dir():
            raise ValueError(f"{folder}: no such named run")
        self[name] = Run(name, folder)
        return self[name]

    def __getattr__(self, name: str) -> Run:
        if name.startswith("_"):
            raise AttributeError(name)
        return self[name]


# -- rendering ---------------------------------------------------------------------------


def document_path(template: Path, root: Path) -> Path:
    """``README.md.j2`` renders into the root, every other template into ``docs/``."""
    name = template.name.removesuffix(".j2")
    return root / name if name == "README.md" else root / "docs" / name


def render_documents(root: Path, extra: dict | None = None) -> dict[Path, str]:
    """Every template of ``docs/templates``, rendered from the named runs (its document's
    path -> its text), and the ``extra`` documents given (path relative to ``root`` -> text:
    the command reference)."""
    import jinja2

    root = Path(root)
    environment = jinja2.Environment(
        loader=jinja2.FileSystemLoader(root / TEMPLATES),
        undefined=jinja2.StrictUndefined,
        keep_trailing_newline=True,
        autoescape=False,  # noqa: S701 (Markdown, not HTML)
    )
    environment.filters.update(FILTERS)
    environment.globals.update(
        runs=Runs(root),
        interval=interval,
        claims_page=_claims_page,
        claims_compare=_claims_compare,
        wide_replicated_page=_wide_replicated_page,
        cold_start_page=_cold_start_page,
        hands_page=_hands_page,
        objects_page=_objects_page,
        soft_label_groups=_soft_label_groups,
        verdicts_compared=_verdicts_compared,
    )
    documents = {root / path: text for path, text in (extra or {}).items()}
    for template in sorted((root / TEMPLATES).glob("*.j2")):
        try:
            text = environment.get_template(template.name).render()
        except (ValueError, jinja2.UndefinedError) as error:
            raise ValueError(f"{template.relative_to(root)}: {error}") from None
        documents[document_path(template, root)] = text
    return documents


def _claims_page(run: Run, table: str = "claims.csv", title: str | None = None) -> str:
    from ..analysis.claims import claims_markdown

    title = title or f"The paper's claims, judged (the run {run.named})"
    return claims_markdown(run.table(table), title=title)


def _claims_compare(title: str, columns: dict, grid: str = "paper") -> str:
    """Several runs' verdicts side by side (``columns``: a column's name -> its run, in the
    order of the columns; each run's ``claims.csv``), as ``graspstudy claims-compare``."""
    from ..analysis.claims import claims_side_by_side

    tables = {name: run.table("claims.csv") for name, run in columns.items()}
    return claims_side_by_side(tables, grid, title)


def _wide_replicated_page(run: Run, title: str) -> str:
    """The wider grid taken apart over replicates (``claims_wide_replicated.csv`` and
    ``wide_replicated.csv``), as ``graspstudy wide-replicated`` writes the page."""
    from ..analysis.wide_replicated import wide_replicated_markdown

    tests, table = run.table("claims_wide_replicated.csv"), run.table("wide_replicated.csv")
    return wide_replicated_markdown(tests, table, title)


def _cold_start_page(run: Run, title: str) -> str:
    """Robots from their first grasp (``cold_start_summary.csv``, ``cold_start_tests.csv``,
    ``cold_start_objects.csv``), as ``graspstudy cold-start-report`` writes the page."""
    from ..analysis.cold_start import cold_start_markdown

    return cold_start_markdown(
        run.table("cold_start_summary.csv"), run.table("cold_start_tests.csv"), title,
        run.table("cold_start_objects.csv"),
    )  # fmt: skip


def _verdicts_compared(first: Run, second: Run, grid: str = "paper") -> dict:
    """How two runs' claims verdicts compare (on ``grid``, the rows both judged):
    ``compared``, ``differ`` (another verdict) and ``opposite`` (confirmed in one, refuted in
    the other)."""
    keys = ["object", "claim", "measure", "setting"]
    tables = [run.table("claims.csv") for run in (first, second)]
    a, b = (t[t["grid"] == grid][keys + ["verdict"]] for t in tables)
    pairs = a.merge(b, on=keys, suffixes=("_1", "_2"), validate="one_to_one")
    verdicts = pairs[["verdict_1", "verdict_2"]].apply(frozenset, axis=1)
    return {
        "compared": len(pairs),
        "differ": int((pairs["verdict_1"] != pairs["verdict_2"]).sum()),
        "opposite": int((verdicts == frozenset({"confirmed", "refuted"})).sum()),
    }


def _hands_page(run: Run, title: str) -> str:
    """Two hands' labels of the same grasps (``hands_agreement.csv``, ``hands_shares.csv``
    of ``graspstudy hands-compare``, kept with the run), as that command writes the page."""
    from ..analysis.hands import hands_markdown

    return hands_markdown(run.table(HANDS_AGREEMENT), run.table(HANDS_SHARES), title)


def _objects_page(forest: Run, runs: list, surveys: list = ()) -> str:
    """The page across objects, as ``graspstudy objects-forest --markdown`` writes it:
    ``forest``'s ``objects.csv`` (the command's table over ``runs``' objects.csv; a run alone
    is its own), then each run's headline and soft labels, each survey's learnability."""
    from ..analysis.across_objects import objects_page

    return objects_page(
        forest.table("objects.csv"),
        [run.named for run in runs],
        [run.table("summary.csv") for run in runs],
        [run.table("soft_labels.csv") for run in runs],
        [survey.table("learnability.csv") for survey in surveys],
        [survey.named for survey in surveys],
    )


def _soft_label_groups(forest: Run, runs: list) -> dict:
    """Per group of ``forest``'s objects (and ``all``): the soft labels' mass against
    SSKLR - KLR at small l over ``runs``' soft_labels.csv, as the page across objects has it
    (``analysis.across_objects.soft_label_groups``)."""
    from ..analysis.across_objects import soft_label_groups, soft_label_mass

    soft = pd.concat([run.table("soft_labels.csv") for run in runs], ignore_index=True)
    mass = soft_label_mass(soft, forest.table("objects.csv"))
    return {row["group"]: row for row in soft_label_groups(mass).to_dict("records")}


def stale_documents(root: Path, extra: dict | None = None) -> list[str]:
    """The documents whose committed text is not their rendering."""
    return [
        str(path.relative_to(root))
        for path, text in render_documents(root, extra).items()
        if not path.is_file() or path.read_text() != text
    ]


def write_documents(root: Path, extra: dict | None = None) -> list[Path]:
    """Write each document that differs from its rendering; the ones written."""
    written = []
    for path, text in render_documents(root, extra).items():
        if not path.is_file() or path.read_text() != text:
            with atomic_output(path) as tmp:
                tmp.write_text(text)
            written.append(path)
    return written


def _shown_figures(root: Path, name: str) -> set[str]:
    """The figures of run ``name`` that a document template shows, relative to its folder."""
    pattern = re.compile(rf"runs/{re.escape(name)}/([^\s)\]]+\.png)")
    templates = sorted((Path(root) / TEMPLATES).glob("*.j2"))
    return {m for t in templates for m in pattern.findall(t.read_text())}


def _layer(config: dict, over: dict) -> None:
    """``over`` over ``config``, in place, key by key into nested mappings (as Snakemake
    layers its --configfile files)."""
    for key, value in over.items():
        if isinstance(value, dict) and isinstance(config.get(key), dict):
            _layer(config[key], value)
        else:
            config[key] = value


def snapshot_run(
    name: str,
    results: Path,
    config: Path | list[Path],
    commit: str,
    root: Path,
    cost: dict | None = None,
) -> list[Path]:
    """Copy a run's quoted tables (:data:`SNAPSHOT_FILES`, and each object's
    :data:`SNAPSHOT_PER_OBJECT`) from ``results`` into ``docs/runs/NAME`` with its
    ``run.yaml`` and, from its benchmark files, its cost per stage (:data:`STAGES`)
    (``cost``: what the run took, e.g. wall and CPU seconds, and a note on how it was
    timed); ``config``: its config file, or the files it was given in order, each over the
    one before as Snakemake layers them; the folder is replaced whole, so a table the run
    no longer writes goes."""
    results, root = Path(results), Path(root)
    configs = [Path(c) for c in (config if isinstance(config, (list, tuple)) else [config])]
    if not results.is_dir():
        raise ValueError(f"{results}: no such results folder")
    for path in configs:
        if not path.is_file():
            raise ValueError(f"{path}: no such config file")
    if not name.isidentifier():
        raise ValueError(f"run name {name!r}: letters, digits and _ only")
    objects = sorted(p.name for p in results.iterdir() if p.is_dir())
    files = [results / f for f in SNAPSHOT_FILES if (results / f).is_file()]
    files += [results / o / f for o in objects for f in SNAPSHOT_PER_OBJECT
              if (results / o / f).is_file()]  # fmt: skip
    if not files:
        raise ValueError(f"{results}: none of the tables a snapshot keeps")
    size = sum(f.stat().st_size for f in files)
    if size > SNAPSHOT_LIMIT:
        raise ValueError(f"{results}: its tables take {size} bytes, over {SNAPSHOT_LIMIT}")
    figures = [results / f for f in SNAPSHOT_RUN_FIGURES if (results / f).is_file()]
    figures += [
        results / pattern.format(object=obj)
        for obj in objects
        for pattern in SNAPSHOT_FIGURES
        if (results / pattern.format(object=obj)).is_file()
    ]
    shown = _shown_figures(root, name)
    figures = [f for f in figures if f.relative_to(results).as_posix() in shown]
    size = sum(f.stat().st_size for f in figures)
    if size > FIGURES_LIMIT:
        raise ValueError(f"{results}: its figures take {size} bytes, over {FIGURES_LIMIT}")
    files += figures
    folder = root / RUNS / name
    staging = folder.with_name(f".{name}.partial")
    shutil.rmtree(staging, ignore_errors=True)
    for source in files:
        target = staging / source.relative_to(results)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, target)
    if (results / "benchmarks").is_dir():  # where its time went, per stage
        from .costs import stages

        stages(results / "benchmarks").to_csv(staging / STAGES, float_format="%.1f")
    given = " ".join(str(c) for c in configs)
    info = {"config": given, "commit": commit, "command": "make study"}
    if given != "config.yaml":
        info["command"] = f"snakemake --cores 2 --configfile {given}"
    info.update(cost or {})
    (staging / RUN_FILE).write_text(yaml.safe_dump(info, sort_keys=False))
    # what the documents say it asked for: its config, or the layered configs merged
    if len(configs) == 1:
        shutil.copyfile(configs[0], staging / "config.yaml")
    else:
        merged = {}
        for path in configs:
            _layer(merged, yaml.safe_load(path.read_text()) or {})
        (staging / "config.yaml").write_text(yaml.safe_dump(merged, sort_keys=False))
    shutil.rmtree(folder, ignore_errors=True)
    staging.rename(folder)
    return sorted(folder.rglob("*"))
