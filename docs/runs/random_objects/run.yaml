config: workflow/configs/random_objects.yaml
commit: 01a8a45
command: snakemake --cores 2 --configfile workflow/configs/random_objects.yaml
wall_s: 2324
cpu_s: 3548
note: a fresh clone on the 2-core machine, after random_survey in the same results
  folder; a benchmark (about 20 CPU-minutes) ran beside its first half, so its wall
  time is an upper bound; its claims (and objects.csv, unlabeled_size_paired.csv where
  it has them) recomputed at 35d2709 from the run's own curves
