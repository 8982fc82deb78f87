"""Which curves a study runs, from its completed config: the workflow's planning as Python.

The rules (``workflow/rules/common.smk``) ask a :class:`StudyPlan` which model runs which
strategy, which curve files the summary reads, how the main curves are grouped into family
jobs, which analyses the config turns on and so which files the study makes (its targets);
the tests ask it the same, without starting Snakemake. Model and strategy
properties come from their registries (``learn.models``, ``learn.query``), so a registered
model or strategy is planned with no other file edited.
"""

from __future__ import annotations

from ..base.names import noise_curve
from ..learn import models
from ..learn.query import batch_name

RESULTS = "<results>"  # the results folder, as the rules' paths name it
NOISE_SCALES = (0, 0.5, 1, 2)  # the label-stability sweep's default (labels.robust)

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
    "A robot from its first grasp",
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
        self.replicates = study["replicates"]
        self.across = list(study["across_objects"])
        self.objects = list(config["objects"])
        self.onpolicy = list(config["onpolicy"]["objects"])
        self.engine_objects = list(config["engines"]["objects"])
        self.solver_check = bool(config["solver_check"]["models"])
        self.robust = config["labels"]["robust"]  # None: no robust labels
        self.ferrari_canny = config.get("simulation", {}).get("ferrari_canny", True)
        # models with the honest nested selection beside the paper's
        self.nested_models = [m for m in study["models"] if m in study["nested_selection"]]
        # models beyond KLR and SSKLR whose readings of eq. (1) and (3) get their own figure
        self.reading_models = [m for m in study["models"] if models.model_spec(m).reading]
        # the wider grid: its models and bandwidth multipliers (as the Gram files name them)
        wide = study["wide_grid"]
        self.wide_models = (
            [m for m in wide["models"] if m in study["models"]] if self.offline else []
        )
        self.wide_scales = [f"{float(s):g}" for s in wide["bandwidth_scale"]]
        # the wider grid taken apart over replicates: its arms (name -> model, kernel, grid)
        arms = study["wide_replicated"]["arms"]
        self.wide_arms = dict(arms) if self.offline else {}
        self.unlabeled_sizes = list(study.get("unlabeled_sizes", []))  # SSKLR's smaller sets
        # robots from their first grasp: the objects, and the models their arms fit
        self.cold_start = list(config.get("cold_start", {}).get("objects", []))
        # the objects with a dataset (and its recordings and closure table): every object,
        # but in a survey (learnability.survey) only those something learns on
        learned = set(self.offline) | set(self.onpolicy) | set(self.across)
        learned |= set(self.cold_start)
        self.learned = [
            o for o in self.objects if not config["learnability"]["survey"] or o in learned
        ]
        self.across_summary = (
            len(self.across) > 1 and self.replicates > 1 and bool(self.replicate_models)
        )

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

    # the path lists the rules read: <results>-relative, in the order the rules give them

    def stopping_curves(self) -> list[str]:
        """The main curves evaluated at every round (the stopping rule's)."""
        at_checkpoints = set(self.study["random_at_checkpoints"])
        return [
            f"{RESULTS}/{o}/curves/{m}_{s}.parquet"
            for o in self.offline
            for m, s in self.model_strategies()
            if not (
                s == "random" and (models.model_spec(m).checkpoints_only or m in at_checkpoints)
            )
        ]

    def robust_tables(self) -> list[str]:
        """The robust labels (labels.robust) of the offline objects: at the noise of
        simulation.noise, and their labeled grasps at each other scale of the sweep."""
        scales = [s for s in self.robust.get("noise_scales", NOISE_SCALES) if s != 1]
        return [f"{RESULTS}/{o}/robust_labels.parquet" for o in self.offline] + [
            f"{RESULTS}/{o}/robust_labels_x{s}.parquet" for o in self.offline for s in scales
        ]

    def wide_selections(self) -> list[str]:
        return [
            f"{RESULTS}/{o}/selection/{m}_wide.json" for o in self.offline for m in self.wide_models
        ]

    def wide_curves(self) -> list[str]:
        """The wider grid's curves: its models with the paper's strategies."""
        return [
            f"{RESULTS}/{o}/curves/{m}_wide_{s}.parquet"
            for o in self.offline
            for m in self.wide_models
            for s in self.study["strategies"]
        ]

    def unlabeled_size_curves(self) -> list[str]:
        """SSKLR's curves at each unlabeled-set size, the full size (the main curves) too."""
        paper = self.study["strategies"]
        return [
            f"{RESULTS}/{o}/curves/ssklr_{s}_u{n}.parquet"
            for o in self.offline
            for s in paper
            for n in self.unlabeled_sizes
        ] + [f"{RESULTS}/{o}/curves/ssklr_{s}.parquet" for o in self.offline for s in paper]

    def gram_summaries(self) -> list[str]:
        """The Gram summaries the study computes: every offline, on-policy and cross-object
        object's, the chordal kernel's where it is compared, the wider grid's bandwidths'."""
        learned = set(self.offline) | set(self.onpolicy) | set(self.across)
        grams = [f"{RESULTS}/{o}/gram.json" for o in sorted(learned)]
        chordal = (
            [f"{RESULTS}/{o}/gram_chordal.json" for o in self.offline] if self.kernel_models else []
        )
        scales = [s for s in self.wide_scales if float(s) != 1] if self.wide_models else []
        return (
            grams
            + chordal
            + [f"{RESULTS}/{o}/gram_x{s}.json" for o in self.offline for s in scales]
        )

    def replicate_curves(self, objects=None) -> list[str]:
        """Every replicate's curves of the replicate models on ``objects`` (default the
        offline ones), replicate 0 being the main ones."""
        objects = self.offline if objects is None else objects
        paper = self.study["strategies"]
        main = [
            f"{RESULTS}/{o}/curves/{m}_{s}.parquet"
            for o in objects
            for m in self.replicate_models
            for s in paper
        ]
        return main + [
            f"{RESULTS}/{o}/replicates/{r}/curves/{m}_{s}.parquet"
            for o in objects
            for r in range(1, self.replicates)
            for m in self.replicate_models
            for s in paper
        ]

    def engine_label_tables(self) -> list[str]:
        return [f"{RESULTS}/{o}/engine_labels.parquet" for o in self.engine_objects]

    def targets(self) -> list[str]:
        """Every output of the study, intermediates included, in the order the ``all`` rule
        asks for them: deleting any of them reruns it and, through its newer timestamp, only
        what depends on it. ``rule:NAME`` stands for every output of the rule NAME (the
        rules own their paths); the rest are paths."""
        learned, offline = self.learned, self.offline
        per_object = [
            f"{RESULTS}/{o}/{f}"
            for f in ("hypotheses.png", "outcomes.png", "labels.parquet")
            for o in self.objects
        ]
        per_object += [
            f"{RESULTS}/{o}/{f}" for f in ("dataset.json", "recordings") for o in learned
        ]
        if learned and self.ferrari_canny:
            per_object += [f"{RESULTS}/grasp_quality.csv", f"{RESULTS}/figures/grasp_quality.png"]
        per_object.append("rule:learnability")
        studied = (
            [f"{RESULTS}/{o}/affordance.png" for o in offline]
            if "ssklr" in self.study["models"]
            else []
        )
        studied += [f"{RESULTS}/{o}/gram.npz" for o in offline] + [
            f"{RESULTS}/{o}/selection/{m}.json" for o in offline for m in self.study["models"]
        ]  # fmt: skip
        studied += [
            f"{RESULTS}/{o}/selection/{m}_nested.json" for o in offline for m in self.nested_models
        ]
        if self.robust is not None and offline:
            studied.append(f"{RESULTS}/label_stability.csv")
            studied += [f"{RESULTS}/{o}/calibration.csv" for o in offline]
            studied += [f"{RESULTS}/figures/{o}_calibration.png" for o in offline]
        onpolicy = [f"{RESULTS}/{o}/onpolicy.json" for o in self.onpolicy]
        if self.solver_check:
            onpolicy += [f"{RESULTS}/{o}/solver_check.csv" for o in offline]
        summary = []
        if offline:
            summary = [
                f"{RESULTS}/summary.csv",
                f"{RESULTS}/findings.rst",
                f"{RESULTS}/claims.csv",
                "rule:paper_figures",
                "rule:query_strategies",
                "rule:stopping",
            ]
            summary += ["rule:kernel_figure"] if self.kernel_models else []
            summary += ["rule:objects_figure"] if len(offline) > 1 else []
            summary += ["rule:unlabeled_size"] if self.unlabeled_sizes else []
            summary += ["rule:soft_label_figures"] if "ssklr" in self.study["models"] else []
            summary += ["rule:readings_figure"] if self.reading_models else []
            if self.replicates > 1 and self.replicate_models:
                summary += ["rule:replicates", "rule:claims_replicates"]
        summary += ["rule:objects_summary"] if self.across_summary else []
        if self.wide_models:
            summary += [
                f"{RESULTS}/summary_wide.csv",
                *self.wide_selections(),
                "rule:wide_grid_figure",
            ]
        summary += ["rule:wide_replicated"] if self.wide_arms else []
        summary += ["rule:cold_start_report"] if self.cold_start else []
        spectra = [f"{RESULTS}/kernels.csv"] if self.gram_summaries() else []
        engines = (
            [
                "rule:engine_agreement",
                *self.engine_label_tables(),
                *(f"{RESULTS}/{o}/engine_replays" for o in self.engine_objects),
            ]
            if self.engine_objects
            else []
        )
        return per_object + studied + onpolicy + self.study_curves() + summary + spectra + engines
