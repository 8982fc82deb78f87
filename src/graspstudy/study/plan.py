"""Which curves a study runs, from its completed config: the workflow's planning as Python.

The rules (``workflow/rules/common.smk``) ask a :class:`StudyPlan` which model runs which
strategy, which curve files the summary reads and how the main curves are grouped into
family jobs; the tests ask it the same, without starting Snakemake. Model and strategy
properties come from their registries (``learn.models``, ``learn.query``), so a registered
model or strategy is planned with no other file edited.
"""

from __future__ import annotations

from ..base.names import noise_curve
from ..learn import models
from ..learn.query import batch_name

RESULTS = "<results>"  # the results folder, as the rules' paths name it

# the report's categories in reading order: the verdicts, the paper's figures, where the
# labels come from, then each question the study asks beyond the paper, the checks last
REPORT_CATEGORIES = (
    "Summary",
    "Curves",
    "On-policy",
    "Hypotheses",
    "Labels",
    "Affordance",
    "Selection",
    "Soft labels",
    "Unlabeled data",
    "Kernels",
    "Query strategies",
    "Calibration",
    "Replicates",
    "Objects",
    "Across objects",
    "Solver check",
)


def report_category(name: str) -> str:
    """A report category's name, numbered so the report (which sorts them by name) lists
    them in reading order."""
    if name not in REPORT_CATEGORIES:
        raise ValueError(f"report category {name!r}: not one of {', '.join(REPORT_CATEGORIES)}")
    return f"{REPORT_CATEGORIES.index(name) + 1:02d} {name}"


class StudyPlan:
    """The curves of the study ``config`` (completed by ``study.config.checked_config``)."""

    def __init__(self, config: dict):
        self.study = study = config["study"]
        self.offline = list(study["offline"])
        size = study["batch_size"]
        batches = [batch_name(s, size) for s in study["batch_strategies"]] if size > 1 else []
        # beyond the paper's two: the query strategies and the batch family, main curves only
        self.new_strategies = list(study["query_strategies"]) + batches
        semi = "ssklr" in study["models"]
        self.kernel_models = list(study.get("kernel_comparison", []))
        # the soft-label ablation's noise rates (percent) and variants: random sampling
        self.soft_label_noise = list(study.get("soft_label_noise", [])) if semi else []
        self.soft_label_variants = list(study.get("soft_label_variants", [])) if semi else []
        self.replicate_models = list(study["replicate_models"])
        self.across = list(study["across_objects"])

    def model_strategies(self) -> list[tuple[str, str]]:
        """(model, strategy) of the main curves: random sampling only for the models whose
        spec says ``checkpoints_only``, the paper's strategies only where it says
        ``paper_strategies_only``; the new strategies for the others."""
        paper = list(self.study["strategies"])
        pairs = []
        for m in self.study["models"]:
            spec = models.model_spec(m)
            for s in paper + self.new_strategies:
                if spec.checkpoints_only and s != "random":
                    continue
                if spec.paper_strategies_only and s not in paper:
                    continue
                pairs.append((m, s))
        return pairs

    def family_strategies(self, model: str) -> list[str]:
        """The main curves' strategies of ``model``, in the order of ``model_strategies``."""
        return [s for m, s in self.model_strategies() if m == model]

    def study_curves(self) -> list[str]:
        """Every curve file the summary reads: the main curves, the chordal kernel's, the
        soft-label ablation's (noise rates and variants)."""
        curves = f"{RESULTS}/{{}}/curves"
        return (
            [f"{curves.format(o)}/{m}_{s}.parquet" for o in self.offline
             for m, s in self.model_strategies()]
            + [f"{curves.format(o)}/{m}_random_chordal.parquet" for o in self.offline
               for m in self.kernel_models]
            + [f"{curves.format(o)}/{noise_curve(n)}_random.parquet" for o in self.offline
               for n in self.soft_label_noise]
            + [f"{curves.format(o)}/ssklr_{v}_random.parquet" for o in self.offline
               for v in self.soft_label_variants]
        )  # fmt: skip

    def curve_families(self) -> list[tuple[str, list, str, list]]:
        """(name, objects, model, strategies) of each family job of main curves: every
        model's main curves on the offline objects, and the replicate models' paper curves
        on the other objects compared across objects."""
        families = [
            (m, self.offline, m, self.family_strategies(m))
            for m in (self.study["models"] if self.offline else [])
        ]
        others = [o for o in self.across if o not in self.offline]
        return families + [
            (f"{m}_paper", others, m, list(self.study["strategies"]))
            for m in (self.replicate_models if others else [])
        ]
