config: config.yaml workflow/configs/parallel_jaw.yaml
commit: 084a67c
command: snakemake --cores 2 --configfile config.yaml workflow/configs/parallel_jaw.yaml
wall_s: 582
cpu_s: 1013
note: a fresh clone on the 2-core machine, alone; hands_agreement.csv, hands_shares.csv
  and figures/hands.png are graspstudy hands-compare of its labels against docs/runs/default's
  (the Barrett on the same hypotheses)
