config: config.yaml workflow/configs/parallel_jaw.yaml
commit: 01a8a45
command: snakemake --cores 2 --configfile config.yaml workflow/configs/parallel_jaw.yaml
wall_s: 421
cpu_s: 749
note: a fresh clone on the 2-core machine, alone; hands_agreement.csv, hands_shares.csv
  and figures/hands.png are graspstudy hands-compare of its labels against docs/runs/default's
  (the Barrett on the same hypotheses); its claims (and objects.csv, unlabeled_size_paired.csv
  where it has them) recomputed at 35d2709 from the run's own curves
