config: config.yaml workflow/configs/wide_grid.yaml
commit: 8791ac0
command: snakemake --cores 2 --configfile config.yaml workflow/configs/wide_grid.yaml
wall_s: 1006
cpu_s: 1874
note: a fresh clone on the 2-core machine, alone; its claims (and objects.csv, unlabeled_size_paired.csv
  where it has them) recomputed at 35d2709 from the run's own curves
