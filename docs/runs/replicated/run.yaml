config: workflow/configs/replicated.yaml
commit: 01a8a45
command: snakemake --cores 2 --configfile workflow/configs/replicated.yaml
wall_s: 1251
cpu_s: 2380
note: a fresh clone on the 2-core machine; document rendering and a 12-grasp replay
  (about 1 CPU-minute) ran beside it; its claims (and objects.csv, unlabeled_size_paired.csv
  where it has them) recomputed at 35d2709 from the run's own curves
