config: config.yaml
commit: 82a7f3d
command: make study
wall_s: 1624
cpu_s: 2887
note: a fresh clone on the 2-core machine; short unit tests and dry runs (about 4
  CPU-minutes) ran beside it, so its wall time is an upper bound; its claims (and
  objects.csv, unlabeled_size_paired.csv where it has them) recomputed at 35d2709
  from the run's own curves
