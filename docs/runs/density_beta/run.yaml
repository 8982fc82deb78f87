config: config.yaml
commit: b297ea6
command: python benchmarks/density_beta.py results/table_tennis_paddle --output density_beta.csv
wall_s: 1419
cpu_s: 1238
note: density_beta.csv on the results of docs/runs/default (82a7f3d), on one core beside a study;
  density_beta_smoke.csv on the smoke study's results (8791ac0) with --folds 3 --train-sets 2
  --initial 4 --added 4
