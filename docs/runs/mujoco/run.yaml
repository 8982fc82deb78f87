config: config.yaml workflow/configs/mujoco.yaml
commit: 01a8a45
command: snakemake --cores 2 --configfile config.yaml workflow/configs/mujoco.yaml
wall_s: 1982
cpu_s: 3762
note: a fresh clone on the 2-core machine; short tests and benchmark trials (about
  4 CPU-minutes) ran beside it, so its wall time is an upper bound; its claims (and
  objects.csv, unlabeled_size_paired.csv where it has them) recomputed at 35d2709
  from the run's own curves
