config: workflow/configs/objects.yaml
commit: 1bc9e4c
command: snakemake --cores 2 --configfile workflow/configs/objects.yaml
wall_s: 5077
cpu_s: 7724
note: a fresh clone on the 2-core machine; for its first 35 minutes another study's
  labeling ran beside it (its wall time is an upper bound); SSKLR's curves on the
  nested 1000 unlabeled grasps, the paired table, the claims and objects.csv made
  at 3ef2db0 from the run's own results (90 s); its claims (and objects.csv, unlabeled_size_paired.csv
  where it has them) recomputed at 35d2709 from the run's own curves
